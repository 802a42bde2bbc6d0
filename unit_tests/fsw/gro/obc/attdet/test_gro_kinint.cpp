// Unit tests: GRO OBC kinematic integration KININT (fsw/gro/obc/attdet/gro_kinint); seed Sec 5.2.3.2,
// digest D sec 2.2, 3 (V1-V6). ATTERR is tested in test_gro_atterr.cpp.
//
// Expected values come from: the closed form of a constant-rate rotation about a fixed axis, built
// with Eigen (Hamilton quaternions, body-fixed rate: Q(t) = Q0 * AngleAxis(|w| t, w/|w|)); the seed's
// element equations K-3..K-6 written out here; hand calculations in the comments.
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
#include "gro_kinint.h"
#include "gro_sched.h"
}

namespace {
using namespace gro_quat_test;

double qnorm(const double q[4]) { return std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]); }

// Angle of the rotation between two seed quaternions (sign invariant).
double qdist(const double a[4], const double b[4]) {
  return eig(a).normalized().angularDistance(eig(b).normalized());
}

// Seed K-1..K-6, written out element by element from the seed text (lines 3580-3628).
void seed_kinint(double epa[4], const double th[3]) {
  const double b = 0.5 * std::sqrt(th[0] * th[0] + th[1] * th[1] + th[2] * th[2]);
  const double s = 0.5 * (1.0 - b * b / 6.0 + b * b * b * b / 120.0);
  const double cb = 1.0 - b * b / 2.0 + b * b * b * b / 24.0;
  const double da1 = s * (th[2] * epa[1] - th[1] * epa[2] + th[0] * epa[3]);
  const double da2 = s * (-th[2] * epa[0] + th[0] * epa[2] + th[1] * epa[3]);
  const double da3 = s * (th[1] * epa[0] - th[0] * epa[1] + th[2] * epa[3]);
  const double da4 = s * (-th[0] * epa[0] - th[1] * epa[1] - th[2] * epa[2]);
  epa[0] = cb * epa[0] + da1;
  epa[1] = cb * epa[1] + da2;
  epa[2] = cb * epa[2] + da3;
  epa[3] = cb * epa[3] + da4;
  if (epa[3] < 0.0)
    for (int i = 0; i < 4; ++i) epa[i] = -epa[i];
  const double e = 0.5 * (3.0 - epa[0] * epa[0] - epa[1] * epa[1] - epa[2] * epa[2] - epa[3] * epa[3]);
  for (int i = 0; i < 4; ++i) epa[i] *= e;
}

gro_kinint_state_t make_kin(const double q[4]) {
  gro_kinint_state_t s;
  gro_kinint_init(&s);
  EXPECT_EQ(gro_kinint_set_attitude(&s, q), GRO_KININT_OK);
  return s;
}

const double kIdQ[4] = {0.0, 0.0, 0.0, 1.0};
const double kZero3[3] = {0.0, 0.0, 0.0};

// ================================================================================================ KININT

