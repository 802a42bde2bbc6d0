// TDRS ephemerides (sim/env/tdrs.hpp): geostationary TDRS-East (41 deg W) and TDRS-West (171 deg W).
// Seed 000 Sec 2.2.2.1, Sec 2.2.7; digest A sec 6 item 1. Expected values are hand calculations from Meeus,
// Astronomical Algorithms (2nd ed.), Examples 12.a and 12.b (GMST), written out below.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "env/ephem_appc.hpp"
#include "env/tdrs.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

sim::TdrsConfig of_date(double jd) {
  sim::TdrsConfig c;
  c.epoch_jd_tt = jd;
  c.precess_to_j2000 = false;
  return c;
}

}  // namespace

// a_geo = (3.986004418e14 / (7.292115e-5)^2)^(1/3) = (7.4960e22)^(1/3) = 42 164 172.93 m.
TEST(GroTdrs, GeostationaryRadius) {
  EXPECT_NEAR(sim::geostationary_radius_m(3.986004418e14, 7.292115e-5), 42164172.93, 0.05);
  EXPECT_THROW(sim::geostationary_radius_m(0.0, 7.292115e-5), std::invalid_argument);
  EXPECT_THROW(sim::geostationary_radius_m(3.986e14, std::nan("")), std::invalid_argument);
}

// GRO-2.1.1-R3. Meeus Example 12.a: 1987 April 10, 0h UT (JD 2446895.5): GMST = 13h 10m 46.3668s = 197.693195 deg.
// TDRS-E at lambda = -41 deg: angle 156.693195 deg -> a_geo (cos, sin) = (-38 723 550.96, 16 682 448.27, 0) m.
// TDRS-W at lambda = -171 deg: angle 26.693195 deg -> (37 670 515.55, 18 940 689.98, 0) m.
// The 0.0001" GMST rounding of Meeus and the 1e-9 rad of the IAU 1982 series are < 0.1 m at 42 000 km.
TEST(GroTdrs, PositionsAtMeeus12aEpoch) {
  const sim::TdrsEphemeris e(of_date(2446895.5));
  EXPECT_NEAR(std::fmod(e.sidereal_angle_rad(0.0), 2 * kPi) / kDeg, 197.693195, 2e-6);
  const Eigen::Vector3d E = e.position_of_date(sim::TdrsId::kEast, 0.0);
  const Eigen::Vector3d W = e.position_of_date(sim::TdrsId::kWest, 0.0);
  EXPECT_NEAR(E.x(), -38723550.96, 3.0);
  EXPECT_NEAR(E.y(), 16682448.27, 3.0);
  EXPECT_EQ(E.z(), 0.0);
  EXPECT_NEAR(W.x(), 37670515.55, 3.0);
  EXPECT_NEAR(W.y(), 18940689.98, 3.0);
  // without precession the GCI position is the of-date one
  EXPECT_EQ((e.position_gci(sim::TdrsId::kEast, 0.0) - E).norm(), 0.0);
}

// Meeus Example 12.b: 1987 April 10, 19h 21m 00s UT: GMST = 8h 34m 57.0896s = 128.7378734 deg. From the 0h epoch,
// t = 69 660 s; the model's IERS rate 7.292115e-5 rad/s differs from the sidereal-time rate 7.2921158553e-5 by
// 8.6e-12 rad/s, i.e. 6.0e-7 rad = 3.4e-5 deg over t (25 m at a_geo).
// TDRS-E: 87.7378734 deg -> (1 664 274.75, 42 131 314.58) m; TDRS-W: -42.2621266 deg -> (31 204 684.23,
// -28 356 395.42) m. Velocity: omega_E a_geo = 3074.66 m/s, perpendicular to r in the equator, eastward.
TEST(GroTdrs, PositionsAtMeeus12bTime) {
  const sim::TdrsEphemeris e(of_date(2446895.5));
  const double t = 19 * 3600.0 + 21 * 60.0;
  EXPECT_NEAR(std::fmod(e.sidereal_angle_rad(t), 2 * kPi) / kDeg, 128.7378734, 5e-5);
  const Eigen::Vector3d E = e.position_gci(sim::TdrsId::kEast, t);
  const Eigen::Vector3d W = e.position_gci(sim::TdrsId::kWest, t);
  EXPECT_NEAR(E.x(), 1664274.75, 30.0);
  EXPECT_NEAR(E.y(), 42131314.58, 30.0);
  EXPECT_NEAR(W.x(), 31204684.23, 30.0);
  EXPECT_NEAR(W.y(), -28356395.42, 30.0);
  const Eigen::Vector3d v = e.velocity_gci(sim::TdrsId::kEast, t);
  EXPECT_NEAR(v.norm(), 7.292115e-5 * 42164172.93, 1e-3);
  EXPECT_NEAR(v.dot(E), 0.0, 1e-3 * E.norm());
  EXPECT_GT(E.cross(v).z(), 0.0);  // prograde (eastward)
  // the two satellites are 130 deg apart in longitude
  EXPECT_NEAR(std::acos(E.normalized().dot(W.normalized())) / kDeg, 130.0, 1e-9);
  // one sidereal day later (2 pi / omega_E) each is back at the same place
  const double day = 2 * kPi / 7.292115e-5;
  EXPECT_LT((e.position_gci(sim::TdrsId::kWest, t + day) - W).norm(), 1e-4);
}

// GCI J2000: P^T of the IAU 1976 precession at the epoch. From J2000 to 1991.27 the equator moves by
// theta_A = 2004.3109" T (T = -0.0873 century) = -175" = -8.48e-4 rad, so the z component of a geostationary
// position in J2000 is at most a_geo sin(theta_A) = 35.8 km, and |r| is unchanged.
TEST(GroTdrs, J2000IsThePrecessedOfDatePosition) {
  sim::TdrsConfig c;
  c.epoch_jd_tt = 2448353.5;  // 1991 Apr 7.0
  const sim::TdrsEphemeris e(c);
  const Eigen::Matrix3d P = sim::precession_j2000_to_date(c.epoch_jd_tt);
  double zmax = 0.0;
  for (double t = 0.0; t < 86400.0; t += 600.0) {
    const Eigen::Vector3d r = e.position_gci(sim::TdrsId::kEast, t);
    EXPECT_NEAR(r.norm(), e.radius_m(), 1e-6);
    EXPECT_LT((P * r - e.position_of_date(sim::TdrsId::kEast, t)).norm(), 1e-6);
    zmax = std::max(zmax, std::abs(r.z()));
  }
  EXPECT_GT(zmax, 30.0e3);
  EXPECT_LT(zmax, 36.0e3);
}

TEST(GroTdrs, BadInputsThrow) {
  sim::TdrsConfig c;
  c.epoch_jd_tt = std::numeric_limits<double>::infinity();
  EXPECT_THROW(sim::TdrsEphemeris{c}, std::invalid_argument);
  c = sim::TdrsConfig{};
  c.east_longitude_rad = std::nan("");
  EXPECT_THROW(sim::TdrsEphemeris{c}, std::invalid_argument);
  c = sim::TdrsConfig{};
  c.radius_m = -1.0;
  EXPECT_THROW(sim::TdrsEphemeris{c}, std::invalid_argument);
}
