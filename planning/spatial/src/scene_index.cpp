#include "calvaria/planning/spatial/scene_index.hpp"

#include <pthread.h>

#include <map>
#include <mutex>
#include <shared_mutex>
#include <unordered_map>

#include "calvaria/planning/common/error.hpp"
#include "embree_device.hpp"
#include "surface_index_impl.hpp"

namespace calvaria {
namespace {

struct IndexedObject {
  ObjectId id = 0;
  LayerMask layers = layer::kAll;
  std::shared_ptr<const SurfaceIndex> surface;  // null for an object of spheres
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  std::vector<PickSphere> spheres;
  unsigned geometry = RTC_INVALID_GEOMETRY_ID;  // in the top-level scene
};

using ObjectsByGeometry = std::unordered_map<unsigned, const IndexedObject*>;

// A ray context that carries the layers the ray sees, for the filter below.
struct LayerContext {
  RTCIntersectContext embree;  // first member, so Embree's pointer is ours
  const ObjectsByGeometry* objects;
  LayerMask layers;
};

void rejectOtherLayers(const RTCFilterFunctionNArguments* arguments) {
  const auto* context = reinterpret_cast<const LayerContext*>(arguments->context);
  const unsigned instance = RTCHitN_instID(arguments->hit, arguments->N, 0, 0);
  const unsigned top = instance != RTC_INVALID_GEOMETRY_ID ? instance : RTCHitN_geomID(arguments->hit, arguments->N, 0);
  const auto found = context->objects->find(top);
  if (found == context->objects->end() || (found->second->layers & context->layers) == 0) arguments->valid[0] = 0;
}

// The instance transform of a SurfaceIndex's BVH, whose vertices are stored relative to `offset`:
// world = R (stored + offset) + t.
std::array<float, 12> instanceTransform(const Eigen::Isometry3d& pose, const Eigen::Vector3d& offset) {
  const Eigen::Matrix3d rotation = pose.linear();
  const Eigen::Vector3d translation = rotation * offset + pose.translation();
  std::array<float, 12> columnMajor{};
  for (int column = 0; column < 3; ++column)
    for (int row = 0; row < 3; ++row) columnMajor[3 * column + row] = static_cast<float>(rotation(row, column));
  for (int row = 0; row < 3; ++row) columnMajor[9 + row] = static_cast<float>(translation(row));
  return columnMajor;
}

bool isRigid(const Eigen::Isometry3d& pose) {
  const Eigen::Matrix3d r = pose.linear();
  return pose.matrix().allFinite() && (r.transpose() * r - Eigen::Matrix3d::Identity()).norm() < 1e-6 && r.determinant() > 0.0;
}

// A readers–writer lock that lets a waiting change go first: with glibc's default (readers first), a
// steady stream of background queries would hold off moving a segment for milliseconds.
class ChangeFirstLock {
 public:
  ChangeFirstLock() {
    pthread_rwlockattr_t attributes;
    pthread_rwlockattr_init(&attributes);
    pthread_rwlockattr_setkind_np(&attributes, PTHREAD_RWLOCK_PREFER_WRITER_NONRECURSIVE_NP);
    pthread_rwlock_init(&lock_, &attributes);
    pthread_rwlockattr_destroy(&attributes);
  }
  ~ChangeFirstLock() { pthread_rwlock_destroy(&lock_); }
  ChangeFirstLock(const ChangeFirstLock&) = delete;
  ChangeFirstLock& operator=(const ChangeFirstLock&) = delete;
  void lock() { pthread_rwlock_wrlock(&lock_); }
  void unlock() { pthread_rwlock_unlock(&lock_); }
  void lock_shared() { pthread_rwlock_rdlock(&lock_); }
  void unlock_shared() { pthread_rwlock_unlock(&lock_); }

 private:
  pthread_rwlock_t lock_;
};

}  // namespace

struct SceneIndex::Impl {
  RTCScene top = nullptr;
  std::map<ObjectId, IndexedObject> objects;
  ObjectsByGeometry byGeometry;
  mutable ChangeFirstLock mutex;  // queries share it; changes hold it alone

  Impl() {
    top = rtcNewScene(embreeDevice());
    rtcSetSceneFlags(top, RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION | RTC_SCENE_FLAG_ROBUST);
    throwOnEmbreeError("scene index");
  }
  ~Impl() { rtcReleaseScene(top); }

