#pragma once
// A point given on the command line as X,Y,Z in mm.

#include <Eigen/Core>
#include <sstream>
#include <string>

#include "calvaria/planning/common/error.hpp"

namespace calvaria::app {

inline Eigen::Vector3d parsePoint(const std::string& text, const char* option) {
  std::stringstream in(text);
  Eigen::Vector3d p;
  char comma1 = 0, comma2 = 0;
  if (!(in >> p.x() >> comma1 >> p.y() >> comma2 >> p.z()) || comma1 != ',' || comma2 != ',' || !in.eof() || !p.allFinite())
    throw Error(std::string(option) + ": expected three finite numbers X,Y,Z in mm, got '" + text + "'");
  return p;
}

}  // namespace calvaria::app