TEST(GroObcKinint, InitDefaultsAndConfigLoads) {  // GRO-5.2.3.2-R13 (DINIT default)
  gro_kinint_state_t s;
  gro_kinint_init(&s);
  EXPECT_EQ(s.epa[3], 1.0);
  EXPECT_EQ(s.epa[0], 0.0);
  EXPECT_EQ(s.update, 0u);
  EXPECT_EQ(s.valid, 0u);
  EXPECT_EQ(gro_kinint_cfg_check(&GRO_KININT_CFG_DEFAULT), GRO_KININT_OK);

  gro_kinint_cfg_t c = GRO_KININT_CFG_DEFAULT;
  c.rate_max_rad_s = 0.05;
  EXPECT_EQ(gro_kinint_load(&s, &c), GRO_KININT_OK);
  EXPECT_EQ(s.cfg.rate_max_rad_s, 0.05);
  const double bad[] = {kNaN, kInf, 0.0, -1.0, 2.0};
  int n = 0;
  for (double v : bad) {
    gro_kinint_cfg_t b = GRO_KININT_CFG_DEFAULT;
    b.rate_max_rad_s = v;
    EXPECT_EQ(gro_kinint_load(&s, &b), GRO_KININT_EINVAL);
    b = GRO_KININT_CFG_DEFAULT;
    b.qnorm_tol = v;
    EXPECT_EQ(gro_kinint_load(&s, &b), GRO_KININT_EINVAL);
    b = GRO_KININT_CFG_DEFAULT;
    b.thetb_max_rad_s = v;
    EXPECT_EQ(gro_kinint_load(&s, &b), GRO_KININT_EINVAL);
    n += 3;
  }
  EXPECT_EQ(s.n_rejected_loads, static_cast<uint32_t>(n));
  EXPECT_EQ(s.cfg.rate_max_rad_s, 0.05);  // the rejected loads changed nothing
  EXPECT_EQ(gro_kinint_load(&s, nullptr), GRO_KININT_EINVAL);
}

TEST(GroObcKinint, SeriesIsTheThreeTermTaylorForm) {  // GRO-5.2.3.2-R3, R4, R8
  // Identity, THETA = (0, 0, 0.4): B = 0.2,
  //   S  = 0.5 (1 - 0.04/6 + 0.0016/120) = 0.4966733333...,
  //   CB = 1 - 0.02 + 0.0016/24          = 0.9800666666...,
  // q = (0, 0, 0.4 S, CB), then E = 0.5 (3 - |q|^2). The exact sin/cos differ from the series in
  // the 8th digit (B^6/5040 = 1.3e-8), so a 1e-15 match pins the 3-term form.
  const double s = 0.5 * (1.0 - 0.04 / 6.0 + 0.0016 / 120.0);
  const double cb = 1.0 - 0.02 + 0.0016 / 24.0;
  const double q3 = 0.4 * s, q4 = cb;
  const double e = 0.5 * (3.0 - q3 * q3 - q4 * q4);
  gro_kinint_state_t k = make_kin(kIdQ);
  const double th[3] = {0.0, 0.0, 0.4};
  gro_kinint_cfg_t c = GRO_KININT_CFG_DEFAULT;
  c.rate_max_rad_s = 1.0;
  ASSERT_EQ(gro_kinint_load(&k, &c), GRO_KININT_OK);
  ASSERT_EQ(gro_kinint_step(&k, th, 512u), GRO_KININT_OK);
  EXPECT_EQ(k.epa[0], 0.0);
  EXPECT_EQ(k.epa[1], 0.0);
  EXPECT_NEAR(k.epa[2], e * q3, 1e-15);
  EXPECT_NEAR(k.epa[3], e * q4, 1e-15);
  // ... and it is not the exact rotation to 1e-15 (the test can tell the two apart).
  EXPECT_GT(std::fabs(k.epa[2] / k.epa[3] - std::tan(0.2)), 1e-10);
}

TEST(GroObcKinint, MatchesSeedElementEquations) {  // GRO-5.2.3.2-R5, R6, R7, R8
  testutil::Rng r(61);
  for (int n = 0; n < 2000; ++n) {
    double q[4], th[3];
    random_quat(r, q);
    for (double& t : th) t = r.U(-0.025, 0.025);
    double ref[4] = {q[0], q[1], q[2], q[3]};
    seed_kinint(ref, th);
    gro_kinint_state_t k = make_kin(q);
    ASSERT_EQ(gro_kinint_step(&k, th, 512u), GRO_KININT_OK);
    for (int i = 0; i < 4; ++i) ASSERT_NEAR(k.epa[i], ref[i], 1e-15) << n;  // a few ulp: summation order differs
  }
  // R7: a step that carries q4 through zero: q = 179.9 deg about Z, +0.2 deg -> 180.1 deg, whose q4 < 0
  // before the sign fix; the stored EPA is (0, 0, -sin(179.9/2 deg), cos(179.9/2 deg)) (same rotation).
  double q[4] = {0.0, 0.0, std::sin(179.9 * kDeg / 2), std::cos(179.9 * kDeg / 2)};
  gro_kinint_state_t k = make_kin(q);
  const double th[3] = {0.0, 0.0, 0.2 * kDeg};
  ASSERT_EQ(gro_kinint_step(&k, th, 512u), GRO_KININT_OK);
  EXPECT_GE(k.epa[3], 0.0);
  EXPECT_NEAR(k.epa[2], -std::sin(179.9 * kDeg / 2), 1e-12);
  EXPECT_NEAR(k.epa[3], std::cos(179.9 * kDeg / 2), 1e-12);
}

