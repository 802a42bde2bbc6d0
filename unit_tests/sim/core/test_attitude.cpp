// Unit tests: sim/core/attitude.hpp (quaternion kinematics, frame convention, exp/log).
// Expected values come from published reference vectors, closed-form solutions or hand calculation.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/attitude.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;

// ----------------------------------------------------------------------------------------------- attitude

TEST(SimAttitude, QuaternionDerivativeHandValues) {
  // q = identity, w = (1, 0, 0): q_dot = 1/2 (0, 1, 0, 0) -> coeffs (x, y, z, w) = (0.5, 0, 0, 0).
  const Eigen::Vector4d d = sim::quat_derivative(Eigen::Quaterniond::Identity(), Eigen::Vector3d(1, 0, 0));
  EXPECT_DOUBLE_EQ(d[0], 0.5);
  EXPECT_DOUBLE_EQ(d[1], 0.0);
  EXPECT_DOUBLE_EQ(d[2], 0.0);
  EXPECT_DOUBLE_EQ(d[3], 0.0);
  // q = 90 deg about z = (w, x, y, z) = (c, 0, 0, c), c = 1/sqrt2; p = (0, 1, 0, 0):
  // q (x) p = (c*0 - (0,0,c).(1,0,0),  c (1,0,0) + (0,0,c) x (1,0,0)) = (0, c, c, 0); q_dot = half of that.
  const double c = std::sqrt(0.5);
  const Eigen::Vector4d d2 = sim::quat_derivative(Eigen::Quaterniond(c, 0, 0, c), Eigen::Vector3d(1, 0, 0));
  EXPECT_NEAR(d2[0], 0.5 * c, 1e-15);  // x
  EXPECT_NEAR(d2[1], 0.5 * c, 1e-15);  // y
  EXPECT_NEAR(d2[2], 0.0, 1e-15);      // z
  EXPECT_NEAR(d2[3], 0.0, 1e-15);      // w
}

TEST(SimAttitude, ConventionBodyToInertial) {
  // 90 deg about +Z: the body X axis points along inertial +Y.
  const Eigen::Quaterniond q = sim::quat_from_axis_angle(Eigen::Vector3d::UnitZ(), kPi / 2);
  const Eigen::Vector3d x_i = sim::body_to_inertial(q, Eigen::Vector3d::UnitX());
  EXPECT_NEAR(x_i.x(), 0.0, 1e-15);
  EXPECT_NEAR(x_i.y(), 1.0, 1e-15);
  const Eigen::Vector3d back = sim::inertial_to_body(q, x_i);
  EXPECT_NEAR((back - Eigen::Vector3d::UnitX()).norm(), 0.0, 1e-15);
  EXPECT_NEAR((sim::skew(Eigen::Vector3d(1, 2, 3)) * Eigen::Vector3d(-4, 5, 0.5) -
               Eigen::Vector3d(1, 2, 3).cross(Eigen::Vector3d(-4, 5, 0.5)))
                  .norm(),
              0.0, 1e-14);
}

TEST(SimAttitude, ExpLogRoundTrip) {
  const Eigen::Vector3d phi(0.3, -1.1, 0.7);
  const Eigen::Quaterniond q = sim::quat_exp(phi);
  EXPECT_NEAR(q.norm(), 1.0, 1e-15);
  EXPECT_NEAR((sim::quat_log(q) - phi).norm(), 0.0, 1e-14);
  EXPECT_NEAR(sim::quat_angle_between(q, Eigen::Quaterniond::Identity()), phi.norm(), 1e-14);
  const Eigen::Vector3d tiny(1e-9, 0, -2e-9);
  EXPECT_NEAR((sim::quat_log(sim::quat_exp(tiny)) - tiny).norm(), 0.0, 1e-22);
  EXPECT_TRUE(sim::quat_canonical(Eigen::Quaterniond(-1, 0, 0, 0)).w() > 0.0);
}

}  // namespace