  void detach(ObjectId id) {
    const auto found = objects.find(id);
    if (found == objects.end()) return;
    byGeometry.erase(found->second.geometry);
    rtcDetachGeometry(top, found->second.geometry);
    objects.erase(found);
  }

  // Attaches a made geometry as object `object` and rebuilds the top level.
  void attach(IndexedObject object, RTCGeometry geometry) {
    rtcCommitGeometry(geometry);
    detach(object.id);
    object.geometry = rtcAttachGeometry(top, geometry);
    rtcReleaseGeometry(geometry);
    const ObjectId id = object.id;
    const auto [where, inserted] = objects.insert_or_assign(id, std::move(object));
    byGeometry[where->second.geometry] = &where->second;
    commit("scene index: object " + std::to_string(id));
  }

  void commit(const std::string& what) {
    rtcCommitScene(top);
    throwOnEmbreeError(what);
  }
};

SceneIndex::SceneIndex() : impl_(std::make_unique<Impl>()) {}
SceneIndex::~SceneIndex() = default;

void SceneIndex::addMesh(ObjectId id, std::shared_ptr<const SurfaceIndex> surface, LayerMask layers, const Eigen::Isometry3d& pose) {
  if (!surface) throw Error("scene index: object " + std::to_string(id) + " has no mesh");
  if (!isRigid(pose)) throw Error("scene index: object " + std::to_string(id) + " is given a pose that is not a rigid motion");
  const std::unique_lock lock(impl_->mutex);
  RTCGeometry geometry = rtcNewGeometry(embreeDevice(), RTC_GEOMETRY_TYPE_INSTANCE);
  rtcSetGeometryInstancedScene(geometry, surface->impl_->scene);
  rtcSetGeometryTimeStepCount(geometry, 1);
  const std::array<float, 12> transform = instanceTransform(pose, surface->impl_->offset);
  rtcSetGeometryTransform(geometry, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, transform.data());
  IndexedObject object;
  object.id = id;
  object.layers = layers;
  object.surface = std::move(surface);
  object.pose = pose;
  impl_->attach(std::move(object), geometry);
}

void SceneIndex::addSpheres(ObjectId id, const std::vector<PickSphere>& spheres, LayerMask layers) {
  for (const PickSphere& sphere : spheres)
    if (!sphere.centre.allFinite() || !std::isfinite(sphere.radius) || sphere.radius <= 0.0)
      throw Error("scene index: object " + std::to_string(id) + " has a sphere with a non-finite centre or a radius not above 0");
  const std::unique_lock lock(impl_->mutex);
  RTCGeometry geometry = rtcNewGeometry(embreeDevice(), RTC_GEOMETRY_TYPE_SPHERE_POINT);
  auto* balls = static_cast<float*>(
      rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, 4 * sizeof(float), spheres.size()));
  if (balls == nullptr) {
    rtcReleaseGeometry(geometry);
    throwOnEmbreeError("scene index: object " + std::to_string(id));
    throw Error("scene index: Embree could not allocate the spheres of object " + std::to_string(id));
  }
  for (std::size_t k = 0; k < spheres.size(); ++k) {
    for (int axis = 0; axis < 3; ++axis) balls[4 * k + axis] = static_cast<float>(spheres[k].centre(axis));
    balls[4 * k + 3] = static_cast<float>(spheres[k].radius);
  }
  IndexedObject object;
  object.id = id;
  object.layers = layers;
  object.spheres = spheres;
  impl_->attach(std::move(object), geometry);
}

void SceneIndex::setPose(ObjectId id, const Eigen::Isometry3d& pose) {
  if (!isRigid(pose)) throw Error("scene index: object " + std::to_string(id) + " is given a pose that is not a rigid motion");
  const std::unique_lock lock(impl_->mutex);
  const auto found = impl_->objects.find(id);
  if (found == impl_->objects.end()) throw Error("scene index: there is no object " + std::to_string(id));
  IndexedObject& object = found->second;
  if (!object.surface) throw Error("scene index: object " + std::to_string(id) + " is made of spheres and has no pose");
  object.pose = pose;
  RTCGeometry geometry = rtcGetGeometry(impl_->top, object.geometry);
  const std::array<float, 12> transform = instanceTransform(pose, object.surface->impl_->offset);
  rtcSetGeometryTransform(geometry, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, transform.data());
  rtcCommitGeometry(geometry);
  impl_->commit("scene index: moving object " + std::to_string(id));
}

