// Shared helpers of the GRO Profile ephemeris tests (test_orbit_j2.cpp, test_ephem_appc.cpp): the angle between two
// vectors and an angle wrapped to [-180, 180) deg.
#pragma once

#include <Eigen/Geometry>
#include <cmath>

namespace ephem_testutil {

inline double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

inline double wrap180(double deg) {
  double x = std::fmod(deg + 180.0, 360.0);
  if (x < 0.0) {
    x += 360.0;
  }
  return x - 180.0;
}

}  // namespace ephem_testutil
