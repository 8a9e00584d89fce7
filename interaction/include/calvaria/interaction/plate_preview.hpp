#pragma once
// The cranioplasty plate of a plan's plate product made again whenever its parameters, its outline
// or the implant design it spans change, in a background thread (NewestOnlyWorker): a slider on the
// overlap or the thickness never waits for the plate, and the session shows the newest one made.

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "calvaria/interaction/newest_only_worker.hpp"
#include "calvaria/planning/plate/cranioplasty_plate.hpp"

namespace calvaria::interaction {

struct PlatePreviewResult {
  std::uint64_t request = 0;
  std::optional<CranioplastyPlate> plate;  // nullopt when it could not be made
  std::string problem;                     // why not
  double seconds = 0.0;                    // from the request to the plate
};

class PlatePreview {
 public:
  PlatePreview();
  ~PlatePreview();  // finishes the plate under way, drops the rest

  // Asks for the plate over `defectSurface` (the design's outer surface across the defect) on `skull`.
  std::uint64_t request(std::shared_ptr<const TriMesh> skull, std::shared_ptr<const TriMesh> defectSurface, const PlateOptions& options);
  std::optional<PlatePreviewResult> take() { return worker_.take(); }  // the newest finished since the last take()
  PlatePreviewResult waitFor(std::uint64_t number) { return worker_.waitFor(number); }  // blocks until request `number` or a later one is done
  bool busy() const { return worker_.busy(); }

 private:
  struct Request {
    std::shared_ptr<const TriMesh> skull, defectSurface;
    PlateOptions options;
    std::chrono::steady_clock::time_point asked;
  };
  static PlatePreviewResult plate(const Request& request);
  NewestOnlyWorker<Request, PlatePreviewResult> worker_;
};

}  // namespace calvaria::interaction
