#include "calvaria/interaction/tool.hpp"

namespace calvaria::interaction {

std::optional<MarkerRef> markerUnderRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, const ToolContext& context) {
  const std::optional<PickResult> ball = context.index.pick(origin, direction, layer::kMarker);
  if (!ball) return std::nullopt;
  const auto refs = context.markersOfObject.find(ball->object);
  if (refs == context.markersOfObject.end() || ball->element < 0 || static_cast<std::size_t>(ball->element) >= refs->second.size())
    return std::nullopt;
  constexpr double kMarkerSizeMm = 2.0;
  const std::optional<PickResult> bone = context.index.pick(origin, direction, layer::kBone);
  if (bone && ball->distance > bone->distance + kMarkerSizeMm) return std::nullopt;
  return refs->second[static_cast<std::size_t>(ball->element)];
}

Eigen::Isometry3d poseOfObject(ObjectId object, const ToolContext& context) {
  const auto named = context.entityOfObject.find(object);
  if (named == context.entityOfObject.end()) return Eigen::Isometry3d::Identity();
  const Entity* entity = context.history.plan().findEntity(named->second);
  const auto* segment = entity ? std::get_if<BoneSegmentEntity>(entity) : nullptr;
  return segment ? segment->pose() : Eigen::Isometry3d::Identity();
}

}  // namespace calvaria::interaction
