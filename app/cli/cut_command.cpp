#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <regex>
#include <sstream>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/cutting/bone_cut.hpp"
#include "calvaria/planning/cutting/cut_report.hpp"
#include "calvaria/planning/io/file_io.hpp"
#include "calvaria/planning/io/mesh_io.hpp"
#include "calvaria/planning/mesh/mesh_topology.hpp"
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

// A cut path file: {"points": [[x, y, z], …], "closed": true|false}, in mm (LPS), on the bone.
CutPath readCutPathFile(const std::string& file) {
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(readFileBytes(file));
  } catch (const nlohmann::json::exception& error) {
    throw Error(file + ": not a JSON file (" + error.what() + ")");
  }
  const auto fail = [&](const std::string& problem) { throw Error(file + ": " + problem); };
  if (!json.is_object() || !json.contains("points") || !json["points"].is_array())
    fail("expected an object with \"points\": [[x, y, z], …] and optionally \"closed\": true");
  for (const auto& [key, value] : json.items())
    if (key != "points" && key != "closed") fail("unknown field \"" + key + "\" (a cut path has points and closed)");
  CutPath path;
  for (std::size_t k = 0; k < json["points"].size(); ++k) {
    const nlohmann::json& p = json["points"][k];
    if (!p.is_array() || p.size() != 3 || !p[0].is_number() || !p[1].is_number() || !p[2].is_number())
      fail("points[" + std::to_string(k) + "]: expected a list of 3 numbers [x, y, z] in mm");
    path.points.emplace_back(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
    if (!path.points.back().allFinite()) fail("points[" + std::to_string(k) + "]: coordinates must be finite");
  }
  if (json.contains("closed")) {
    if (!json["closed"].is_boolean()) fail("closed: expected true or false");
    path.closed = json["closed"].get<bool>();
  }
  if (path.points.size() < (path.closed ? 3u : 2u)) fail(path.closed ? "a closed path needs at least three points" : "a path needs at least two points");
  return path;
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
  auto* command = app.add_subcommand("cut", "Cut a bone mesh by planes and along cut paths into closed bone segments");
  command->footer(
      "Each plane, then each path, cuts every piece made so far; the saw's kerf (default 1 mm, centred on the\n"
      "plane or the path) is taken out. A path follows the bone surface and goes through the bone along its\n"
      "normal; a closed one lifts out a flap. The segments are closed, watertight and outward, largest first:\n"
      "DIR/segment_1.stl, … and their volumes in DIR/report.json. Examples:\n"
      "  calvaria cut skull.stl --plane 0,-60,120,0,0.4,1 --plane 0,-60,120,1,0,0 --out segments\n"
      "  calvaria cut skull.stl --path flap.json --out flap     (flap.json: {\"points\": [[x,y,z], …], \"closed\": true})");
  static std::string input, folder;
  static std::vector<std::string> planeTexts, pathFiles;
  static double kerf = 1.0;
  command->add_option("MESH", input, "watertight bone mesh (.stl, .obj, .ply)")->required();
  command->add_option("--plane", planeTexts, "cutting plane X,Y,Z,NX,NY,NZ: a point on it (mm, LPS) and its normal; repeatable")
      ->allow_extra_args(false);
  command->add_option("--path", pathFiles, "cut path file (JSON: points on the bone in mm, closed or not); repeatable")
      ->allow_extra_args(false);
  command->add_option("--kerf", kerf, "width of bone the saw removes, mm (default 1; 0 for an ideal cut)")->check(CLI::NonNegativeNumber);
  command->add_option("--out", folder, "folder for segment_<n>.stl and report.json")->required();
  command->callback([] {
    std::vector<Plane> planes;
    for (const std::string& text : planeTexts) planes.push_back(parsePlane(text));
    if (planeTexts.empty() && pathFiles.empty()) throw Error("cut: give at least one --plane or --path");
    std::vector<CutPath> paths;
    for (const std::string& file : pathFiles) paths.push_back(readCutPathFile(file));
    const TriMesh mesh = readMesh(input);
    if (!isWatertight(mesh))
      throw Error(input + ": the mesh is not watertight (closed, manifold, consistently oriented); repair it first, e.g. with calvaria convert");
    BoneCutOptions options;
    options.kerfMm = kerf;
    BoneCut cut;
    try {
      cut = cutBone(mesh, planes, paths, options);
    } catch (const Error& error) {
      throw Error(input + ": " + error.what());
    }
    if (cut.segments.empty()) throw Error(input + ": the cut leaves no bone (every piece was thinner than the kerf)");
    CutReportInputs report{input, planes, paths, options, signedVolume(mesh), {}};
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
    if (planes.empty())
      std::printf("kerf: %.2f mm³; %d sliver%s dropped\n", cut.kerfVolume, cut.droppedSegments, cut.droppedSegments == 1 ? "" : "s");
    else
      std::printf("kerf: %.2f mm³ (planes: over %.2f mm² of cut faces); %d sliver%s dropped\n", cut.kerfVolume, cut.capArea,
                  cut.droppedSegments, cut.droppedSegments == 1 ? "" : "s");
  });
}

}  // namespace calvaria::app
