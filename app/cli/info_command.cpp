#include <cstdio>

#include "calvaria/planning/io/mesh_io.hpp"
#include "calvaria/planning/io/volume_io.hpp"
#include "commands.hpp"
#include "mesh_summary.hpp"

namespace calvaria::app {
void addInfoCommand(CLI::App& app) {
  auto* command = app.add_subcommand("info", "Describe a mesh (STL, OBJ, PLY) or a volume (NRRD, MetaImage)");
  command->footer(
      "For a mesh: triangles, vertices, connected components, whether it is watertight, boundary loops,\n"
      "non-manifold and mis-oriented edges, degenerate faces, bounding box in mm, area and enclosed volume.\n"
      "STL corners are welded where bit-identical, so counts describe the surface, not the triangle soup.");
  static std::string file;
  command->add_option("FILE", file, "mesh or volume file")->required();
  command->callback([] {
    if (isVolumePath(file)) {
      const Volume volume = readVolume(file);
      std::printf("%s\n%s", file.c_str(), describeVolume(volume).c_str());
      return;
    }
    const TriMesh mesh = readMesh(file);
    std::printf("%s\n%s", file.c_str(), describeMesh(meshStatistics(mesh)).c_str());
  });
}

}  // namespace calvaria::app