TEST(GroObcKinint, OldEpaUsedForAllFourIncrements) {  // GRO-5.2.3.2-R5 (digest D V6)
  // An implementation that overwrote EPA1 before computing DA2..DA4 ("in place") would give a
  // different, non-rotation result; the step must equal the exact rotation to 1e-12 (V1).
  double q[4] = {0.3, -0.5, 0.1, 0.0};
  q[3] = std::sqrt(1.0 - q[0] * q[0] - q[1] * q[1] - q[2] * q[2]);
  gro_kinint_state_t k = make_kin(q);
  const double th[3] = {1e-3, -2e-3, 5e-4};
  ASSERT_EQ(gro_kinint_step(&k, th, 512u), GRO_KININT_OK);
  const Eigen::Matrix3d expect = frame_rot(Eigen::Vector3d(th[0], th[1], th[2])) * att(q);
  EXPECT_LT((att(k.epa) - expect).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(GroObcKinint, ConstantRateClosedForm) {  // GRO-5.2.3.2-R3..R8, GRO-5.2.3-R2 (digest D V2, V4)
  // q(t) = q0 (x) [sin(|w| t/2) w/|w|, cos(|w| t/2)] (Hamilton, body-fixed rate). Three cases:
  // 0.1 deg/s about an oblique axis, 1000 x 512 ms (51.2 deg); 2 deg/s (IRU high range) at 256 ms
  // for 2000 steps (1024 deg: q4 changes sign several times and must be flipped back each time);
  // 1 deg/s at 512 ms for 10000 steps.
  struct Case {
    Eigen::Vector3d axis;
    double rate_deg_s;
    uint32_t acsint_ms;
    int steps;
  } cases[] = {{Eigen::Vector3d(1.0, 2.0, -0.5), 0.1, 512u, 1000},
               {Eigen::Vector3d(-0.3, 0.2, 1.0), 2.0, 256u, 2000},
               {Eigen::Vector3d(0.0, 1.0, 0.0), 1.0, 512u, 10000}};
  testutil::Rng r(7);
  for (const Case& c : cases) {
    double q0[4];
    random_quat(r, q0);
    const Eigen::Vector3d u = c.axis.normalized();
    const double w = c.rate_deg_s * kDeg, dt = c.acsint_ms * 1e-3;
    const double th[3] = {u.x() * w * dt, u.y() * w * dt, u.z() * w * dt};
    gro_kinint_state_t k = make_kin(q0);
    double worst = 0.0;
    for (int n = 1; n <= c.steps; ++n) {
      ASSERT_EQ(gro_kinint_step(&k, th, c.acsint_ms), GRO_KININT_OK);
      ASSERT_GE(k.epa[3], 0.0);
      double ref[4];
      from_eig(eig(q0) * Eigen::Quaterniond(Eigen::AngleAxisd(w * dt * n, u)), ref);
      worst = std::max(worst, qdist(k.epa, ref));
      if (std::fabs(ref[3]) > 1e-6) {  // same sign convention -> same four numbers
        for (int i = 0; i < 4; ++i) ASSERT_NEAR(k.epa[i], ref[i], 1e-11) << n;
      }
    }
    // Truncation error per step is O(B^6/5040) <= 4e-16 here; round-off accumulates ~sqrt(N) 1e-16.
    EXPECT_LT(worst, 1e-11) << c.rate_deg_s;
  }
}

TEST(GroObcKinint, NormPreservedOver1e5Steps) {  // GRO-5.2.3.2-R7, R8 (digest D V3)
  testutil::Rng r(99);
  double q0[4];
  random_quat(r, q0);
  gro_kinint_state_t k = make_kin(q0);
  double worst = 0.0;
  for (int n = 0; n < 100000; ++n) {
    double th[3];
    for (double& t : th) t = r.U(-0.029, 0.029);  // |th| <= 0.0503 < 0.1 rad/s * 0.512 s
    ASSERT_EQ(gro_kinint_step(&k, th, 512u), GRO_KININT_OK);
    ASSERT_GE(k.epa[3], 0.0);
    worst = std::max(worst, std::fabs(qnorm(k.epa) - 1.0));
  }
  EXPECT_LT(worst, 1e-13);
  EXPECT_EQ(k.n_step, 100000u);
  EXPECT_EQ(k.n_bad_theta, 0u);
}

TEST(GroObcKinint, NormalisationIsOneNewtonStep) {  // GRO-5.2.3.2-R8
  // |q| = 1 + eps, THETA = 0 (S, CB = 1/2, 1): E = 0.5 (3 - (1+eps)^2) = 1 - eps - eps^2/2, so
  // |q_new| = (1 + eps) E = 1 - 1.5 eps^2 - 0.5 eps^3. eps = 0.004 -> 0.999975968.
  double q[4] = {0.0, 0.0, 0.6 * 1.004, 0.8 * 1.004};
  gro_kinint_propagate(q, kZero3);
  EXPECT_NEAR(qnorm(q), 1.0 - 1.5 * 0.004 * 0.004 - 0.5 * 0.004 * 0.004 * 0.004, 1e-15);
  EXPECT_NEAR(q[2] / q[3], 0.75, 1e-15);  // direction unchanged
}

TEST(GroObcKinint, AttestUpdateAppliedOnceAfterGyroStep) {  // GRO-5.2.3.2-R9, R10, R11, R12
  testutil::Rng r(3);
  double q0[4];
  random_quat(r, q0);
  gro_kinint_state_t k = make_kin(q0);
  const double tb0[3] = {1e-6, -2e-6, 3e-7};
  ASSERT_EQ(gro_kinint_set_bias(&k, tb0), GRO_KININT_OK);

  // UPDATE = 0 (R9): SE is ignored; THETA = 0 leaves EPA and THETB as they were.
  const double se[6] = {0.0, 0.04, 0.0, 2e-7, -1e-7, 5e-8};
  ASSERT_EQ(gro_kinint_set_estimate(&k, se, 0u), GRO_KININT_OK);
  ASSERT_EQ(gro_kinint_step(&k, kZero3, 512u), GRO_KININT_OK);
  EXPECT_LT(qdist(k.epa, q0), 1e-15);
  EXPECT_EQ(k.thetb[0], tb0[0]);
  EXPECT_EQ(k.thetb_changed, 0u);
  EXPECT_EQ(k.n_update, 0u);

  // UPDATE = 1: gyro step by THETA about X, then the correction SE1..3 about Y (non-commuting: the
  // other order differs by about |th||se|/2 = 1e-3 rad). Expected, body-fixed rotations in order:
  // Q = Q0 * R(th) * R(se) (Hamilton).
  ASSERT_EQ(gro_kinint_set_estimate(&k, se, 1u), GRO_KININT_OK);
  EXPECT_EQ(k.update, 1u);
  const double th[3] = {0.05, 0.0, 0.0};
  ASSERT_EQ(gro_kinint_step(&k, th, 512u), GRO_KININT_OK);
  const Eigen::Quaterniond expect = eig(q0) * Eigen::Quaterniond(Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitX())) *
                                    Eigen::Quaterniond(Eigen::AngleAxisd(0.04, Eigen::Vector3d::UnitY()));
  double ref[4];
  from_eig(expect, ref);
  EXPECT_LT(qdist(k.epa, ref), 1e-12);
  const Eigen::Quaterniond wrong = eig(q0) * Eigen::Quaterniond(Eigen::AngleAxisd(0.04, Eigen::Vector3d::UnitY())) *
                                   Eigen::Quaterniond(Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitX()));
  double wr[4];
  from_eig(wrong, wr);
  EXPECT_GT(qdist(k.epa, wr), 1e-3);
  // R11: THETB += SE4..6 exactly; R12: UPDATE = 0.
  for (int i = 0; i < 3; ++i) EXPECT_EQ(k.thetb[i], tb0[i] + se[3 + i]);
  EXPECT_EQ(k.update, 0u);
  EXPECT_EQ(k.thetb_changed, 1u);
  EXPECT_EQ(k.n_update, 1u);

  // Next cycle without a new estimate: nothing is applied again.
  const double q1[4] = {k.epa[0], k.epa[1], k.epa[2], k.epa[3]};
  ASSERT_EQ(gro_kinint_step(&k, kZero3, 512u), GRO_KININT_OK);
  EXPECT_LT(qdist(k.epa, q1), 1e-15);
  EXPECT_EQ(k.thetb[1], tb0[1] + se[4]);
  EXPECT_EQ(k.thetb_changed, 0u);
  EXPECT_EQ(k.n_update, 1u);
}

