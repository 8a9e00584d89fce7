#include <cstdio>
#include <sstream>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/io/mesh_io.hpp"
#include "calvaria/planning/mesh/mesh_repair.hpp"
#include "calvaria/planning/mesh/mesh_simplify.hpp"
#include "commands.hpp"
#include "positive_number.hpp"
#include "mesh_summary.hpp"

namespace calvaria::app {
namespace {

// "x,-z,y": output x is input x, output y is minus input z, output z is input y.
Eigen::Matrix3d parseAxes(const std::string& text) {
  Eigen::Matrix3d R = Eigen::Matrix3d::Zero();
  std::stringstream in(text);
  std::string item;
  int row = 0;
  bool used[3] = {false, false, false};
  while (std::getline(in, item, ',')) {
    if (row == 3) throw Error("--axes: expected three axes such as x,-z,y, got '" + text + "'");
    double sign = 1.0;
    if (!item.empty() && (item[0] == '-' || item[0] == '+')) {
      sign = item[0] == '-' ? -1.0 : 1.0;
      item = item.substr(1);
    }
    if (item.size() != 1 || item[0] < 'x' || item[0] > 'z' || used[item[0] - 'x'])
      throw Error("--axes: each of x, y, z must appear once, with an optional sign, as in x,-z,y; got '" + text + "'");
    used[item[0] - 'x'] = true;
    R(row++, item[0] - 'x') = sign;
  }
  if (row != 3) throw Error("--axes: expected three axes such as x,-z,y, got '" + text + "'");
  return R;
}

}  // namespace

void addConvertCommand(CLI::App& app) {
  auto* command = app.add_subcommand("convert", "Convert a mesh between STL, OBJ and PLY (by file extension)");
  command->footer(
      "Examples:\n"
      "  calvaria convert scan.stl scan.ply\n"
      "  calvaria convert skull.obj skull.stl --scale 15 --axes x,-z,y   (unit-less, Y-up file to mm, LPS)\n"
      "--axes names, for each output axis, the input axis it takes (with a sign); a mirroring choice also\n"
      "flips the faces so that normals keep pointing outward.");
  static std::string input, output, axes;
  static double scale = 1.0, weld = -1.0;
  static bool ascii = false;
  static std::size_t triangles = 0;
  command->add_option("IN", input, "input mesh (.stl, .obj, .ply)")->required();
  command->add_option("OUT", output, "output mesh (.stl, .obj, .ply)")->required();
  command->add_flag("--ascii", ascii, "write text STL or PLY instead of binary");
  command->add_option("--scale", scale, "multiply coordinates by this factor (e.g. 25.4 for inches to mm)")
      ->check(kPositiveNumber);
  command->add_option("--axes", axes, "reorder and flip axes, e.g. x,-z,y");
  command->add_option("--weld", weld, "merge vertices closer than this many mm")->check(CLI::NonNegativeNumber);
  command->add_option("--triangles", triangles, "simplify a watertight mesh to at most this many triangles");
  command->callback([] {
    TriMesh mesh = readMesh(input);
    meshFormatOf(output);  // reject an unknown output extension before doing any work
    const Eigen::Matrix3d R = axes.empty() ? Eigen::Matrix3d::Identity() : parseAxes(axes);
    transformMesh(mesh, R, Eigen::Vector3d::Zero(), scale);
    if (weld >= 0.0) mesh = weldVertices(mesh, weld).mesh;
    if (triangles > 0) mesh = simplifyMesh(mesh, triangles);
    writeMesh(output, mesh, MeshWriteOptions{ascii});
    std::printf("%s\n%s", output.c_str(), describeMesh(meshStatistics(mesh)).c_str());
  });
}

}  // namespace calvaria::app
