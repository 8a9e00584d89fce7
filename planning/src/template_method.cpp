#include "calvaria/planning/template_method.hpp"

namespace calvaria {

const char* templateMethodName(TemplateMethod method) {
  switch (method) {
    case TemplateMethod::Automatic: return "auto";
    case TemplateMethod::Mirror: return "mirror";
    case TemplateMethod::Sphere: return "sphere";
    case TemplateMethod::Mesh: return "mesh";
  }
  return "?";
}

std::optional<TemplateMethod> templateMethodNamed(const std::string& name) {
  for (TemplateMethod method : {TemplateMethod::Automatic, TemplateMethod::Mirror, TemplateMethod::Sphere, TemplateMethod::Mesh})
    if (name == templateMethodName(method)) return method;
  return std::nullopt;
}

}  // namespace calvaria
