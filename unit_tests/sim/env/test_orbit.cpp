// Unit tests: sim/env/orbit (circular orbit).
// Expected values come from closed-form expressions or hand calculation.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "core/attitude.hpp"
#include "env/orbit.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// ----------------------------------------------------------------------------------------------- orbit

TEST(SimOrbit, PeriodAndSpeedClosedForm) {
  const sim::CircularOrbit orbit;  // P-11: 600 km, 38 deg
  const double a = 6378137.0 + 600.0e3;
  EXPECT_DOUBLE_EQ(orbit.semi_major_axis(), a);
  const double t_ref = 2.0 * kPi * std::sqrt(a * a * a / 3.986004418e14);
  EXPECT_NEAR(orbit.period(), t_ref, 1e-9 * t_ref);
  EXPECT_NEAR(orbit.period(), 5801.23, 0.01);  // 96.7 min (P-11)
  EXPECT_NEAR(orbit.speed(), std::sqrt(3.986004418e14 / a), 1e-9);
}

TEST(SimOrbit, RadiusConstantAndClosedAfterOnePeriod) {
  sim::CircularOrbitConfig cfg;
  cfg.altitude_m = 550e3;
  cfg.inclination_rad = 38.0 * kDeg;
  cfg.raan_rad = 123.0 * kDeg;
  cfg.arg_latitude0_rad = 40.0 * kDeg;
  const sim::CircularOrbit orbit(cfg);
  const double a = 6378137.0 + 550e3;
  const double period = orbit.period();
  for (int k = 0; k <= 1000; ++k) {
    const double t = 86400.0 * k / 1000.0;
    Eigen::Vector3d r, v;
    orbit.state_eci(t, r, v);
    ASSERT_NEAR(r.norm(), a, 1e-6);
    ASSERT_NEAR(v.norm(), std::sqrt(3.986004418e14 / a), 1e-8);
    ASSERT_NEAR(r.dot(v) / (r.norm() * v.norm()), 0.0, 1e-14);
    ASSERT_NEAR((r - orbit.position_eci(t)).norm(), 0.0, 1e-9);
  }
  EXPECT_NEAR((orbit.position_eci(period) - orbit.position_eci(0.0)).norm(), 0.0, 1e-6);
  EXPECT_NEAR((orbit.position_eci(0.5 * period) + orbit.position_eci(0.0)).norm(), 0.0, 1e-6);
  // Velocity is the time derivative of position. Central difference on a circle: |v_cd| = v sin(nh)/(nh),
  // i.e. truncation v (nh)^2 / 6 = 1.5e-7 m/s at h = 0.01 s, plus rounding ~ a eps / h = 8e-8 m/s.
  const double t = 1234.5;
  const double h = 0.01;
  const Eigen::Vector3d vd = (orbit.position_eci(t + h) - orbit.position_eci(t - h)) / (2 * h);
  EXPECT_NEAR((vd - orbit.velocity_eci(t)).norm(), 0.0, 5e-7);
}

TEST(SimOrbit, GeometryOfNodesAndNormal) {
  sim::CircularOrbitConfig cfg;
  cfg.inclination_rad = 38.0 * kDeg;
  cfg.raan_rad = 30.0 * kDeg;
  cfg.arg_latitude0_rad = 0.0;
  const sim::CircularOrbit orbit(cfg);
  const double a = orbit.semi_major_axis();
  // u = 0: ascending node, r = a (cos RAAN, sin RAAN, 0), moving north.
  const Eigen::Vector3d r0 = orbit.position_eci(0.0);
  EXPECT_NEAR(r0.x(), a * std::cos(30 * kDeg), 1e-6);
  EXPECT_NEAR(r0.y(), a * std::sin(30 * kDeg), 1e-6);
  EXPECT_NEAR(r0.z(), 0.0, 1e-6);
  EXPECT_GT(orbit.velocity_eci(0.0).z(), 0.0);
  // u = 90 deg (quarter period): highest latitude, z = a sin i.
  EXPECT_NEAR(orbit.position_eci(0.25 * orbit.period()).z(), a * std::sin(38 * kDeg), 1e-6);
  // Orbit normal h_hat = (sin i sin RAAN, -sin i cos RAAN, cos i), along r x v.
  const Eigen::Vector3d nrm(std::sin(38 * kDeg) * std::sin(30 * kDeg), -std::sin(38 * kDeg) * std::cos(30 * kDeg),
                            std::cos(38 * kDeg));
  EXPECT_NEAR((orbit.orbit_normal_eci() - nrm).norm(), 0.0, 1e-15);
  const Eigen::Vector3d hv = orbit.position_eci(100.0).cross(orbit.velocity_eci(100.0)).normalized();
  EXPECT_NEAR((hv - nrm).norm(), 0.0, 1e-12);
}

}  // namespace
