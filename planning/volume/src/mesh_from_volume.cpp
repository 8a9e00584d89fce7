#include "calvaria/planning/volume/mesh_from_volume.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/mesh/mesh_repair.hpp"
#include "calvaria/planning/mesh/mesh_simplify.hpp"
#include "calvaria/planning/mesh/mesh_topology.hpp"
#include "volume_filter.hpp"

namespace calvaria {
namespace {

// Cube corners are numbered by bits: x = bit 0, y = bit 1, z = bit 2. The six Kuhn tetrahedra are the
// monotone paths from corner 0 to corner 7, one per order of the axes.
constexpr std::array<std::array<int, 4>, 6> kTetrahedra = {{
    {0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7}, {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7},
}};

Eigen::Vector3d cornerOffset(int corner) { return Eigen::Vector3d(corner & 1, (corner >> 1) & 1, (corner >> 2) & 1); }

// Padded grid access: indices outside the volume read as the padding value. The padding is the
// volume's lowest value, or the mirror image of its highest about the iso value if that is lower: a
// 0/1 mask padded with 0 crosses halfway, as it does inside.
class PaddedGrid {
 public:
  PaddedGrid(const Volume& volume, double iso) : volume_(volume), values_(voxelValues(volume)) {
    const auto [lowest, highest] = std::minmax_element(values_.begin(), values_.end());
    outside_ = std::min(*lowest, 2.0 * iso - *highest);
  }

  double at(int i, int j, int k) const {
    if (i < 0 || j < 0 || k < 0 || i >= volume_.size[0] || j >= volume_.size[1] || k >= volume_.size[2]) return outside_;
    return values_[volume_.index(i, j, k)];
  }

 private:
  const Volume& volume_;
  std::vector<double> values_;
  double outside_ = 0.0;
};

class TetrahedraMarcher {
 public:
  TetrahedraMarcher(const Volume& volume, double iso)
      : volume_(volume),
        iso_(iso),
        toPatient_(volume.voxelToPatient()),
        grid_(volume, iso),
        slabWidth_(volume.size[0] + 2),
        slabPoints_(static_cast<std::size_t>(volume.size[0] + 2) * static_cast<std::size_t>(volume.size[1] + 2)) {
    for (auto& slab : slabs_) slab.assign(slabPoints_ * 8, -1);
  }

  TriMesh run(const std::function<void(double)>& progress) {
    const int nx = volume_.size[0], ny = volume_.size[1], nz = volume_.size[2];
    for (int k = -1; k < nz; ++k) {
      layer_ = k;
      for (int j = -1; j < ny; ++j)
        for (int i = -1; i < nx; ++i) marchCell(i, j, k);
      std::swap(slabs_[0], slabs_[1]);
      std::fill(slabs_[1].begin(), slabs_[1].end(), -1);
      if (progress) progress(double(k + 2) / double(nz + 1));
    }
    TriMesh mesh = meshFromArrays(positions_, faces_);
    // Orientation was decided in voxel space; a mirroring voxel-to-patient map turns it inside out.
    if (toPatient_.determinant() < 0.0) mesh.F.col(1).swap(mesh.F.col(2));
    return mesh;
  }

