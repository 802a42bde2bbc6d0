// Unit tests: sim/env Sun, eclipse and albedo models. Expected values come from closed forms written out here
// (mean-Sun rate 360/365.2422 deg/day, obliquity 23.439 deg, the shadow arc 2 asin(R_E/r), the penumbra duration
// 2 asin(R_S/AU)/n, the 37 % albedo peak of HESSI-4.2-R2), never from running the models.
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

// -------------------------------------------------------------------------------------------------------- eclipse

TEST(SimSunEclipse, CylindricalNightAndDaySide) {  // digest §7: cylindrical shadow
  const Eigen::Vector3d s(1.0, 0.0, 0.0);
  const double re = sim::kEarthRadius;
  EXPECT_TRUE(sim::in_cylindrical_shadow(Eigen::Vector3d(-7.0e6, 0.0, 0.0), s));           // anti-Sun point
  EXPECT_FALSE(sim::in_cylindrical_shadow(Eigen::Vector3d(7.0e6, 0.0, 0.0), s));           // sub-solar point
  EXPECT_TRUE(sim::in_cylindrical_shadow(Eigen::Vector3d(-7.0e6, re - 1.0, 0.0), s));      // just inside
  EXPECT_FALSE(sim::in_cylindrical_shadow(Eigen::Vector3d(-7.0e6, re + 1.0, 0.0), s));     // just outside
  EXPECT_FALSE(sim::in_cylindrical_shadow(Eigen::Vector3d(0.0, 0.0, 7.0e6), s));           // terminator plane
  EXPECT_FALSE(sim::in_cylindrical_shadow(Eigen::Vector3d(-7.0e6, 0.0, 0.0), 2.0 * -s));   // Sun on the other side
  EXPECT_TRUE(sim::in_cylindrical_shadow(Eigen::Vector3d(-1.0e9, 0.0, re * 0.5), s));      // far behind, in cylinder
  const sim::Eclipse ecl;  // default: cylindrical
  EXPECT_EQ(ecl.config().model, sim::EclipseModel::kCylindrical);
  EXPECT_EQ(ecl.sunlit_fraction(Eigen::Vector3d(-7.0e6, 0.0, 0.0), sim::kAstronomicalUnit * s), 0.0);
  EXPECT_EQ(ecl.sunlit_fraction(Eigen::Vector3d(7.0e6, 0.0, 0.0), sim::kAstronomicalUnit * s), 1.0);
}

// Fraction of one orbit spent in the cylindrical shadow, by sampling the orbit at N equal time steps.
double shadow_fraction(const sim::CircularOrbit& orbit, const Eigen::Vector3d& sun_dir, int n) {
  int dark = 0;
  const double period = orbit.period();
  for (int j = 0; j < n; ++j) {
    const double t = (j + 0.5) * period / n;
    dark += sim::in_cylindrical_shadow(orbit.position_eci(t), sun_dir) ? 1 : 0;
  }
  return static_cast<double>(dark) / n;
}

TEST(SimSunEclipse, OrbitFractionAt600kmBetaZero) {  // P-11: eclipse <= ~36 min per 96.7-min orbit
  sim::CircularOrbitConfig cfg;
  cfg.inclination_rad = 0.0;  // orbit in the XY plane, Sun along +X: beta = 0
  const sim::CircularOrbit orbit(cfg);
  const int n = 200000;
  const double r = sim::kEarthRadius + 600.0e3;
  const double expected = 2.0 * std::asin(sim::kEarthRadius / r) / (2.0 * kPi);
  const double got = shadow_fraction(orbit, Eigen::Vector3d(1.0, 0.0, 0.0), n);
  EXPECT_NEAR(got, expected, 2.0 / n);
  EXPECT_NEAR(expected, 0.3670, 1e-4);  // asin(6378.137/6978.137)/pi
  const double period_min = 2.0 * kPi * std::sqrt(r * r * r / sim::kMuEarth) / 60.0;
  EXPECT_NEAR(period_min, 96.69, 0.01);
  EXPECT_NEAR(got * period_min, 35.49, 0.01);  // minutes of shadow per orbit
}

