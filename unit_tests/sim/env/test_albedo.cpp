// Unit tests: sim/env/albedo. Expected values come from closed forms written out here (the 37 % albedo peak of
// HESSI-4.2-R2), never from running the model.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "env/albedo.hpp"
#include "env/eclipse.hpp"
#include "env/orbit.hpp"
#include "env/sun.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// --------------------------------------------------------------------------------------------------------- albedo

TEST(SimSunAlbedo, PeakIs37PercentAtSubSolarPointAndNadir) {  // HESSI-4.2-R2, P-11
  const sim::AlbedoModel albedo;
  const double r_ref = sim::kEarthRadius + 600.0e3;
  const Eigen::Vector3d r(r_ref, 0.0, 0.0);
  const Eigen::Vector3d s(1.0, 0.0, 0.0);
  const double e = albedo.earth_factor(r, s);
  EXPECT_NEAR(e, 0.37, 1e-15);
  const Eigen::Vector3d nadir = -r.normalized();
  EXPECT_NEAR(sim::AlbedoModel::sensor_fraction(e, nadir, nadir), 0.37, 1e-15);
  // Sensor 60 deg from nadir: cos 60 = 1/2.
  const Eigen::Vector3d n60(-std::cos(60.0 * kDeg), std::sin(60.0 * kDeg), 0.0);
  EXPECT_NEAR(sim::AlbedoModel::sensor_fraction(e, n60, nadir), 0.185, 1e-15);
  // Sensor facing away from the Earth: nothing.
  EXPECT_EQ(sim::AlbedoModel::sensor_fraction(e, -nadir, nadir), 0.0);
}

TEST(SimSunAlbedo, SolarZenithAltitudeAndNightSide) {
  const sim::AlbedoModel albedo;
  const double r_ref = sim::kEarthRadius + 600.0e3;
  // Sun 60 deg from the local vertical: 0.37 cos 60.
  const Eigen::Vector3d s(std::cos(60.0 * kDeg), std::sin(60.0 * kDeg), 0.0);
  EXPECT_NEAR(albedo.earth_factor(Eigen::Vector3d(r_ref, 0.0, 0.0), s), 0.185, 1e-15);
  // Terminator and night side: zero (so none in the Earth's shadow).
  EXPECT_EQ(albedo.earth_factor(Eigen::Vector3d(0.0, 0.0, r_ref), Eigen::Vector3d(1.0, 0.0, 0.0)), 0.0);
  EXPECT_EQ(albedo.earth_factor(Eigen::Vector3d(-r_ref, 0.0, 0.0), Eigen::Vector3d(1.0, 0.0, 0.0)), 0.0);
  // Higher orbit: the Earth's disc view factor falls as (r_ref / r)^2; lower orbit: clipped at the 37 % peak.
  const double r_hi = sim::kEarthRadius + 1000.0e3;
  EXPECT_NEAR(albedo.earth_factor(Eigen::Vector3d(r_hi, 0.0, 0.0), Eigen::Vector3d(1.0, 0.0, 0.0)),
              0.37 * (r_ref / r_hi) * (r_ref / r_hi), 1e-15);
  const Eigen::Vector3d r_lo(sim::kEarthRadius + 400.0e3, 0.0, 0.0);
  EXPECT_NEAR(albedo.earth_factor(r_lo, Eigen::Vector3d(2.0, 0.0, 0.0)), 0.37, 1e-15);  // Sun vector need not be unit
  sim::AlbedoConfig off;
  off.enabled = false;
  EXPECT_EQ(sim::AlbedoModel(off).earth_factor(Eigen::Vector3d(r_ref, 0.0, 0.0), Eigen::Vector3d(1.0, 0.0, 0.0)), 0.0);
}

TEST(SimSunAlbedo, NeverAbovePeak) {  // HESSI-4.2-R2: albedo <= 37 % of full Sun
  const sim::AlbedoModel albedo;
  double worst = 0.0;
  for (int i = 0; i < 2000; ++i) {
    // Deterministic spread of geometries: altitudes 300-1200 km, Sun and boresight on Fibonacci-like spirals.
    const double alt = 300.0e3 + 900.0e3 * ((i * 37) % 2000) / 2000.0;
    const double z = 1.0 - 2.0 * (i + 0.5) / 2000.0;
    const double ph = i * 2.399963229728653;
    const Eigen::Vector3d rhat(std::sqrt(1.0 - z * z) * std::cos(ph), std::sqrt(1.0 - z * z) * std::sin(ph), z);
    const Eigen::Vector3d s = Eigen::Vector3d(std::cos(0.7 * i), std::sin(0.7 * i), std::cos(1.3 * i)).normalized();
    const Eigen::Vector3d n = Eigen::Vector3d(std::sin(2.1 * i), std::cos(0.3 * i), std::sin(0.9 * i)).normalized();
    const double e = albedo.earth_factor((sim::kEarthRadius + alt) * rhat, s);
    const double f = sim::AlbedoModel::sensor_fraction(e, n, -rhat);
    ASSERT_GE(e, 0.0);
    ASSERT_LE(e, 0.37);
    ASSERT_GE(f, 0.0);
    ASSERT_LE(f, 0.37);
    worst = std::max(worst, f);
  }
  EXPECT_GT(worst, 0.1);  // the sweep did exercise lit geometries
}

TEST(SimSunAlbedo, RejectsBadConfig) {
  sim::AlbedoConfig bad;
  bad.peak_fraction = 1.5;
  EXPECT_THROW(sim::AlbedoModel{bad}, std::invalid_argument);
  sim::EclipseConfig ebad;
  ebad.earth_radius_m = 0.0;
  EXPECT_THROW(sim::Eclipse{ebad}, std::invalid_argument);
  sim::SunConfig sbad;
  sbad.distance_m = -1.0;
  EXPECT_THROW(sim::SunModel{sbad}, std::invalid_argument);
}

}  // namespace
