#pragma once
// The Plan document: everything a surgical plan is, as data. A plan names its input files (relative to
// the plan, with SHA-256), holds entities with stable ids (plan_entities.hpp), parameters with their
// defaults, and the products `calvaria run` makes (plan_products.hpp). Reading and writing it is
// plan_file.hpp; its file format is documented in docs/plan-format.md.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "calvaria/planning/plan/plan_entities.hpp"
#include "calvaria/planning/plan/plan_products.hpp"

namespace calvaria {

// The plan format version this build reads and writes. A newer file is refused, never half-read.
inline constexpr int kPlanFormatVersion = 1;

enum class InputKind { Mesh, Volume };

struct PlanInput {
  std::string id;
  InputKind kind = InputKind::Mesh;
  std::filesystem::path path;         // relative to the plan file (or absolute)
  std::optional<std::string> sha256;  // lower-case hex; absent until the plan records it
  std::string series{};               // a volume that is a DICOM folder: the series (empty: the CT with most slices)
  std::string segment{};              // a volume that is a 3D Slicer .seg.nrrd: the segment (empty: its only one)
};

// Parameters a plan may override; the defaults are the values used when a plan says nothing.
struct PlanParameters {
  double weldToleranceMm = 0.0;  // 0: weld bit-identical corners only (what STL needs)
};

struct Plan {
  std::string id;     // identifies the plan on every printout
  std::string title;
  std::string date;   // ISO 8601 date of the plan (printed on products instead of the clock)
  std::vector<PlanInput> inputs;
  std::vector<Entity> entities;
  PlanParameters parameters;
  std::vector<Product> products;
  unsigned long long nextEntityNumber = 1;  // ids handed out never come back, even after a delete

  const PlanInput* findInput(const std::string& id) const;
  const Product* findProduct(const std::string& id) const;
  const Entity* findEntity(const std::string& id) const;
  // A fresh id such as "reference-point-7" that no entity has ever had.
  std::string newEntityId(const std::string& prefix);
};

// Where an input's file is, given the plan file that names it.
std::filesystem::path resolveInputPath(const std::filesystem::path& planFile, const PlanInput& input);

// A plate product's options with the points of its outline, the closed cut_path it names (none when
// it names none, or no such path).
PlateOptions plateOptionsOf(const PlateProduct& product, const Plan& plan);

}  // namespace calvaria
