// Unit tests: GRO OBC observatory support -- OCCULT (fsw/gro/obc/support/gro_occult); seed Sec 5.2.2.3, digest C sec 2.10 and sec 5
// (T-OCCULT-*); the EPHEM -> ORIENT -> OCCULT chain test ends here.
// Split from test_gro_obc_support.cpp (issue 12: one test file per module).
//
// Expected values: the digest's worked values, hand geometry written in the comments, published examples
// (Meeus 12.a/12.b sidereal time, 26.a Sun J2000 vector), and second methods coded here with Eigen
// (axis-angle DCMs, closed-form circular orbits, the angle between two vectors).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <random>

extern "C" {
#include "gro_appc.h"
#include "gro_ephem.h"
#include "gro_occult.h"
#include "gro_orient.h"
}

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kMu = 398600.4418;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

const double kIdQ[4] = {0.0, 0.0, 0.0, 1.0};

gro_occult_cfg_t test_params(double ifov) {
  gro_occult_cfg_t p;
  p.georad_km = 6500.0;
  p.ifov_rad[0] = p.ifov_rad[1] = ifov;
  p.insel_rad[0] = p.insel_rad[1] = kPi / 2;
  p.insaz_rad[0] = 3 * kPi / 4;
  p.insaz_rad[1] = 5 * kPi / 4;
  return p;
}

TEST(GroObcSupport, OccultEarthAngleT_OCCULT_1) {  // GRO-5.2.2.3-R2
  gro_occult_state_t s;
  gro_occult_init(&s);
  const double g[3] = {6828.14, 0.0, 0.0};
  ASSERT_EQ(gro_occult_step(&s, kPi, kPi / 2, g), GRO_APPC_OK);
  EXPECT_NEAR(s.eang_rad, 1.2595185, 1e-7);  // asin(6500 / 6828.14) = 72.165 deg
  EXPECT_NEAR(s.eang_rad / kDeg, 72.165, 1e-3);
  EXPECT_EQ(s.cfg.georad_km, 6500.0);  // seed DBC
}

TEST(GroObcSupport, OccultLawOfCosinesT_OCCULT_2) {  // GRO-5.2.2.3-R3, GRO-5.2.2.3-R4
  gro_occult_state_t s;
  gro_occult_init(&s);
  const gro_occult_cfg_t p = test_params(0.1);
  ASSERT_EQ(gro_occult_load(&s, &p), GRO_APPC_OK);
  const double g[3] = {6828.14, 0.0, 0.0};
  // GEOAZ = pi: ANG_1 = pi/4 < 1.2595 + 0.1 -> occulted; ANG_2 = pi/4 as well.
  ASSERT_EQ(gro_occult_step(&s, kPi, kPi / 2, g), GRO_APPC_OK);
  EXPECT_NEAR(s.ang_rad[0], kPi / 4, 1e-12);
  EXPECT_EQ(s.ocstat[0], 1u);
  EXPECT_EQ(s.ocstat[1], 1u);
  // GEOAZ = 0: ANG = 3 pi/4 = 2.356 > 1.3595 -> clear.
  ASSERT_EQ(gro_occult_step(&s, 0.0, kPi / 2, g), GRO_APPC_OK);
  EXPECT_NEAR(s.ang_rad[0], 3 * kPi / 4, 1e-12);
  EXPECT_EQ(s.ocstat[0], 0u);
  EXPECT_EQ(s.ocstat[1], 0u);
  // Off-plane geometry against the angle between the two unit vectors (second method).
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 500; ++k) {
    const double az = 2 * kPi * u(rng), el = kPi * u(rng);
    ASSERT_EQ(gro_occult_step(&s, az, el, g), GRO_APPC_OK);
    const Eigen::Vector3d e(std::sin(el) * std::cos(az), std::sin(el) * std::sin(az), std::cos(el));
    for (int i = 0; i < 2; ++i) {
      const Eigen::Vector3d b(std::sin(p.insel_rad[i]) * std::cos(p.insaz_rad[i]),
                              std::sin(p.insel_rad[i]) * std::sin(p.insaz_rad[i]), std::cos(p.insel_rad[i]));
      const double ang = std::atan2(e.cross(b).norm(), e.dot(b));
      EXPECT_NEAR(s.ang_rad[i], ang, 1e-7);
      if (std::fabs(ang - (s.eang_rad + 0.1)) > 1e-6) {
        EXPECT_EQ(s.ocstat[i], ang < s.eang_rad + 0.1 ? 1u : 0u);
      }
    }
  }
}