 private:
  void marchCell(int i, int j, int k) {
    std::array<double, 8> value;
    int insideCount = 0;
    for (int c = 0; c < 8; ++c) {
      value[c] = grid_.at(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
      insideCount += value[c] > iso_;
    }
    if (insideCount == 0 || insideCount == 8) return;
    cell_ = {i, j, k};
    for (const auto& tet : kTetrahedra) marchTetrahedron(tet, value);
  }

  void marchTetrahedron(const std::array<int, 4>& tet, const std::array<double, 8>& value) {
    std::array<int, 4> inside{}, outside{};
    int ni = 0, no = 0;
    for (int c : tet) (value[c] > iso_ ? inside[ni++] : outside[no++]) = c;
    if (ni == 0 || no == 0) return;
    const Eigen::Vector3d outward = centroid(outside, no) - centroid(inside, ni);
    if (ni == 1) {
      emitTriangle({edgeVertex(inside[0], outside[0], value), edgeVertex(inside[0], outside[1], value),
                    edgeVertex(inside[0], outside[2], value)}, outward);
    } else if (ni == 3) {
      emitTriangle({edgeVertex(outside[0], inside[0], value), edgeVertex(outside[0], inside[1], value),
                    edgeVertex(outside[0], inside[2], value)}, outward);
    } else {
      // Two in, two out: the section is a quad a-c, a-d, b-d, b-c around the tetrahedron.
      const EdgePoint q0 = edgeVertex(inside[0], outside[0], value), q1 = edgeVertex(inside[0], outside[1], value),
                      q2 = edgeVertex(inside[1], outside[1], value), q3 = edgeVertex(inside[1], outside[0], value);
      emitTriangle({q0, q1, q2}, outward);
      emitTriangle({q0, q2, q3}, outward);
    }
  }

  struct EdgePoint {
    int vertex;
    Eigen::Vector3d probe;  // edge midpoint in cell-local voxel coordinates, for the orientation test
  };

  static Eigen::Vector3d centroid(const std::array<int, 4>& corners, int count) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int n = 0; n < count; ++n) sum += cornerOffset(corners[n]);
    return sum / count;
  }

  // The surface vertex on the edge between two corners of the current cell, made once per grid edge.
  EdgePoint edgeVertex(int cornerA, int cornerB, const std::array<double, 8>& value) {
    // Along a Kuhn path one corner's bits contain the other's: make `low` the one with fewer bits.
    int low = cornerA, high = cornerB;
    if ((low & high) != low) std::swap(low, high);
    const int direction = low ^ high;  // 1..7
    const int px = cell_[0] + (low & 1), py = cell_[1] + ((low >> 1) & 1), pz = cell_[2] + ((low >> 2) & 1);
    // Keeping the crossing a hair inside the edge (1e-4 voxel) keeps triangles from collapsing where a
    // voxel value equals the iso value, as integer CT values often do.
    const double t = std::clamp((iso_ - value[low]) / (value[high] - value[low]), 1e-4, 1.0 - 1e-4);
    const Eigen::Vector3d local = cornerOffset(low) + t * (cornerOffset(high) - cornerOffset(low));
    // Orientation is decided on the edge midpoints: that triangle is never degenerate and is a
    // continuous deformation of the real one inside the tetrahedron, so it faces the same way.
    const Eigen::Vector3d midpoint = 0.5 * (cornerOffset(low) + cornerOffset(high));

    std::vector<int>& slab = slabs_[pz - layer_];
    int& slot = slab[(static_cast<std::size_t>(px + 1) + static_cast<std::size_t>(py + 1) * slabWidth_) * 8 +
                     static_cast<std::size_t>(direction)];
    if (slot < 0) {
      slot = static_cast<int>(positions_.size() / 3);
      const Eigen::Vector3d voxel = Eigen::Vector3d(cell_[0], cell_[1], cell_[2]) + local;
      const Eigen::Vector3d p = volume_.origin + toPatient_ * voxel;
      positions_.insert(positions_.end(), {p.x(), p.y(), p.z()});
    }
    return {slot, midpoint};
  }

  void emitTriangle(const std::array<EdgePoint, 3>& t, const Eigen::Vector3d& outward) {
    const Eigen::Vector3d normal = (t[1].probe - t[0].probe).cross(t[2].probe - t[0].probe);
    if (normal.dot(outward) >= 0.0) faces_.insert(faces_.end(), {t[0].vertex, t[1].vertex, t[2].vertex});
    else faces_.insert(faces_.end(), {t[0].vertex, t[2].vertex, t[1].vertex});
  }

