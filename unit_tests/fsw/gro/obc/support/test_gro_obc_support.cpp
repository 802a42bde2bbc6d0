// Unit tests: GRO OBC observatory support -- EPHEM (fsw/gro/obc/gro_ephem), ORIENT (gro_orient),
// OCCULT (gro_occult); seed Sec 5.2.2, digest C sec 2.8-2.10 and sec 5 (T-ORIENT-*, T-OCCULT-*).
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

// Independent frame-rotation DCM for a rotation by theta about n (v_body = C v_eci), quaternion
// (n sin(theta/2), cos(theta/2)).
Eigen::Matrix3d dcm(const Eigen::Vector3d& n, double theta) {
  return Eigen::AngleAxisd(theta, n.normalized()).toRotationMatrix().transpose();
}

void quat(const Eigen::Vector3d& n, double theta, double q[4]) {
  const Eigen::Vector3d u = n.normalized();
  q[0] = u.x() * std::sin(theta / 2);
  q[1] = u.y() * std::sin(theta / 2);
  q[2] = u.z() * std::sin(theta / 2);
  q[3] = std::cos(theta / 2);
}

double wrap_2pi(double x) {
  double y = std::fmod(x, 2 * kPi);
  return y < 0 ? y + 2 * kPi : y;
}

double wrap_pi(double x) {
  double y = std::fmod(x + kPi, 2 * kPi);
  if (y < 0) y += 2 * kPi;
  return y - kPi;
}

const double kIdQ[4] = {0.0, 0.0, 0.0, 1.0};

// --------------------------------------------------------------------------------------------------- EPHEM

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
  const gro_ephem_set_t before = s.set[GRO_EPHEM_TDRE];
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
    EXPECT_EQ(s.set[GRO_EPHEM_TDRE].el.a_km, before.el.a_km) << b.what;  // active set untouched
    EXPECT_EQ(s.set[GRO_EPHEM_TDRE].el.m0_rad, before.el.m0_rad) << b.what;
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

// -------------------------------------------------------------------------------------------------- ORIENT

TEST(GroObcSupport, OrientIdentityAttitudeT_ORIENT_2) {  // GRO-5.2.2.2-R4, GRO-5.2.2.2-R5
  gro_orient_state_t o;
  gro_orient_init(&o);
  // GROP = (7000, 0, 0): Earth centre along -X -> GEOEL = pi/2 (in the X-Y plane), GEOAZ = pi.
  const double gx[3] = {7000.0, 0.0, 0.0};
  ASSERT_EQ(gro_orient_step(&o, kIdQ, kIdQ, gx), GRO_APPC_OK);
  EXPECT_NEAR(o.geoel_rad, kPi / 2, 0.5e-4);
  EXPECT_NEAR(o.geoaz_rad, kPi, 0.5e-4);
  // GROP = (0, 0, 7000): Earth along -Z -> GEOEL = pi. GROP = (0, 0, -7000): Earth along +Z -> 0.
  const double gz[3] = {0.0, 0.0, 7000.0}, gmz[3] = {0.0, 0.0, -7000.0};
  ASSERT_EQ(gro_orient_step(&o, kIdQ, kIdQ, gz), GRO_APPC_OK);
  EXPECT_NEAR(o.geoel_rad, kPi, 0.5e-4);
  ASSERT_EQ(gro_orient_step(&o, kIdQ, kIdQ, gmz), GRO_APPC_OK);
  EXPECT_NEAR(o.geoel_rad, 0.0, 0.5e-4);
  // GROP = (0, 7000, 0): Earth along -Y -> GEOAZ = 3 pi / 2 (range [0, 2 pi)).
  const double gy[3] = {0.0, 7000.0, 0.0};
  ASSERT_EQ(gro_orient_step(&o, kIdQ, kIdQ, gy), GRO_APPC_OK);
  EXPECT_NEAR(o.geoaz_rad, 1.5 * kPi, 0.5e-4);
  EXPECT_EQ(o.valid, 1u);
}

TEST(GroObcSupport, OrientRotationDirectionT_ORIENT_3) {  // GRO-5.2.2.2-R4, GRO-5.2.2.2-R5
  // EPA = (0, 0, sin 45, cos 45) (frame rotated 90 deg about Z), QOA = identity, GROP = (7000, 0, 0).
  // Hand: body axes x_b = +Y_eci, y_b = -X_eci -> GROP in body = (0, -7000, 0); Earth along +y_b ->
  // GEOAZ = +pi/2. The printed (transposed) Q gives (0, +7000, 0) and GEOAZ = 3 pi/2 (-pi/2).
  gro_orient_state_t o;
  gro_orient_init(&o);
  const double epa[4] = {0.0, 0.0, std::sin(45 * kDeg), std::cos(45 * kDeg)};
  const double g[3] = {7000.0, 0.0, 0.0};
  ASSERT_EQ(gro_orient_step(&o, epa, kIdQ, g), GRO_APPC_OK);
  EXPECT_NEAR(o.q_body_km[0], 0.0, 1e-9);
  EXPECT_NEAR(o.q_body_km[1], -7000.0, 1e-9);
  EXPECT_NEAR(o.q_body_km[2], 0.0, 1e-9);
  EXPECT_NEAR(o.geoaz_rad, kPi / 2, 0.5e-4);
  EXPECT_NEAR(o.geoel_rad, kPi / 2, 0.5e-4);
}