TEST(GroObcSupport, OccultBoundaryJustInsideOutside) {  // GRO-5.2.2.3-R4, GRO-5.2.2.3-R1 (1e-2 rad)
  gro_occult_state_t s;
  gro_occult_init(&s);
  const double ifov = 4.0 * std::sqrt(2.0) * kDeg;  // default: circumscribed cone of the 8 x 8 deg FOV
  EXPECT_NEAR(s.cfg.ifov_rad[0], ifov, 1e-15);
  const double g[3] = {0.0, 0.0, 6828.14};
  const double limit = std::asin(6500.0 / 6828.14) + ifov;
  // On the equator (GEOEL = INSEL = pi/2) ANG = |GEOAZ - INSAZ|.
  for (double d : {1e-3, 1e-5}) {
    ASSERT_EQ(gro_occult_step(&s, 3 * kPi / 4 + limit - d, kPi / 2, g), GRO_APPC_OK);
    EXPECT_EQ(s.ocstat[0], 1u) << "just inside by " << d;
    ASSERT_EQ(gro_occult_step(&s, 3 * kPi / 4 + limit + d, kPi / 2, g), GRO_APPC_OK);
    EXPECT_EQ(s.ocstat[0], 0u) << "just outside by " << d;
    // FHST 2 (INSAZ = 5 pi/4), approached from the other side.
    ASSERT_EQ(gro_occult_step(&s, 5 * kPi / 4 - limit + d, kPi / 2, g), GRO_APPC_OK);
    EXPECT_EQ(s.ocstat[1], 1u);
    ASSERT_EQ(gro_occult_step(&s, 5 * kPi / 4 - limit - d, kPi / 2, g), GRO_APPC_OK);
    EXPECT_EQ(s.ocstat[1], 0u);
  }
  // Elevation direction: boresight INSEL = pi/2, Earth straight above at GEOEL = pi/2 - (limit +- d), same az.
  for (double d : {1e-3, 1e-5}) {
    ASSERT_EQ(gro_occult_step(&s, 3 * kPi / 4, kPi / 2 - limit + d, g), GRO_APPC_OK);
    EXPECT_EQ(s.ocstat[0], 1u);
    ASSERT_EQ(gro_occult_step(&s, 3 * kPi / 4, kPi / 2 - limit - d, g), GRO_APPC_OK);
    EXPECT_EQ(s.ocstat[0], 0u);
  }
}

