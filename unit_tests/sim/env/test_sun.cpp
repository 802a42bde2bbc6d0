// Unit tests: sim/env/sun (mean Sun). Expected values come from closed forms written out here (mean-Sun rate
// 360/365.2422 deg/day, obliquity 23.439 deg), never from running the model.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "env/sun.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

// ------------------------------------------------------------------------------------------------------------ Sun

TEST(SimSunModel, DefaultsMatchSpec) {  // P-11, HESSI-3.2-R9
  const sim::SunConfig cfg;
  EXPECT_DOUBLE_EQ(cfg.ecliptic_longitude0_rad, 0.0);
  EXPECT_NEAR(cfg.obliquity_rad / kDeg, 23.439, 1e-12);
  EXPECT_NEAR(cfg.rate_rad_per_s * 86400.0 / kDeg, 360.0 / 365.2422, 1e-12);
  EXPECT_NEAR(cfg.rate_rad_per_s * 86400.0 / kDeg, 0.98564733, 1e-8);  // "0.9856 deg/day"
}

TEST(SimSunModel, MovesOneDegreePerDay) {  // HESSI-3.2-R9: the Sun line moves ~1 deg/day (0.9856 deg/day)
  for (const double l0_deg : {0.0, 37.0, 123.4, 271.0}) {
    sim::SunConfig cfg;
    cfg.ecliptic_longitude0_rad = l0_deg * kDeg;
    const sim::SunModel sun(cfg);
    const double day = 86400.0;
    EXPECT_NEAR((sun.ecliptic_longitude(day) - sun.ecliptic_longitude(0.0)) / kDeg, 0.98564733, 1e-8);
    // Both directions lie on the ecliptic great circle, so the angle between them is the longitude step.
    EXPECT_NEAR(angle_between(sun.direction_eci(0.0), sun.direction_eci(day)) / kDeg, 360.0 / 365.2422, 1e-9);
    EXPECT_NEAR(angle_between(sun.direction_eci(5.0 * day), sun.direction_eci(15.0 * day)) / kDeg,
                3600.0 / 365.2422, 1e-8);
    EXPECT_NEAR(sun.direction_eci(1.0e7).norm(), 1.0, 1e-15);
  }
}

TEST(SimSunModel, EquinoxAndSolsticePositions) {  // ECI geometry: X = vernal equinox, declination = +-obliquity
  const sim::SunModel sun;  // lambda0 = 0: March equinox at t = 0
  const double eps = 23.439 * kDeg;
  const double quarter = 365.2422 * 86400.0 / 4.0;
  const Eigen::Vector3d march = sun.direction_eci(0.0);
  const Eigen::Vector3d june = sun.direction_eci(quarter);
  const Eigen::Vector3d september = sun.direction_eci(2.0 * quarter);
  const Eigen::Vector3d december = sun.direction_eci(3.0 * quarter);
  EXPECT_NEAR((march - Eigen::Vector3d(1.0, 0.0, 0.0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((june - Eigen::Vector3d(0.0, std::cos(eps), std::sin(eps))).norm(), 0.0, 1e-12);
  EXPECT_NEAR((september - Eigen::Vector3d(-1.0, 0.0, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((december - Eigen::Vector3d(0.0, -std::cos(eps), -std::sin(eps))).norm(), 0.0, 1e-12);
  EXPECT_NEAR(std::asin(june.z()) / kDeg, 23.439, 1e-9);       // declination at the June solstice
  EXPECT_NEAR(std::asin(december.z()) / kDeg, -23.439, 1e-9);  // and at the December solstice
  EXPECT_NEAR((sun.position_eci(0.0) - Eigen::Vector3d(sim::kAstronomicalUnit, 0.0, 0.0)).norm(), 0.0, 1e-3);
}

TEST(SimSunModel, MeanLongitudeFromJ2000AndParallax) {
  // Astronomical Almanac: L = 280.460 + 0.9856474 d (deg), wrapped.
  EXPECT_NEAR(sim::sun_mean_longitude_j2000(0.0) / kDeg, 280.460, 1e-10);
  EXPECT_NEAR(sim::sun_mean_longitude_j2000(100.0) / kDeg, 280.460 + 98.56474 - 360.0, 1e-9);
  EXPECT_NEAR(sim::sun_mean_longitude_j2000(-300.0) / kDeg, 280.460 - 295.69422 + 360.0, 1e-9);
  // Observer 7000 km from the Earth's centre at right angles to the Sun line: parallax atan(7e6 / 1 AU).
  const sim::SunModel sun;
  const Eigen::Vector3d from_sc = sun.direction_from(Eigen::Vector3d(0.0, 7.0e6, 0.0), 0.0);
  EXPECT_NEAR(angle_between(from_sc, sun.direction_eci(0.0)), std::atan(7.0e6 / sim::kAstronomicalUnit), 1e-12);
  EXPECT_LT(from_sc.y(), 0.0);
}

}  // namespace
