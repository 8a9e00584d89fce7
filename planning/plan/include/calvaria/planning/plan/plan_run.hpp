#pragma once
// `calvaria run`: regenerate every product a plan names, deterministically, into one folder, with a
// report.json of what was made, the parameters used and the figures measured. The same plan and inputs
// give byte-identical files: nothing depends on the clock, the machine or hash order.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "calvaria/planning/io/volume_io.hpp"
#include "calvaria/planning/plan/plan.hpp"

namespace calvaria {

// How an input file compares with the SHA-256 its plan recorded.
struct InputCheck {
  std::string id;
  std::filesystem::path path;  // as resolved against the plan's folder
  std::string sha256;          // of the file now
  enum class Status { Verified, Changed, Unrecorded } status = Status::Verified;
};

// How a volume input is read: the DICOM series or the segment it names.
VolumeReadOptions volumeReadOptions(const PlanInput& input);

// The SHA-256 a plan records for an input at `resolved`: of the file's bytes, or for a DICOM series of
// its voxels and grid (sha256OfVolume), so that renaming or re-sorting the slices changes nothing.
std::string inputSha256(const PlanInput& input, const std::filesystem::path& resolved);

// Hashes every input. Throws FileError for an input that cannot be read.
std::vector<InputCheck> checkInputs(const Plan& plan, const std::filesystem::path& planFile);

struct RunOptions {
  bool acceptChangedInputs = false;  // otherwise a changed input stops the run before anything is written
  std::function<void(const std::string& product, double fraction)> progress;
  std::function<void(const std::string& message)> warn;
};

struct RunResult {
  std::vector<std::filesystem::path> files;  // every product file, then report.json
  std::filesystem::path report;
};

RunResult runPlan(const Plan& plan, const std::filesystem::path& planFile, const std::filesystem::path& outputFolder,
                  const RunOptions& options = {});

}  // namespace calvaria