TEST(SimSunEclipse, OrbitFractionWithBetaAngle) {
  // Sun at beta = 30 deg out of the orbit plane: |cos u| > sqrt(1 - (R_E/r)^2) / cos(beta) on the night side, so the
  // shadowed fraction is acos(sqrt(1 - (R_E/r)^2) / cos beta) / pi.
  sim::CircularOrbitConfig cfg;
  cfg.inclination_rad = 0.0;
  const sim::CircularOrbit orbit(cfg);
  const double beta = 30.0 * kDeg;
  const double rho = sim::kEarthRadius / (sim::kEarthRadius + 600.0e3);
  const double expected = std::acos(std::sqrt(1.0 - rho * rho) / std::cos(beta)) / kPi;
  const int n = 200000;
  EXPECT_NEAR(shadow_fraction(orbit, Eigen::Vector3d(std::cos(beta), 0.0, std::sin(beta)), n), expected, 2.0 / n);
  // Beyond the critical beta = asin(R_E/r) = 66.1 deg there is no eclipse.
  const double beta_no = 67.0 * kDeg;
  EXPECT_EQ(shadow_fraction(orbit, Eigen::Vector3d(std::cos(beta_no), 0.0, std::sin(beta_no)), 20000), 0.0);
}

TEST(SimSunEclipse, ConicalPenumbraContinuousAndConsistent) {
  sim::CircularOrbitConfig cfg;
  cfg.inclination_rad = 0.0;
  const sim::CircularOrbit orbit(cfg);
  const Eigen::Vector3d sun_pos(sim::kAstronomicalUnit, 0.0, 0.0);
  const double r = orbit.semi_major_axis();
  // Entry into shadow: u = pi - asin(R_E/r) (cylinder boundary on the way into the night side).
  const double u_entry = kPi - std::asin(sim::kEarthRadius / r);
  const double t_entry = u_entry / orbit.mean_motion();
  const double dt = 0.01;  // s
  double prev = sim::sunlit_fraction_conical(orbit.position_eci(t_entry - 30.0), sun_pos);
  EXPECT_EQ(prev, 1.0);
  double t_first_partial = -1.0;
  double t_last_partial = -1.0;
  double max_step = 0.0;
  for (double t = t_entry - 30.0; t <= t_entry + 30.0; t += dt) {
    const double f = sim::sunlit_fraction_conical(orbit.position_eci(t), sun_pos);
    ASSERT_GE(f, 0.0);
    ASSERT_LE(f, 1.0);
    EXPECT_LE(f, prev + 1e-12);  // monotone on entry
    max_step = std::max(max_step, prev - f);
    if (f < 1.0 && f > 0.0) {
      if (t_first_partial < 0.0) {
        t_first_partial = t;
      }
      t_last_partial = t;
    }
    prev = f;
  }
  EXPECT_EQ(prev, 0.0);
  // Continuity: over 10 ms the fraction changes by at most ~2 * (dt / duration) (steepest at mid-penumbra).
  EXPECT_LT(max_step, 0.005);
  // Duration: the Sun-Earth separation changes at the orbit rate n, the penumbra spans 2 asin(R_S/AU) of it.
  const double duration = 2.0 * std::asin(sim::kSunRadius / sim::kAstronomicalUnit) / orbit.mean_motion();
  EXPECT_NEAR(duration, 8.6, 0.1);
  EXPECT_NEAR(t_last_partial - t_first_partial, duration, 0.1);
  // The cylindrical boundary lies in the middle of the penumbra: the fraction there is close to 1/2.
  const double f_mid = sim::sunlit_fraction_conical(orbit.position_eci(t_entry), sun_pos);
  EXPECT_NEAR(f_mid, 0.5, 0.02);
  EXPECT_NEAR(0.5 * (t_first_partial + t_last_partial), t_entry, 0.1);
  // Deep shadow and full Sun.
  EXPECT_EQ(sim::sunlit_fraction_conical(Eigen::Vector3d(-r, 0.0, 0.0), sun_pos), 0.0);
  EXPECT_EQ(sim::sunlit_fraction_conical(Eigen::Vector3d(r, 0.0, 0.0), sun_pos), 1.0);
  sim::EclipseConfig ecfg;
  ecfg.model = sim::EclipseModel::kConical;
  const sim::Eclipse conical(ecfg);
  EXPECT_EQ(conical.sunlit_fraction(orbit.position_eci(t_entry), sun_pos), f_mid);
}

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
