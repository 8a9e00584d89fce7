#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/implant/implant_design.hpp"
#include "calvaria/planning/io/file_io.hpp"
#include "calvaria/planning/io/mesh_io.hpp"
#include "calvaria/planning/plate/cranioplasty_plate.hpp"
#include "calvaria/planning/plate/plate_drawing.hpp"
#include "calvaria/planning/plate/plate_report_object.hpp"
#include "commands.hpp"
#include "point_option.hpp"

namespace calvaria::app {
namespace {

struct PlateArguments {
  std::string skull, output, report, centre, smoothing = "gcv";
  std::vector<std::string> outlines;      // .svg or .dxf
  std::vector<std::string> sideOverlaps;  // SIDE=MM
  std::vector<std::string> screwsAt;      // X,Y,Z
  double overlap = kPlateOverlapMm, thickness = kPlateThicknessMm;
  double screwSpacing = 0.0, screwDiameter = kPlateScrewDiameterMm, perforationSpacing = 0.0, perforationDiameter = kPlatePerforationDiameterMm;
};

// --smoothing: gcv (generalised cross-validation), or mm² on the spline's diagonal.
std::optional<double> smoothingOf(const std::string& text) {
  if (text == "gcv") return std::nullopt;
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value) || value < 0.0)
    throw Error("--smoothing: expected gcv or a number of mm² (0 or more), got '" + text + "'");
  return value;
}

// --overlap-side: SIDE=MM, SIDE one of the patient's six.
SideOverlap sideOverlapOf(const std::string& text) {
  const std::size_t equals = text.find('=');
  const std::optional<PatientSide> side = patientSideNamed(text.substr(0, std::min(equals, text.size())));
  double mm = 0.0;
  const char* end = text.data() + text.size();
  if (!side || equals == std::string::npos || std::from_chars(text.data() + equals + 1, end, mm).ptr != end)
    throw Error("--overlap-side: expected SIDE=MM with SIDE left, right, anterior, posterior, superior or inferior, got '" + text + "'");
  return {*side, mm};
}

void writePlateReport(const std::string& file, const CranioplastyPlate& plate, const PlateOptions& options, const std::string& output,
                      const std::optional<PlateDrawing>& drawing, const std::vector<std::string>& outlines, double seconds) {
  nlohmann::ordered_json report;
  report["plate"] = output;
  const nlohmann::ordered_json figures = plateReportObject(plate, options);
  for (const auto& [key, value] : figures.items()) report[key] = value;
  if (drawing) report["cutting_outline"] = drawingReportObject(*drawing, outlines);
  report["seconds"] = seconds;
  writeFileAtomically(file, report.dump(2) + "\n");
}