  const Volume& volume_;
  double iso_;
  Eigen::Matrix3d toPatient_;
  PaddedGrid grid_;
  std::size_t slabWidth_;
  std::size_t slabPoints_;
  std::array<std::vector<int>, 2> slabs_;  // vertex per (grid point, edge direction) at z = layer, layer + 1
  int layer_ = 0;
  std::array<int, 3> cell_{};
  std::vector<double> positions_;
  std::vector<int> faces_;
};

// Enclosed volume of each component (mm³), from the divergence theorem.
std::vector<double> componentVolumes(const TriMesh& mesh, const Components& components) {
  std::vector<double> volume(static_cast<std::size_t>(components.count), 0.0);
  std::vector<Eigen::Vector3d> reference(static_cast<std::size_t>(components.count));
  std::vector<bool> seen(static_cast<std::size_t>(components.count), false);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const auto c = static_cast<std::size_t>(components.faceComponent[static_cast<std::size_t>(f)]);
    if (!seen[c]) reference[c] = mesh.V.row(mesh.F(f, 0)), seen[c] = true;
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)).transpose() - reference[c];
    const Eigen::Vector3d b = mesh.V.row(mesh.F(f, 1)).transpose() - reference[c];
    const Eigen::Vector3d d = mesh.V.row(mesh.F(f, 2)).transpose() - reference[c];
    volume[c] += a.dot(b.cross(d)) / 6.0;
  }
  return volume;
}

}  // namespace

MeshFromVolumeResult meshFromVolume(const Volume& volume, const MeshFromVolumeOptions& options) {
  if (!std::isfinite(options.iso)) throw Error("mesh-from-volume: the iso value must be a finite number");
  // Progress: extraction is the whole job, or its first fifth when the simplification follows.
  const double extractionShare = options.targetTriangles > 0 ? 0.2 : 1.0;
  const auto report = [&](double begin, double share) {
    return [&options, begin, share](double f) {
      if (options.progress) options.progress(begin + share * f);
    };
  };
  MeshFromVolumeResult result;
  if (options.smoothingSigmaMm > 0.0)
    result.mesh = TetrahedraMarcher(gaussianSmoothed(volume, options.smoothingSigmaMm), options.iso).run(report(0.0, extractionShare));
  else
    result.mesh = TetrahedraMarcher(volume, options.iso).run(report(0.0, extractionShare));
  if (result.mesh.F.rows() == 0)
    throw Error("no voxel is above the iso value " + std::to_string(options.iso) + ": the surface is empty");

  const Components components = connectedComponents(result.mesh);
  const std::vector<double> volumes = componentVolumes(result.mesh, components);
  result.componentsFound = components.count;
  std::vector<bool> keep(volumes.size(), true);
  if (options.largestComponentOnly) {
    const auto largest = std::max_element(volumes.begin(), volumes.end()) - volumes.begin();
    for (std::size_t c = 0; c < keep.size(); ++c) keep[c] = static_cast<std::ptrdiff_t>(c) == largest;
  }
  for (std::size_t c = 0; c < keep.size(); ++c)
    if (std::abs(volumes[c]) < options.minComponentVolume) keep[c] = false;
  result.componentsKept = static_cast<int>(std::count(keep.begin(), keep.end(), true));
  if (result.componentsKept == 0)
    throw Error("every surface component encloses less than the minimum volume of " +
                std::to_string(options.minComponentVolume) + " mm³");

  std::vector<int> dropped;
  for (Eigen::Index f = 0; f < result.mesh.F.rows(); ++f)
    if (!keep[static_cast<std::size_t>(components.faceComponent[static_cast<std::size_t>(f)])]) dropped.push_back(int(f));
  if (!dropped.empty()) {
    removeFaces(result.mesh, dropped);
    removeUnusedVertices(result.mesh);
  }
  if (options.targetTriangles > 0)
    result.mesh = simplifyMesh(result.mesh, options.targetTriangles, report(extractionShare, 1.0 - extractionShare));
  return result;
}

}  // namespace calvaria
