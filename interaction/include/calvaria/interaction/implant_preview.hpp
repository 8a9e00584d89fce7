#pragma once
// The implant of a design made again whenever its markers or parameters change, in a background
// thread (NewestOnlyWorker), so that dragging a marker never waits for it: the session shows the
// newest design finished. The reference surface (mirrored skull, fitted sphere) does not depend on
// the markers, so it is fitted once per reference key and reused with the defect as located then, and the skull's index is built
// once per skull: a marker drag costs the markers' smoothing, triangulation and the solid, not a new
// fit or search.

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "calvaria/interaction/newest_only_worker.hpp"
#include "calvaria/planning/implant/implant_design.hpp"

namespace calvaria::interaction {

// What decides a design's reference surface: the skull, the method and the hints of where the
// defect and the symmetry plane are. Requests with equal keys share one fitted reference.
struct ReferenceKey {
  std::string skull;
  ReferenceMethod method = ReferenceMethod::Automatic;
  bool plainSphere = false;
  std::string referenceMesh;
  std::optional<Eigen::Vector3d> defectCentre;
  std::optional<Plane> symmetryPlane;
  bool operator==(const ReferenceKey&) const = default;
};

struct PreviewResult {
  std::uint64_t request = 0;
  std::optional<ImplantDesign> design;  // nullopt when it could not be made
  std::string problem;                  // why not
  double seconds = 0.0;                 // from the request to the design
  bool templateReused = false;          // the reference of an earlier request served
};

class ImplantPreview {
 public:
  ImplantPreview();
  ~ImplantPreview();  // finishes the design under way, drops the rest

  // Asks for the design of `skull` with `options`. Requests with the same `referenceKey` share one
  // fitted reference. Returns the request's number.
  std::uint64_t request(std::shared_ptr<const TriMesh> skull, const ImplantDesignOptions& options, const ReferenceKey& referenceKey);
  // The newest result finished since the last take(); nullopt when none.
  std::optional<PreviewResult> take() { return worker_.take(); }
  // Blocks until request `number` (or a later one) is finished, and takes its result.
  PreviewResult waitFor(std::uint64_t number) { return worker_.waitFor(number); }
  bool busy() const { return worker_.busy(); }

 private:
  struct Request {
    std::shared_ptr<const TriMesh> skull;
    ImplantDesignOptions options;
    ReferenceKey referenceKey;
    std::chrono::steady_clock::time_point asked;
  };
  struct FittedReference {
    ReferenceKey key;
    TriMesh mesh;
    Eigen::Vector3d defectCentre = Eigen::Vector3d::Zero();
    std::optional<Plane> symmetryPlane;
    ReferenceMethod method = ReferenceMethod::Mirror;
    std::string reason;
    LocatedDefect located;  // the defect as located with it: not searched for again either
  };
  PreviewResult design(const Request& request);

  std::optional<FittedReference> fitted_;  // the worker's own, as is the skull's index
  std::shared_ptr<const TriMesh> indexedSkull_;
  std::unique_ptr<SurfaceIndex> skullIndex_;
  NewestOnlyWorker<Request, PreviewResult> worker_;  // last: it uses the members above
};

}  // namespace calvaria::interaction
