#include "calvaria/planning/strip_template/template_positioning.hpp"

namespace calvaria {

std::vector<StripEnd> stripEnds(const StripTemplate& strips, const FlatPattern& pattern) {
  std::vector<StripEnd> ends;
  for (std::size_t k = 0; k < strips.strips.size(); ++k) {
    const Polyline& centre = strips.strips[k].lines[kCentreLine];
    const FlatLine& flat = pattern.strips[k].lines[kCentreLine];
    ends.push_back({strips.strips[k].id + ".1", centre.front(), flat.start});
    ends.push_back({strips.strips[k].id + ".2", centre.back(), flat.end});
  }
  return ends;
}

std::vector<PositioningDistance> positioningDistances(std::span<const StripEnd> ends, std::span<const NamedPoint> references) {
  std::vector<PositioningDistance> distances;
  for (const NamedPoint& reference : references)
    for (const StripEnd& end : ends) distances.push_back({end.id, reference.name, (end.point - reference.position).norm()});
  return distances;
}

}  // namespace calvaria
