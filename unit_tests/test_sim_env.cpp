// Unit tests: sim/env (circular orbit, tilted-dipole field, gravity gradient).
// Expected values come from closed-form expressions or hand calculation.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "core/attitude.hpp"
#include "env/gravity_gradient.hpp"
#include "env/magfield.hpp"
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

// ----------------------------------------------------------------------------------------------- gravity gradient

TEST(SimGravityGradient, ZeroForPrincipalAxisAlongNadir) {
  const Eigen::Matrix3d inertia = Eigen::Vector3d(95, 97, 100).asDiagonal();
  const double r = 6978137.0;
  for (const Eigen::Vector3d& dir : {Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0)}) {
    EXPECT_EQ(sim::gravity_gradient_torque(inertia, Eigen::Vector3d(r * dir)).norm(), 0.0);
  }
}

TEST(SimGravityGradient, SmallTiltClosedForm) {
  // r_hat_b = (0, sin th, cos th): r_hat x I r_hat = ((Iz - Iy) sin th cos th, 0, 0).
  const double ix = 95, iy = 97, iz = 100;
  const Eigen::Matrix3d inertia = Eigen::Vector3d(ix, iy, iz).asDiagonal();
  const double r = 6978137.0;
  const double k = 3.0 * 3.986004418e14 / (r * r * r);  // 3.519e-6 s^-2
  for (double th_deg : {0.5, 2.0, 10.0}) {
    const double th = th_deg * kDeg;
    const Eigen::Vector3d t =
        sim::gravity_gradient_torque(inertia, Eigen::Vector3d(0, r * std::sin(th), r * std::cos(th)));
    const double expected = k * (iz - iy) * std::sin(th) * std::cos(th);
    EXPECT_NEAR(t.x(), expected, 1e-12 * std::abs(expected));
    EXPECT_NEAR(t.y(), 0.0, 1e-20);
    EXPECT_NEAR(t.z(), 0.0, 1e-20);
  }
  // 2 deg: 3.519e-6 * 3 * sin(2 deg) cos(2 deg) = 3.682e-7 N m (hand).
  EXPECT_NEAR(sim::gravity_gradient_torque(inertia, Eigen::Vector3d(0, r * std::sin(2 * kDeg), r * std::cos(2 * kDeg)))
                  .x(),
              3.682e-7, 0.001e-7);
  // Attitude form: body tilted by th about X with the Earth-to-S/C vector along inertial +Z:
  // r_b = Rx(-th) (0, 0, r) = r (0, sin th, cos th) -> same torque.
  const double th = 3.0 * kDeg;
  const Eigen::Quaterniond q = sim::quat_from_axis_angle(Eigen::Vector3d::UnitX(), th);
  const Eigen::Vector3d tq = sim::gravity_gradient_torque(inertia, q, Eigen::Vector3d(0, 0, r));
  EXPECT_NEAR(tq.x(), k * (iz - iy) * std::sin(th) * std::cos(th), 1e-18);
  EXPECT_NEAR(tq.y(), 0.0, 1e-20);
  EXPECT_NEAR(tq.z(), 0.0, 1e-20);
}

}  // namespace
