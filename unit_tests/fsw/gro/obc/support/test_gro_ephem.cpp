// Unit tests: GRO OBC observatory support -- EPHEM (fsw/gro/obc/support/gro_ephem); seed Sec 5.2.2.1, digest C sec 2.8.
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
}

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kMu = 398600.4418;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

double wrap_pi(double x) {
  double y = std::fmod(x + kPi, 2 * kPi);
  if (y < 0) y += 2 * kPi;
  return y - kPi;
}

TEST(GroObcSupport, EphemRateConstant) {  // GRO-5.2.2.1-R1
  // 2.048 s = 32 ticks of the 64-ms base tick (digest C sec 0).
  EXPECT_DOUBLE_EQ(GRO_EPHEM_PERIOD_TICKS * 0.064, GRO_EPHEM_PERIOD_S);
  EXPECT_DOUBLE_EQ(GRO_EPHEM_PERIOD_S, 2.048);
}

TEST(GroObcSupport, GmstMeeus12aAnd12b) {  // GRO-5.2.2.1-R3 (TDRS defaults)
  // Meeus 12.a: 1987 April 10 0h UT -> 13h10m46.3668s = 197.693195 deg.
  EXPECT_NEAR(gro_gmst_rad(2446895.5) / kDeg, 197.693195, 1e-6);
  // Meeus 12.b: 1987 April 10 19h21m00s UT -> 8h34m57.0896s = 128.7378734 deg.
  EXPECT_NEAR(gro_gmst_rad(2446896.30625) / kDeg, 128.7378734, 1e-6);
  EXPECT_EQ(gro_gmst_rad(kNaN), 0.0);
}

TEST(GroObcSupport, EphemDefaultTdrsGeostationary) {  // GRO-5.2.2.1-R3, GRO-5.1.1-R9
  gro_ephem_state_t s;
  gro_ephem_init(&s);
  EXPECT_EQ(s.valid, 0u);
  const double epoch_s = (2448353.5 - 2436082.5) * 86400.0;  // 1991-04-07 0h UT in TCON seconds
  // Over one day the sub-satellite longitude stays at 41 W / 171 W (geostationary: n = Earth rate).
  for (double dt : {0.0, 2.048, 3600.0, 43200.0, 86400.0}) {
    const double t = epoch_s + dt;
    gro_ephem_step(&s, t);
    ASSERT_EQ(s.valid, 1u);
    const double gmst = gro_gmst_rad(2436082.5 + t / 86400.0);
    const Eigen::Vector3d e(s.tdrep[0], s.tdrep[1], s.tdrep[2]), w(s.tdrwp[0], s.tdrwp[1], s.tdrwp[2]);
    EXPECT_NEAR(e.norm(), 42164.17, 1e-6);
    EXPECT_NEAR(w.norm(), 42164.17, 1e-6);
    EXPECT_NEAR(e.z(), 0.0, 1e-9);
    EXPECT_NEAR(wrap_pi(std::atan2(e.y(), e.x()) - gmst) / kDeg, -41.0, 0.01) << dt;
    EXPECT_NEAR(wrap_pi(std::atan2(w.y(), w.x()) - gmst) / kDeg, -171.0, 0.01) << dt;
  }
  // Hand: a_geo = (mu / omega_E^2)^(1/3) with omega_E = 7.2921159e-5 rad/s.
  EXPECT_NEAR(std::cbrt(kMu / (7.2921159e-5 * 7.2921159e-5)), GRO_GEO_A_KM, 0.01);
}

