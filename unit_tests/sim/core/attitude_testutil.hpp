// Shared attitude helpers of the GRO truth-model tests (sim/core/test_amb.cpp, sim/gro/test_gro_dynamics.cpp,
// sim/gro/test_gro_internal.cpp, sim/gro/test_gro_maneuver.cpp): rotation angles between two attitudes.
#pragma once

#include <Eigen/Geometry>
#include <cmath>

#include "core/attitude.hpp"

namespace attitude_testutil {

// Rotation angle between two attitudes (atan2 form, either sign of the quaternion).
inline double quat_angle(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  const Eigen::Quaterniond d = a.conjugate() * b;
  return 2.0 * std::atan2(d.vec().norm(), std::abs(d.w()));
}

// Rotation angle between two attitudes, accurate for small angles (acos is not).
inline double att_err(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return sim::quat_log(a.conjugate() * b).norm();
}

}  // namespace attitude_testutil
