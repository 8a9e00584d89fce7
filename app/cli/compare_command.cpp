#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <sstream>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/common/report_numbers.hpp"
#include "calvaria/planning/compare/comparison_page.hpp"
#include "calvaria/planning/compare/comparison_report.hpp"
#include "calvaria/planning/compare/surface_comparison.hpp"
#include "calvaria/planning/io/file_io.hpp"
#include "calvaria/planning/io/mesh_io.hpp"
#include "calvaria/planning/io/number_table.hpp"
#include "commands.hpp"
#include "compared_shape.hpp"
#include "deviation_views.hpp"
#include "picture.hpp"
#include "point_option.hpp"

namespace calvaria::app {
namespace {

namespace fs = std::filesystem;

struct CompareArguments {
  std::string a, b, output, landmarks, table, regionMask, regionCentre;
  double thinMm = kThinningGridMm, trim = IcpOptions{}.trimmedShare, regionRadius = 0.0;
  std::optional<double> iso;  // a volume's threshold; none: its default
  std::size_t icpPoints = IcpOptions{}.maxPoints;
  int icpIterations = IcpOptions{}.maxIterations;
  bool noAlign = false, noPictures = false;
};

// FILE.csv of pairs, or A.mrk.json,B.mrk.json.
ComparisonOptions optionsOf(const CompareArguments& arguments, const std::string& landmarks, bool noAlign) {
  ComparisonOptions options;
  options.thinningMm = arguments.thinMm;
  options.icp.trimmedShare = arguments.trim;
  options.icp.maxPoints = arguments.icpPoints;
  options.icp.maxIterations = arguments.icpIterations;
  if (noAlign) {
    options.alignment = AlignmentMethod::None;
  } else if (!landmarks.empty()) {
    options.alignment = AlignmentMethod::LandmarksThenIcp;
    options.landmarks = readLandmarks(landmarks);
  }
  if (!arguments.regionMask.empty()) options.region.mask = readMesh(arguments.regionMask);
  if (!arguments.regionCentre.empty()) {
    options.region.centre = parsePoint(arguments.regionCentre, "--region-centre");
    options.region.radiusMm = arguments.regionRadius;
  }
  return options;
}

struct Done {
  SurfaceComparison comparison;
  ComparisonPage page;
  double seconds = 0.0;
};

// Measures A against B and writes the comparison's files into `folder`; the pictures only once
// everything is measured, so a refusal leaves nothing behind.
Done compareInto(const std::string& aPath, const std::string& bPath, const ComparisonOptions& options, const fs::path& folder,
                 const std::string& title, const CompareArguments& arguments, std::optional<PictureWriter>& pictures) {
  const TriMesh a = readComparedShape(aPath, arguments.iso);
  const TriMesh b = readComparedShape(bPath, arguments.iso);
  const auto start = std::chrono::steady_clock::now();
  Done done;
  try {
    done.comparison = compareSurfaces(a, b, options);
  } catch (const FileError&) {
    throw;
  } catch (const Error& error) {
    throw Error(aPath + " against " + bPath + ": " + error.what());
  }
  done.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const SurfaceComparison& c = done.comparison;

  fs::create_directories(folder);
  nlohmann::ordered_json report;
  report["a"] = aPath;
  report["b"] = bPath;
  const nlohmann::ordered_json figures = comparisonReportObject(c, options);
  for (const auto& [key, value] : figures.items()) report[key] = value;
  report["seconds"] = {{"total", detail::rounded(done.seconds)},
                       {"index_and_alignment", detail::rounded(c.alignmentSeconds)},
                       {"deviations", detail::rounded(c.measuringSeconds)}};
  writeFileAtomically(folder / "report.json", report.dump(2) + "\n");
  writeDeviationCsv(folder / "deviations.csv", c);
  writeHistogramCsv(folder / "histogram.csv", c.histogram);
  writeHistogramPng(folder / "histogram.png", c.histogram, title);

  done.page = {title, aPath, bPath, {}, nullptr, {}};
  if (!arguments.noPictures) {
    if (!pictures) pictures.emplace();
    TriMesh onB = a;
    transformMesh(onB, c.motion.rotation, c.motion.translation);
    done.page.views = writeDeviationViews(*pictures, onB, c.vertexSignedMm, -c.histogram.lowMm, folder / "views");
  }
  return done;
}

void printComparison(const Done& done, const fs::path& folder) {
  const SurfaceComparison& c = done.comparison;
  const DeviationStatistics& s = c.statistics;
  std::printf("alignment        %s", alignmentMethodName(c.method));
  if (c.method != AlignmentMethod::None)
    std::printf(": RMS %.3f mm after %d iterations, A rotated %.3f degrees and moved %.3f mm", c.alignmentRmsMm, c.iterations,
                c.motion.angleDegrees(), c.motion.translation.norm());
  if (c.landmarkRmsMm) std::printf("; landmarks %.3f mm RMS", *c.landmarkRmsMm);
  std::printf("\npoints           %zu of A's %zu (%zu after thinning)\n", s.count, c.pointsOfA, c.pointsAfterThinning);
  std::printf("signed (mm)      mean %.3f ± %.3f, min %.3f, max %.3f\n", s.signedMm.mean, s.signedMm.sd, s.signedMm.min, s.signedMm.max);
  std::printf("unsigned (mm)    mean %.3f, RMS %.3f, p50 %.3f, p95 %.3f, p99 %.3f, max %.3f\n", s.unsignedMm.mean, s.unsignedMm.rms,
              s.unsignedMm.p50, s.unsignedMm.p95, s.unsignedMm.p99, s.unsignedMm.max);
  std::printf("within           ±0.5 mm %.1f %%, ±1 mm %.1f %%, ±2 mm %.1f %%\n", 100 * s.shareWithin05, 100 * s.shareWithin1, 100 * s.shareWithin2);
  std::printf("time             %.2f s after loading\nwritten          %s\n", done.seconds, folder.string().c_str());
}

void runCompare(const CompareArguments& arguments) {
  if (arguments.a.empty() || arguments.b.empty()) throw Error("compare: give A and B, or --table PAIRS.csv");
  const ComparisonOptions options = optionsOf(arguments, arguments.landmarks, arguments.noAlign);
  std::optional<PictureWriter> pictures;
  const fs::path folder = arguments.output;
  const std::string title = fs::path(arguments.a).filename().string() + " vs " + fs::path(arguments.b).filename().string();
  Done done = compareInto(arguments.a, arguments.b, options, folder, title, arguments, pictures);
  done.page.comparison = &done.comparison;
  writeComparisonPdf(folder / "comparison.pdf", {done.page});
  printComparison(done, folder);
}

// A table row: name,a,b[,alignment] with alignment icp (the default), none, or a landmark file;
// paths relative to the table's folder.
struct TableRow {
  std::string name, a, b, alignment;
};

std::vector<TableRow> readPairs(const fs::path& table) {
  std::ifstream in(table);
  if (!in) throw FileError(table, "cannot be read");
  std::vector<TableRow> rows;
  std::string line;
  int number = 0;
  const fs::path base = table.parent_path();
  const auto resolved = [&](const std::string& p) { return fs::path(p).is_absolute() || base.empty() ? p : (base / p).string(); };
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> fields;
    std::stringstream split(line);
    for (std::string field; std::getline(split, field, ',');) fields.push_back(field);
    if (number == 1 && fields.size() >= 3 && fields[0] == "name") continue;  // the column names
    if (fields.size() < 3 || fields.size() > 4)
      throw FileError(table, fmt::format("line {}: expected name,a,b[,alignment], got {} fields", number, fields.size()));
    TableRow row{fields[0], resolved(fields[1]), resolved(fields[2]), fields.size() == 4 ? fields[3] : "icp"};
    if (row.alignment != "icp" && row.alignment != "none") row.alignment = resolved(row.alignment);
    rows.push_back(std::move(row));
  }
  if (rows.empty()) throw FileError(table, "lists no comparisons");
  return rows;
}

// "die B, STL" -> "die-b-stl": a folder name.
std::string slug(const std::string& name) {
  std::string out;
  for (char c : name) {
    if (std::isalnum(static_cast<unsigned char>(c))) out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    else if (!out.empty() && out.back() != '-') out += '-';
  }
  while (!out.empty() && out.back() == '-') out.pop_back();
  return out.empty() ? "comparison" : out;
}

void runTable(const CompareArguments& arguments) {
  const std::vector<TableRow> rows = readPairs(arguments.table);
  const fs::path folder = arguments.output;
  std::optional<PictureWriter> pictures;
  std::vector<Done> done;
  done.reserve(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const TableRow& row = rows[i];
    const ComparisonOptions options = optionsOf(arguments, row.alignment == "icp" || row.alignment == "none" ? "" : row.alignment, row.alignment == "none");
    done.push_back(compareInto(row.a, row.b, options, folder / fmt::format("{:02d}-{}", i + 1, slug(row.name)), row.name, arguments, pictures));
  }
  std::string markdown = "| No | comparison | A | B | alignment | max [mm] | mean ± sd [mm] |\n|---|---|---|---|---|---|---|\n";
  std::string csv = "no,comparison,a,b,alignment,rms_mm,max_mm,mean_mm,sd_mm,unsigned_mean_mm,p95_mm\n";
  std::vector<ComparisonPage> pages;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const SurfaceComparison& c = done[i].comparison;
    const DeviationStatistics& s = c.statistics;
    markdown += fmt::format("| {} | {} | {} | {} | {} | {:.3f} | {:.3f} ± {:.3f} |\n", i + 1, rows[i].name, fs::path(rows[i].a).filename().string(),
                            fs::path(rows[i].b).filename().string(), alignmentMethodName(c.method), s.unsignedMm.max, s.signedMm.mean, s.signedMm.sd);
    csv += fmt::format("{},{},{},{},{},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f}\n", i + 1, rows[i].name, rows[i].a, rows[i].b, alignmentMethodName(c.method),
                       c.alignmentRmsMm, s.unsignedMm.max, s.signedMm.mean, s.signedMm.sd, s.unsignedMm.mean, s.unsignedMm.p95);
    done[i].page.comparison = &done[i].comparison;
    pages.push_back(done[i].page);
  }
  writeFileAtomically(folder / "table.md", markdown);
  writeFileAtomically(folder / "table.csv", csv);
  writeComparisonPdf(folder / "comparisons.pdf", pages);
  std::printf("%s\nwritten          %s (table.md, table.csv, comparisons.pdf and a folder per comparison)\n", markdown.c_str(), folder.string().c_str());
}

}  // namespace

