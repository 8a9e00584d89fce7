// The time to make a strip template for the bundled template plan's two segments (frontal and
// occipital bone of assets/meshes/skull.obj, 100,000 triangles), median of 10 runs of each step:
// growing the outer surface, the strips (main plane, cross-planes, curves), the flat pattern, the
// template mesh, and writing the PDF and SVG; with the flat-versus-3D length error and the template
// mesh's largest distance to the bone. The template paper took about an hour for this by hand.
//   build/release/bench/template_bench
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "calvaria/planning/cutting/bone_cut.hpp"
#include "calvaria/planning/io/mesh_io.hpp"
#include "calvaria/planning/plan/osteotomy_cuts.hpp"
#include "calvaria/planning/plan/plan_file.hpp"
#include "calvaria/planning/spatial/surface_index.hpp"
#include "calvaria/planning/strip_template/outer_surface.hpp"
#include "calvaria/planning/strip_template/strip_template.hpp"
#include "calvaria/planning/strip_template/template_mesh.hpp"
#include "calvaria/planning/strip_template/template_printout.hpp"

namespace {

using namespace calvaria;
using Clock = std::chrono::steady_clock;

template <typename Work>
double medianMilliseconds(Work&& work) {
  std::vector<double> times;
  for (int k = 0; k < 10; ++k) {
    const auto start = Clock::now();
    work();
    times.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
  }
  std::nth_element(times.begin(), times.begin() + 5, times.end());
  return times[5];
}

}  // namespace

int main() {
  const std::filesystem::path planFile = std::filesystem::path(CALVARIA_ASSETS) / "plans" / "templates.plan.json";
  const Plan plan = loadPlan(planFile);
  const auto& osteotomy = std::get<OsteotomyProduct>(plan.products.front());
  const TriMesh skull = readMesh(resolveInputPath(planFile, *plan.findInput(osteotomy.input)));
  const OsteotomyCuts cuts = osteotomyCuts(osteotomy, plan);
  const BoneCut cut = cutBone(skull, cuts.planes, cuts.paths, cuts.options);
  const Eigen::Vector3d centre = 0.5 * (skull.V.colwise().minCoeff() + skull.V.colwise().maxCoeff()).transpose();
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "calvaria_template_bench";
  std::filesystem::create_directories(folder);

  for (const Entity& entity : plan.entities) {
    const auto* design = std::get_if<StripTemplateEntity>(&entity);
    if (!design) continue;
    const auto& named = std::get<BoneSegmentEntity>(*plan.findEntity(design->segment));
    const TriMesh* segment = nullptr;
    for (const TriMesh& piece : cut.segments)
      if (SurfaceIndex(piece).contains(named.seed)) segment = &piece;
    std::printf("%s on %s (%lld triangles)\n", design->name.c_str(), named.name.c_str(), static_cast<long long>(segment->F.rows()));

    OuterSurfaceOptions growing;
    growing.excludedFaces = facesOnPlanes(*segment, cuts.planes, 0.5 * cuts.options.kerfMm);
    OuterSurface outer;
    const double growingMs = medianMilliseconds([&] { outer = growOuterSurface(*segment, centre, growing); });
    StripTemplate strips;
    const double stripsMs = medianMilliseconds([&] { strips = makeStripTemplate(outer.surface, design->mainPoints, design->crossPoints); });
    FlatPattern pattern;
    const double unfoldMs = medianMilliseconds([&] { pattern = unfoldTemplate(strips); });
    TriMesh mesh;
    const double meshMs = medianMilliseconds([&] { mesh = stripTemplateMesh(strips); });
    TemplatePrintout printout{plan.id, plan.date, named.name, strips.stripWidthMm, stripEnds(strips, pattern), {}, PaperSize::A4};
    const double printMs = medianMilliseconds([&] { writeTemplatePrintout(pattern, printout, folder / "t.pdf", folder / "t.svg"); });

    double flatError = 0.0, farthest = 0.0;
    for (const FlatStrip& strip : pattern.strips)
      for (const FlatLine& line : strip.lines) flatError = std::max(flatError, std::abs(line.length() - line.curveLengthMm));
    const SurfaceIndex bone(outer.surface);
    for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) farthest = std::max(farthest, bone.closestPoint(mesh.V.row(v).transpose())->distance);
    std::printf("  %-46s %8.1f ms  (%zu of %lld faces)\n", "outer surface growing", growingMs, outer.faces.size(), static_cast<long long>(segment->F.rows()));
    std::printf("  %-46s %8.1f ms  (%zu strips)\n", "strips: main plane, cross-planes, curves", stripsMs, strips.strips.size());
    std::printf("  %-46s %8.2f ms  (flat vs 3D length error %.1e mm)\n", "flat pattern", unfoldMs, flatError);
    std::printf("  %-46s %8.1f ms  (%lld triangles, %.1e mm from the bone at most)\n", "template mesh (constrained Delaunay)", meshMs,
                static_cast<long long>(mesh.F.rows()), farthest);
    std::printf("  %-46s %8.1f ms\n", "PDF and SVG", printMs);
    std::printf("  %-46s %8.1f ms\n", "template in all", growingMs + stripsMs + unfoldMs + meshMs + printMs);
  }
  std::filesystem::remove_all(folder);
  return 0;
}
