#include "calvaria/planning/cutting/cut_report.hpp"

#include "calvaria/planning/common/report_numbers.hpp"
#include "calvaria/planning/cutting/cut_report_object.hpp"
#include "calvaria/planning/mesh/mesh_topology.hpp"

namespace calvaria {

namespace detail {

nlohmann::ordered_json cutReportObject(const CutReportInputs& inputs, const BoneCut& cut) {
  nlohmann::ordered_json report;
  report["input"] = inputs.input;
  nlohmann::ordered_json planes = nlohmann::ordered_json::array();
  for (const Plane& plane : inputs.planes)
    planes.push_back({{"point", roundedPoint(plane.point)}, {"normal", roundedPoint(plane.normal.normalized(), 1e-6)}});
  report["planes"] = planes;
  if (!inputs.paths.empty()) {
    nlohmann::ordered_json paths = nlohmann::ordered_json::array();
    for (const CutPath& path : inputs.paths) {
      double length = 0.0;
      for (std::size_t k = 1; k < path.points.size(); ++k) length += (path.points[k] - path.points[k - 1]).norm();
      if (path.closed) length += (path.points.front() - path.points.back()).norm();
      paths.push_back({{"points", path.points.size()}, {"closed", path.closed}, {"drawn_length_mm", rounded(length, 0.01)}});
    }
    report["paths"] = paths;
  }
  report["kerf_mm"] = rounded(inputs.options.kerfMm);
  report["input_volume_mm3"] = rounded(inputs.inputVolume, 0.01);
  nlohmann::ordered_json segments = nlohmann::ordered_json::array();
  double total = 0.0;
  for (std::size_t k = 0; k < cut.segments.size(); ++k) {
    total += cut.volumes[k];
    segments.push_back({{"file", k < inputs.segmentFiles.size() ? inputs.segmentFiles[k] : ""},
                        {"volume_mm3", rounded(cut.volumes[k], 0.01)},
                        {"triangles", cut.segments[k].F.rows()},
                        {"watertight", isWatertight(cut.segments[k])}});
  }
  report["segments"] = segments;
  report["segments_volume_mm3"] = rounded(total, 0.01);
  report["kerf_volume_mm3"] = rounded(cut.kerfVolume, 0.01);
  report["cut_area_mm2"] = rounded(cut.capArea, 0.01);
  report["dropped_slivers"] = {{"count", cut.droppedSegments}, {"volume_mm3", rounded(cut.droppedVolume, 1e-6)}};
  return report;
}

}  // namespace detail

std::string cutReportJson(const CutReportInputs& inputs, const BoneCut& cut) {
  return detail::cutReportObject(inputs, cut).dump(2) + "\n";
}

}  // namespace calvaria
