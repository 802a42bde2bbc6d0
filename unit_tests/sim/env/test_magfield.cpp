// Unit tests: sim/env/magfield (tilted-dipole field).
// Expected values come from closed-form expressions or hand calculation.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "core/attitude.hpp"
#include "env/magfield.hpp"
#include "env/orbit.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// ----------------------------------------------------------------------------------------------- field

struct DipoleRef {
  double g10 = -29404.8e-9, g11 = -1450.9e-9, h11 = 4652.5e-9;  // T
  double a = 6371.2e3;
  double b0() const { return std::sqrt(g10 * g10 + g11 * g11 + h11 * h11); }  // 2.98059e-5 T
  Eigen::Vector3d axis_ecef() const { return Eigen::Vector3d(g11, h11, g10) / b0(); }
};

Eigen::Matrix3d rz(double th) {
  Eigen::Matrix3d r;
  r << std::cos(th), -std::sin(th), 0, std::sin(th), std::cos(th), 0, 0, 0, 1;
  return r;
}

TEST(SimMagField, CoefficientsGiveB0AndTilt) {
  const sim::DipoleField field;
  const DipoleRef ref;
  EXPECT_NEAR(field.B0_tesla(), ref.b0(), 1e-18);
  EXPECT_NEAR(field.B0_tesla(), 29805.92e-9, 0.01e-9);
  const double tilt = std::acos(-field.dipole_axis_ecef().z());  // angle of -m from +Z
  EXPECT_NEAR(tilt / kDeg, 9.4105, 1e-3);
}

TEST(SimMagField, MagnitudeAtMagneticPoleAndEquator) {
  sim::DipoleFieldConfig cfg;
  cfg.theta0_rad = 0.7;
  const sim::DipoleField field(cfg);
  const DipoleRef ref;
  const double r = 6378137.0 + 600e3;
  const double scale = std::pow(ref.a / r, 3);
  for (double t : {0.0, 1000.0, 43210.0}) {
    const double theta = 0.7 + 7.2921150e-5 * t;
    const Eigen::Vector3d m_eci = rz(theta) * ref.axis_ecef();
    // Poles (r along +-m): |B| = 2 B0 (a/r)^3, and B parallel to m.
    for (double sgn : {1.0, -1.0}) {
      const Eigen::Vector3d b = field.B_eci(sgn * r * m_eci, t);
      EXPECT_NEAR(b.norm(), 2.0 * ref.b0() * scale, 1e-15);
      EXPECT_NEAR((b - 2.0 * ref.b0() * scale * m_eci).norm(), 0.0, 1e-15);
    }
    // Magnetic equator (r perpendicular to m): |B| = B0 (a/r)^3, B = -m-direction.
    const Eigen::Vector3d e1 = m_eci.cross(Eigen::Vector3d::UnitZ()).normalized();
    const Eigen::Vector3d e2 = m_eci.cross(e1);
    for (double phi = 0.0; phi < 2 * kPi; phi += 0.5) {
      const Eigen::Vector3d pos = r * (std::cos(phi) * e1 + std::sin(phi) * e2);
      const Eigen::Vector3d b = field.B_eci(pos, t);
      EXPECT_NEAR(b.norm(), ref.b0() * scale, 1e-15);
      EXPECT_NEAR((b + ref.b0() * scale * m_eci).norm(), 0.0, 1e-15);
    }
  }
}

TEST(SimMagField, GeographicNorthPoleClosedForm) {
  // r = (0, 0, r) in ECEF: B = (a/r)^3 (-g11, -h11, 2 g10) [from B = (3 (m.z) z - m) / r^3, m = a^3 (g11, h11, g10)].
  const sim::DipoleField field;
  const DipoleRef ref;
  const double r = 7.0e6;
  const double s = std::pow(ref.a / r, 3);
  const Eigen::Vector3d b = field.B_ecef(Eigen::Vector3d(0, 0, r));
  EXPECT_NEAR(b.x(), -ref.g11 * s, 1e-16);
  EXPECT_NEAR(b.y(), -ref.h11 * s, 1e-16);
  EXPECT_NEAR(b.z(), 2.0 * ref.g10 * s, 1e-16);
  EXPECT_LT(b.z(), 0.0);  // field points down (into the Earth) in the north
}

TEST(SimMagField, RotatesWithTheEarth) {
  // theta0 = 0, t such that theta = 90 deg: ECI +Y is ECEF +X (equator, longitude 0), where
  // B_ecef = (a/r)^3 (2 g11, -h11, -g10), and Rz(90)(X, Y, Z) = (-Y, X, Z) -> B_eci = (a/r)^3 (h11, 2 g11, -g10).
  const sim::DipoleField field;
  const DipoleRef ref;
  const double r = 6.9e6;
  const double s = std::pow(ref.a / r, 3);
  const double t90 = (kPi / 2) / 7.2921150e-5;
  const Eigen::Vector3d b = field.B_eci(Eigen::Vector3d(0, r, 0), t90);
  EXPECT_NEAR(b.x(), ref.h11 * s, 1e-15);
  EXPECT_NEAR(b.y(), 2.0 * ref.g11 * s, 1e-15);
  EXPECT_NEAR(b.z(), -ref.g10 * s, 1e-15);
  // One sidereal rotation later the ECI field at a fixed ECI point repeats.
  const Eigen::Vector3d p(3.1e6, -5.2e6, 3.3e6);
  const double t_sid = 2 * kPi / 7.2921150e-5;
  EXPECT_NEAR((field.B_eci(p, 500.0) - field.B_eci(p, 500.0 + t_sid)).norm(), 0.0, 1e-16);
  // B_eci(Rz r_ecef, t) = Rz B_ecef(r_ecef).
  const double t = 777.0;
  const Eigen::Vector3d pe(4.0e6, 2.0e6, -5.0e6);
  EXPECT_NEAR((field.B_eci(field.ecef_to_eci(t) * pe, t) - field.ecef_to_eci(t) * field.B_ecef(pe)).norm(), 0.0,
              1e-17);
}

TEST(SimMagField, OrbitFieldInsideMagRange) {  // HESSI-3.3-R3 (range +-600 mG = +-6e-5 T)
  // At 600 km the dipole gives B0 (a/r)^3 = 22.7 uT .. 2 B0 (a/r)^3 = 45.4 uT, inside the MAG range.
  const sim::CircularOrbit orbit;
  const sim::DipoleField field;
  const DipoleRef ref;
  const double s = std::pow(ref.a / orbit.semi_major_axis(), 3);
  for (int k = 0; k < 2000; ++k) {
    const double t = 86400.0 * k / 2000.0;
    const double bn = field.B_eci(orbit.position_eci(t), t).norm();
    ASSERT_GE(bn, ref.b0() * s * (1 - 1e-12));
    ASSERT_LE(bn, 2 * ref.b0() * s * (1 + 1e-12));
    ASSERT_LT(bn, 6e-5);
  }
}

}  // namespace