TEST(GroObcSupport, OrientHandGeometryAndMisalignment) {  // GRO-5.2.2.2-R3, R4, R5, R6
  gro_orient_state_t o;
  gro_orient_init(&o);
  // Frame rotated +90 deg about X: x_b = X, y_b = Z_eci, z_b = -Y_eci. GROP = (0, 7000, 0) -> body
  // (0, 0, -7000): Earth along +z_b -> GEOEL = 0.
  double epa[4], qoa[4];
  quat(Eigen::Vector3d::UnitX(), kPi / 2, epa);
  const double g[3] = {0.0, 7000.0, 0.0};
  ASSERT_EQ(gro_orient_step(&o, epa, kIdQ, g), GRO_APPC_OK);
  EXPECT_NEAR(o.q_body_km[2], -7000.0, 1e-9);
  EXPECT_NEAR(o.geoel_rad, 0.0, 0.5e-4);
  // Random attitudes and misalignments vs Eigen: Q = C(QOA) C(EPA) GROP, az = atan2(-Q2,-Q1), el = acos(-Q3/|Q|).
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 300; ++k) {
    const Eigen::Vector3d na(u(rng), u(rng), u(rng)), nq(u(rng), u(rng), u(rng));
    const double ta = kPi * u(rng), tq = 0.01 * u(rng);  // cube misalignment: small
    quat(na, ta, epa);
    quat(nq, tq, qoa);
    const Eigen::Vector3d gp = 7000.0 * Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    const double gc[3] = {gp.x(), gp.y(), gp.z()};
    ASSERT_EQ(gro_orient_step(&o, epa, qoa, gc), GRO_APPC_OK);
    const Eigen::Vector3d qe = dcm(nq, tq) * dcm(na, ta) * gp;
    EXPECT_LT((Eigen::Vector3d(o.q_body_km[0], o.q_body_km[1], o.q_body_km[2]) - qe).norm(), 1e-8);
    const double az = wrap_2pi(std::atan2(-qe.y(), -qe.x())), el = std::acos(-qe.z() / qe.norm());
    EXPECT_LE(std::fabs(wrap_pi(o.geoaz_rad - az)), 0.5e-4 + 1e-12);  // R6: 1e-4 rad LSB, rounded
    EXPECT_LE(std::fabs(o.geoel_rad - el), 0.5e-4 + 1e-12);
    EXPECT_EQ(o.geoaz_rad, o.geoaz_cnt * 1e-4);
    EXPECT_EQ(o.geoel_rad, o.geoel_cnt * 1e-4);
    EXPECT_LT(o.geoaz_cnt, 62832u);
    EXPECT_NEAR(std::sqrt(o.epo[0] * o.epo[0] + o.epo[1] * o.epo[1] + o.epo[2] * o.epo[2] + o.epo[3] * o.epo[3]), 1.0,
                1e-15);  // T-ORIENT-4
  }
}