void SceneIndex::remove(ObjectId id) {
  const std::unique_lock lock(impl_->mutex);
  impl_->detach(id);
  impl_->commit("scene index: removing object " + std::to_string(id));
}

bool SceneIndex::contains(ObjectId id) const {
  const std::shared_lock lock(impl_->mutex);
  return impl_->objects.contains(id);
}

std::optional<PickResult> SceneIndex::pick(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, LayerMask layers,
                                           double maxDistance) const {
  if (!origin.allFinite() || !direction.allFinite() || direction.squaredNorm() == 0.0) return std::nullopt;
  const Eigen::Vector3d unit = direction.normalized();
  const std::shared_lock lock(impl_->mutex);
  RTCRayHit ray{};
  ray.ray.org_x = static_cast<float>(origin.x()), ray.ray.org_y = static_cast<float>(origin.y()), ray.ray.org_z = static_cast<float>(origin.z());
  ray.ray.dir_x = static_cast<float>(unit.x()), ray.ray.dir_y = static_cast<float>(unit.y()), ray.ray.dir_z = static_cast<float>(unit.z());
  ray.ray.tnear = 0.0f;
  ray.ray.tfar = std::isfinite(maxDistance) ? static_cast<float>(maxDistance) : std::numeric_limits<float>::infinity();
  ray.ray.mask = 0xFFFFFFFFu;
  ray.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  ray.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  LayerContext context;
  rtcInitIntersectContext(&context.embree);
  context.objects = &impl_->byGeometry;
  context.layers = layers;
  if (layers != layer::kAll) context.embree.filter = rejectOtherLayers;  // no filter cost when every layer counts
  rtcIntersect1(impl_->top, &context.embree, &ray);
  if (ray.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;

  const bool instanced = ray.hit.instID[0] != RTC_INVALID_GEOMETRY_ID;
  const IndexedObject& object = *impl_->byGeometry.at(instanced ? ray.hit.instID[0] : ray.hit.geomID);
  PickResult result;
  result.object = object.id;
  result.element = ray.hit.primID;
  if (object.surface) {
    // The position from the hit's barycentric weights on the double-precision mesh, so that a
    // picked point lies on the surface to far better than Embree's float ray distance.
    const TriMesh& mesh = object.surface->mesh();
    const double u = ray.hit.u, v = ray.hit.v;
    result.barycentric = Eigen::Vector3d(1.0 - u - v, u, v);
    Eigen::Vector3d local = Eigen::Vector3d::Zero();
    for (int corner = 0; corner < 3; ++corner) local += result.barycentric(corner) * mesh.V.row(mesh.F(ray.hit.primID, corner)).transpose();
    result.position = object.pose * local;
    result.normal = object.pose.linear() * object.surface->impl_->faceNormal(ray.hit.primID);
  } else {
    const PickSphere& sphere = object.spheres.at(ray.hit.primID);
    result.position = origin + static_cast<double>(ray.ray.tfar) * unit;
    result.normal = (result.position - sphere.centre).normalized();
  }
  result.distance = (result.position - origin).dot(unit);
  return result;
}

std::optional<ClosestSurfacePoint> SceneIndex::closestPoint(const Eigen::Vector3d& point, LayerMask layers, double maxDistance) const {
  if (!point.allFinite()) return std::nullopt;
  const std::shared_lock lock(impl_->mutex);
  std::optional<ClosestSurfacePoint> best;
  double bestDistance = maxDistance;
  for (const auto& [id, object] : impl_->objects) {
    if (!object.surface || (object.layers & layers) == 0) continue;
    // Rigid poses keep distances, so the nearest point is looked for in the object's own frame.
    const std::optional<SurfacePoint> nearest = object.surface->closestPoint(object.pose.inverse() * point, bestDistance);
    if (!nearest || nearest->distance >= bestDistance) continue;
    bestDistance = nearest->distance;
    best = ClosestSurfacePoint{id, nearest->face, object.pose * nearest->point, nearest->distance};
  }
  return best;
}

}  // namespace calvaria
