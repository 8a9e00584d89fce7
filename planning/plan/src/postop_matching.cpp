#include "calvaria/planning/plan/postop_matching.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/io/mesh_io.hpp"
#include "calvaria/planning/mesh/surface_sampling.hpp"

namespace calvaria {
namespace {

namespace fs = std::filesystem;

// A segment the plan leaves where the cut left it.
bool unmoved(const EvaluatedSegment& segment) { return segment.pose().isApprox(Eigen::Isometry3d::Identity(), 1e-12); }

RigidMotion rigidMotion(const Eigen::Isometry3d& pose) { return {pose.linear(), pose.translation()}; }

TriMesh movedMesh(const TriMesh& mesh, const RigidMotion& motion) {
  TriMesh out = mesh;
  transformMesh(out, motion.rotation, motion.translation);
  return out;
}

// A device matched to its own surface lies this close to it, on at least this share of its points.
constexpr double kDeviceOnItsSurfaceMm = 0.5;
constexpr double kLeastDeviceCoverage = 0.6;

// A product's file as the run wrote it.
TriMesh madeMesh(const fs::path& productsFolder, const std::string& file) {
  const fs::path path = productsFolder / file;
  if (!fs::exists(path)) throw FileError(path, "not made yet; run `calvaria run` on the plan into " + productsFolder.string() + " first");
  return readMesh(path);
}

// The skull an implant_design entity names: an earlier product's file, or a mesh input.
TriMesh designSkull(const Plan& plan, PlanEvaluation& evaluation, const fs::path& productsFolder, const std::string& designId) {
  const auto* design = plan.findEntity(designId) ? std::get_if<ImplantDesignEntity>(plan.findEntity(designId)) : nullptr;
  if (!design) throw Error("no implant_design entity '" + designId + "'");
  if (const Product* product = plan.findProduct(design->skull)) return madeMesh(productsFolder, std::visit([](const auto& p) { return p.file; }, *product));
  return *evaluation.mesh(plan, design->skull);
}

// Matches `piece.planned` (in the post-operative frame) to `target` by ICP from where it lies: the
// motion from its planned to its achieved pose, in the plan's frame. `points` lie on piece.planned.
void matchPiece(PieceOutcome& piece, const Eigen::MatrixX3d& points, const DistanceTarget& target, const IcpOptions& icp,
                const RigidMotion& planToPostop) {
  IcpResult fit;
  try {
    fit = alignByIcp(points, target, RigidMotion{}, icp);
  } catch (const Error& error) {
    throw Error(fmt::format("matching {} ({}) to {}: {}", piece.label(), piece.id, piece.device ? "its own surface" : "the post-operative skull",
                            error.what()));
  }
  if (piece.device) {
    // A device's own surface is the device alone: after the match most of the device lies on it,
    // or the segmentation given for it is not it (too coarse a scan for a thin plate, another object).
    const Eigen::MatrixX3d at = moved(points, fit.motion);
    std::size_t near = 0;
    for (Eigen::Index i = 0; i < at.rows(); ++i) near += target.nearest(at.row(i).transpose()).distance <= kDeviceOnItsSurfaceMm ? 1 : 0;
    const double share = double(near) / double(std::max<Eigen::Index>(at.rows(), 1));
    if (share < kLeastDeviceCoverage)
      throw Error(fmt::format("matching {} ({}) to its own surface: only {:.0f} % of the {} lies within {:g} mm of it after the match (at least "
                              "{:.0f} % needed); check its segmentation on the post-operative scan",
                              piece.label(), piece.id, 100.0 * share, deviceKindName(*piece.device), kDeviceOnItsSurfaceMm,
                              100.0 * kLeastDeviceCoverage));
  }
  piece.poseFound = true;
  piece.fitRmsMm = fit.rmsMm;
  piece.iterations = fit.iterations;
  // In the plan's frame: into the post-operative frame, the piece's own correction, back.
  piece.plannedToAchieved = planToPostop.then(fit.motion).then(planToPostop.inverse());
  const Eigen::Vector3d centroid = planToPostop.inverse().apply(piece.planned.V.colwise().mean().transpose());
  piece.centroidShiftMm = piece.plannedToAchieved.apply(centroid) - centroid;
  piece.rotationDegrees = piece.plannedToAchieved.angleDegrees();
}

// Points spread evenly over a device, one per cell of the thinning grid: its vertices alone leave
// its rim (the faces across the bone's thickness, the edges of its screw holes) with none, and the
// rim is what keeps a device's match from sliding along the bone its faces follow.
Eigen::MatrixX3d evenPoints(const TriMesh& device, double gridMm) {
  constexpr std::size_t kMostSamples = 400000;
  const double cellArea = std::max(gridMm, 0.2) * std::max(gridMm, 0.2);
  const auto count = static_cast<std::size_t>(std::min<double>(kMostSamples, std::ceil(4.0 * surfaceArea(device) / cellArea)));
  const Eigen::MatrixX3d samples = sampleSurface(device, std::max<std::size_t>(count, 1000));
  return gridMm > 0.0 ? rowsAt(samples, thinOnGrid(samples, gridMm)) : samples;
}

void measurePlanned(PieceOutcome& piece, const DistanceTarget& target, const PostopOptions& options) {
  ComparisonOptions where;
  where.alignment = AlignmentMethod::None;
  where.thinningMm = options.thinningMm;
  piece.plannedAgainstOutcome = compareSurfaces(piece.planned, target, where);
}

}  // namespace

const char* deviceKindName(PlannedDevice::Kind kind) { return kind == PlannedDevice::Kind::Implant ? "implant" : "plate"; }

bool hasDevices(const Plan& plan) {
  for (const Product& product : plan.products)
    if (std::holds_alternative<ImplantProduct>(product) || std::holds_alternative<PlateProduct>(product)) return true;
  return false;
}

PlannedDevices plannedDevices(const Plan& plan, PlanEvaluation& evaluation, const fs::path& productsFolder) {
  PlannedDevices out;
  for (const Product& product : plan.products) {
    PlannedDevice device;
    std::string design;
    if (const auto* implant = std::get_if<ImplantProduct>(&product)) {
      device.kind = PlannedDevice::Kind::Implant;
      device.productId = implant->id;
      device.file = implant->file;
      design = implant->design;
    } else if (const auto* plate = std::get_if<PlateProduct>(&product)) {
      device.kind = PlannedDevice::Kind::Plate;
      device.productId = plate->id;
      device.file = plate->file;
      design = plate->design;
    } else {
      continue;
    }
    device.planned = madeMesh(productsFolder, device.file.string());
    device.file = productsFolder / device.file;
    if (out.skull.empty()) out.skull = designSkull(plan, evaluation, productsFolder, design);
    out.devices.push_back(std::move(device));
  }
  return out;
}

PostopOutcome matchPostop(const Plan& plan, PlanEvaluation& evaluation, const TriMesh& postop, const PlannedDevices& devices,
                          const PostopOptions& options) {
  struct Moved {
    const EvaluatedOsteotomy* osteotomy;
    const EvaluatedSegment* segment;
  };
  TriMesh base;
  std::vector<Moved> moved;
  bool anySegment = false;
  for (const Product& product : plan.products) {
    const auto* osteotomy = std::get_if<OsteotomyProduct>(&product);
    if (!osteotomy) continue;
    const EvaluatedOsteotomy& evaluated = evaluation.osteotomy(plan, *osteotomy);
    for (const EvaluatedSegment& segment : evaluated.segments) {
      anySegment = true;
      if (unmoved(segment)) appendMesh(base, *segment.mesh);
      else moved.push_back({&evaluated, &segment});
    }
  }
  const bool withDevices = !devices.devices.empty();
  if (!anySegment && !withDevices)
    throw Error("the plan has no osteotomy, implant or plate: there is nothing to match the post-operative skull to");
  PostopOutcome outcome;
  if (base.empty() && withDevices) {
    base = devices.skull;
    outcome.baseIsDeviceSkull = true;
  }
  if (base.empty()) throw Error("the plan moves every bone segment: no unmoved bone is left to match the post-operative skull to");
  if (moved.empty() && !withDevices)
    throw Error("the plan moves no bone segment and has no implant or plate: compare the skulls with `calvaria compare` instead");

  ComparisonOptions baseOptions;
  baseOptions.thinningMm = options.thinningMm;
  baseOptions.icp.trimmedShare = options.baseTrimmedShare;
  if (options.baseLandmarks.onA.rows() > 0) {
    baseOptions.alignment = AlignmentMethod::LandmarksThenIcp;
    baseOptions.landmarks = options.baseLandmarks;
  }
  const DistanceTarget target(postop);
  SurfaceComparison baseMatch;
  try {
    baseMatch = compareSurfaces(base, target, baseOptions);
  } catch (const Error& error) {
    throw Error(std::string(outcome.baseIsDeviceSkull ? "matching the skull the plan's implant was designed on" : "matching the unmoved bone") +
                " to the post-operative skull: " + error.what());
  }
  outcome.planToPostop = baseMatch.motion;
  outcome.baseRmsMm = baseMatch.alignmentRmsMm;
  outcome.baseLandmarkRmsMm = baseMatch.landmarkRmsMm;
  outcome.baseIterations = baseMatch.iterations;
  outcome.basePoints = baseMatch.pointsAfterThinning;

  for (const Moved& m : moved) {
    PieceOutcome s;
    s.osteotomy = m.osteotomy->product->id;
    s.number = m.segment->number;
    s.id = m.segment->entity->id;
    s.name = m.segment->entity->name;
    const RigidMotion planned = rigidMotion(m.segment->pose()).then(outcome.planToPostop);  // as cut -> planned, in the post-op frame
    s.planned = movedMesh(*m.segment->mesh, planned);
    IcpOptions icp;
    icp.trimmedShare = options.segmentTrimmedShare;
    matchPiece(s, rowsAt(s.planned.V, thinOnGrid(s.planned.V, options.thinningMm)), target, icp, outcome.planToPostop);
    measurePlanned(s, target, options);
    outcome.segments.push_back(std::move(s));
  }

  for (const PlannedDevice& device : devices.devices) {
    PieceOutcome d;
    d.id = device.productId;
    d.name = device.file.filename().string();
    d.device = device.kind;
    d.planned = movedMesh(device.planned, outcome.planToPostop);
    if (device.achieved) {
      const DistanceTarget own(*device.achieved);
      matchPiece(d, evenPoints(d.planned, options.thinningMm), own, options.deviceIcp, outcome.planToPostop);
      measurePlanned(d, own, options);
      d.measuredAgainstOwnSurface = true;
    } else {
      measurePlanned(d, target, options);
    }
    outcome.devices.push_back(std::move(d));
  }
  return outcome;
}

}  // namespace calvaria
