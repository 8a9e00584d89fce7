#include "calvaria/planning/spatial/surface_index.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

#include "calvaria/planning/common/error.hpp"
#include "surface_index_impl.hpp"

namespace calvaria {
namespace {

// A ray context that also carries the list the all-hits filter collects into.
struct CollectingContext {
  RTCIntersectContext embree;  // first member, so Embree's pointer is ours
  std::vector<std::pair<float, unsigned>>* hits;
};

void collectEveryHit(const RTCFilterFunctionNArguments* arguments) {
  auto* context = reinterpret_cast<const CollectingContext*>(arguments->context);
  context->hits->emplace_back(RTCRayN_tfar(arguments->ray, arguments->N, 0),
                              RTCHitN_primID(arguments->hit, arguments->N, 0));
  arguments->valid[0] = 0;  // reject, so the traversal goes on to the next face
}

}  // namespace

SurfaceIndex::SurfaceIndex(const TriMesh& mesh) : impl_(std::make_unique<Impl>()) {
  impl_->mesh = mesh;
  const BoundingBox box = boundingBox(mesh);
  impl_->offset = 0.5 * (box.min + box.max);
  RTCDevice device = embreeDevice();
  impl_->scene = rtcNewScene(device);
  rtcSetSceneFlags(impl_->scene, RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION | RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);
  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                               3 * sizeof(float), static_cast<std::size_t>(mesh.V.rows())));
  auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                 3 * sizeof(unsigned), static_cast<std::size_t>(mesh.F.rows())));
  if (vertices == nullptr || indices == nullptr) throw Error("surface index: Embree could not allocate the mesh buffers");
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v)
    for (int k = 0; k < 3; ++k) vertices[3 * v + k] = static_cast<float>(mesh.V(v, k) - impl_->offset(k));
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) indices[3 * f + k] = static_cast<unsigned>(mesh.F(f, k));
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(impl_->scene, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(impl_->scene);
  throwOnEmbreeError("surface index: Embree could not build the BVH");
}

SurfaceIndex::~SurfaceIndex() = default;
SurfaceIndex::SurfaceIndex(SurfaceIndex&&) noexcept = default;
SurfaceIndex& SurfaceIndex::operator=(SurfaceIndex&&) noexcept = default;

const TriMesh& SurfaceIndex::mesh() const { return impl_->mesh; }

std::optional<SurfaceHit> SurfaceIndex::firstHit(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                                 double maxDistance, double minDistance) const {
  const Eigen::Vector3d unit = direction.normalized();
  RTCRayHit ray = impl_->makeRay(origin, unit, minDistance, maxDistance);
  RTCIntersectContext context;  // no filter: Embree keeps the nearest hit itself
  rtcInitIntersectContext(&context);
  rtcIntersect1(impl_->scene, &context, &ray);
  if (ray.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
  return impl_->makeHit(origin, unit, ray.ray.tfar, ray.hit.primID);
}

std::vector<SurfaceHit> SurfaceIndex::allHits(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                              double maxDistance) const {
  const Eigen::Vector3d unit = direction.normalized();
  RTCRayHit ray = impl_->makeRay(origin, unit, 0.0, maxDistance);
  std::vector<std::pair<float, unsigned>> collected;
  CollectingContext context;
  rtcInitIntersectContext(&context.embree);
  context.embree.filter = collectEveryHit;
  context.hits = &collected;
  rtcIntersect1(impl_->scene, &context.embree, &ray);
  std::sort(collected.begin(), collected.end());
  std::vector<SurfaceHit> hits;
  hits.reserve(collected.size());
  for (const auto& [t, face] : collected) {
    // A ray through a shared edge meets both faces at the same distance: count the crossing once.
    if (!hits.empty() && std::abs(hits.back().distance - t) < 1e-5 &&
        hits.back().normal.dot(unit) * impl_->faceNormal(face).dot(unit) > 0.0)
      continue;
    hits.push_back(impl_->makeHit(origin, unit, t, face));
  }
  return hits;
}

namespace {

struct ClosestQuery {
  const TriMesh* mesh = nullptr;
  Eigen::Vector3d query;  // in mesh coordinates
  SurfacePoint best;
  double bestSquared = std::numeric_limits<double>::infinity();
};

bool visitCandidateFace(RTCPointQueryFunctionArguments* arguments) {
  auto* state = static_cast<ClosestQuery*>(arguments->userPtr);
  const TriMesh& mesh = *state->mesh;
  const unsigned f = arguments->primID;
  const Eigen::Vector3d p = closestPointOnTriangle(state->query, mesh.V.row(mesh.F(f, 0)), mesh.V.row(mesh.F(f, 1)),
                                                   mesh.V.row(mesh.F(f, 2)));
  const double squared = (p - state->query).squaredNorm();
  if (squared >= state->bestSquared) return false;
  state->bestSquared = squared;
  state->best.point = p;
  state->best.face = f;
  arguments->query->radius = static_cast<float>(std::sqrt(squared)) * 1.0001f + 1e-6f;  // only nearer faces now
  return true;
}

}  // namespace

std::optional<SurfacePoint> SurfaceIndex::closestPoint(const Eigen::Vector3d& query, double maxDistance) const {
  ClosestQuery state;
  state.mesh = &impl_->mesh;
  state.query = query;
  if (std::isfinite(maxDistance)) state.bestSquared = maxDistance * maxDistance;
  RTCPointQuery pointQuery{};
  const Eigen::Vector3d local = query - impl_->offset;
  pointQuery.x = static_cast<float>(local.x());
  pointQuery.y = static_cast<float>(local.y());
  pointQuery.z = static_cast<float>(local.z());
  pointQuery.time = 0.0f;
  pointQuery.radius = std::isfinite(maxDistance) ? static_cast<float>(maxDistance) : std::numeric_limits<float>::infinity();
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  rtcPointQuery(impl_->scene, &pointQuery, &context, visitCandidateFace, &state);
  if (state.best.face < 0) return std::nullopt;
  state.best.distance = std::sqrt(state.bestSquared);
  return state.best;
}

bool SurfaceIndex::contains(const Eigen::Vector3d& point) const {
  // Directions no mesh of ours is aligned with, so grazing an edge or a face plane is unlikely.
  static const Eigen::Vector3d directions[3] = {Eigen::Vector3d(0.5773, 0.5774, 0.5775), Eigen::Vector3d(-0.8017, 0.2673, 0.5346),
                                                Eigen::Vector3d(0.1543, -0.9258, 0.3450)};
  int insideVotes = 0;
  for (const Eigen::Vector3d& direction : directions)
    if (allHits(point, direction).size() % 2 == 1) ++insideVotes;
  return insideVotes >= 2;
}

Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                       const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + (d1 / (d1 - d3)) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double denominator = 1.0 / (va + vb + vc);
  return a + ab * (vb * denominator) + ac * (vc * denominator);
}

}  // namespace calvaria
