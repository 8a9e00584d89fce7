#include "calvaria/planning/ct/outer_table_agreement.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/common/percentile.hpp"
#include "calvaria/planning/spatial/surface_index.hpp"

namespace calvaria {

OuterTableAgreement compareWithOuterTable(const TriMesh& outer, const TriMesh& iso, const Eigen::Vector3d& centre,
                                          const OuterTableAgreementOptions& options) {
  if (outer.F.rows() == 0 || iso.F.rows() == 0) throw Error("both surfaces need triangles to be compared");
  const SurfaceIndex outerIndex(outer), isoIndex(iso);
  const double far = 2.0 * ((outer.V.rowwise() - centre.transpose()).rowwise().norm().maxCoeff() +
                            (iso.V.rowwise() - centre.transpose()).rowwise().norm().maxCoeff());
  OuterTableAgreement agreement;
  agreement.rays = options.rays;
  std::vector<double> signedGap;  // > 0: the outer surface outside the outer table
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int k = 0; k < options.rays; ++k) {  // a Fibonacci sphere
    const double z = 1.0 - 2.0 * (k + 0.5) / options.rays, r = std::sqrt(1.0 - z * z);
    const Eigen::Vector3d d(r * std::cos(golden * k), r * std::sin(golden * k), z);
    const Eigen::Vector3d origin = centre + far * d;
    const auto onOuter = outerIndex.firstHit(origin, -d);
    const auto onIso = isoIndex.firstHit(origin, -d);
    if (!onOuter || !onIso || onOuter->normal.dot(d) <= 0.0) continue;  // missed, or in through the open border
    signedGap.push_back(onIso->distance - onOuter->distance);
  }
  agreement.compared = static_cast<int>(signedGap.size());
  if (signedGap.empty()) return agreement;
  std::vector<double> gap(signedGap.size());
  std::transform(signedGap.begin(), signedGap.end(), gap.begin(), [](double g) { return std::abs(g); });
  for (std::size_t i = 0; i < gap.size(); ++i) {
    agreement.meanMm += gap[i];
    agreement.withinTolerance += gap[i] <= options.toleranceMm;
    agreement.insideShare += signedGap[i] < -options.toleranceMm;
    agreement.outsideShare += signedGap[i] > options.toleranceMm;
  }
  const double n = static_cast<double>(gap.size());
  agreement.meanMm /= n;
  agreement.withinTolerance /= n;
  agreement.insideShare /= n;
  agreement.outsideShare /= n;
  agreement.medianMm = detail::median(gap);
  agreement.p95Mm = detail::percentile(gap, 0.95);
  agreement.maximumMm = *std::max_element(gap.begin(), gap.end());
  return agreement;
}

}  // namespace calvaria