void runPlate(const PlateArguments& arguments, const CLI::App& command) {
  meshFormatOf(arguments.output);
  for (const std::string& outline : arguments.outlines)
    if (const std::string extension = std::filesystem::path(outline).extension().string(); extension != ".svg" && extension != ".dxf")
      throw Error("--outline: " + outline + ": the cutting outline is written as .svg or .dxf");
  PlateOptions plateOptions;
  plateOptions.overlapMm = arguments.overlap;
  for (const std::string& side : arguments.sideOverlaps) plateOptions.sideOverlaps.push_back(sideOverlapOf(side));
  plateOptions.thicknessMm = arguments.thickness;
  plateOptions.smoothing = smoothingOf(arguments.smoothing);
  if (command.count("--screw-holes")) plateOptions.screwSpacingMm = arguments.screwSpacing;
  for (const std::string& at : arguments.screwsAt) plateOptions.screwPositions.push_back(parsePoint(at, "--screw-at"));
  plateOptions.screwDiameterMm = arguments.screwDiameter;
  if (command.count("--perforations")) plateOptions.perforationSpacingMm = arguments.perforationSpacing;
  plateOptions.perforationDiameterMm = arguments.perforationDiameter;
  checkPlateOptions(plateOptions);
  ImplantDesignOptions designOptions;
  if (command.count("--defect-center")) designOptions.defectCentre = parsePoint(arguments.centre, "--defect-center");

  const TriMesh skull = readMesh(arguments.skull);
  const auto start = std::chrono::steady_clock::now();
  // The reconstruction across the defect: the implant design's outer surface.
  const ImplantDesign design = designImplant(skull, designOptions);
  const auto designed = std::chrono::steady_clock::now();
  const CranioplastyPlate plate = makePlate(skull, design.solid.outerSurface, plateOptions);
  const auto end = std::chrono::steady_clock::now();
  const double seconds = std::chrono::duration<double>(end - start).count();
  writeMesh(arguments.output, plate.solid);
  std::optional<PlateDrawing> drawing;
  if (!arguments.outlines.empty()) {
    drawing = plateDrawing(plate);
    const std::string title = std::filesystem::path(arguments.output).filename().string();
    for (const std::string& outline : arguments.outlines)
      if (std::filesystem::path(outline).extension() == ".svg") writePlateDrawingSvg(*drawing, title, outline);
      else writePlateDrawingDxf(*drawing, title, outline);
  }
  if (!arguments.report.empty()) writePlateReport(arguments.report, plate, plateOptions, arguments.output, drawing, arguments.outlines, seconds);

  const Eigen::Vector3d& c = design.patch.centre;
  std::printf("defect           centre (%.1f, %.1f, %.1f), border radius up to %.1f mm, spanned by the %s template\n", c.x(), c.y(), c.z(),
              design.defectRadius, referenceMethodName(design.referenceMethod));
  std::printf("plate            %s: %lld triangles, %.0f mm² inside, %.0f mm³, %.2f mm thick, %.1f mm overlap\n", arguments.output.c_str(),
              static_cast<long long>(plate.solid.F.rows()), plate.area, plate.volume, arguments.thickness, arguments.overlap);
  for (const SideOverlap& side : plateOptions.sideOverlaps) std::printf("overlap          %.1f mm toward %s\n", side.mm, patientSideName(side.side));
  std::printf("press axis       (%.3f, %.3f, %.3f)\n", plate.axis.x(), plate.axis.y(), plate.axis.z());
  std::printf("thickness        %.3f ± %.3f mm (asked %.2f mm)\n", plate.thicknessMean, plate.thicknessSd, arguments.thickness);
  std::printf("spline           smoothing %.3g mm² (%s), fit rms %.3f mm\n", plate.smoothing,
              arguments.smoothing == "gcv" ? "generalised cross-validation" : "given", plate.fitRms);
  std::printf("on the bone      overlap gap mean %.3f mm, max %.3f mm\n", plate.overlapGapMean, plate.overlapGapMax);
  std::printf("shape            largest curvature %.4f /mm (radius %.0f mm), slope change at the defect %.1f degrees\n", plate.maxCurvature,
              plate.maxCurvature > 0.0 ? 1.0 / plate.maxCurvature : 0.0, plate.borderSlopeChangeDegrees);
  if (!plate.screwHoles.empty() || !plate.perforations.empty())
    std::printf("holes            %zu screw holes of %.1f mm, %zu perforations of %.1f mm\n", plate.screwHoles.size(), arguments.screwDiameter,
                plate.perforations.size(), arguments.perforationDiameter);
  for (const std::string& outline : arguments.outlines) std::printf("cutting outline  %s (seen down the press axis, 1:1 mm)\n", outline.c_str());
  std::printf("time             %.2f s after loading (defect and its template %.2f s, plate %.2f s)\n", seconds,
              std::chrono::duration<double>(designed - start).count(), std::chrono::duration<double>(end - designed).count());
}

}  // namespace

void addPlateCommand(CLI::App& app) {
  auto* command = app.add_subcommand("plate", "Design a cranioplasty plate over the defect in a skull");
  command->footer(
      "Finds the defect (or takes --defect-center) and spans it as the implant design does, grows its\n"
      "outline by the overlap onto the sound bone, fits a thin-plate smoothing spline to the bone and the\n"
      "span (the smoothing by generalised cross-validation unless given), and thickens it away from the\n"
      "bone into a closed plate. Example:\n"
      "  calvaria plate defective.stl --out plate.stl --overlap 12 --thickness 0.6 --report plate.json\n"
      "  calvaria plate defective.stl --out plate.stl --screw-holes 12 --perforations 6 --outline cut.dxf");
  static PlateArguments arguments;
  command->add_option("SKULL", arguments.skull, "skull mesh with the defect (.stl, .obj, .ply)")->required();
  command->add_option("--out", arguments.output, "the plate (.stl, .obj, .ply)")->required();
  command->add_option("--report", arguments.report, "also write the plate's figures and outline as JSON");
  command->add_option("--outline", arguments.outlines, "also write the cutting outline seen down the press axis (.svg or .dxf; repeatable)");
  command->add_option("--overlap", arguments.overlap, "mm beyond the defect's border onto the bone (default 10)");
  command->add_option("--overlap-side", arguments.sideOverlaps,
                      "SIDE=MM: the overlap toward one of the patient's sides (left, right, anterior, posterior, superior, inferior; repeatable)");
  command->add_option("--thickness", arguments.thickness, "plate thickness in mm, 0.1-3 (default 0.5)");
  command->add_option("--smoothing", arguments.smoothing, "gcv (default) or mm² on the spline's diagonal (0 interpolates)");
  command->add_option("--screw-holes", arguments.screwSpacing, "screw holes every MM along the middle of the overlap (5 or more)");
  command->add_option("--screw-at", arguments.screwsAt, "a screw hole at X,Y,Z in mm (LPS) on the bone of the overlap (repeatable; not with --screw-holes)");
  command->add_option("--screw-diameter", arguments.screwDiameter, "screw hole diameter in mm (default 1.6)");
  command->add_option("--perforations", arguments.perforationSpacing, "CSF perforations on a grid over the defect, MM apart (3 or more)");
  command->add_option("--perforation-diameter", arguments.perforationDiameter, "perforation diameter in mm (default 1.5)");
  command->add_option("--defect-center", arguments.centre, "defect centre X,Y,Z in mm (LPS); found automatically without it");
  command->callback([command] { runPlate(arguments, *command); });
}

}  // namespace calvaria::app
