// Unit tests: GRO OBC observatory support -- ORIENT (fsw/gro/obc/support/gro_orient); seed Sec 5.2.2.2, digest C sec 2.9 and sec 5 (T-ORIENT-*).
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

// Module shape (issue 12): gro_orient_cfg_default gives qnorm_tol = 0.01 and min_r_km = 1 km, which the validated
// load accepts; a NaN qnorm_tol and min_r_km = 7000 km (above the 6000 km limit: it would reject every orbit) are
// rejected whole, the active cfg kept, counted. A loaded tighter qnorm_tol then rejects a 2 % off-unit EPA that the
// default accepts. GRO-5.2.2.2-R3, GRO-5.2.2.2-R4 (bad input).
TEST(GroObcSupport, OrientCfgDefaultAndValidatedLoad) {
  gro_orient_state_t o;
  gro_orient_init(&o);
  gro_orient_cfg_t c;
  gro_orient_cfg_default(&c);
  EXPECT_EQ(c.qnorm_tol, 0.01);
  EXPECT_EQ(c.min_r_km, 1.0);
  EXPECT_EQ(gro_orient_cfg_check(&c), GRO_APPC_OK);
  EXPECT_EQ(gro_orient_load(&o, &c), GRO_APPC_OK);
  gro_orient_cfg_t bad = c;
  bad.qnorm_tol = kNaN;
  EXPECT_EQ(gro_orient_cfg_check(&bad), GRO_APPC_EBADIN);
  EXPECT_EQ(gro_orient_load(&o, &bad), GRO_APPC_EBADIN);
  bad = c;
  bad.min_r_km = 7000.0;
  EXPECT_EQ(gro_orient_cfg_check(&bad), GRO_APPC_EBADIN);
  EXPECT_EQ(gro_orient_load(&o, &bad), GRO_APPC_EBADIN);
  EXPECT_EQ(o.n_load_ok, 1u);
  EXPECT_EQ(o.n_load_rejected, 2u);
  EXPECT_EQ(o.cfg.qnorm_tol, 0.01);
  EXPECT_EQ(o.cfg.min_r_km, 1.0);

  const double g[3] = {7000.0, 0.0, 0.0};
  const double epa_off[4] = {0.0, 0.0, 0.0, 1.005};  // | |q| - 1 | = 0.005: inside 0.01
  EXPECT_EQ(gro_orient_step(&o, epa_off, kIdQ, g), GRO_APPC_OK);
  gro_orient_cfg_t tight = c;
  tight.qnorm_tol = 0.001;
  ASSERT_EQ(gro_orient_load(&o, &tight), GRO_APPC_OK);
  EXPECT_EQ(gro_orient_step(&o, epa_off, kIdQ, g), GRO_APPC_EBADIN);
  gro_orient_cfg_default(nullptr);  // ignored
}

}  // namespace
