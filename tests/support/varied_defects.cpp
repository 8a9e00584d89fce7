#include "varied_defects.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdlib>
#include <random>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/implant/defect_tool.hpp"
#include "calvaria/planning/io/mesh_io.hpp"
#include "calvaria/planning/io/volume_io.hpp"
#include "calvaria/planning/mesh/mesh_topology.hpp"
#include "calvaria/planning/spatial/surface_index.hpp"
#include "calvaria/planning/volume/mesh_from_volume.hpp"

namespace calvaria::testing {
namespace {

struct Site {
  const char* name;
  Eigen::Vector3d direction;  // from the skull's centre, LPS (x left, y back, z up)
  bool midline;
  double largestRadius;       // mm: beyond it the defect runs into the orbit or the cut skull base
};

const std::vector<Site>& sites() {
  static const std::vector<Site> all = {
      {"frontal left", Eigen::Vector3d(0.45, -0.75, 0.55).normalized(), false, 35.0},
      {"frontal midline", Eigen::Vector3d(0.0, -0.7, 0.7).normalized(), true, 35.0},
      {"parietal left", Eigen::Vector3d(0.6, 0.3, 0.75).normalized(), false, 50.0},
      {"parietal right", Eigen::Vector3d(-0.6, 0.25, 0.75).normalized(), false, 50.0},
      {"vertex midline", Eigen::Vector3d(0.0, 0.15, 1.0).normalized(), true, 50.0},
      {"temporal left", Eigen::Vector3d(0.95, 0.05, 0.3).normalized(), false, 30.0},
      {"temporal right", Eigen::Vector3d(-0.95, 0.05, 0.3).normalized(), false, 30.0},
      {"occipital midline", Eigen::Vector3d(0.0, 1.0, 0.35).normalized(), true, 40.0},
      {"occipital right", Eigen::Vector3d(-0.5, 0.85, 0.3).normalized(), false, 40.0},
  };
  return all;
}

// Calvaria's mesh of the mask, as the demo makes it.
MeshFromVolumeOptions ourMeshing(std::size_t triangles) {
  MeshFromVolumeOptions options;
  options.iso = 0.5;
  options.smoothingSigmaMm = 1.0;
  options.minComponentVolume = 1.0;
  options.targetTriangles = triangles;
  return options;
}

}  // namespace

const char* wallName(DefectWallKind wall) {
  switch (wall) {
    case DefectWallKind::Perpendicular: return "perpendicular";
    case DefectWallKind::BevelledOut: return "bevel out";
    case DefectWallKind::BevelledIn: return "bevel in";
    case DefectWallKind::Ball: return "ball";
    case DefectWallKind::Ragged: return "ragged";
  }
  return "?";
}

const char* outlineName(DefectOutlineKind outline) {
  switch (outline) {
    case DefectOutlineKind::Round: return "round";
    case DefectOutlineKind::Oval: return "oval";
    case DefectOutlineKind::Irregular: return "irregular";
  }
  return "?";
}

const char* mesherName(SkullMesher mesher) {
  switch (mesher) {
    case SkullMesher::CutAsMesh: return "ours, mesh cut";
    case SkullMesher::CutInVoxels: return "ours, voxel cut";
    case SkullMesher::VtkMarchingCubes: return "vtk mc";
    case SkullMesher::VtkSmoothed: return "vtk mc smoothed";
    case SkullMesher::VtkDecimated: return "vtk 100k";
  }
  return "?";
}

std::string VariedDefectCase::label() const {
  std::string wallText = wallName(wall);
  if (wall == DefectWallKind::BevelledOut || wall == DefectWallKind::BevelledIn)
    wallText += fmt::format(" {:.0f}°", std::abs(spec.bevelDegrees));
  if (wall == DefectWallKind::Ragged) wallText += fmt::format(" {:.1f}", spec.raggedness);
  std::string outlineText = outlineName(outline);
  if (outline == DefectOutlineKind::Oval) outlineText += fmt::format(" {:.1f}:1", spec.aspect);
  return fmt::format("#{:02} {} r{:.0f} {} {} [{}]", index, site, spec.radius, wallText, outlineText, mesherName(mesher));
}

std::vector<VariedDefectCase> variedDefectCases(int count, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto between = [&](double low, double high) { return low + (high - low) * unit(random); };
  constexpr int kWalls = 5, kMeshers = 5, kOutlines = 3;
  std::vector<VariedDefectCase> cases;
  for (int i = 0; i < count; ++i) {
    VariedDefectCase item;
    item.index = i;
    // Every wall meets every mesher within 25 cases (5 and 5 stepped together, shifted each round).
    item.wall = static_cast<DefectWallKind>(i % kWalls);
    item.mesher = static_cast<SkullMesher>((i + i / kWalls) % kMeshers);
    item.outline = static_cast<DefectOutlineKind>((i / 2) % kOutlines);
    const Site& site = sites()[static_cast<std::size_t>(i % static_cast<int>(sites().size()))];
    item.site = site.name;
    item.midline = site.midline;
    DefectSpec& spec = item.spec;
    spec.radius = between(12.0, site.largestRadius);
    spec.shape = item.wall == DefectWallKind::Ball ? DefectShape::Sphere : DefectShape::Cylinder;
    if (item.wall == DefectWallKind::BevelledOut) spec.bevelDegrees = between(15.0, 45.0);
    if (item.wall == DefectWallKind::BevelledIn) spec.bevelDegrees = -between(15.0, 45.0);
    if (item.wall == DefectWallKind::Ragged) spec.raggedness = std::min(between(1.0, 3.0), 0.2 * spec.radius);
    if (item.outline == DefectOutlineKind::Oval)  // the long semi-axis stays under 60 mm
      spec.aspect = std::min(between(1.5, 2.5), std::max(1.2, std::pow(60.0 / spec.radius, 2.0)));
    if (item.outline == DefectOutlineKind::Irregular) spec.irregularity = between(0.08, 0.2);
    spec.orientationDegrees = between(0.0, 180.0);
    spec.seed = seed + static_cast<unsigned>(i);
    // Through the whole bone at the rim of the widest part (a head of about 90 mm radius drops by
    // r²/180 there, the bone is up to 10 mm thick), short of the structures deeper in.
    const double widest = spec.radius * std::sqrt(spec.aspect) * (1.0 + spec.irregularity);
    spec.cylinderHalfLength = 12.0 + widest * widest / 180.0 + 10.0;
    const Eigen::Vector3d turnAxis = Eigen::Vector3d(between(-1.0, 1.0), between(-1.0, 1.0), between(-1.0, 1.0)).normalized();
    item.turn = Eigen::AngleAxisd(between(0.0, 3.14159), turnAxis).toRotationMatrix();
    item.move = Eigen::Vector3d(between(-100.0, 100.0), between(-100.0, 100.0), between(-100.0, 100.0));
    cases.push_back(item);
  }
  return cases;
}

struct VariedDefectMaker::Cache {
  std::filesystem::path assets, vtkMesher, scratch;
  std::optional<Volume> mask;
  std::optional<TriMesh> ourSkull;
  std::optional<SurfaceIndex> ourSkullIndex;
};

VariedDefectMaker::VariedDefectMaker(const std::filesystem::path& assets, const std::filesystem::path& vtkMesher,
                                     const std::filesystem::path& scratch, std::optional<TriMesh> skull)
    : cache_(std::make_unique<Cache>()) {
  if (skull) {
    cache_->ourSkull = std::move(skull);
    cache_->ourSkullIndex.emplace(*cache_->ourSkull);
  }
  cache_->assets = assets;
  cache_->vtkMesher = vtkMesher;
  cache_->scratch = scratch;
  std::filesystem::create_directories(scratch);
}

VariedDefectMaker::~VariedDefectMaker() = default;

MadeDefect VariedDefectMaker::make(const VariedDefectCase& item) {
  Cache& c = *cache_;
  if (!c.mask) c.mask = readVolume(c.assets / "volumes" / "Skull.nrrd");
  if (!c.ourSkull) {
    MeshFromVolumeOptions options = ourMeshing(300000);
    options.minComponentVolume = 0.0;
    options.largestComponentOnly = true;
    c.ourSkull = meshFromVolume(*c.mask, options).mesh;
    c.ourSkullIndex.emplace(*c.ourSkull);
  }
  // The centre: the outermost bone along the site's direction from the middle of the skull.
  const BoundingBox box = boundingBox(*c.ourSkull);
  const Site* site = nullptr;
  for (const Site& s : sites())
    if (item.site == s.name) site = &s;
  if (!site) throw Error("varied defect: no site named " + item.site);
  const std::vector<SurfaceHit> hits = c.ourSkullIndex->allHits(0.5 * (box.min + box.max), site->direction);
  if (hits.empty()) throw Error("varied defect: no bone toward " + item.site);
  DefectSpec spec = item.spec;
  spec.centre = hits.back().point;
  const Eigen::Vector3d axis = defectAxis(*c.ourSkull, spec.centre, 0.5 * spec.radius);

  MadeDefect made;
  if (item.mesher == SkullMesher::CutAsMesh) {
    DefectResult cut = makeDefect(*c.ourSkull, spec);
    made.defective = std::move(cut.defective);
    made.piece = std::move(cut.piece);
  } else {
    const MaskDefect cut = makeDefectInMask(*c.mask, 0.5, spec, axis);
    if (item.mesher == SkullMesher::CutInVoxels) {
      made.defective = meshFromVolume(cut.defective, ourMeshing(300000)).mesh;
      made.piece = meshFromVolume(cut.piece, ourMeshing(0)).mesh;
    } else {
      const std::string stem = fmt::format("case{:02}", item.index);
      const std::filesystem::path defectiveMask = c.scratch / (stem + "_defective.mha"), pieceMask = c.scratch / (stem + "_piece.mha");
      const std::filesystem::path defectiveMesh = c.scratch / (stem + "_defective.stl"), pieceMesh = c.scratch / (stem + "_piece.stl");
      writeMetaImage(defectiveMask, cut.defective);
      writeMetaImage(pieceMask, cut.piece);
      const std::string smooth = item.mesher == SkullMesher::VtkMarchingCubes ? "" : " --smooth 1.0";
      const std::string decimate = item.mesher == SkullMesher::VtkDecimated ? " --decimate 100000" : "";
      auto run = [&](const std::filesystem::path& in, const std::filesystem::path& out, const std::string& extra) {
        const std::string command = fmt::format("/usr/bin/python3 '{}' '{}' '{}'{}", c.vtkMesher.string(), in.string(), out.string(), extra);
        if (std::system(command.c_str()) != 0) throw Error("varied defect: the VTK mesher failed: " + command);
      };
      run(defectiveMask, defectiveMesh, smooth + decimate);
      run(pieceMask, pieceMesh, smooth);
      made.defective = readMesh(defectiveMesh);
      made.piece = readMesh(pieceMesh);
    }
  }
  transformMesh(made.defective, item.turn, item.move);
  transformMesh(made.piece, item.turn, item.move);
  made.centre = item.turn * spec.centre + item.move;
  made.axis = item.turn * axis;
  made.removedVolume = signedVolume(made.piece);
  return made;
}

}  // namespace calvaria::testing