TEST(GroObcSupport, EphemGroFromUplinkedElements) {  // GRO-5.2.2.1-R3, GRO-5.2.2-R1, GRO-5.1.1-R9
  gro_ephem_state_t s;
  gro_ephem_init(&s);
  // Circular two-body (no J2) equatorial orbit, a = 7000 km, epoch 1e9 s, M0 = 0.
  gro_ephem_set_t set;
  set.el = {7000.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0e9};
  set.opts = 0u;
  ASSERT_EQ(gro_ephem_load(&s, GRO_EPHEM_GRO, &set), GRO_APPC_OK);
  EXPECT_EQ(s.n_load_ok[GRO_EPHEM_GRO], 1u);
  const double n = std::sqrt(kMu / (7000.0 * 7000.0 * 7000.0)), vc = std::sqrt(kMu / 7000.0);
  for (int k = 0; k < 50; ++k) {
    const double t = 1.0e9 + 2.048 * k * 20;
    gro_ephem_step(&s, t);
    const double u = n * (t - 1.0e9);
    // Closed form: r = a (cos u, sin u, 0), v = vc (-sin u, cos u, 0).
    EXPECT_NEAR(s.grop[0], 7000.0 * std::cos(u), 1e-6);
    EXPECT_NEAR(s.grop[1], 7000.0 * std::sin(u), 1e-6);
    EXPECT_NEAR(s.grop[2], 0.0, 1e-9);
    EXPECT_NEAR(s.grov[0], -vc * std::sin(u), 1e-9);
    EXPECT_NEAR(s.grov[1], vc * std::cos(u), 1e-9);
  }
  EXPECT_EQ(s.stale[GRO_EPHEM_GRO], 0u);
  gro_ephem_step(&s, 1.0e9 + 15.0 * 86400.0);  // 15 days after epoch: stale flag, still propagated
  EXPECT_EQ(s.stale[GRO_EPHEM_GRO], 1u);
  EXPECT_NEAR(Eigen::Vector3d(s.grop[0], s.grop[1], s.grop[2]).norm(), 7000.0, 1e-6);
  // J2 option: node regression (closed form -3/2 n J2 (Re/a)^2 cos i) after one day, i = 28.5 deg.
  set.el = {6828.137, 0.0, 28.5 * kDeg, 1.0, 0.0, 0.0, 1.0e9};
  set.opts = GRO_FASTOX_OPT_J2;
  ASSERT_EQ(gro_ephem_load(&s, GRO_EPHEM_GRO, &set), GRO_APPC_OK);
  gro_ephem_step(&s, 1.0e9 + 86400.0);
  const double a = 6828.137, nn = std::sqrt(kMu / (a * a * a));
  const double odot = -1.5 * nn * 1.08262668e-3 * std::pow(6378.137 / a, 2) * std::cos(28.5 * kDeg);
  const double om = 1.0 + odot * 86400.0;
  const Eigen::Vector3d nrm(std::sin(om) * std::sin(28.5 * kDeg), -std::cos(om) * std::sin(28.5 * kDeg),
                            std::cos(28.5 * kDeg));
  EXPECT_NEAR(nrm.dot(Eigen::Vector3d(s.grop[0], s.grop[1], s.grop[2])), 0.0, 1e-6);  // r in the regressed plane
}

TEST(GroObcSupport, EphemSunVectorMeeus26a) {  // GRO-5.2.2-R1 (SI for ATTEST)
  gro_ephem_state_t s;
  gro_ephem_init(&s);
  gro_ephem_step(&s, (2448908.5 - 2436082.5) * 86400.0);  // 1992 October 13.0
  const Eigen::Vector3d si(s.si[0], s.si[1], s.si[2]);
  const Eigen::Vector3d ref = Eigen::Vector3d(-0.9373959, -0.3131679, -0.1357792).normalized();  // Meeus 26.a
  EXPECT_NEAR(si.norm(), 1.0, 1e-12);
  EXPECT_LT(std::acos(std::min(1.0, si.dot(ref))), 0.01 * kDeg);
}