void addCompareCommand(CLI::App& app) {
  auto* command = app.add_subcommand("compare", "Measure how far surface A deviates from surface B (paper 002's protocol)");
  command->footer(
      "A and B are meshes (.stl, .obj, .ply), point clouds as a scanner writes them (.ply without faces, .xyz,\n"
      ".txt, .asc, .pts, .csv of x y z) or volumes meshed at a threshold (a DICOM folder, .nrrd, .nii, .mha).\n"
      "A's points are thinned on a grid (0.4 mm, as the paper), moved onto B by point-to-plane ICP (from\n"
      "landmarks when given), and each one's closest-point distance to B measured, positive outside B.\n"
      "Writes report.json, deviations.csv, histogram.csv, histogram.png, views/deviation_*.png (the colour\n"
      "map from six sides) and comparison.pdf into the folder. Examples:\n"
      "  calvaria compare die_scan.xyz die.stl --out die_check\n"
      "  calvaria compare plate_outside.stl plate_inside.stl --no-align --out thickness\n"
      "  calvaria compare postop.stl plan_skull.stl --landmarks postop.mrk.json,plan.mrk.json --out postop_check\n"
      "  calvaria compare --table pairs.csv --out table2      (pairs.csv: name,a,b[,icp|none|LANDMARKS])");
  static CompareArguments arguments;
  command->add_option("A", arguments.a, "the surface measured");
  command->add_option("B", arguments.b, "the reference it is measured against");
  command->add_option("--out", arguments.output, "folder for the report, tables and pictures")->required();
  auto* table = command->add_option("--table", arguments.table, "a CSV of comparisons (name,a,b[,alignment]) to run at once");
  auto* noAlign = command->add_flag("--no-align", arguments.noAlign, "measure A where it lies (a thickness between two sides)");
  command->add_option("--landmarks", arguments.landmarks, "PAIRS.csv (ax,ay,az,bx,by,bz) or A.mrk.json,B.mrk.json: place A by them, then ICP")
      ->excludes(noAlign);
  command->add_option("--thin", arguments.thinMm, "thinning grid in mm (default 0.4; 0: every point)");
  command->add_option("--trim", arguments.trim, "share of the nearest pairs that steer ICP (default 0.9; 1: all)");
  command->add_option("--icp-points", arguments.icpPoints, "A's points ICP uses, evenly picked (default 100000; all are measured)");
  command->add_option("--icp-iterations", arguments.icpIterations, "at most this many ICP steps before it is refused as not converging (default 100)");
  command->add_option("--region-mask", arguments.regionMask, "only A's points inside this closed mesh (in B's frame)");
  command->add_option("--region-centre", arguments.regionCentre, "only A's points within --region-radius of X,Y,Z (B's frame)");
  command->add_option("--region-radius", arguments.regionRadius, "mm, with --region-centre");
  command->add_option("--iso", arguments.iso, "threshold for a volume input (default 300 HU for a CT, 0.5 for a mask)");
  command->add_flag("--no-pictures", arguments.noPictures, "skip the colour maps (no GPU or lavapipe needed)");
  command->callback([table] {
    if (table->count()) {
      if (!arguments.a.empty()) throw Error("compare: give either A and B or --table, not both");
      runTable(arguments);
    } else {
      runCompare(arguments);
    }
  });
}

}  // namespace calvaria::app
