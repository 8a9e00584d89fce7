#include "calvaria/planning/implant/reference_method.hpp"

namespace calvaria {

const char* referenceMethodName(ReferenceMethod method) {
  switch (method) {
    case ReferenceMethod::Automatic: return "auto";
    case ReferenceMethod::Mirror: return "mirror";
    case ReferenceMethod::Sphere: return "sphere";
    case ReferenceMethod::Mesh: return "mesh";
  }
  return "?";
}

std::optional<ReferenceMethod> referenceMethodNamed(const std::string& name) {
  for (ReferenceMethod method : {ReferenceMethod::Automatic, ReferenceMethod::Mirror, ReferenceMethod::Sphere, ReferenceMethod::Mesh})
    if (name == referenceMethodName(method)) return method;
  return std::nullopt;
}

}  // namespace calvaria