TEST(GroObcSupport, EphemLoadValidation) {  // GRO-5.2.2.1-R3, GRO-5.1.1-R9
  gro_ephem_state_t s;
  gro_ephem_init(&s);
  const gro_ephem_set_t before = s.cfg.set[GRO_EPHEM_TDRE];
  gro_ephem_set_t good;
  good.el = {7000.0, 0.01, 0.5, 0.1, 0.2, 0.3, 1.0e9};
  good.opts = GRO_FASTOX_OPT_J2;
  ASSERT_EQ(gro_ephem_set_ok(&good), 1);
  struct Bad {
    const char* what;
    gro_ephem_set_t set;
  };
  std::vector<Bad> bad;
  auto add = [&](const char* w, auto mod) {
    gro_ephem_set_t b = good;
    mod(b);
    bad.push_back({w, b});
  };
  add("e = 1", [](gro_ephem_set_t& b) { b.el.e = 1.0; });
  add("e > 1", [](gro_ephem_set_t& b) { b.el.e = 1.5; });
  add("e < 0", [](gro_ephem_set_t& b) { b.el.e = -0.01; });
  add("a < Re", [](gro_ephem_set_t& b) { b.el.a_km = 6000.0; });
  add("perigee < Re", [](gro_ephem_set_t& b) { b.el.e = 0.1; });  // 7000 (1 - 0.1) = 6300 km
  add("a NaN", [](gro_ephem_set_t& b) { b.el.a_km = kNaN; });
  add("a Inf", [](gro_ephem_set_t& b) { b.el.a_km = kInf; });
  add("a huge", [](gro_ephem_set_t& b) { b.el.a_km = 1e9; });
  add("i < 0", [](gro_ephem_set_t& b) { b.el.i_rad = -0.1; });
  add("i > pi", [](gro_ephem_set_t& b) { b.el.i_rad = 3.2; });
  add("raan NaN", [](gro_ephem_set_t& b) { b.el.raan_rad = kNaN; });
  add("argp huge", [](gro_ephem_set_t& b) { b.el.argp_rad = 1e6; });
  add("m0 Inf", [](gro_ephem_set_t& b) { b.el.m0_rad = -kInf; });
  add("epoch < 0", [](gro_ephem_set_t& b) { b.el.epoch_s = -1.0; });
  add("epoch NaN", [](gro_ephem_set_t& b) { b.el.epoch_s = kNaN; });
  add("opts", [](gro_ephem_set_t& b) { b.opts = GRO_FASTOX_OPT_VEL; });
  uint32_t rejected = 0;
  for (const Bad& b : bad) {
    EXPECT_EQ(gro_ephem_load(&s, GRO_EPHEM_TDRE, &b.set), GRO_APPC_EBADIN) << b.what;
    EXPECT_EQ(s.n_load_rejected, ++rejected) << b.what;
    EXPECT_EQ(s.cfg.set[GRO_EPHEM_TDRE].el.a_km, before.el.a_km) << b.what;  // active set untouched
    EXPECT_EQ(s.cfg.set[GRO_EPHEM_TDRE].el.m0_rad, before.el.m0_rad) << b.what;
  }
  EXPECT_EQ(gro_ephem_load(&s, 3u, &good), GRO_APPC_EBADIN);  // bad body index
  EXPECT_EQ(gro_ephem_load(&s, 0xFFFFFFFFu, &good), GRO_APPC_EBADIN);
  EXPECT_EQ(gro_ephem_load(&s, GRO_EPHEM_GRO, nullptr), GRO_APPC_EBADIN);
  EXPECT_EQ(s.n_load_rejected, rejected + 3u);
  EXPECT_EQ(s.n_load_ok[GRO_EPHEM_TDRE], 0u);
  EXPECT_EQ(gro_ephem_load(nullptr, GRO_EPHEM_GRO, &good), GRO_APPC_EBADIN);  // no crash
}