TEST(GroObcSupport, OrientRaDecOfXAndZ) {  // GRO-5.2.2.2-R2
  gro_orient_state_t o;
  gro_orient_init(&o);
  const double g[3] = {7000.0, 0.0, 0.0};
  ASSERT_EQ(gro_orient_step(&o, kIdQ, kIdQ, g), GRO_APPC_OK);
  EXPECT_NEAR(o.ra_x_rad, 0.0, 1e-15);
  EXPECT_NEAR(o.dec_x_rad, 0.0, 1e-15);
  EXPECT_NEAR(o.dec_z_rad, kPi / 2, 1e-7);
  // Frame rotated 30 deg about Z: body +X points to (cos 30, sin 30, 0) -> RA_X = 30 deg, Dec_X = 0.
  double q[4];
  quat(Eigen::Vector3d::UnitZ(), 30 * kDeg, q);
  ASSERT_EQ(gro_orient_step(&o, q, kIdQ, g), GRO_APPC_OK);
  EXPECT_NEAR(o.ra_x_rad, 30 * kDeg, 1e-12);
  EXPECT_NEAR(o.dec_x_rad, 0.0, 1e-12);
  // Frame rotated -30 deg about Y: body +X = (cos 30, 0, sin 30) -> Dec_X = +30 deg, RA_X = 0;
  // body +Z = (-sin 30, 0, cos 30) -> Dec_Z = 60 deg, RA_Z = 180 deg.
  quat(Eigen::Vector3d::UnitY(), -30 * kDeg, q);
  ASSERT_EQ(gro_orient_step(&o, q, kIdQ, g), GRO_APPC_OK);
  EXPECT_NEAR(o.dec_x_rad, 30 * kDeg, 1e-12);
  EXPECT_NEAR(o.ra_x_rad, 0.0, 1e-12);
  EXPECT_NEAR(o.dec_z_rad, 60 * kDeg, 1e-12);
  EXPECT_NEAR(o.ra_z_rad, kPi, 1e-12);
  // Random: the +X and +Z directions from RA/Dec equal the independent DCM's rows.
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 100; ++k) {
    const Eigen::Vector3d n(u(rng), u(rng), u(rng));
    const double t = kPi * u(rng);
    quat(n, t, q);
    ASSERT_EQ(gro_orient_step(&o, q, kIdQ, g), GRO_APPC_OK);
    const Eigen::Matrix3d c = dcm(n, t);
    const Eigen::Vector3d x(std::cos(o.dec_x_rad) * std::cos(o.ra_x_rad), std::cos(o.dec_x_rad) * std::sin(o.ra_x_rad),
                            std::sin(o.dec_x_rad));
    const Eigen::Vector3d z(std::cos(o.dec_z_rad) * std::cos(o.ra_z_rad), std::cos(o.dec_z_rad) * std::sin(o.ra_z_rad),
                            std::sin(o.dec_z_rad));
    EXPECT_LT((x - c.row(0).transpose()).norm(), 1e-7);
    EXPECT_LT((z - c.row(2).transpose()).norm(), 1e-7);
  }
}

TEST(GroObcSupport, OrientBadInputHeld) {  // GRO-5.2.2.2-R4
  gro_orient_state_t o;
  gro_orient_init(&o);
  const double g[3] = {7000.0, 0.0, 0.0};
  ASSERT_EQ(gro_orient_step(&o, kIdQ, kIdQ, g), GRO_APPC_OK);
  const double az = o.geoaz_rad, el = o.geoel_rad;
  const double qnan[4] = {kNaN, 0, 0, 1}, q2[4] = {0, 0, 0, 2}, q0[4] = {0, 0, 0, 0};
  const double gnan[3] = {kNaN, 0, 0}, g0[3] = {0, 0, 0}, ginf[3] = {kInf, 0, 0};
  EXPECT_EQ(gro_orient_step(&o, qnan, kIdQ, g), GRO_APPC_EBADIN);
  EXPECT_EQ(gro_orient_step(&o, q2, kIdQ, g), GRO_APPC_EBADIN);
  EXPECT_EQ(gro_orient_step(&o, kIdQ, q0, g), GRO_APPC_EBADIN);
  EXPECT_EQ(gro_orient_step(&o, kIdQ, kIdQ, gnan), GRO_APPC_EBADIN);
  EXPECT_EQ(gro_orient_step(&o, kIdQ, kIdQ, g0), GRO_APPC_EBADIN);
  EXPECT_EQ(gro_orient_step(&o, kIdQ, kIdQ, ginf), GRO_APPC_EBADIN);
  EXPECT_EQ(gro_orient_step(&o, nullptr, kIdQ, g), GRO_APPC_EBADIN);
  EXPECT_EQ(o.n_bad_input, 7u);
  EXPECT_EQ(o.geoaz_rad, az);
  EXPECT_EQ(o.geoel_rad, el);
  EXPECT_EQ(gro_orient_step(nullptr, kIdQ, kIdQ, g), GRO_APPC_EBADIN);
}

// -------------------------------------------------------------------------------------------------- OCCULT

gro_occult_params_t test_params(double ifov) {
  gro_occult_params_t p;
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
  EXPECT_EQ(s.p.georad_km, 6500.0);  // seed DBC
}

TEST(GroObcSupport, OccultLawOfCosinesT_OCCULT_2) {  // GRO-5.2.2.3-R3, GRO-5.2.2.3-R4
  gro_occult_state_t s;
  gro_occult_init(&s);
  const gro_occult_params_t p = test_params(0.1);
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
  EXPECT_NEAR(s.p.ifov_rad[0], ifov, 1e-15);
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
  const gro_occult_params_t before = s.p;
  gro_occult_params_t p = test_params(0.1);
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
  EXPECT_EQ(s.p.ifov_rad[1], before.ifov_rad[1]);
  EXPECT_EQ(s.p.georad_km, before.georad_km);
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

}  // namespace
