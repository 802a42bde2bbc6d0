// Gravity-gradient torque. See gravity_gradient.hpp.
#include "env/gravity_gradient.hpp"

#include <cmath>

namespace sim {

Eigen::Vector3d gravity_gradient_torque(const Eigen::Matrix3d& inertia_b, const Eigen::Vector3d& r_b_m, double mu) {
  const double r = r_b_m.norm();
  if (!(r > 0.0)) {
    return Eigen::Vector3d::Zero();
  }
  const Eigen::Vector3d u = r_b_m / r;
  return (3.0 * mu / (r * r * r)) * u.cross(inertia_b * u);
}

Eigen::Vector3d gravity_gradient_torque(const Eigen::Matrix3d& inertia_b, const Eigen::Quaterniond& q_ib,
                                        const Eigen::Vector3d& r_eci_m, double mu) {
  return gravity_gradient_torque(inertia_b, Eigen::Vector3d(q_ib.conjugate() * r_eci_m), mu);
}

}  // namespace sim