TEST(GroObcSupport, OccultDegenerateAndBadInputT_OCCULT_4) {  // GRO-5.2.2.3-R2, R3, R4
  gro_occult_state_t s;
  gro_occult_init(&s);
  // Boresight exactly on the Earth centre: cos argument may round above 1 -> clamped, ANG = 0, no NaN.
  const double g[3] = {6828.14, 0.0, 0.0};
  ASSERT_EQ(gro_occult_step(&s, 3 * kPi / 4, kPi / 2, g), GRO_APPC_OK);
  EXPECT_TRUE(std::isfinite(s.ang_rad[0]));
  EXPECT_NEAR(s.ang_rad[0], 0.0, 1e-7);
  EXPECT_EQ(s.ocstat[0], 1u);
  // ORBRAD <= GEORAD: EANG = pi/2, no NaN, counted.
  const double low[3] = {6400.0, 0.0, 0.0};
  ASSERT_EQ(gro_occult_step(&s, 0.0, kPi / 2, low), GRO_APPC_OK);
  EXPECT_EQ(s.eang_rad, kPi / 2);
  EXPECT_EQ(s.n_below_georad, 1u);
  EXPECT_TRUE(std::isfinite(s.ang_rad[0]) && std::isfinite(s.ang_rad[1]));
  // Bad inputs: fail safe (both occulted), counted.
  ASSERT_EQ(gro_occult_step(&s, 0.0, kPi / 2, g), GRO_APPC_OK);
  ASSERT_EQ(s.ocstat[0], 0u);
  const double gn[3] = {kNaN, 0, 0};
  EXPECT_EQ(gro_occult_step(&s, kNaN, kPi / 2, g), GRO_APPC_EBADIN);
  EXPECT_EQ(s.ocstat[0], 1u);
  EXPECT_EQ(s.ocstat[1], 1u);
  EXPECT_EQ(gro_occult_step(&s, 0.0, -0.1, g), GRO_APPC_EBADIN);
  EXPECT_EQ(gro_occult_step(&s, 0.0, 4.0, g), GRO_APPC_EBADIN);
  EXPECT_EQ(gro_occult_step(&s, kInf, 1.0, g), GRO_APPC_EBADIN);
  EXPECT_EQ(gro_occult_step(&s, 0.0, 1.0, gn), GRO_APPC_EBADIN);
  EXPECT_EQ(gro_occult_step(&s, 0.0, 1.0, nullptr), GRO_APPC_EBADIN);
  EXPECT_EQ(s.n_bad_input, 6u);
  EXPECT_EQ(gro_occult_step(nullptr, 0.0, 1.0, g), GRO_APPC_EBADIN);
  // Parameter loads.
  const gro_occult_cfg_t before = s.cfg;
  gro_occult_cfg_t p = test_params(0.1);
  p.ifov_rad[1] = 0.0;
  EXPECT_EQ(gro_occult_load(&s, &p), GRO_APPC_EBADIN);
  p = test_params(kNaN);
  EXPECT_EQ(gro_occult_load(&s, &p), GRO_APPC_EBADIN);
  p = test_params(0.1);
  p.insel_rad[0] = -0.01;
  EXPECT_EQ(gro_occult_load(&s, &p), GRO_APPC_EBADIN);
  p = test_params(0.1);
  p.georad_km = -6500.0;
  EXPECT_EQ(gro_occult_load(&s, &p), GRO_APPC_EBADIN);
  p = test_params(0.1);
  p.insaz_rad[1] = kInf;
  EXPECT_EQ(gro_occult_load(&s, &p), GRO_APPC_EBADIN);
  EXPECT_EQ(gro_occult_load(&s, nullptr), GRO_APPC_EBADIN);
  EXPECT_EQ(s.n_load_rejected, 6u);
  EXPECT_EQ(s.cfg.ifov_rad[1], before.ifov_rad[1]);
  EXPECT_EQ(s.cfg.georad_km, before.georad_km);
}

// ------------------------------------------------------------------------------------------ EPHEM -> OCCULT