TEST(GroObcKinint, CorrectionSignRemovesAttitudeError) {  // GRO-5.2.3.2-R10 (digest D sec 2.4.1 sign)
  // psi = SE1..3 is the rotation from the estimated to the true body frame: A_true = R(psi) A_est.
  // After the update the estimate equals the truth (to the second-order series error, 1e-13 here).
  testutil::Rng r(5);
  double qt[4];
  random_quat(r, qt);
  const Eigen::Vector3d psi(3e-4, -2e-4, 5e-4);
  double qe[4];
  quat_of(frame_rot(-psi) * att(qt), qe);  // estimate = truth rotated back by psi
  gro_kinint_state_t k = make_kin(qe);
  const double se[6] = {psi.x(), psi.y(), psi.z(), 0.0, 0.0, 0.0};
  ASSERT_EQ(gro_kinint_set_estimate(&k, se, 1u), GRO_KININT_OK);
  ASSERT_EQ(gro_kinint_step(&k, kZero3, 512u), GRO_KININT_OK);
  EXPECT_LT(qdist(k.epa, qt), 1e-13);
  EXPECT_GT(qdist(qe, qt), 6e-4);
}

TEST(GroObcKinint, BadThetaHeldCountedUpdateStillApplied) {  // GRO-5.2.3.2-R1 (bad input)
  testutil::Rng r(11);
  double q0[4];
  random_quat(r, q0);
  gro_kinint_state_t k = make_kin(q0);
  const double bad[][3] = {{kNaN, 0.0, 0.0}, {0.0, kInf, 0.0}, {0.0, 0.0, -kInf}, {0.0513, 0.0, 0.0}};
  for (const auto& th : bad) {
    EXPECT_EQ(gro_kinint_step(&k, th, 512u), GRO_KININT_EINVAL);
    EXPECT_LT(qdist(k.epa, q0), 1e-15);
    EXPECT_TRUE(std::isfinite(k.epa[0]) && std::isfinite(k.epa[3]));
  }
  EXPECT_EQ(gro_kinint_step(&k, nullptr, 512u), GRO_KININT_EINVAL);
  EXPECT_EQ(k.n_bad_theta, 5u);
  // Limit = rate_max * ACSINT = 0.1 rad/s * 0.512 s = 0.0512 rad (0.0256 rad at 256 ms).
  const double th_ok[3] = {0.0511, 0.0, 0.0};
  EXPECT_EQ(gro_kinint_step(&k, th_ok, 512u), GRO_KININT_OK);
  EXPECT_EQ(gro_kinint_step(&k, th_ok, 256u), GRO_KININT_EINVAL);
  EXPECT_EQ(k.n_bad_theta, 6u);
  // A bad increment does not lose a pending ATTEST update.
  const double q1[4] = {k.epa[0], k.epa[1], k.epa[2], k.epa[3]};
  const double se[6] = {0.0, 0.0, 1e-3, 1e-7, 0.0, 0.0};
  ASSERT_EQ(gro_kinint_set_estimate(&k, se, 1u), GRO_KININT_OK);
  EXPECT_EQ(gro_kinint_step(&k, bad[0], 512u), GRO_KININT_EINVAL);
  EXPECT_NEAR(qdist(k.epa, q1), 1e-3, 1e-12);
  EXPECT_EQ(k.thetb[0], 1e-7);
  EXPECT_EQ(k.n_update, 1u);
}

