#pragma once
// The figures of an implant design as JSON: what the engineer checks before printing (area, volume,
// thickness range, border fit, reference and markers used). The same object is the implant's entry in
// a plan run's report.json.

#include <string>

#include "calvaria/planning/implant/implant_design.hpp"

namespace calvaria {

// Pretty-printed JSON; `implantFile` is the name the implant mesh was written under.
std::string implantReportJson(const ImplantDesign& design, const std::string& implantFile);

// Writes it atomically.
void writeImplantReport(const std::string& path, const ImplantDesign& design, const std::string& implantFile);

}  // namespace calvaria