TEST(GroObcSupport, EphemOrientOccultChain) {  // GRO-5.2.2-R1, GRO-5.2.2.2-R1, GRO-5.2.2.3-R1
  // GRO equatorial circular at a = 7000 km with M0 = -45 deg: at epoch GROP = 7000 (cos 45, -sin 45, 0).
  // Identity attitude: Earth direction -GROP_hat = (-0.707, 0.707, 0) = FHST 1 boresight (az 135 deg) ->
  // FHST 1 occulted; FHST 2 (az 225 deg) is 90 deg away > EANG + IFOV = asin(6500/7000) + 5.657 deg =
  // 68.20 + 5.66 = 73.86 deg -> clear.
  gro_ephem_state_t e;
  gro_orient_state_t o;
  gro_occult_state_t c;
  gro_ephem_init(&e);
  gro_orient_init(&o);
  gro_occult_init(&c);
  gro_ephem_set_t set;
  set.el = {7000.0, 0.0, 0.0, 0.0, 0.0, -45.0 * kDeg, 1.0e9};
  set.opts = 0u;
  ASSERT_EQ(gro_ephem_load(&e, GRO_EPHEM_GRO, &set), GRO_APPC_OK);
  gro_ephem_step(&e, 1.0e9);
  ASSERT_EQ(gro_orient_step(&o, kIdQ, kIdQ, e.grop), GRO_APPC_OK);
  ASSERT_EQ(gro_occult_step(&c, o.geoaz_rad, o.geoel_rad, e.grop), GRO_APPC_OK);
  EXPECT_NEAR(o.geoaz_rad, 135.0 * kDeg, 0.5e-4);
  EXPECT_NEAR(c.eang_rad / kDeg, 68.2132, 1e-3);
  EXPECT_EQ(c.ocstat[0], 1u);
  EXPECT_EQ(c.ocstat[1], 0u);
  // A quarter orbit later GROP = 7000 (cos 45, sin 45, 0): Earth at az 225 deg -> FHST 2 occulted.
  gro_ephem_step(&e, 1.0e9 + 0.25 * 2 * kPi * std::sqrt(7000.0 * 7000.0 * 7000.0 / kMu));
  ASSERT_EQ(gro_orient_step(&o, kIdQ, kIdQ, e.grop), GRO_APPC_OK);
  ASSERT_EQ(gro_occult_step(&c, o.geoaz_rad, o.geoel_rad, e.grop), GRO_APPC_OK);
  EXPECT_NEAR(o.geoaz_rad, 225.0 * kDeg, 0.5e-4);
  EXPECT_EQ(c.ocstat[0], 0u);
  EXPECT_EQ(c.ocstat[1], 1u);
}

// Module shape (issue 12): gro_occult_cfg_default is the seed/decision DBC set (GEORAD = 6500 km, R2; IFOV =
// 4 sqrt(2) deg; INSEL = pi/2; INSAZ = 3pi/4, 5pi/4) and passes gro_occult_cfg_check; a NaN INSAZ_2 and
// IFOV_1 = pi/2 (outside (0, pi/2)) are rejected whole, the active set kept, counted. GRO-5.2.2.3-R2, GRO-5.2.2.3-R4.
TEST(GroObcSupport, OccultCfgDefaultAndValidatedLoad) {
  gro_occult_state_t s;
  gro_occult_init(&s);
  gro_occult_cfg_t c;
  gro_occult_cfg_default(&c);
  EXPECT_EQ(c.georad_km, 6500.0);
  EXPECT_NEAR(c.ifov_rad[0], 4.0 * std::sqrt(2.0) * kDeg, 1e-15);
  EXPECT_NEAR(c.insaz_rad[1], 1.25 * kPi, 1e-15);
  EXPECT_NEAR(c.insel_rad[0], 0.5 * kPi, 1e-15);
  EXPECT_EQ(gro_occult_cfg_check(&c), GRO_APPC_OK);
  EXPECT_EQ(gro_occult_load(&s, &c), GRO_APPC_OK);
  gro_occult_cfg_t bad = c;
  bad.insaz_rad[1] = kNaN;
  EXPECT_EQ(gro_occult_cfg_check(&bad), GRO_APPC_EBADIN);
  EXPECT_EQ(gro_occult_load(&s, &bad), GRO_APPC_EBADIN);
  bad = c;
  bad.ifov_rad[0] = 0.5 * kPi;
  EXPECT_EQ(gro_occult_cfg_check(&bad), GRO_APPC_EBADIN);
  EXPECT_EQ(gro_occult_load(&s, &bad), GRO_APPC_EBADIN);
  EXPECT_EQ(s.n_load_ok, 1u);
  EXPECT_EQ(s.n_load_rejected, 2u);
  EXPECT_NEAR(s.cfg.insaz_rad[1], 1.25 * kPi, 1e-15);
  EXPECT_EQ(gro_occult_cfg_check(nullptr), GRO_APPC_EBADIN);
  gro_occult_cfg_default(nullptr);  // ignored
}

}  // namespace
