#include <cstdio>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/implant/defect.hpp"
#include "calvaria/planning/io/mesh_io.hpp"
#include "calvaria/planning/mesh/mesh_topology.hpp"
#include "commands.hpp"
#include "positive_number.hpp"
#include "point_option.hpp"

namespace calvaria::app {

void addDefectCommand(CLI::App& app) {
  auto* command = app.add_subcommand("defect", "Cut a craniectomy defect into a skull, keeping the removed piece");
  command->footer(
      "Removes the bone inside a cylinder (a saw cut perpendicular to the bone, along the surface normal at\n"
      "the centre) or a sphere, through the full bone thickness, closes the cut faces, and writes the removed\n"
      "bone as ground truth for implant design. The wall can be bevelled (--bevel, degrees: + wider at the\n"
      "outer table) or ragged (--ragged, mm), the outline oval (--aspect, --orientation) or irregular\n"
      "(--irregular). Examples:\n"
      "  calvaria defect skull.stl --center 60,10,120 --radius 25 --out defective.stl --piece piece.stl\n"
      "  calvaria defect skull.stl --center 60,10,120 --radius 35 --aspect 2 --bevel 30 --ragged 1.5 --out d.stl --piece p.stl");
  static std::string input, output, piece, centre, shape = "cylinder";
  static double radius = 20.0, bevel = 0.0, ragged = 0.0, aspect = 1.0, orientation = 0.0, irregular = 0.0;
  static unsigned seed = 1;
  command->add_option("SKULL", input, "watertight skull mesh (.stl, .obj, .ply)")->required();
  command->add_option("--center", centre, "defect centre X,Y,Z in mm (LPS), on the outer bone surface")->required();
  command->add_option("--radius", radius, "defect radius in mm (of an oval or irregular outline: that of the circle of its area)")->check(kPositiveNumber)->required();
  command->add_option("--shape", shape, "cylinder (default) or sphere")->check(CLI::IsMember({"cylinder", "sphere"}));
  command->add_option("--bevel", bevel, "cylinder: the wall leans this many degrees off the axis (+: wider outside, -: wider inside)");
  command->add_option("--ragged", ragged, "mm the wall wanders in and out (a trauma's or a rongeur's edge)");
  command->add_option("--aspect", aspect, "long to short axis of an oval outline (1: round; 2-2.5: a decompressive craniectomy)");
  command->add_option("--orientation", orientation, "degrees of the oval's long axis about the cut axis");
  command->add_option("--irregular", irregular, "fraction of the radius an irregular outline wanders by (0-0.4)");
  command->add_option("--seed", seed, "of the raggedness and the irregular outline (default 1)");
  command->add_option("--out", output, "the skull with the defect")->required();
  command->add_option("--piece", piece, "the removed bone piece")->required();
  command->callback([] {
    meshFormatOf(output);
    meshFormatOf(piece);
    DefectSpec spec;
    spec.centre = parsePoint(centre, "--center");
    spec.radius = radius;
    spec.shape = shape == "sphere" ? DefectShape::Sphere : DefectShape::Cylinder;
    spec.bevelDegrees = bevel;
    spec.raggedness = ragged;
    spec.aspect = aspect;
    spec.orientationDegrees = orientation;
    spec.irregularity = irregular;
    spec.seed = seed;
    const DefectResult result = makeDefect(readMesh(input), spec);
    // Both or neither: the piece is written only once the defective skull is safely on disk.
    writeMesh(output, result.defective);
    writeMesh(piece, result.piece);
    const MeshStatistics skull = meshStatistics(result.defective);
    std::printf("%s: %zu triangles, %s\n%s: %.2f mm³ (%.2f cm³) of bone removed\n", output.c_str(), skull.faces,
                skull.watertight ? "watertight" : "NOT watertight", piece.c_str(), result.removedVolume,
                result.removedVolume / 1000.0);
    if (spec.shape == DefectShape::Cylinder)
      std::printf("cut axis (surface normal): (%.3f, %.3f, %.3f)\n", result.axis.x(), result.axis.y(), result.axis.z());
  });
}

}  // namespace calvaria::app
