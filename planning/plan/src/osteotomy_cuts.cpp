#include "calvaria/planning/plan/osteotomy_cuts.hpp"

namespace calvaria {

OsteotomyCuts osteotomyCuts(const OsteotomyProduct& product, const Plan& plan) {
  OsteotomyCuts cuts;
  for (const std::string& id : product.planes)
    if (const Entity* entity = plan.findEntity(id); entity && std::holds_alternative<CuttingPlaneEntity>(*entity))
      cuts.planes.push_back(std::get<CuttingPlaneEntity>(*entity).plane);
  for (const std::string& id : product.paths)
    if (const Entity* entity = plan.findEntity(id); entity && std::holds_alternative<CutPathEntity>(*entity)) {
      const auto& drawn = std::get<CutPathEntity>(*entity);
      cuts.paths.push_back(CutPath{drawn.points, drawn.closed});
    }
  cuts.options.kerfMm = product.kerfMm;
  return cuts;
}

}  // namespace calvaria
