#pragma once
// Defects as patients have them, for the implant tests and bench/implant_accuracy --set varied: cut
// into the bundled CT skull along every axis a real case varies, each on its own seed.
//  - wall: perpendicular (a trephine), bevelled 15-45° wider outside or wider inside, carved as a
//    ball, ragged (1-3 mm);
//  - outline: round, oval up to 2.5:1 (a decompressive craniectomy), irregular;
//  - size: equivalent radius 12-50 mm; site: frontal, parietal, temporal, occipital, vertex, on and
//    off the midline;
//  - mesher: the skull meshed by Calvaria and cut as a mesh; the bone removed in voxel space, then
//    meshed by Calvaria; by VTK's marching cubes (python3-vtk9) of the mask, raw or Gaussian-smoothed;
//    smoothed and decimated to 100k triangles;
//  - pose: a random rigid motion of the whole skull.
// The removed bone, meshed the same way (not decimated), is the ground truth.

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "calvaria/planning/implant/defect.hpp"
#include "calvaria/planning/mesh/tri_mesh.hpp"
#include "calvaria/planning/volume/volume.hpp"

namespace calvaria::testing {

enum class DefectWallKind { Perpendicular, BevelledOut, BevelledIn, Ball, Ragged };
enum class DefectOutlineKind { Round, Oval, Irregular };
enum class SkullMesher { CutAsMesh, CutInVoxels, VtkMarchingCubes, VtkSmoothed, VtkDecimated };

const char* wallName(DefectWallKind wall);
const char* outlineName(DefectOutlineKind outline);
const char* mesherName(SkullMesher mesher);

struct VariedDefectCase {
  int index = 0;
  DefectWallKind wall = DefectWallKind::Perpendicular;
  DefectOutlineKind outline = DefectOutlineKind::Round;
  SkullMesher mesher = SkullMesher::CutAsMesh;
  std::string site;
  bool midline = false;  // the site lies on the mid-sagittal plane
  DefectSpec spec;       // as cut, in the skull's own pose (centre from the site)
  Eigen::Matrix3d turn = Eigen::Matrix3d::Identity();  // the pose: p -> turn p + move
  Eigen::Vector3d move = Eigen::Vector3d::Zero();
  std::string label() const;  // one line: what the case varies
};

// `count` cases, every wall with every mesher, outlines, sites, sizes and poses drawn from `seed`.
// The centres are placed on the skull by the maker (site directions only here).
std::vector<VariedDefectCase> variedDefectCases(int count = 48, unsigned seed = 2026);

struct MadeDefect {
  TriMesh defective;  // in the case's pose
  TriMesh piece;      // the removed bone, the same mesher, in the case's pose
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // where it was cut, in the case's pose
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();    // the cut axis, in the case's pose
  double removedVolume = 0.0;                        // mm³, of the piece mesh
};

// Makes the cases' meshes. Holds the CT mask and Calvaria's mesh of it between cases. `vtkMesher`
// is bench/vtk_mesh_mask.py (run with Debian's /usr/bin/python3); `scratch` a folder for its files.
class VariedDefectMaker {
 public:
  // `skull`: Calvaria's mesh of the mask to place the centres on and to cut as a mesh; meshed as the
  // demo does (300,000 triangles) when not given.
  VariedDefectMaker(const std::filesystem::path& assets, const std::filesystem::path& vtkMesher, const std::filesystem::path& scratch,
                    std::optional<TriMesh> skull = std::nullopt);
  ~VariedDefectMaker();
  // Throws Error when the case cannot be cut (no bone there) or a mesher fails.
  MadeDefect make(const VariedDefectCase& item);

 private:
  struct Cache;
  std::unique_ptr<Cache> cache_;
};

}  // namespace calvaria::testing