TEST(GroObcSupport, EphemBadTimeHoldsOutputs) {  // GRO-5.2.2.1-R3
  gro_ephem_state_t s;
  gro_ephem_init(&s);
  const double t0 = (2448353.5 - 2436082.5) * 86400.0 + 100.0;
  gro_ephem_step(&s, t0);
  const double held[3] = {s.grop[0], s.grop[1], s.grop[2]};
  for (double b : {kNaN, kInf, -1.0, 1e300}) {
    gro_ephem_step(&s, b);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(s.grop[i], held[i]);
    EXPECT_EQ(s.t_last_s, t0);
  }
  EXPECT_EQ(s.n_bad_time, 4u);
  // Time far from every epoch (beyond the FASTOX cap): each body fails, outputs held, counted.
  gro_ephem_step(&s, 4.3e9);
  EXPECT_EQ(s.n_fastox_fail[GRO_EPHEM_GRO], 1u);
  EXPECT_EQ(s.n_fastox_fail[GRO_EPHEM_TDRE], 1u);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(s.grop[i], held[i]);
  EXPECT_TRUE(std::isfinite(s.grop[0]) && std::isfinite(s.grov[0]) && std::isfinite(s.si[0]));
  gro_ephem_step(nullptr, t0);
  gro_ephem_init(nullptr);
}

// Module shape (issue 12): gro_ephem_cfg_default is the power-on element table (GRO 450 km circular at 28.5 deg,
// J2 on; TDRS geostationary a = 42164.17 km) and passes gro_ephem_cfg_check; the whole-table load accepts it and
// rejects a NaN TDRS-W eccentricity and a GRO inclination of 3.2 rad (> pi), keeping the active table, counted.
// GRO-5.2.2.1-R3, GRO-5.1.1-R9 (uplinked elements).
TEST(GroObcSupport, EphemCfgDefaultAndValidatedLoad) {
  gro_ephem_state_t s;
  gro_ephem_init(&s);
  gro_ephem_cfg_t c;
  gro_ephem_cfg_default(&c);
  EXPECT_NEAR(c.set[GRO_EPHEM_GRO].el.a_km, 6378.137 + 450.0, 1e-9);
  EXPECT_NEAR(c.set[GRO_EPHEM_GRO].el.i_rad, 28.5 * kDeg, 1e-15);
  EXPECT_EQ(c.set[GRO_EPHEM_GRO].opts, GRO_FASTOX_OPT_J2);
  EXPECT_NEAR(c.set[GRO_EPHEM_TDRE].el.a_km, 42164.17, 1e-9);
  EXPECT_EQ(c.set[GRO_EPHEM_TDRW].el.e, 0.0);
  EXPECT_EQ(gro_ephem_cfg_check(&c), GRO_APPC_OK);
  EXPECT_EQ(gro_ephem_cfg_load(&s, &c), GRO_APPC_OK);
  for (unsigned b = 0; b < 3u; ++b) EXPECT_EQ(s.n_load_ok[b], 1u);

  gro_ephem_cfg_t bad = c;
  bad.set[GRO_EPHEM_TDRW].el.e = kNaN;
  EXPECT_EQ(gro_ephem_cfg_check(&bad), GRO_APPC_EBADIN);
  EXPECT_EQ(gro_ephem_cfg_load(&s, &bad), GRO_APPC_EBADIN);
  bad = c;
  bad.set[GRO_EPHEM_GRO].el.i_rad = 3.2;
  EXPECT_EQ(gro_ephem_cfg_check(&bad), GRO_APPC_EBADIN);
  EXPECT_EQ(gro_ephem_cfg_load(&s, &bad), GRO_APPC_EBADIN);
  EXPECT_EQ(s.n_load_rejected, 2u);
  EXPECT_NEAR(s.cfg.set[GRO_EPHEM_GRO].el.i_rad, 28.5 * kDeg, 1e-15);
  EXPECT_EQ(s.cfg.set[GRO_EPHEM_TDRW].el.e, 0.0);
  EXPECT_EQ(gro_ephem_cfg_check(nullptr), GRO_APPC_EBADIN);
  EXPECT_EQ(gro_ephem_cfg_load(&s, nullptr), GRO_APPC_EBADIN);
  gro_ephem_cfg_default(nullptr);  // ignored
}

}  // namespace
