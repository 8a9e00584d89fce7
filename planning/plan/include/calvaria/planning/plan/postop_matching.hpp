#pragma once
// The plan against the outcome: the post-operative skull matched to the plan (paper 000 matches the
// post-operative CT to the plan and finds the bone pieces within 1-2 mm). The post-operative skull is
// first matched to the bone the plan leaves where it is (the segments it does not move, or, in a plan
// that cuts nothing, the skull its implant or plate was designed on); then each moved segment is
// matched on its own, by ICP from where the plan puts it, and the motion from its planned to its
// achieved pose reported, with how far the planned segment lies from the outcome.
//
// An implant or a plate is matched the same way, but to its own surface (segmented on the
// post-operative scan by its material): its outer face continues the skull's, so matched to the
// skull it would slide along the bone. Without its own surface only its contour is measured: how far
// the planned device lies from the post-operative skull.

#include <filesystem>
#include <string>
#include <vector>

#include "calvaria/planning/compare/surface_comparison.hpp"
#include "calvaria/planning/plan/plan.hpp"
#include "calvaria/planning/plan/plan_evaluation.hpp"

namespace calvaria {

struct PostopOptions {
  double thinningMm = kThinningGridMm;
  // Points on the plan's unmoved bone (A, the plan's frame) and on the post-operative skull (B), to
  // place the one near the other before ICP: a scan in a pose far from the plan's. Empty: ICP alone.
  LandmarkPairs baseLandmarks;
  // The unmoved bone against the whole post-operative skull: only its worst pairs (where the scan
  // lacks bone, bone has healed over, or an implant now fills the defect) are left out.
  double baseTrimmedShare = 0.9;
  // A moved segment against the skull round it too: its cut faces lie against other bone.
  double segmentTrimmedShare = 0.8;
  // A device against its own surface, which is the device alone: every pair steers, since the few
  // that hold it from sliding along the bone (on its rim, at its holes) are the farthest while it is
  // off; and it creeps along that valley in small steps, so it is followed further.
  IcpOptions deviceIcp = {.trimmedShare = 1.0, .farthestPairMm = 1.0, .maxIterations = 2000, .convergedMm = 0.0005, .maxPoints = 40000, .accelerate = true};
};

// What the plan puts on the patient besides moved bone, as its run made it (plannedDevices).
struct PlannedDevice {
  enum class Kind { Implant, Plate } kind = Kind::Implant;
  std::string productId;
  std::filesystem::path file;         // what the run wrote, and was made
  TriMesh planned;                    // in the plan's frame
  const TriMesh* achieved = nullptr;  // its own surface on the post-operative scan, in that scan's frame; null: none given
};
const char* deviceKindName(PlannedDevice::Kind kind);  // "implant", "plate"

// A moved segment's or a device's outcome.
struct PieceOutcome {
  std::string id, name;            // the bone_segment entity's, or the product's id and its file's name
  std::string osteotomy;           // a segment's
  std::size_t number = 0;          // a segment's, in its osteotomy, from 1
  std::optional<PlannedDevice::Kind> device;  // none: a bone segment
  bool poseFound = false;          // false: a device without its own surface, only measured against the skull
  RigidMotion plannedToAchieved;   // in the plan's frame: from where the plan puts the piece to where it is
  Eigen::Vector3d centroidShiftMm = Eigen::Vector3d::Zero();  // of the planned piece's centroid, LPS
  double rotationDegrees = 0.0;
  double fitRmsMm = 0.0;           // of its own ICP
  int iterations = 0;
  // The piece where planned, measured against the post-operative skull (a segment, a device without
  // its own surface) or against the device's own surface.
  SurfaceComparison plannedAgainstOutcome;
  bool measuredAgainstOwnSurface = false;
  TriMesh planned;                 // the piece where planned, in the post-operative frame
  const std::string& label() const { return name.empty() ? id : name; }
};

struct PostopOutcome {
  RigidMotion planToPostop;        // the unmoved bone's match
  bool baseIsDeviceSkull = false;  // the base was the skull the devices were designed on, not unmoved segments
  double baseRmsMm = 0.0;
  std::optional<double> baseLandmarkRmsMm;  // of the landmark pairs after the match, where given
  int baseIterations = 0;
  std::size_t basePoints = 0;
  std::vector<PieceOutcome> segments;  // the moved ones, by osteotomy and number
  std::vector<PieceOutcome> devices;   // in the plan's order
};

// The plan's implant and plate products as its run wrote them into `productsFolder`, and the skull
// they were designed on (the first one's; empty when the plan has none). Throws FileError for a
// product the run has not made.
struct PlannedDevices {
  std::vector<PlannedDevice> devices;
  TriMesh skull;
};
PlannedDevices plannedDevices(const Plan& plan, PlanEvaluation& evaluation, const std::filesystem::path& productsFolder);
// Whether a plan has an implant or a plate product.
bool hasDevices(const Plan& plan);

// Throws Error for a plan with no osteotomy and no device, one that moves every segment with no
// device skull to match to, one that moves none and has no device, and where a match fails (see
// alignByIcp).
PostopOutcome matchPostop(const Plan& plan, PlanEvaluation& evaluation, const TriMesh& postop, const PlannedDevices& devices = {},
                          const PostopOptions& options = {});

}  // namespace calvaria
