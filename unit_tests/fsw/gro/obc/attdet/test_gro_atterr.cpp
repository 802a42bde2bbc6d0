// Unit tests: GRO OBC attitude error computation ATTERR (fsw/gro/obc/attdet/gro_atterr); seed Sec 5.2.3.3,
// digest D sec 2.3, 3 (V7-V10). Split from test_gro_kinint.cpp (issue 12: one test file per module); the
// KININT -> ATTERR chain sign test uses KININT as the attitude source.
//
// Expected values come from: the printed 4x4 matrices E-1, E-2 written out here; independent
// rotation-matrix compositions in Eigen; hand calculations in the comments.
//
// Convention bridge (digest D sec 0): the seed's q = (q1, q2, q3, q4) (q4 scalar) with the Wertz
// matrix A(q) (v_body = A v_eci) is the Eigen quaternion Quaterniond(q4, q1, q2, q3) of the body ->
// ECI rotation: A(q) = Quaterniond(q4, q1, q2, q3).toRotationMatrix().transpose().
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

#include "test_rng.hpp"
#include "fsw/gro/obc/attdet/gro_quat_testutil.hpp"

extern "C" {
#include "gro_atterr.h"
#include "gro_kinint.h"
}

namespace {
using namespace gro_quat_test;

gro_kinint_state_t make_kin(const double q[4]) {
  gro_kinint_state_t s;
  gro_kinint_init(&s);
  EXPECT_EQ(gro_kinint_set_attitude(&s, q), GRO_KININT_OK);
  return s;
}

const double kIdQ[4] = {0.0, 0.0, 0.0, 1.0};

// ================================================================================================ ATTERR

// Printed E-1 and E-2 matrices (seed lines 3701, 3715), written out.
Eigen::Matrix4d m_qoa(const double q[4]) {
  Eigen::Matrix4d m;
  m << -q[3], q[2], -q[1], q[0],  //
      -q[2], -q[3], q[0], q[1],   //
      q[1], -q[0], -q[3], q[2],   //
      -q[0], -q[1], -q[2], -q[3];
  return m;
}
Eigen::Matrix4d m_tar(const double t[4]) {
  Eigen::Matrix4d m;
  m << t[3], t[2], -t[1], t[0],  //
      -t[2], t[3], t[0], t[1],   //
      t[1], -t[0], t[3], t[2],   //
      -t[0], -t[1], -t[2], t[3];
  return m;
}

gro_atterr_state_t make_err() {
  gro_atterr_state_t s;
  gro_atterr_init(&s);
  return s;
}

TEST(GroObcAtterr, ZeroErrorWhenOnTarget) {  // GRO-5.2.3.3-R8 (digest D V7)
  testutil::Rng r(17);
  gro_atterr_state_t s = make_err();
  EXPECT_EQ(s.valid, 0u);
  for (int n = 0; n < 100; ++n) {
    double d[4];
    random_quat(r, d);
    ASSERT_EQ(gro_atterr_step(&s, 2u, d, nullptr, kIdQ, d), GRO_ATTERR_OK);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(s.e[i], 0.0, 1e-15);
    EXPECT_NEAR(s.c[3], 1.0, 1e-15);
    EXPECT_EQ(s.valid, 1u);
  }
}

TEST(GroObcAtterr, PrintedMatricesAndSignFixes) {  // GRO-5.2.3.3-R4, R5, R6, R7, R8
  testutil::Rng r(19);
  gro_atterr_state_t s = make_err();
  for (int n = 0; n < 2000; ++n) {
    double d[4], qoa[4], epa[4];
    random_quat(r, d);
    random_quat(r, qoa);
    random_quat(r, epa);
    if (r.P(0.5))
      for (double& x : d) x = -x;  // a command with q4 < 0 is a valid input
    Eigen::Vector4d t = m_qoa(qoa) * Eigen::Vector4d(d[0], d[1], d[2], d[3]);
    if (t(3) < 0.0) t = -t;
    const double tt[4] = {t(0), t(1), t(2), t(3)};
    Eigen::Vector4d c = m_tar(tt) * Eigen::Vector4d(epa[0], epa[1], epa[2], -epa[3]);
    if (c(3) < 0.0) c = -c;
    ASSERT_EQ(gro_atterr_step(&s, 1u, d, nullptr, qoa, epa), GRO_ATTERR_OK);
    for (int i = 0; i < 4; ++i) {
      ASSERT_NEAR(s.taratt[i], t(i), 1e-15);
      ASSERT_NEAR(s.c[i], c(i), 1e-15);
    }
    ASSERT_GE(s.taratt[3], 0.0);
    ASSERT_GE(s.c[3], 0.0);
    for (int i = 0; i < 3; ++i) ASSERT_NEAR(s.e[i], 2.0 * c(i), 3e-15);
  }
}

TEST(GroObcAtterr, MatchesIndependentRotationComposition) {  // GRO-5.2.3.3-R4, R6, R8, GRO-5.2.3.1.1-R2 (digest D V8, V9)
  // A(TARATT) = A(QOA)^T A(D) and A(C) = A(TARATT) A(EPA)^T (Eigen). Then the error of a target that is
  // the current body rotated by delta: E = 2 sin(|delta|/2) delta/|delta|.
  testutil::Rng r(23);
  gro_atterr_state_t s = make_err();
  for (int n = 0; n < 500; ++n) {
    double qoa[4], epa[4], d[4];
    random_quat(r, qoa);
    random_quat(r, epa);
    const Eigen::Vector3d delta(r.U(-0.3, 0.3), r.U(-0.3, 0.3), r.U(-0.3, 0.3));
    const Eigen::Matrix3d a_target = frame_rot(delta) * att(epa);  // commanded ACAD body
    quat_of(att(qoa) * a_target, d);                                // commanded observatory frame
    ASSERT_EQ(gro_atterr_step(&s, 2u, d, nullptr, qoa, epa), GRO_ATTERR_OK);
    EXPECT_LT((att(s.taratt) - att(qoa).transpose() * att(d)).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_LT((att(s.c) - att(s.taratt) * att(epa).transpose()).cwiseAbs().maxCoeff(), 1e-14);
    const Eigen::Vector3d e_ref = 2.0 * std::sin(delta.norm() / 2) * delta.normalized();
    for (int i = 0; i < 3; ++i) ASSERT_NEAR(s.e[i], e_ref(i), 1e-14) << n;
  }
  // Small error (V8): delta = (0.01, -0.005, 0.002) -> E = delta to 2e-7 (E = 2 sin(phi/2) axis).
  double epa[4], d[4];
  random_quat(r, epa);
  const Eigen::Vector3d delta(0.01, -0.005, 0.002);
  quat_of(frame_rot(delta) * att(epa), d);
  ASSERT_EQ(gro_atterr_step(&s, 3u, d, nullptr, kIdQ, epa), GRO_ATTERR_OK);
  EXPECT_NEAR(s.e[0], 0.01, 2e-7);
  EXPECT_NEAR(s.e[1], -0.005, 2e-7);
  EXPECT_NEAR(s.e[2], 0.002, 2e-7);
  // 10 deg about X: E_X = 2 sin 5 deg = 0.1743114855 (not 0.1745329252).
  quat_of(frame_rot(Eigen::Vector3d(10 * kDeg, 0, 0)) * att(epa), d);
  ASSERT_EQ(gro_atterr_step(&s, 3u, d, nullptr, kIdQ, epa), GRO_ATTERR_OK);
  EXPECT_NEAR(s.e[0], 0.1743114855, 1e-10);
  EXPECT_NEAR(s.e[1], 0.0, 1e-15);
}

TEST(GroObcAtterr, OffsetPointingByHand) {  // GRO-5.2.3.3-R4, R5, R7, R8
  gro_atterr_state_t s = make_err();
  const double h = std::sqrt(0.5);
  // (a) QOA = +90 deg about ACAD Z = (0, 0, h, h): A(QOA) = [[0 1 0], [-1 0 0], [0 0 1]], so the observatory
  // X axis is ACAD +Y. D = identity (observatory axes on ECI). The ACAD body must then be turned by
  // -90 deg about Z: A(TARATT) = A(QOA)^T, TARATT = (0, 0, -h, h). With EPA = identity:
  // C = TARATT (x) (0, 0, 0, -1) = (0, 0, h, -h) -> sign fix -> (0, 0, -h, h); E = (0, 0, -2h) = (0, 0, -1.41421356).
  const double qoa[4] = {0.0, 0.0, h, h};
  ASSERT_EQ(gro_atterr_step(&s, 2u, kIdQ, nullptr, qoa, kIdQ), GRO_ATTERR_OK);
  EXPECT_NEAR(s.taratt[2], -h, 1e-16);
  EXPECT_NEAR(s.taratt[3], h, 1e-16);
  EXPECT_NEAR(s.c[2], -h, 1e-16);
  EXPECT_NEAR(s.c[3], h, 1e-16);
  EXPECT_NEAR(s.e[2], -1.4142135623730951, 1e-15);
  EXPECT_EQ(s.e[0], 0.0);
  // (b) same QOA, D = +90 deg about Z: target ACAD = R_z(-90) R_z(90) = I. EPA = 10 deg about Z
  // -> the body is 10 deg past the target: E_Z = 2 sin(-5 deg) = -0.1743114855.
  const double epa[4] = {0.0, 0.0, std::sin(5 * kDeg), std::cos(5 * kDeg)};
  ASSERT_EQ(gro_atterr_step(&s, 2u, qoa, nullptr, qoa, epa), GRO_ATTERR_OK);
  EXPECT_NEAR(s.taratt[3], 1.0, 1e-15);
  EXPECT_NEAR(s.e[2], -0.1743114855, 1e-10);
  // (c) QOA = 180 deg about X = (1, 0, 0, 0), D = identity: TARATT = -((-1,0,0,0) (x) (0,0,0,1)) =
  // (1, 0, 0, 0) (TARATT4 = 0: no flip). EPA = 179 deg about X = (s, 0, 0, c), s = sin 89.5, c = cos 89.5:
  // C = (1,0,0,0) (x) (s, 0, 0, -c) = (-c, 0, 0, -s) -> flip -> (c, 0, 0, s); E_X = 2 cos 89.5 deg = 0.0174530709.
  const double qx[4] = {1.0, 0.0, 0.0, 0.0};
  const double epa2[4] = {std::sin(89.5 * kDeg), 0.0, 0.0, std::cos(89.5 * kDeg)};
  ASSERT_EQ(gro_atterr_step(&s, 2u, kIdQ, nullptr, qx, epa2), GRO_ATTERR_OK);
  EXPECT_NEAR(s.taratt[0], 1.0, 1e-16);
  EXPECT_NEAR(s.taratt[3], 0.0, 1e-16);
  EXPECT_NEAR(s.c[3], std::sin(89.5 * kDeg), 1e-15);
  EXPECT_NEAR(s.e[0], 0.0174530709, 1e-10);
}

TEST(GroObcAtterr, CommandSourceByMode) {  // GRO-5.2.3.3-R3 (digest D V10)
  gro_atterr_state_t s = make_err();
  const double d[4] = {0.0, 0.0, std::sin(1 * kDeg), std::cos(1 * kDeg)};     // 2 deg about Z
  const double dtcp[4] = {std::sin(2 * kDeg), 0.0, 0.0, std::cos(2 * kDeg)};  // 4 deg about X
  for (uint8_t m = 1; m <= 7; ++m) {
    ASSERT_EQ(gro_atterr_step(&s, m, d, dtcp, kIdQ, kIdQ), GRO_ATTERR_OK);
    if (m <= 5) {  // E = 2 sin(1 deg) about Z
      EXPECT_EQ(s.cmd_src, 0u);
      EXPECT_NEAR(s.e[2], 2 * std::sin(1 * kDeg), 1e-15);
      EXPECT_EQ(s.e[0], 0.0);
    } else {
      EXPECT_EQ(s.cmd_src, 1u);
      EXPECT_NEAR(s.e[0], 2 * std::sin(2 * kDeg), 1e-15);
      EXPECT_EQ(s.e[2], 0.0);
    }
  }
  // Modes 0, 8 (THRCOM), 9 (ORBCON), 255: rejected, outputs held from the last good (mode 7) step.
  for (uint8_t m : {0, 8, 9, 255}) EXPECT_EQ(gro_atterr_step(&s, m, d, dtcp, kIdQ, kIdQ), GRO_ATTERR_EINVAL);
  EXPECT_EQ(s.n_bad_mode, 4u);
  EXPECT_NEAR(s.e[0], 2 * std::sin(2 * kDeg), 1e-15);
  // DTCP missing (THRUSTR not there): modes 6, 7 rejected as a bad command.
  EXPECT_EQ(gro_atterr_step(&s, 6u, d, nullptr, kIdQ, kIdQ), GRO_ATTERR_EINVAL);
  EXPECT_EQ(s.n_bad_cmd, 1u);
}

TEST(GroObcAtterr, BadQuaternionsHeldAndCounted) {  // GRO-5.2.3.3-R9 (bad input)
  gro_atterr_state_t s = make_err();
  const double d[4] = {0.0, std::sin(0.01), 0.0, std::cos(0.01)};
  ASSERT_EQ(gro_atterr_step(&s, 2u, d, nullptr, kIdQ, kIdQ), GRO_ATTERR_OK);
  const double e1 = s.e[1];
  const double bad[][4] = {{0, 0, 0, 0}, {kNaN, 0, 0, 1}, {0, 0, 0, kInf}, {0, 0, 0, 1.5}, {0.0, 0.0, 0.0, 0.98}};
  for (const auto& q : bad) {
    EXPECT_EQ(gro_atterr_step(&s, 2u, q, nullptr, kIdQ, kIdQ), GRO_ATTERR_EINVAL);
    EXPECT_EQ(gro_atterr_step(&s, 2u, d, nullptr, q, kIdQ), GRO_ATTERR_EINVAL);
    EXPECT_EQ(gro_atterr_step(&s, 2u, d, nullptr, kIdQ, q), GRO_ATTERR_EINVAL);
  }
  EXPECT_EQ(gro_atterr_step(&s, 2u, nullptr, nullptr, kIdQ, kIdQ), GRO_ATTERR_EINVAL);
  EXPECT_EQ(gro_atterr_step(&s, 2u, d, nullptr, nullptr, kIdQ), GRO_ATTERR_EINVAL);
  EXPECT_EQ(gro_atterr_step(&s, 2u, d, nullptr, kIdQ, nullptr), GRO_ATTERR_EINVAL);
  EXPECT_EQ(s.n_bad_cmd, 6u);
  EXPECT_EQ(s.n_bad_qoa, 6u);
  EXPECT_EQ(s.n_bad_epa, 6u);
  EXPECT_EQ(s.e[1], e1);  // held
  EXPECT_TRUE(std::isfinite(s.c[0]) && std::isfinite(s.taratt[3]));
  EXPECT_EQ(gro_atterr_step(nullptr, 2u, d, nullptr, kIdQ, kIdQ), GRO_ATTERR_EINVAL);
  // Within tolerance (|q| = 1.005): normalised, same error as the unit command.
  const double d2[4] = {0.0, 1.005 * std::sin(0.01), 0.0, 1.005 * std::cos(0.01)};
  ASSERT_EQ(gro_atterr_step(&s, 2u, d2, nullptr, kIdQ, kIdQ), GRO_ATTERR_OK);
  EXPECT_NEAR(s.e[1], 2 * std::sin(0.01), 1e-15);
  // Config.
  gro_atterr_cfg_t c = GRO_ATTERR_CFG_DEFAULT;
  for (double v : {kNaN, 0.0, -0.01, 0.2}) {
    c.qnorm_tol = v;
    EXPECT_EQ(gro_atterr_load(&s, &c), GRO_ATTERR_EINVAL);
  }
  EXPECT_EQ(gro_atterr_load(&s, nullptr), GRO_ATTERR_EINVAL);
  EXPECT_EQ(s.n_rejected_loads, 5u);
  c.qnorm_tol = 0.05;
  EXPECT_EQ(gro_atterr_load(&s, &c), GRO_ATTERR_OK);
  EXPECT_EQ(s.cfg.qnorm_tol, 0.05);
}

TEST(GroObcAtterr, KinintThenAtterrErrorSign) {  // GRO-5.2.3.3-R8, GRO-5.2.3.2-R2 (chain sign check)
  // Hold command D = the initial attitude; the body then turns at +0.5 deg/s about its Z axis for
  // 20 x 512 ms (5.12 deg). Commanded minus actual: E_Z = -2 sin(5.12 deg / 2) = -0.08932.
  testutil::Rng r(29);
  double q0[4];
  random_quat(r, q0);
  gro_kinint_state_t k = make_kin(q0);
  gro_atterr_state_t s = make_err();
  const double th[3] = {0.0, 0.0, 0.5 * kDeg * 0.512};
  for (int n = 0; n < 20; ++n) {
    ASSERT_EQ(gro_kinint_step(&k, th, 512u), GRO_KININT_OK);
    ASSERT_EQ(gro_atterr_step(&s, 2u, q0, nullptr, kIdQ, k.epa), GRO_ATTERR_OK);
  }
  EXPECT_NEAR(s.e[2], -2 * std::sin(5.12 * kDeg / 2), 1e-12);
  EXPECT_NEAR(s.e[0], 0.0, 1e-12);
  EXPECT_NEAR(s.e[1], 0.0, 1e-12);
}

// Module shape (issue 12): gro_atterr_cfg_default gives the const default qnorm_tol = 0.01 (as ORIENT), which the
// validated load accepts; a NaN and 0.2 (> the 0.1 limit: a quaternion 20 % off unit is not an attitude) are
// rejected whole, the active table kept, counted. GRO-5.2.3.3-R9 (bad input).
TEST(GroObcAtterr, CfgDefaultAndValidatedLoad) {
  gro_atterr_state_t s = make_err();
  gro_atterr_cfg_t c;
  gro_atterr_cfg_default(&c);
  EXPECT_EQ(c.qnorm_tol, 0.01);
  EXPECT_EQ(gro_atterr_cfg_check(&c), GRO_ATTERR_OK);
  EXPECT_EQ(gro_atterr_load(&s, &c), GRO_ATTERR_OK);
  gro_atterr_cfg_t bad = c;
  bad.qnorm_tol = kNaN;
  EXPECT_EQ(gro_atterr_cfg_check(&bad), GRO_ATTERR_EINVAL);
  EXPECT_EQ(gro_atterr_load(&s, &bad), GRO_ATTERR_EINVAL);
  bad.qnorm_tol = 0.2;
  EXPECT_EQ(gro_atterr_cfg_check(&bad), GRO_ATTERR_EINVAL);
  EXPECT_EQ(gro_atterr_load(&s, &bad), GRO_ATTERR_EINVAL);
  EXPECT_EQ(s.n_rejected_loads, 2u);
  EXPECT_EQ(s.cfg.qnorm_tol, 0.01);
  gro_atterr_cfg_default(nullptr);  // ignored
}

}  // namespace
