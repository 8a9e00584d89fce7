#include "calvaria/planning/compare/rigid_motion.hpp"

namespace calvaria {

Eigen::MatrixX3d moved(const Eigen::MatrixX3d& points, const RigidMotion& motion) {
  return (points * motion.rotation.transpose()).rowwise() + motion.translation.transpose();
}

}  // namespace calvaria
