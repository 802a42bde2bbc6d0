// Shared helpers of the KININT and ATTERR tests (test_gro_kinint.cpp, test_gro_atterr.cpp): the seed quaternion
// (q1..q3 vector, q4 scalar; Wertz A(q), v_body = A v_eci) as an Eigen quaternion, attitude matrices and frame
// rotations computed by Eigen, independently of the flight code.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

#include "test_rng.hpp"

namespace gro_quat_test {


constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

inline Eigen::Quaterniond eig(const double q[4]) { return Eigen::Quaterniond(q[3], q[0], q[1], q[2]); }

inline void from_eig(const Eigen::Quaterniond& e, double q[4]) {
  const double s = (e.w() < 0.0) ? -1.0 : 1.0;  // q4 >= 0 like the flight code
  q[0] = s * e.x();
  q[1] = s * e.y();
  q[2] = s * e.z();
  q[3] = s * e.w();
}

// Wertz attitude matrix (ECI -> body) of a seed quaternion, via Eigen.
inline Eigen::Matrix3d att(const double q[4]) { return eig(q).normalized().toRotationMatrix().transpose(); }

// Seed quaternion of an attitude matrix A (ECI -> body).
inline void quat_of(const Eigen::Matrix3d& a, double q[4]) { from_eig(Eigen::Quaterniond(Eigen::Matrix3d(a.transpose())), q); }

// Frame rotation (passive) by angle |v| about v: R such that A_new = R A_old for a body rotated by v.
inline Eigen::Matrix3d frame_rot(const Eigen::Vector3d& v) {
  const double a = v.norm();
  if (a == 0.0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(a, v / a).toRotationMatrix().transpose();
}

inline void random_quat(testutil::Rng& r, double q[4]) {
  Eigen::Quaterniond e(r.Gauss(), r.Gauss(), r.Gauss(), r.Gauss());
  e.normalize();
  from_eig(e, q);
}

}  // namespace gro_quat_test
