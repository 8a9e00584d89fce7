#pragma once
// How an implant's template surface is made (implant paper, step 1), by name as plans and the command
// line spell it.

#include <optional>
#include <string>

namespace calvaria {

enum class TemplateMethod {
  Automatic,  // mirroring for a one-sided defect, the sphere where the defect reaches the midline
  Mirror,     // the skull mirrored through its mid-sagittal plane, fitted onto the bone around the defect
  Sphere,     // a sphere fitted to the outer table around the defect, as a shell of the bone's thickness
  Mesh,       // a template mesh the user gives (a healthy scan, a statistical model)
};
const char* templateMethodName(TemplateMethod method);  // "auto", "mirror", "sphere", "mesh"
// The method of that name, or nullopt.
std::optional<TemplateMethod> templateMethodNamed(const std::string& name);

}  // namespace calvaria
