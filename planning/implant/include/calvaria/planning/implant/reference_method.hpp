#pragma once
// How an implant's reference surface is made (implant paper, step 1), by name as plans and the command
// line spell it.

#include <optional>
#include <string>

namespace calvaria {

enum class ReferenceMethod {
  Automatic,  // mirroring for a one-sided defect, the sphere where the defect reaches the midline
  Mirror,     // the skull mirrored through its mid-sagittal plane, fitted onto the bone around the defect
  Sphere,     // a sphere fitted to the outer table around the defect, as a shell of the bone's thickness
  Mesh,       // a reference mesh the user gives (a healthy scan, a statistical model)
};
const char* referenceMethodName(ReferenceMethod method);  // "auto", "mirror", "sphere", "mesh"
// The method of that name, or nullopt.
std::optional<ReferenceMethod> referenceMethodNamed(const std::string& name);

}  // namespace calvaria
