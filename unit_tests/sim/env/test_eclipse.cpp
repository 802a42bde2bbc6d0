// Unit tests: sim/env/eclipse (cylindrical shadow, conical penumbra), on the HESSI circular orbit and on the GRO
// Profile orbit with J2 (issue 4). Expected values come from closed forms written out here (the shadow arc
// 2 asin(R_E/r), the penumbra duration 2 asin(R_S/AU)/n) and a second method coded in this file (the seed's Eq 2-31
// shadow test), never from running the models.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "env/eclipse.hpp"
#include "env/ephem_appc.hpp"
#include "env/orbit.hpp"
#include "env/orbit_j2.hpp"
#include "env/sun.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kMu = 3.986004418e14;
constexpr double kRe = 6378137.0;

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

// ---------------------------------------------------------------------------------------------------- eclipse

// Eclipse time over one orbit, with the orbit plane through the Sun (beta = 0), sampled every 0.5 s with the
// existing cylindrical model; also counts the samples where the seed's Eq 2-31 test disagrees.
void eclipse_over_one_orbit(double altitude_m, double& shadow_s, int& disagreements, double& hand_j2_s,
                            double& beta_deg) {
  const sim::AppCEphemeris eph;  // 1991 Apr 7, J2000 GCI
  const Eigen::Vector3d s = eph.sun_direction_eci(0.0);
  const double inc = 28.5 * kDeg;
  const double phi = std::atan2(s.y(), s.x());
  const double rho = std::hypot(s.x(), s.y());
  const double raan = phi + std::asin(-s.z() / (std::tan(inc) * rho));  // h . s = 0
  const Eigen::Vector3d node(std::cos(raan), std::sin(raan), 0.0);
  const Eigen::Vector3d h(std::sin(raan) * std::sin(inc), -std::cos(raan) * std::sin(inc), std::cos(inc));
  const double u0 = std::atan2(s.dot(h.cross(node)), s.dot(node));  // start at orbit noon
  beta_deg = std::asin(s.dot(h)) / kDeg;
  sim::OrbitJ2Config cfg;
  cfg.elements = sim::circular_elements(altitude_m, inc, raan, u0);
  const sim::OrbitJ2 orbit(cfg);
  const sim::Eclipse eclipse;  // cylindrical (default)
  const double period = orbit.nodal_period();
  int shadow = 0;
  disagreements = 0;
  for (double t = 0.0; t < period; t += 0.5) {
    const Eigen::Vector3d r = orbit.position_eci(t);
    const Eigen::Vector3d sun = eph.sun_position_eci(t);
    const bool in_shadow = eclipse.sunlit_fraction(r, sun) < 0.5;
    shadow += in_shadow ? 1 : 0;
    // Eq 2-31: SHADOW = (R_hat . PSUN_hat) - sqrt(1 - (Re/|SCTE|)^2) > 0 -> in shadow (R_hat = S/C -> Earth).
    const double eq231 = (-r.normalized()).dot((sun - r).normalized()) - std::sqrt(1.0 - std::pow(kRe / r.norm(), 2));
    disagreements += ((eq231 > 0.0) != in_shadow) ? 1 : 0;
  }
  shadow_s = 0.5 * shadow;
  // Hand value with the J2 model: the shadowed arc 2 asin(Re/a), swept at the in-plane inertial rate
  // du/dt + dOmega/dt cos i.
  const double a = kRe + altitude_m;
  hand_j2_s = 2.0 * std::asin(kRe / a) / (orbit.rates().mean_anomaly_rad_s + orbit.rates().argp_rad_s +
                                          orbit.rates().raan_rad_s * std::cos(inc));
}

TEST(GroEphemEclipse, DurationPerOrbitAt350And450km) {  // GRO-1.1-R1, GRO-2.2.5.2-R1 (shadow test), GRO-4.2.4.2-R2
  struct Case {
    double altitude_m;
    double hand_min;  // digest A sec 5 #8: P asin(Re/(Re+h)) / pi (two-body period)
  };
  for (const Case c : {Case{350.0e3, 36.33}, Case{450.0e3, 35.92}}) {
    double shadow_s, hand_j2_s, beta_deg;
    int disagreements;
    eclipse_over_one_orbit(c.altitude_m, shadow_s, disagreements, hand_j2_s, beta_deg);
    const double a = kRe + c.altitude_m;
    const double hand_kepler_s = 2.0 * kPi * std::sqrt(a * a * a / kMu) * std::asin(kRe / a) / kPi;
    std::printf("[ measured ] %.0f km, beta %.2e deg: eclipse %.1f s = %.3f min (hand: two-body %.1f s, with J2 "
                "rates %.1f s); Eq 2-31 disagrees on %d samples\n",
                c.altitude_m / 1e3, beta_deg, shadow_s, shadow_s / 60.0, hand_kepler_s, hand_j2_s, disagreements);
    EXPECT_LT(std::fabs(beta_deg), 1e-9);
    EXPECT_NEAR(hand_kepler_s / 60.0, c.hand_min, 0.01);
    EXPECT_NEAR(shadow_s, hand_j2_s, 2.0);      // sampling 0.5 s, Sun and node motion over the orbit < 1 s
    EXPECT_NEAR(shadow_s, hand_kepler_s, 8.0);  // J2 shortens the nodal period by 0.3 %: -4 s
    EXPECT_LE(disagreements, 2);                // only at the boundaries (solar parallax)
  }
}

}  // namespace
