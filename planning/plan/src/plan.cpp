// The plan document's lookups, and where its input files are.

#include "calvaria/planning/plan/plan.hpp"

namespace calvaria {

const PlanInput* Plan::findInput(const std::string& inputId) const {
  for (const PlanInput& input : inputs)
    if (input.id == inputId) return &input;
  return nullptr;
}
const Product* Plan::findProduct(const std::string& wanted) const {
  for (const Product& product : products)
    if (productId(product) == wanted) return &product;
  return nullptr;
}
const Entity* Plan::findEntity(const std::string& wanted) const {
  for (const Entity& entity : entities)
    if (entityId(entity) == wanted) return &entity;
  return nullptr;
}

std::string Plan::newEntityId(const std::string& prefix) { return prefix + "-" + std::to_string(nextEntityNumber++); }

std::filesystem::path resolveInputPath(const std::filesystem::path& planFile, const PlanInput& input) {
  if (input.path.is_absolute()) return input.path;
  return planFile.parent_path() / input.path;
}

}  // namespace calvaria
