#include "calvaria/planning/plan/postop_matching.hpp"

#include <fmt/format.h>

#include "calvaria/planning/common/error.hpp"

namespace calvaria {
namespace {

// A segment the plan leaves where the cut left it.
bool unmoved(const EvaluatedSegment& segment) { return segment.pose().isApprox(Eigen::Isometry3d::Identity(), 1e-12); }

RigidMotion rigidMotion(const Eigen::Isometry3d& pose) { return {pose.linear(), pose.translation()}; }

TriMesh movedMesh(const TriMesh& mesh, const RigidMotion& motion) {
  TriMesh out = mesh;
  transformMesh(out, motion.rotation, motion.translation);
  return out;
}

}  // namespace

PostopOutcome matchPostop(const Plan& plan, PlanEvaluation& evaluation, const TriMesh& postop, const PostopOptions& options) {
  struct Moved {
    const EvaluatedOsteotomy* osteotomy;
    const EvaluatedSegment* segment;
  };
  TriMesh base;
  std::vector<Moved> moved;
  for (const Product& product : plan.products) {
    const auto* osteotomy = std::get_if<OsteotomyProduct>(&product);
    if (!osteotomy) continue;
    const EvaluatedOsteotomy& evaluated = evaluation.osteotomy(plan, *osteotomy);
    for (const EvaluatedSegment& segment : evaluated.segments) {
      if (unmoved(segment)) appendMesh(base, *segment.mesh);
      else moved.push_back({&evaluated, &segment});
    }
  }
  if (moved.empty() && base.empty()) throw Error("the plan has no osteotomy: there are no bone segments to match the post-operative skull to");
  if (base.empty()) throw Error("the plan moves every bone segment: no unmoved bone is left to match the post-operative skull to");
  if (moved.empty()) throw Error("the plan moves no bone segment: compare the skulls with `calvaria compare` instead");

  PostopOutcome outcome;
  ComparisonOptions baseOptions;
  baseOptions.thinningMm = options.thinningMm;
  baseOptions.icp.trimmedShare = options.baseTrimmedShare;
  const DistanceTarget target(postop);
  SurfaceComparison baseMatch;
  try {
    baseMatch = compareSurfaces(base, target, baseOptions);
  } catch (const Error& error) {
    throw Error(std::string("matching the unmoved bone to the post-operative skull: ") + error.what());
  }
  outcome.planToPostop = baseMatch.motion;
  outcome.baseRmsMm = baseMatch.alignmentRmsMm;
  outcome.baseIterations = baseMatch.iterations;
  outcome.basePoints = baseMatch.pointsAfterThinning;

  for (const Moved& m : moved) {
    SegmentOutcome s;
    s.osteotomy = m.osteotomy->product->id;
    s.number = m.segment->number;
    s.entityId = m.segment->entity->id;
    s.name = m.segment->entity->name;
    const RigidMotion planned = rigidMotion(m.segment->pose()).then(outcome.planToPostop);  // as cut -> planned, in the post-op frame
    s.planned = movedMesh(*m.segment->mesh, planned);
    const Eigen::MatrixX3d points = rowsAt(s.planned.V, thinOnGrid(s.planned.V, options.thinningMm));
    IcpOptions icp;
    icp.trimmedShare = options.segmentTrimmedShare;
    IcpResult fit;
    try {
      fit = alignByIcp(points, target, RigidMotion{}, icp);
    } catch (const Error& error) {
      throw Error(fmt::format("matching {} ({}) to the post-operative skull: {}", s.name.empty() ? s.entityId : s.name, s.entityId, error.what()));
    }
    s.fitRmsMm = fit.rmsMm;
    s.iterations = fit.iterations;
    // In the plan's frame: into the post-operative frame, the segment's own correction, back.
    s.plannedToAchieved = outcome.planToPostop.then(fit.motion).then(outcome.planToPostop.inverse());
    const Eigen::Vector3d centroid = outcome.planToPostop.inverse().apply(s.planned.V.colwise().mean().transpose());
    s.centroidShiftMm = s.plannedToAchieved.apply(centroid) - centroid;
    s.rotationDegrees = s.plannedToAchieved.angleDegrees();
    ComparisonOptions where;
    where.alignment = AlignmentMethod::None;
    where.thinningMm = options.thinningMm;
    s.plannedAgainstOutcome = compareSurfaces(s.planned, target, where);
    outcome.segments.push_back(std::move(s));
  }
  return outcome;
}

}  // namespace calvaria
