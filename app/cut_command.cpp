#include <cstdio>
#include <filesystem>
#include <regex>
#include <sstream>

#include "calvaria/planning/cut_report.hpp"
#include "calvaria/planning/error.hpp"
#include "calvaria/planning/file_io.hpp"
#include "calvaria/planning/mesh_io.hpp"
#include "calvaria/planning/mesh_topology.hpp"
#include "calvaria/planning/bone_cut.hpp"
#include "commands.hpp"

namespace calvaria::app {
namespace {

Plane parsePlane(const std::string& text) {
  std::stringstream in(text);
  double value[6];
  for (int k = 0; k < 6; ++k) {
    char comma = ',';
    if (!(in >> value[k]) || (k < 5 && (!(in >> comma) || comma != ',')))
      throw Error("--plane: expected six finite numbers X,Y,Z,NX,NY,NZ (a point in mm and a normal), got '" + text + "'");
  }
  const Plane plane{Eigen::Vector3d(value[0], value[1], value[2]), Eigen::Vector3d(value[3], value[4], value[5])};
  if (!in.eof() || !plane.point.allFinite() || !plane.normal.allFinite())
    throw Error("--plane: expected six finite numbers X,Y,Z,NX,NY,NZ (a point in mm and a normal), got '" + text + "'");
  if (plane.normal.norm() < 1e-9) throw Error("--plane: the normal of '" + text + "' has no length");
  return Plane{plane.point, plane.normal.normalized()};
}

// Segment files an earlier cut into the same folder left beyond this cut's count would be taken for
// this cut's: they go.
void removeStaleSegments(const std::filesystem::path& folder, std::size_t count) {
  static const std::regex segmentName(R"(segment_(\d+)\.stl)");
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    std::smatch match;
    const std::string name = entry.path().filename().string();
    if (std::regex_match(name, match, segmentName) && std::stoul(match[1].str()) > count) std::filesystem::remove(entry.path());
  }
}

}  // namespace

void addCutCommand(CLI::App& app) {
  auto* command = app.add_subcommand("cut", "Cut a bone mesh by planes into closed bone segments");
  command->footer(
      "Each plane cuts every piece made so far; the saw's kerf (default 1 mm, centred on the plane) is taken\n"
      "out. The segments are closed, watertight and outward, largest first: DIR/segment_1.stl, … and their\n"
      "volumes in DIR/report.json. Example:\n"
      "  calvaria cut skull.stl --plane 0,-60,120,0,0.4,1 --plane 0,-60,120,1,0,0 --out segments");
  static std::string input, folder;
  static std::vector<std::string> planeTexts;
  static double kerf = 1.0;
  command->add_option("MESH", input, "watertight bone mesh (.stl, .obj, .ply)")->required();
  command->add_option("--plane", planeTexts, "cutting plane X,Y,Z,NX,NY,NZ: a point on it (mm, LPS) and its normal; repeatable")
      ->required()
      ->allow_extra_args(false);
  command->add_option("--kerf", kerf, "width of bone the saw removes, mm (default 1; 0 for an ideal cut)")->check(CLI::NonNegativeNumber);
  command->add_option("--out", folder, "folder for segment_<n>.stl and report.json")->required();
  command->callback([] {
    std::vector<Plane> planes;
    for (const std::string& text : planeTexts) planes.push_back(parsePlane(text));
    const TriMesh mesh = readMesh(input);
    if (!isWatertight(mesh))
      throw Error(input + ": the mesh is not watertight (closed, manifold, consistently oriented); repair it first, e.g. with calvaria convert");
    BoneCutOptions options;
    options.kerfMm = kerf;
    BoneCut cut;
    try {
      cut = cutBone(mesh, planes, {}, options);
    } catch (const Error& error) {
      throw Error(input + ": " + error.what());
    }
    if (cut.segments.empty()) throw Error(input + ": the cut leaves no bone (every piece was thinner than the kerf)");
    CutReportInputs report{input, planes, options, signedVolume(mesh), {}};
    // Everything is computed before the first file is written; the report comes last.
    std::filesystem::create_directories(folder);
    for (std::size_t k = 0; k < cut.segments.size(); ++k) {
      report.segmentFiles.push_back("segment_" + std::to_string(k + 1) + ".stl");
      writeMesh(std::filesystem::path(folder) / report.segmentFiles.back(), cut.segments[k]);
    }
    removeStaleSegments(folder, cut.segments.size());
    writeFileAtomically(std::filesystem::path(folder) / "report.json", cutReportJson(report, cut));
    for (std::size_t k = 0; k < cut.segments.size(); ++k)
      std::printf("%s: %.2f mm³ (%.2f cm³), %lld triangles\n", report.segmentFiles[k].c_str(), cut.volumes[k], cut.volumes[k] / 1000.0,
                  static_cast<long long>(cut.segments[k].F.rows()));
    std::printf("kerf: %.2f mm³ over %.2f mm² of cut faces; %d sliver%s dropped\n", cut.kerfVolume, cut.capArea, cut.droppedSegments,
                cut.droppedSegments == 1 ? "" : "s");
  });
}

}  // namespace calvaria::app