TEST(GroObcKinint, BadPeriodRejected) {  // GRO-5.2.3.2-R1
  gro_kinint_state_t k = make_kin(kIdQ);
  const double th[3] = {1e-3, 0.0, 0.0};
  for (uint32_t ms : {0u, 128u, 255u, 1024u, 0xFFFFFFFFu}) {
    EXPECT_EQ(gro_kinint_step(&k, th, ms), GRO_KININT_EINVAL);
  }
  EXPECT_EQ(k.n_bad_period, 5u);
  EXPECT_EQ(k.n_step, 0u);
  EXPECT_EQ(k.epa[3], 1.0);
  EXPECT_EQ(gro_kinint_step(nullptr, th, 512u), GRO_KININT_EINVAL);
}

TEST(GroObcKinint, AttitudeLoadsValidated) {  // GRO-5.2.3.2-R13 (DINIT / ground EPA)
  gro_kinint_state_t k;
  gro_kinint_init(&k);
  const double bad[][4] = {{0.0, 0.0, 0.0, 0.0}, {kNaN, 0.0, 0.0, 1.0}, {0.0, 0.0, kInf, 1.0}, {0.0, 0.0, 0.0, 1.5},
                           {0.0, 0.0, 0.0, 0.98}};
  for (const auto& q : bad) EXPECT_EQ(gro_kinint_set_attitude(&k, q), GRO_KININT_EINVAL);
  EXPECT_EQ(gro_kinint_set_attitude(&k, nullptr), GRO_KININT_EINVAL);
  EXPECT_EQ(gro_kinint_set_attitude_f(&k, nullptr), GRO_KININT_EINVAL);
  EXPECT_EQ(k.n_bad_attitude, 7u);
  EXPECT_EQ(k.valid, 0u);
  EXPECT_EQ(k.epa[3], 1.0);
  // Within tolerance: normalised exactly and sign-fixed: (0.6, 0, 0, -0.804) -> (-0.6, 0, 0, 0.804)/1.003.
  const double q[4] = {0.6, 0.0, 0.0, -0.804};
  EXPECT_EQ(gro_kinint_set_attitude(&k, q), GRO_KININT_OK);
  const double n = std::sqrt(0.36 + 0.804 * 0.804);
  EXPECT_NEAR(k.epa[0], -0.6 / n, 1e-16);
  EXPECT_NEAR(k.epa[3], 0.804 / n, 1e-16);
  EXPECT_EQ(k.valid, 1u);
  // App. D float32 DINIT: 90 deg about Z.
  const float qf[4] = {0.0f, 0.0f, 0.70710678f, 0.70710678f};
  EXPECT_EQ(gro_kinint_set_attitude_f(&k, qf), GRO_KININT_OK);
  EXPECT_NEAR(k.epa[2], std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(qnorm(k.epa), 1.0, 1e-15);
}

TEST(GroObcKinint, CorruptedStateRestoredFromLastGood) {  // GRO-5.2.3.2-R8 (bad input: zero / NaN EPA)
  testutil::Rng r(13);
  double q0[4];
  random_quat(r, q0);
  gro_kinint_state_t k = make_kin(q0);
  const double th[3] = {0.0, 0.0, 0.01};
  ASSERT_EQ(gro_kinint_step(&k, th, 512u), GRO_KININT_OK);
  const double good[4] = {k.epa[0], k.epa[1], k.epa[2], k.epa[3]};
  k.epa[0] = k.epa[1] = k.epa[2] = k.epa[3] = 0.0;  // external corruption
  EXPECT_EQ(gro_kinint_step(&k, th, 512u), GRO_KININT_EINVAL);
  EXPECT_EQ(k.n_state_restored, 1u);
  double ref[4] = {good[0], good[1], good[2], good[3]};
  seed_kinint(ref, th);  // propagated from the last good attitude
  EXPECT_LT(qdist(k.epa, ref), 1e-15);
  k.epa[2] = kNaN;
  EXPECT_EQ(gro_kinint_step(&k, th, 512u), GRO_KININT_EINVAL);
  EXPECT_EQ(k.n_state_restored, 2u);
  EXPECT_NEAR(qnorm(k.epa), 1.0, 1e-15);
}

TEST(GroObcKinint, EstimateAndBiasLoadsValidated) {  // GRO-5.2.3.2-R11, R13 (bad input)
  gro_kinint_state_t k = make_kin(kIdQ);
  const double bad_se[][6] = {{kNaN, 0, 0, 0, 0, 0}, {0, 0, 0, 0, kInf, 0}, {0.2, 0, 0, 0, 0, 0},
                              {0, 0, 0, 0, 0, -2e-4}};
  for (const auto& se : bad_se) EXPECT_EQ(gro_kinint_set_estimate(&k, se, 1u), GRO_KININT_EINVAL);
  const double se_ok[6] = {1e-4, 0, 0, 1e-6, 0, 0};
  EXPECT_EQ(gro_kinint_set_estimate(&k, se_ok, 2u), GRO_KININT_EINVAL);
  EXPECT_EQ(gro_kinint_set_estimate(&k, nullptr, 1u), GRO_KININT_EINVAL);
  EXPECT_EQ(k.n_bad_estimate, 6u);
  EXPECT_EQ(k.update, 0u);

  const double bad_b[][3] = {{kNaN, 0, 0}, {0, 1.1e-3, 0}, {0, 0, -kInf}};
  for (const auto& b : bad_b) EXPECT_EQ(gro_kinint_set_bias(&k, b), GRO_KININT_EINVAL);
  EXPECT_EQ(gro_kinint_set_bias(&k, nullptr), GRO_KININT_EINVAL);
  EXPECT_EQ(k.n_bad_bias, 4u);
  EXPECT_EQ(k.thetb[1], 0.0);

  // An estimate that would push THETB past thetb_max (1e-3) is refused whole at application:
  // 9.9e-4 + 5e-5 = 1.04e-3. EPA is not corrected either; UPDATE is consumed.
  const double b0[3] = {9.9e-4, 0.0, 0.0};
  ASSERT_EQ(gro_kinint_set_bias(&k, b0), GRO_KININT_OK);
  const double se_big[6] = {1e-3, 0, 0, 5e-5, 0, 0};
  ASSERT_EQ(gro_kinint_set_estimate(&k, se_big, 1u), GRO_KININT_OK);
  EXPECT_EQ(gro_kinint_step(&k, kZero3, 512u), GRO_KININT_EINVAL);
  EXPECT_EQ(k.thetb[0], 9.9e-4);
  EXPECT_EQ(k.epa[0], 0.0);
  EXPECT_EQ(k.update, 0u);
  EXPECT_EQ(k.n_bad_estimate, 7u);
  EXPECT_EQ(k.n_update, 0u);
}

TEST(GroObcKinint, ScheduleRateAndOrder) {  // GRO-5.2.3.2-R1, R2, GRO-5.2.3.3-R1, R2, GRO-5.2.3.1.2-R2, GRO-5.2.3.1.3-R2, GRO-5.2.3.1.4-R3, GRO-5.2.3.1.5-R3
  // 512 ms = 4 minor frames of 128 ms in modes 1..5; 256 ms = 2 frames in modes 6 (TMM), 7 (VCM).
  for (uint8_t m = 1; m <= 5; ++m) {
    EXPECT_EQ(gro_sched_period(GRO_F_KININT, m), 4u) << int(m);
    EXPECT_EQ(gro_sched_period(GRO_F_ATTERR, m), 4u) << int(m);
  }
  for (uint8_t m = 6; m <= 7; ++m) {
    EXPECT_EQ(gro_sched_period(GRO_F_KININT, m), 2u) << int(m);
    EXPECT_EQ(gro_sched_period(GRO_F_ATTERR, m), 2u) << int(m);
  }
  // Row order is execution order: GYRODAT (GYROCOMP) < KININT < ATTEST < ATTERR < the control laws, ANTCON.
  EXPECT_LT(GRO_F_GYRODAT, GRO_F_KININT);
  EXPECT_LT(GRO_F_KININT, GRO_F_ATTEST);
  EXPECT_LT(GRO_F_ATTEST, GRO_F_ATTERR);
  for (enum gro_func f : {GRO_F_HLTCON, GRO_F_LLTCON, GRO_F_WHECON, GRO_F_ANTCON}) EXPECT_LT(GRO_F_ATTERR, f);
}

// Module shape (issue 12): gro_kinint_cfg_default gives the const default (rate_max 0.1 rad/s, se_att_max 0.1 rad,
// se_bias_max 1e-4 rad/s, thetb_max 1e-3 rad/s, qnorm_tol 0.01), which the validated load accepts; a NaN
// se_bias_max and rate_max = 2 rad/s (> the 1 rad/s limit) are rejected whole, the active table kept, counted.
// GRO-5.2.3.2-R1 (bad increment bound), GRO-5.2.3.2-R11 (estimate bound).
TEST(GroObcKinint, CfgDefaultAndValidatedLoad) {
  gro_kinint_state_t s;
  gro_kinint_init(&s);
  gro_kinint_cfg_t c;
  gro_kinint_cfg_default(&c);
  EXPECT_EQ(c.rate_max_rad_s, 0.1);
  EXPECT_EQ(c.se_att_max_rad, 0.1);
  EXPECT_EQ(c.se_bias_max_rad_s, 1e-4);
  EXPECT_EQ(c.thetb_max_rad_s, 1e-3);
  EXPECT_EQ(c.qnorm_tol, 0.01);
  EXPECT_EQ(gro_kinint_cfg_check(&c), GRO_KININT_OK);
  EXPECT_EQ(gro_kinint_load(&s, &c), GRO_KININT_OK);
  gro_kinint_cfg_t bad = c;
  bad.se_bias_max_rad_s = kNaN;
  EXPECT_EQ(gro_kinint_cfg_check(&bad), GRO_KININT_EINVAL);
  EXPECT_EQ(gro_kinint_load(&s, &bad), GRO_KININT_EINVAL);
  bad = c;
  bad.rate_max_rad_s = 2.0;
  EXPECT_EQ(gro_kinint_cfg_check(&bad), GRO_KININT_EINVAL);
  EXPECT_EQ(gro_kinint_load(&s, &bad), GRO_KININT_EINVAL);
  EXPECT_EQ(s.n_rejected_loads, 2u);
  EXPECT_EQ(s.cfg.rate_max_rad_s, 0.1);
  gro_kinint_cfg_default(nullptr);  // ignored
}

}  // namespace
