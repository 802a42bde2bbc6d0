// GRO OBC ATTEST filter core (fsw/gro/obc/attdet/gro_attest.[ch]), seed Sec 5.2.3.4, digest D sec 2.4.
// The sensor selection and the star-identification bookkeeping are gro_attmeas's (test_gro_attmeas.cpp).
// Reference values: the seed's closed forms written out by hand, and an independent Eigen Kalman filter
// (P' = Phi P Phi^T + Q; K = P H^T (H P H^T + R)^-1; P+ = (I - K H) P) built in this file.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <random>

extern "C" {
#include "gro_attest.h"
}

namespace {

using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Storage form (columnwise 3x3 blocks) -> Eigen, written independently of gro_attest_cov6.
Mat6 getP(const gro_attest_state_t& s) {
  Mat6 p;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      p(r, c) = s.pm11[r + 3 * c];
      p(r, c + 3) = s.pm12[r + 3 * c];
      p(c + 3, r) = s.pm12[r + 3 * c];
      p(r + 3, c + 3) = s.pm22[r + 3 * c];
    }
  }
  return p;
}

void setP(gro_attest_state_t& s, const Mat6& p) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      s.pm11[r + 3 * c] = p(r, c);
      s.pm12[r + 3 * c] = p(r, c + 3);
      s.pm22[r + 3 * c] = p(r + 3, c + 3);
    }
  }
}

// Random SPD covariance at filter-like scales: attitude ~1e-8 rad^2, drift ~1e-14 (rad/s)^2.
Mat6 randomP(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Mat6 a;
  for (int i = 0; i < 36; ++i) a.data()[i] = n(rng);
  Mat6 m = a * a.transpose() + 0.5 * Mat6::Identity();
  Vec6 sc;
  sc << 1e-4, 1e-4, 1e-4, 1e-7, 1e-7, 1e-7;
  Mat6 p = sc.asDiagonal() * m * sc.asDiagonal();
  return 0.5 * (p + p.transpose());
}

// Seed R9/R10 in matrix form: Phi = [[I, -TP I], [0, I]], Q = [[p1 I, p3 I], [p3 I, p2 I]] per axis.
void phiQ(double tp, const double vg[3], const double vr[3], Mat6& phi, Mat6& q) {
  phi.setIdentity();
  q.setZero();
  for (int i = 0; i < 3; ++i) {
    phi(i, i + 3) = -tp;
    q(i, i) = vg[i] * tp + vr[i] * tp * tp * tp / 3.0;
    q(i, i + 3) = q(i + 3, i) = -vr[i] * tp * tp / 2.0;
    q(i + 3, i + 3) = vr[i] * tp;
  }
}

double relErr(const Mat6& a, const Mat6& b) { return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff(); }

gro_attest_input_t goodInput(double tu) {
  gro_attest_input_t in{};
  for (int i = 0; i < 2; ++i) {
    in.fhha[i] = 10.0;
    in.fhva[i] = -5.0;
    in.fhm[i] = 300;
    in.fht[i] = 20;
    in.ivasd[i] = 1;
    in.ocstat[i] = 0;
  }
  in.epa[3] = 1.0;
  in.be[0] = 0.2;
  in.md[1] = 3.0;
  in.grop[0] = 6828.0;
  in.grov[1] = 7.6;
  in.w[2] = 1e-4;
  in.sunprs = 1;
  in.hn = 1;
  in.ta = 0.1;
  in.tb = -0.2;
  in.si[0] = 1.0;
  in.ve[1] = 29.8;
  in.tu = tu;
  return in;
}

class GroObcAttest : public ::testing::Test {
 protected:
  void SetUp() override { gro_attest_init(&s); }
  gro_attest_state_t s{};
};

// ------------------------------------------------------------------------------ config / init

TEST_F(GroObcAttest, DefaultsValidAndLoadRejectsBadSets) {
  gro_attest_cfg_t c;
  gro_attest_cfg_default(&c);
  EXPECT_EQ(gro_attest_cfg_check(&c), GRO_ATTEST_CFG_OK);
  // Defaults traced to the sensor specs (Sec 1.2.1): PG0 = (0.1"/s)^2, VG = sigma_v^2 with 3.16e-7 rad/sqrt(s).
  EXPECT_NEAR(c.pg0, std::pow(0.1 * 4.84813681109536e-6, 2), 1e-17);
  EXPECT_DOUBLE_EQ(c.tpsnom, 32.768);

  struct Bad {
    void (*mut)(gro_attest_cfg_t&);
    gro_attest_cfg_status_t want;
  };
  const Bad bad[] = {
      {[](gro_attest_cfg_t& x) { x.pa0 = kNaN; }, GRO_ATTEST_CFG_PA0},
      {[](gro_attest_cfg_t& x) { x.pa0 = 0.0; }, GRO_ATTEST_CFG_PA0},
      {[](gro_attest_cfg_t& x) { x.pg0 = -1e-14; }, GRO_ATTEST_CFG_PG0},
      {[](gro_attest_cfg_t& x) { x.vg[1] = -1e-14; }, GRO_ATTEST_CFG_VG},
      {[](gro_attest_cfg_t& x) { x.vr[2] = kInf; }, GRO_ATTEST_CFG_VR},
      {[](gro_attest_cfg_t& x) { x.tpsnom = 0.0; }, GRO_ATTEST_CFG_TPSNOM},
      {[](gro_attest_cfg_t& x) { x.tpd = 40.0; }, GRO_ATTEST_CFG_TPD},
      {[](gro_attest_cfg_t& x) { x.tpmax = 1e9; }, GRO_ATTEST_CFG_TPMAX},
      {[](gro_attest_cfg_t& x) { x.tfmod = 100.0; }, GRO_ATTEST_CFG_TFMOD},
      {[](gro_attest_cfg_t& x) { x.st[2] = 2; }, GRO_ATTEST_CFG_FLAG},
      {[](gro_attest_cfg_t& x) { x.aeoff = 7; }, GRO_ATTEST_CFG_FLAG},
      // MAXFOV / NFOVO are the owner's (gro_attmeas): ConfigLoadValidation there
  };
  for (const auto& b : bad) {
    gro_attest_cfg_t x = c;
    x.vg[0] = 5e-14;  // marker: must not become active
    b.mut(x);
    EXPECT_EQ(gro_attest_load(&s, &x), b.want);
    EXPECT_DOUBLE_EQ(s.cfg.vg[0], c.vg[0]);
  }
  EXPECT_EQ(s.n_load_rejected, sizeof(bad) / sizeof(bad[0]));
  EXPECT_EQ(gro_attest_load(&s, nullptr), GRO_ATTEST_CFG_NULL);
  c.vg[0] = 5e-14;
  EXPECT_EQ(gro_attest_load(&s, &c), GRO_ATTEST_CFG_OK);
  EXPECT_DOUBLE_EQ(s.cfg.vg[0], 5e-14);
  EXPECT_EQ(s.n_load_ok, 1u);
}

// GRO-5.2.3.4-R1: ATTEST in SM, NPM, SRPM, SHM only.
TEST_F(GroObcAttest, R1_ModeGating) {
  for (int m = 0; m <= 10; ++m) {
    const bool want = (m == 1 || m == 2 || m == 4 || m == 5);
    EXPECT_EQ(gro_attest_mode_runs(m) != 0, want) << m;
  }
}

// GRO-5.2.3.4-R6, R7, R9, R10 (V13): first cycle after FLTINIT; hand values of W and of P.
TEST_F(GroObcAttest, R6_R7_R9_R10_FirstCycleHandValues) {
  gro_attest_cfg_t c = s.cfg;
  const double vg[3] = {1e-13, 2e-13, 4e-13};
  const double vr[3] = {1e-21, 3e-21, 5e-21};
  for (int i = 0; i < 3; ++i) {
    c.vg[i] = vg[i];
    c.vr[i] = vr[i];
  }
  ASSERT_EQ(gro_attest_load(&s, &c), GRO_ATTEST_CFG_OK);
  gro_attest_input_t in = goodInput(5000.0);
  ASSERT_EQ(gro_attest_begin(&s, &in), GRO_ATTEST_RUN);
  EXPECT_EQ(s.fltinit, 0);
  EXPECT_EQ(s.n_init, 1u);
  EXPECT_EQ(s.init_done, 1);  // the caller resets gro_attmeas' NFAIL, LSTID, NFOV, FSS (its ResetR6)
  const double tp = 32.768;  // TUS = TU - TPSNOM, so TP = TPSNOM
  EXPECT_DOUBLE_EQ(s.tp, tp);
  EXPECT_DOUBLE_EQ(s.tps, tp);
  EXPECT_DOUBLE_EQ(s.tus, 5000.0);
  // STM: F11 = F22 = F33 = 1, F14 = F25 = F36 = -TP, others 0.
  for (int k = 0; k < 9; ++k) {
    EXPECT_DOUBLE_EQ(s.fm11[k], (k % 4 == 0) ? 1.0 : 0.0);
    EXPECT_DOUBLE_EQ(s.fm12[k], (k % 4 == 0) ? -tp : 0.0);
  }
  // W111 = VG_X TP + VR_X TP^3/3 = 1e-13*32.768 + 1e-21*35184.372/3 = 3.2768e-12 + 1.1728e-17
  EXPECT_NEAR(s.w11[0], 3.2768e-12 + 1e-21 * 35184.372088832 / 3.0, 1e-14 * s.w11[0]);
  EXPECT_NEAR(s.w11[3], 2e-13 * tp + 3e-21 * 35184.372088832 / 3.0, 1e-14 * s.w11[3]);
  EXPECT_NEAR(s.w11[5], 4e-13 * tp + 5e-21 * 35184.372088832 / 3.0, 1e-14 * s.w11[5]);
  EXPECT_EQ(s.w11[1], 0.0);
  EXPECT_EQ(s.w11[2], 0.0);
  EXPECT_EQ(s.w11[4], 0.0);
  // W121 = -VR_X TP^2/2 = -1e-21 * 1073.741824 / 2
  EXPECT_NEAR(s.w12[0], -1e-21 * 1073.741824 / 2.0, 1e-32);
  EXPECT_NEAR(s.w12[4], -3e-21 * 1073.741824 / 2.0, 3e-32);
  EXPECT_NEAR(s.w22[2], 5e-21 * tp, 1e-32);
  // P after one propagation from diag(PA0, PG0), per axis (hand): P11 = PA0 + TP^2 PG0 + W11,
  // P12 = -TP PG0 + W12, P22 = PG0 + VR TP.
  for (int i = 0; i < 3; ++i) {
    const double p11 = c.pa0 + tp * tp * c.pg0 + vg[i] * tp + vr[i] * tp * tp * tp / 3.0;
    EXPECT_NEAR(s.pm11[4 * i], p11, 1e-15 * p11);
    EXPECT_NEAR(s.pm12[4 * i], -tp * c.pg0 - vr[i] * tp * tp / 2.0, 1e-24);
    EXPECT_NEAR(s.pm22[4 * i], c.pg0 + vr[i] * tp, 1e-28);
  }
  // next cycle: no init
  in.tu += 32.768;
  ASSERT_EQ(gro_attest_begin(&s, &in), GRO_ATTEST_RUN);
  EXPECT_EQ(s.init_done, 0);
  EXPECT_EQ(s.n_init, 1u);
}

// GRO-5.2.3.4-R11 (V12): element algorithm A-3 = Phi P Phi^T + Q (Eigen), symmetric copies bit-exact.
TEST_F(GroObcAttest, R11_PropagationEqualsMatrixForm) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> utp(1.0, 600.0);
  gro_attest_input_t in = goodInput(100.0);
  ASSERT_EQ(gro_attest_begin(&s, &in), GRO_ATTEST_RUN);
  for (int trial = 0; trial < 200; ++trial) {
    const Mat6 p0 = randomP(rng);
    setP(s, p0);
    const double tp = utp(rng);
    s.tus = in.tu;
    in.tu += tp;
    ASSERT_EQ(gro_attest_begin(&s, &in), GRO_ATTEST_RUN);
    Mat6 phi, q;
    phiQ(tp, s.cfg.vg, s.cfg.vr, phi, q);
    const Mat6 want = phi * p0 * phi.transpose() + q;
    EXPECT_LT(relErr(getP(s), want), 1e-13) << trial;
    for (const double* b : {s.pm11, s.pm22}) {
      EXPECT_EQ(b[1], b[3]);
      EXPECT_EQ(b[2], b[6]);
      EXPECT_EQ(b[5], b[7]);
    }
  }
}

// GRO-5.2.3.4-R11: the element algorithm with a general FM11 (not identity) still equals Phi P Phi^T + Q.
TEST_F(GroObcAttest, R11_PropagationGeneralStm) {
  std::mt19937 rng(12);
  gro_attest_input_t in = goodInput(100.0);
  ASSERT_EQ(gro_attest_begin(&s, &in), GRO_ATTEST_RUN);
  const Mat6 p0 = randomP(rng);
  setP(s, p0);
  // Rotation about (1,2,3)/|.| by 0.3 rad as FM11, a full FM12; TPS = TP so A-2 reuses them (R8).
  const Eigen::Matrix3d f11 = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  Eigen::Matrix3d f12;
  f12 << -30, 0.5, 0.1, -0.2, -31, 0.3, 0.4, -0.6, -33;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      s.fm11[r + 3 * c] = f11(r, c);
      s.fm12[r + 3 * c] = f12(r, c);
    }
  Mat6 phi = Mat6::Identity();
  phi.block<3, 3>(0, 0) = f11;
  phi.block<3, 3>(0, 3) = f12;
  Mat6 q = Mat6::Zero();
  for (int i = 0; i < 3; ++i) {  // the cached W of the first cycle
    q(i, i + 3) = q(i + 3, i) = s.w12[4 * i];
    q(i + 3, i + 3) = s.w22[i];
  }
  q(0, 0) = s.w11[0];
  q(1, 1) = s.w11[3];
  q(2, 2) = s.w11[5];
  s.tus = in.tu;
  in.tu += s.tps;
  const uint32_t n_stm = s.n_stm;
  ASSERT_EQ(gro_attest_begin(&s, &in), GRO_ATTEST_RUN);
  EXPECT_EQ(s.n_stm, n_stm);
  EXPECT_LT(relErr(getP(s), phi * p0 * phi.transpose() + q), 1e-13);
}

// GRO-5.2.3.4-R8 (V14): |TP - TPS| <= TPD keeps FM/W/TPS; beyond, recompute and TPS = TP.
TEST_F(GroObcAttest, R8_StmCache) {
  gro_attest_input_t in = goodInput(0.0);
  ASSERT_EQ(gro_attest_begin(&s, &in), GRO_ATTEST_RUN);
  EXPECT_EQ(s.n_stm, 1u);
  const double tps = s.tps;
  const double w111 = s.w11[0];
  in.tu += 32.768 + 0.05;  // TP - TPS = TPD/2
  ASSERT_EQ(gro_attest_begin(&s, &in), GRO_ATTEST_RUN);
  EXPECT_EQ(s.n_stm, 1u);
  EXPECT_DOUBLE_EQ(s.tps, tps);
  EXPECT_DOUBLE_EQ(s.w11[0], w111);
  EXPECT_DOUBLE_EQ(s.fm12[0], -tps);
  in.tu += 32.768 + 0.2;  // TP - TPS = 2 TPD
  ASSERT_EQ(gro_attest_begin(&s, &in), GRO_ATTEST_RUN);
  EXPECT_EQ(s.n_stm, 2u);
  EXPECT_NEAR(s.tps, 32.968, 1e-9);
  EXPECT_NEAR(s.fm12[4], -32.968, 1e-9);
}

// ----------------------------------------------------------------------------- gain / update

// GRO-5.2.3.4-R36, R37, R40: one scalar pass = textbook Kalman update (Eigen), for the seed's h = (H, 0)
// and for a general 6-element h.
TEST_F(GroObcAttest, R36_R37_R40_ScalarPassEqualsKalman) {
  std::mt19937 rng(36);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Mat6 p0 = randomP(rng);
    setP(s, p0);
    Vec6 h;
    for (int i = 0; i < 6; ++i) h(i) = n(rng);
    if (trial % 2 == 0) h.tail<3>().setZero();  // the seed's measurement models
    else h.tail<3>() *= 1e3;                    // general sensitivity on the drift states
    const double z = 1e-5 * n(rng);
    const double r = 2.35e-9;
    double hh[6];
    for (int i = 0; i < 6; ++i) hh[i] = h(i);
    ASSERT_EQ(gro_attest_scalar_pass(&s, 1, hh, z, r, 1), GRO_ATTEST_UPD_OK);
    const double uu = h.dot(p0 * h) + r;
    const Vec6 k = p0 * h / uu;
    const Mat6 pw = (Mat6::Identity() - k * h.transpose()) * p0;
    const Vec6 se = k * z;
    EXPECT_NEAR(s.u, uu, 1e-14 * uu);
    for (int i = 0; i < 6; ++i) {
      EXPECT_NEAR(s.k[i], k(i), 1e-12 * k.cwiseAbs().maxCoeff()) << trial;
      EXPECT_NEAR(s.se[i], se(i), 1e-12 * se.cwiseAbs().maxCoeff() + 1e-300) << trial;
    }
    EXPECT_LT(relErr(getP(s), 0.5 * (pw + pw.transpose())), 1e-10) << trial;
    EXPECT_EQ(s.pass, 1);
  }
}

// GRO-5.2.3.4-R35, R38, R41 (V15): pass 1 then pass 2 = batch 2x2 update with diagonal R.
TEST_F(GroObcAttest, R35_R38_R41_TwoPassesEqualBatch) {
  std::mt19937 rng(35);
  std::normal_distribution<double> n(0.0, 1.0);
  gro_attest_input_t in = goodInput(0.0);
  for (int trial = 0; trial < 100; ++trial) {
    in.tu += 32.768;
    ASSERT_EQ(gro_attest_begin(&s, &in), GRO_ATTEST_RUN);
    const Mat6 p0 = randomP(rng);
    setP(s, p0);
    gro_attest_meas_t m{};
    Eigen::Matrix<double, 2, 6> hm = Eigen::Matrix<double, 2, 6>::Zero();
    for (int i = 0; i < 3; ++i) {
      m.h1[i] = hm(0, i) = n(rng);
      m.h2[i] = hm(1, i) = n(rng);
    }
    m.z1 = 1e-5 * n(rng);
    m.z2 = 1e-5 * n(rng);
    m.r1 = 2.35e-9;
    m.r2 = 5.29e-9;
    ASSERT_EQ(gro_attest_update(&s, GRO_ATTEST_FHST1, &m), GRO_ATTEST_UPD_OK);
    Eigen::Matrix2d rm = Eigen::Matrix2d::Zero();
    rm(0, 0) = m.r1;
    rm(1, 1) = m.r2;
    const Eigen::Matrix<double, 6, 2> k = p0 * hm.transpose() * (hm * p0 * hm.transpose() + rm).inverse();
    const Vec6 x = k * Eigen::Vector2d(m.z1, m.z2);
    const Mat6 pw = (Mat6::Identity() - k * hm) * p0;
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(s.se[i], x(i), 1e-9 * x.cwiseAbs().maxCoeff()) << trial;
    EXPECT_LT(relErr(getP(s), 0.5 * (pw + pw.transpose())), 1e-9) << trial;
    EXPECT_EQ(s.pass, 2);
    EXPECT_EQ(s.update, 1);  // R39: UPDATE = IENUPD = 1
    EXPECT_EQ(s.vsd, 1);
  }
}

// GRO-5.2.3.4-R36, R37, R40: hand-derived scalar case, h = (1,0,0,0,0,0), P per axis a, c, g.
TEST_F(GroObcAttest, R36_HandDerivedScalar) {
  // P11 = diag(a), P12 = diag(c), P22 = diag(g); a = 4e-8, c = -2e-10, g = 1e-12, R = 1e-8, Z = 5e-5.
  // U = a + R = 5e-8; K1 = a/U = 0.8; K4 = c/U = -4e-3; SE1 = 4e-5; SE4 = -2e-7.
  // PM111 = a - a^2/U = 8e-9; PM121 = c - a c/U = -4e-11; PM221 = g - c^2/U = 1e-12 - 8e-13 = 2e-13.
  Mat6 p = Mat6::Zero();
  for (int i = 0; i < 3; ++i) {
    p(i, i) = 4e-8;
    p(i, i + 3) = p(i + 3, i) = -2e-10;
    p(i + 3, i + 3) = 1e-12;
  }
  setP(s, p);
  const double h[6] = {1, 0, 0, 0, 0, 0};
  ASSERT_EQ(gro_attest_scalar_pass(&s, 1, h, 5e-5, 1e-8, 1), GRO_ATTEST_UPD_OK);
  EXPECT_NEAR(s.u, 5e-8, 1e-22);
  EXPECT_NEAR(s.k[0], 0.8, 1e-14);
  EXPECT_NEAR(s.k[3], -4e-3, 1e-16);
  EXPECT_NEAR(s.se[0], 4e-5, 1e-19);
  EXPECT_NEAR(s.se[3], -2e-7, 1e-21);
  EXPECT_EQ(s.se[1], 0.0);
  EXPECT_NEAR(s.pm11[0], 8e-9, 1e-22);
  EXPECT_NEAR(s.pm12[0], -4e-11, 1e-24);
  EXPECT_NEAR(s.pm22[0], 2e-13, 1e-26);
  EXPECT_DOUBLE_EQ(s.pm11[4], 4e-8);  // other axes untouched
  // pass 2 with the same h and Z2 = SE1 = 4e-5: innovation Z2 - H.SE = 0 -> SE unchanged (R38)
  ASSERT_EQ(gro_attest_scalar_pass(&s, 2, h, 4e-5, 1e-8, 1), GRO_ATTEST_UPD_OK);
  EXPECT_NEAR(s.se[0], 4e-5, 1e-19);
  EXPECT_NEAR(s.se[3], -2e-7, 1e-21);
  // P111 = 8e-9 - (8e-9)^2 / 1.8e-8 = 8e-9 * 1e-8 / 1.8e-8 = 4.4444e-9
  EXPECT_NEAR(s.pm11[0], 8e-9 / 1.8, 1e-22);
}

// GRO-5.2.3.4-R2, R11, R40 (V16): 3000 cycles of propagate + two-pass update stay symmetric, PD, and equal
// to an independent Eigen filter run alongside; each update never increases a diagonal element.
TEST_F(GroObcAttest, R2_LongRunMatchesReferenceAndStaysPD) {
  std::mt19937 rng(2);
  std::normal_distribution<double> n(0.0, 1.0);
  gro_attest_input_t in = goodInput(1000.0);
  Mat6 pref = Mat6::Zero();
  for (int i = 0; i < 3; ++i) {
    pref(i, i) = s.cfg.pa0;
    pref(i + 3, i + 3) = s.cfg.pg0;
  }
  Mat6 phi, q;
  phiQ(s.cfg.tpsnom, s.cfg.vg, s.cfg.vr, phi, q);
  // tracker axes of two FHSTs 45 deg either side of -X (Sec 1.2.1.1)
  const Eigen::Vector3d zt[2] = {Eigen::Vector3d(-1, 1, 0).normalized(), Eigen::Vector3d(-1, -1, 0).normalized()};
  for (int cyc = 0; cyc < 3000; ++cyc) {
    ASSERT_EQ(gro_attest_begin(&s, &in), GRO_ATTEST_RUN);
    pref = phi * pref * phi.transpose() + q;
    // the trackers alternate as gro_attmeas selects them when both give data (R14, its AlternatesR14)
    const gro_attest_sensor_t sen = (cyc % 2 == 0) ? GRO_ATTEST_FHST1 : GRO_ATTEST_FHST2;
    ASSERT_TRUE(sen == GRO_ATTEST_FHST1 || sen == GRO_ATTEST_FHST2);
    const Eigen::Vector3d z = zt[sen];
    const Eigen::Vector3d x = Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d y = z.cross(x);
    // star near the boresight: LS = z + small offsets
    const Eigen::Vector3d ls = (z + 0.02 * n(rng) * x + 0.02 * n(rng) * y).normalized();
    gro_attest_meas_t m{};
    const Eigen::Vector3d h1 = x.cross(ls), h2 = y.cross(ls);
    for (int i = 0; i < 3; ++i) {
      m.h1[i] = h1(i);
      m.h2[i] = h2(i);
    }
    m.z1 = 4.8e-5 * n(rng);
    m.z2 = 4.8e-5 * n(rng);
    m.r1 = m.r2 = 2.35e-9;
    const Mat6 before = getP(s);
    ASSERT_EQ(gro_attest_update(&s, sen, &m), GRO_ATTEST_UPD_OK) << cyc;
    for (int k = 0; k < 2; ++k) {
      Vec6 hv = Vec6::Zero();
      hv.head<3>() = (k == 0) ? h1 : h2;
      const double rr = 2.35e-9;
      const Vec6 kk = pref * hv / (hv.dot(pref * hv) + rr);
      pref = pref - kk * (pref * hv).transpose();
      pref = 0.5 * (pref + pref.transpose());
    }
    const Mat6 after = getP(s);
    for (int i = 0; i < 6; ++i) EXPECT_LE(after(i, i), before(i, i));
    ASSERT_TRUE(gro_attest_cov_pd(&s)) << cyc;
    ASSERT_LT(relErr(after, pref), 1e-8) << cyc;
    ASSERT_EQ(gro_attest_take(&s, m.h1), 1);
    in.tu += 32.768;
  }
  // sensors alternated (R14: the other FHST has gone longer without an update)
  EXPECT_EQ(s.n_updates, 3000u);
  EXPECT_EQ(s.n_not_pd, 0u);
  // steady state well below PA0: sigma_att < 10" per axis
  const Mat6 p = getP(s);
  for (int i = 0; i < 3; ++i) EXPECT_LT(std::sqrt(p(i, i)), 10 * 4.848e-6);
}

// ------------------------------------------------------------------- selection, flags, counters

// GRO-5.2.3.4-R13, R14, R44 (the filter's side; the selection order is gro_attmeas's: its
// SelectionOrderTwoFhstsR13R14 and SelectionOrderFssAndOneFhstR13R14): the measurement of whichever sensor
// was selected (FHST1, FHST2, FSS) is taken while a cycle is open; neither valid -> the cycle ends with no
// update (counted), and a late measurement is refused.
TEST_F(GroObcAttest, R13_R14_MeasurementOfTheSelectedSensor) {
  gro_attest_input_t in = goodInput(0.0);
  gro_attest_meas_t m{};
  m.h1[0] = 1.0;
  m.h2[1] = 1.0;
  m.r1 = m.r2 = 2.35e-9;
  ASSERT_EQ(gro_attest_begin(&s, &in), GRO_ATTEST_RUN);
  ASSERT_EQ(gro_attest_update(&s, GRO_ATTEST_FHST1, &m), GRO_ATTEST_UPD_OK);
  EXPECT_EQ(s.vsd, 1);
  EXPECT_EQ(gro_attest_update(&s, GRO_ATTEST_FHST2, &m), GRO_ATTEST_UPD_BADSENSOR);  // one per cycle
  // next cycle: FHST2 (TRY 2 after the preferred one had no valid data)
  in.tu += 32.768;
  ASSERT_EQ(gro_attest_begin(&s, &in), GRO_ATTEST_RUN);
  EXPECT_EQ(s.vsd, 0);
  ASSERT_EQ(gro_attest_update(&s, GRO_ATTEST_FHST2, &m), GRO_ATTEST_UPD_OK);
  // third cycle: neither valid
  EXPECT_EQ(gro_attest_take(&s, m.h1), 1);
  m.h1[0] = 1.0;
  in.tu += 32.768;
  ASSERT_EQ(gro_attest_begin(&s, &in), GRO_ATTEST_RUN);
  gro_attest_end_nomeas(&s);
  EXPECT_EQ(s.n_nomeas, 1u);
  EXPECT_EQ(s.update, 0);
  EXPECT_EQ(s.vsd, 0);
  EXPECT_EQ(gro_attest_update(&s, GRO_ATTEST_FHST1, &m), GRO_ATTEST_UPD_BADSENSOR);  // cycle over
  // ST1 = 0 (FSS + FHST(pointer)): the FSS measurement goes through the same two passes
  gro_attest_cfg_t c = s.cfg;
  c.st[0] = 0;
  ASSERT_EQ(gro_attest_load(&s, &c), GRO_ATTEST_CFG_OK);
  m.h1[0] = 0.0;
  m.h1[2] = 1.0;
  m.h2[1] = 0.0;
  m.h2[0] = 1.0;
  m.r1 = m.r2 = 1.1e-7;
  in.tu += 32.768;
  ASSERT_EQ(gro_attest_begin(&s, &in), GRO_ATTEST_RUN);
  ASSERT_EQ(gro_attest_update(&s, GRO_ATTEST_FSS, &m), GRO_ATTEST_UPD_OK);
  EXPECT_EQ(s.update, 1);
  EXPECT_EQ(s.pass, 2);
}

// GRO-5.2.3.4-R13, R39, R40 (V17): an inhibited sensor (ST2 = 1 for FHST1): SE computed, P unchanged,
// UPDATE = 0; the turn still passes to the other sensor.
TEST_F(GroObcAttest, R13_R39_InhibitedSensor) {
  gro_attest_cfg_t c = s.cfg;
  c.st[1] = 1;
  ASSERT_EQ(gro_attest_load(&s, &c), GRO_ATTEST_CFG_OK);
  gro_attest_input_t in = goodInput(0.0);
  ASSERT_EQ(gro_attest_begin(&s, &in), GRO_ATTEST_RUN);
  const Mat6 before = getP(s);
  gro_attest_meas_t m{};
  m.h1[0] = 1.0;
  m.h2[1] = 1.0;
  m.z1 = 1e-4;
  m.z2 = -1e-4;
  m.r1 = m.r2 = 2.35e-9;
  ASSERT_EQ(gro_attest_update(&s, GRO_ATTEST_FHST1, &m), GRO_ATTEST_UPD_OK);
  EXPECT_EQ(s.ienupd, 0);
  EXPECT_EQ(s.update, 0);
  EXPECT_TRUE(getP(s) == before);
  // SE1 = P11 Z1 / (P11 + R) with the un-updated P (hand)
  EXPECT_NEAR(s.se[0], before(0, 0) * 1e-4 / (before(0, 0) + 2.35e-9), 1e-16);
  EXPECT_NEAR(s.se[1], -before(1, 1) * 1e-4 / (before(1, 1) + 2.35e-9), 1e-16);
  EXPECT_EQ(s.n_inhibited, 1u);  // the turn still passes to FHST2: gro_attmeas' SelectionOrderTwoFhstsR13R14
  double se[6];
  EXPECT_EQ(gro_attest_take(&s, se), 0);
  EXPECT_EQ(se[0], 0.0);
}

// GRO-5.2.3.4-R3, R43: KININT takes SE1..6 once; UPDATE cleared.
TEST_F(GroObcAttest, R3_TakeClearsUpdate) {
  gro_attest_input_t in = goodInput(0.0);
  ASSERT_EQ(gro_attest_begin(&s, &in), GRO_ATTEST_RUN);
  gro_attest_meas_t m{};
  m.h1[0] = 1.0;
  m.h2[1] = 1.0;
  m.z1 = 2e-4;
  m.r1 = m.r2 = 2.35e-9;
  ASSERT_EQ(gro_attest_update(&s, GRO_ATTEST_FHST1, &m), GRO_ATTEST_UPD_OK);
  double se[6] = {0};
  EXPECT_EQ(gro_attest_take(&s, se), 1);
  EXPECT_GT(se[0], 1.9e-4);  // P11 >> R: nearly the full residual
  EXPECT_LT(se[0], 2e-4);
  EXPECT_EQ(gro_attest_take(&s, se), 0);
  EXPECT_EQ(se[0], 0.0);
  EXPECT_EQ(gro_attest_take(nullptr, se), 0);
}

// GRO-5.2.3.4-R5, R6 (V18): AEOFF = 1 -> FLTINIT = 1 only; back to 0 -> re-initialised P.
TEST_F(GroObcAttest, R5_R6_AeoffAndReinit) {
  gro_attest_input_t in = goodInput(0.0);
  gro_attest_meas_t m{};
  m.h1[0] = 1.0;
  m.h2[1] = 1.0;
  m.r1 = m.r2 = 2.35e-9;
  for (int i = 0; i < 3; ++i) {
    ASSERT_EQ(gro_attest_begin(&s, &in), GRO_ATTEST_RUN);
    ASSERT_EQ(gro_attest_update(&s, GRO_ATTEST_FHST1, &m), GRO_ATTEST_UPD_OK);
    in.tu += 32.768;
  }
  const Mat6 before = getP(s);
  const double tus = s.tus;
  gro_attest_cfg_t c = s.cfg;
  c.aeoff = 1;
  ASSERT_EQ(gro_attest_load(&s, &c), GRO_ATTEST_CFG_OK);
  EXPECT_EQ(gro_attest_begin(&s, &in), GRO_ATTEST_OFF);
  EXPECT_EQ(s.fltinit, 1);
  EXPECT_TRUE(getP(s) == before);
  EXPECT_EQ(s.tus, tus);
  EXPECT_EQ(s.init_done, 0);  // NFAIL etc. kept while off (the node: GroObcAttdetNode AeoffKeepsStarIdBookkeeping)
  EXPECT_EQ(gro_attest_update(&s, GRO_ATTEST_FHST1, &m), GRO_ATTEST_UPD_BADSENSOR);  // no measurement processing
  c.aeoff = 0;
  ASSERT_EQ(gro_attest_load(&s, &c), GRO_ATTEST_CFG_OK);
  in.tu += 500.0;
  ASSERT_EQ(gro_attest_begin(&s, &in), GRO_ATTEST_RUN);
  EXPECT_EQ(s.n_init, 2u);
  EXPECT_EQ(s.init_done, 1);  // the caller resets NFAIL
  EXPECT_DOUBLE_EQ(s.tp, 32.768);  // TUS = TU - TPSNOM, not the 500 s gap
  const double tp = 32.768;
  EXPECT_NEAR(s.pm11[0], s.cfg.pa0 + tp * tp * s.cfg.pg0 + s.cfg.vg[0] * tp + s.cfg.vr[0] * tp * tp * tp / 3,
              1e-20);
  EXPECT_EQ(s.pm11[1], 0.0);
  // mode entry (Table 5-6) requests the same
  gro_attest_request_init(&s);
  in.tu += 32.768;
  ASSERT_EQ(gro_attest_begin(&s, &in), GRO_ATTEST_RUN);
  EXPECT_EQ(s.n_init, 3u);
}

// GRO-5.2.3.4-R4: the Table 5-3 set is saved and used; bad items are counted and disable their sensors.
TEST_F(GroObcAttest, R4_SavedDataAndBadItems) {
  gro_attest_input_t in = goodInput(10.0);
  in.epa[0] = 0.1;
  in.epa[3] = 0.99;  // |q| = 0.99504: saved normalised
  ASSERT_EQ(gro_attest_begin(&s, &in), GRO_ATTEST_RUN);
  const double nq = std::sqrt(0.01 + 0.9801);
  EXPECT_NEAR(s.saved.sepa[0], 0.1 / nq, 1e-15);
  EXPECT_NEAR(s.saved.sepa[3], 0.99 / nq, 1e-15);
  EXPECT_EQ(s.saved.fhhas[0], 10.0);
  EXPECT_EQ(s.saved.fhms[1], 300);
  EXPECT_EQ(s.saved.staru[0], 1);
  EXPECT_EQ(s.saved.sunps, 1);
  EXPECT_EQ(s.saved.head, 1);
  EXPECT_EQ(s.saved.xpc, 0.1);
  EXPECT_EQ(s.saved.vexs[1], 29.8);
  EXPECT_EQ(s.saved.tu, 10.0);
  EXPECT_EQ(s.n_bad_input, 0u);
  // changing the live input after the save does not change the saved copy
  in.fhha[0] = 99.0;
  EXPECT_EQ(s.saved.fhhas[0], 10.0);
  // the sensors' data as the measurement processing sees them: STARU_1 and SUNPS present
  EXPECT_EQ(s.saved.staru[0], 1);
  EXPECT_EQ(s.saved.sunps, 1);

  in = goodInput(42.768);
  in.fhha[1] = kNaN;  // FHST2 data bad
  in.ivasd[0] = 7;    // not a flag
  in.ocstat[1] = 3;   // not a flag -> occulted
  in.hn = 4;          // FSS head bad
  ASSERT_EQ(gro_attest_begin(&s, &in), GRO_ATTEST_RUN);
  EXPECT_EQ(s.saved.staru[0], 0);
  EXPECT_EQ(s.saved.staru[1], 0);
  EXPECT_EQ(s.saved.fhhas[1], 0.0);
  EXPECT_EQ(s.saved.ocstats[1], 1);
  EXPECT_EQ(s.saved.sunps, 0);
  EXPECT_EQ(s.n_bad_input, 4u);

  in = goodInput(75.536);
  in.grov[2] = kInf;  // ephemeris bad: no FHST (aberration) and no FSS
  ASSERT_EQ(gro_attest_begin(&s, &in), GRO_ATTEST_RUN);
  EXPECT_EQ(s.saved.staru[0] + s.saved.staru[1] + s.saved.sunps, 0);
  EXPECT_EQ(s.saved.vxs[2], 0.0);

  in = goodInput(108.304);
  in.epa[2] = kNaN;  // attitude bad: propagate, but no measurement
  const uint32_t nn = s.n_nomeas;
  EXPECT_EQ(gro_attest_begin(&s, &in), GRO_ATTEST_NOMEAS);
  EXPECT_EQ(s.n_nomeas, nn + 1);
  EXPECT_EQ(s.saved.sepa[3], 1.0);
  gro_attest_meas_t m{};
  m.h1[0] = 1.0;
  m.h2[1] = 1.0;
  m.r1 = m.r2 = 2.35e-9;
  EXPECT_EQ(gro_attest_update(&s, GRO_ATTEST_FHST1, &m), GRO_ATTEST_UPD_BADSENSOR);  // no measurement this cycle
  EXPECT_DOUBLE_EQ(s.tus, 108.304);
}

// Bad clock: NaN TU skipped; TU not advancing -> no propagation; huge gap clamped; wrap by TFMOD.
TEST_F(GroObcAttest, R7_BadPropagationInterval) {
  gro_attest_input_t in = goodInput(1000.0);
  ASSERT_EQ(gro_attest_begin(&s, &in), GRO_ATTEST_RUN);
  Mat6 before = getP(s);
  in.tu = kNaN;
  EXPECT_EQ(gro_attest_begin(&s, &in), GRO_ATTEST_SKIP);
  EXPECT_TRUE(getP(s) == before);
  EXPECT_EQ(gro_attest_begin(&s, nullptr), GRO_ATTEST_SKIP);
  EXPECT_EQ(s.n_bad_input, 2u);
  in.tu = 900.0;  // backwards
  EXPECT_EQ(gro_attest_begin(&s, &in), GRO_ATTEST_RUN);
  EXPECT_TRUE(getP(s) == before);
  EXPECT_EQ(s.n_bad_tp, 1u);
  EXPECT_EQ(s.tus, 900.0);
  in.tu = 900.0 + 1e5;  // > TPMAX: clamped
  EXPECT_EQ(gro_attest_begin(&s, &in), GRO_ATTEST_RUN);
  EXPECT_EQ(s.n_bad_tp, 2u);
  EXPECT_DOUBLE_EQ(s.tp, GRO_ATTEST_TPMAX_DEFAULT);
  EXPECT_TRUE(gro_attest_cov_pd(&s));
  // clock modulus: TFMOD = 1e6 s, TUS = 1e6 - 10, TU = 22.768 -> TP = 32.768
  gro_attest_cfg_t c = s.cfg;
  c.tfmod = 1e6;
  ASSERT_EQ(gro_attest_load(&s, &c), GRO_ATTEST_CFG_OK);
  s.tus = 1e6 - 10.0;
  in.tu = 22.768;
  EXPECT_EQ(gro_attest_begin(&s, &in), GRO_ATTEST_RUN);
  EXPECT_NEAR(s.tp, 32.768, 1e-9);
}

// Bad measurements: rejected, counted, nothing changed, the cycle stays open for the other sensor.
TEST_F(GroObcAttest, BadMeasurementsRejected) {
  gro_attest_input_t in = goodInput(0.0);
  ASSERT_EQ(gro_attest_begin(&s, &in), GRO_ATTEST_RUN);
  const gro_attest_sensor_t sen = GRO_ATTEST_FHST1;
  const Mat6 before = getP(s);
  gro_attest_meas_t good{};
  good.h1[0] = 1.0;
  good.h2[1] = 1.0;
  good.r1 = good.r2 = 2.35e-9;
  gro_attest_meas_t bad[6];
  for (auto& b : bad) b = good;
  bad[0].z1 = kNaN;
  bad[1].r2 = 0.0;
  bad[2].r1 = -1e-9;
  bad[3].h2[4] = kInf;
  bad[4].r1 = kNaN;
  bad[5].h1[0] = 1e200;  // U overflows
  for (auto& b : bad) {
    EXPECT_EQ(gro_attest_update(&s, sen, &b), GRO_ATTEST_UPD_BADMEAS);
    EXPECT_TRUE(getP(s) == before);
    EXPECT_EQ(s.update, 0);
    for (double v : s.se) EXPECT_EQ(v, 0.0);
  }
  EXPECT_EQ(s.n_bad_meas, 6u);
  EXPECT_EQ(gro_attest_update(&s, sen, nullptr), GRO_ATTEST_UPD_NULL);
  EXPECT_EQ(gro_attest_update(&s, GRO_ATTEST_NONE, &good), GRO_ATTEST_UPD_BADSENSOR);
  const double h[6] = {1, 0, 0, 0, 0, 0};
  EXPECT_EQ(gro_attest_scalar_pass(&s, 3, h, 0.0, 1e-9, 1), GRO_ATTEST_UPD_BADMEAS);
  EXPECT_EQ(gro_attest_scalar_pass(&s, 1, h, 0.0, 1e-9, 2), GRO_ATTEST_UPD_BADMEAS);
  EXPECT_EQ(gro_attest_scalar_pass(&s, 1, nullptr, 0.0, 1e-9, 1), GRO_ATTEST_UPD_NULL);
  // still open: the good one goes through
  EXPECT_EQ(gro_attest_update(&s, sen, &good), GRO_ATTEST_UPD_OK);
  EXPECT_EQ(s.update, 1);
}

// Non-PD covariance: after an update -> pass undone; after propagation -> filter re-initialised.
TEST_F(GroObcAttest, NonPositiveDefiniteSurvived) {
  gro_attest_input_t in = goodInput(0.0);
  ASSERT_EQ(gro_attest_begin(&s, &in), GRO_ATTEST_RUN);
  // corrupt P (e.g. an SEU): |PM12| > sqrt(PM11 PM22) on axis 2
  s.pm12[4] = 1e-3;
  const Mat6 bad = getP(s);
  ASSERT_FALSE(gro_attest_cov_pd(&s));
  gro_attest_meas_t m{};
  m.h1[0] = 1.0;
  m.h2[2] = 1.0;
  m.z1 = 1e-4;
  m.r1 = m.r2 = 2.35e-9;
  EXPECT_EQ(gro_attest_update(&s, GRO_ATTEST_FHST1, &m), GRO_ATTEST_UPD_NOTPD);
  EXPECT_EQ(s.n_not_pd, 1u);
  EXPECT_EQ(s.update, 0);
  EXPECT_TRUE(getP(s) == bad);
  for (double v : s.se) EXPECT_EQ(v, 0.0);
  // next propagation detects it and re-initialises P to diag(PA0, PG0)
  in.tu += 32.768;
  ASSERT_EQ(gro_attest_begin(&s, &in), GRO_ATTEST_RUN);
  EXPECT_EQ(s.n_reinit, 1u);
  EXPECT_TRUE(gro_attest_cov_pd(&s));
  EXPECT_EQ(s.pm11[0], s.cfg.pa0);
  EXPECT_EQ(s.pm22[8], s.cfg.pg0);
  // NaN in P -> also re-initialised, never propagated into the state
  s.pm22[3] = kNaN;
  in.tu += 32.768;
  ASSERT_EQ(gro_attest_begin(&s, &in), GRO_ATTEST_RUN);
  EXPECT_EQ(s.n_reinit, 2u);
  for (double v : s.pm22) EXPECT_TRUE(std::isfinite(v));
  // runaway variance
  s.pm11[4] = 2e4;
  in.tu += 32.768;
  ASSERT_EQ(gro_attest_begin(&s, &in), GRO_ATTEST_RUN);
  EXPECT_EQ(s.n_reinit, 3u);
}

// App. D PM111/PM115/PM119 override (the FHST pointer setter is gro_attmeas': SetFhstPointer).
TEST_F(GroObcAttest, OverridesValidated) {
  gro_attest_input_t in = goodInput(0.0);
  ASSERT_EQ(gro_attest_begin(&s, &in), GRO_ATTEST_RUN);
  std::mt19937 rng(5);
  setP(s, randomP(rng));
  EXPECT_EQ(gro_attest_set_pm11_diag(&s, 3, 1e-6), -1);
  EXPECT_EQ(gro_attest_set_pm11_diag(&s, 1, 0.0), -1);
  EXPECT_EQ(gro_attest_set_pm11_diag(&s, 1, -1e-6), -1);
  EXPECT_EQ(gro_attest_set_pm11_diag(&s, 1, kNaN), -1);
  EXPECT_EQ(gro_attest_set_pm11_diag(&s, 1, 1e3), -1);
  EXPECT_EQ(s.n_bad_input, 5u);
  EXPECT_EQ(gro_attest_set_pm11_diag(&s, 1, 4e-6), 0);
  const Mat6 p = getP(s);
  EXPECT_EQ(p(1, 1), 4e-6);
  for (int j = 0; j < 6; ++j)
    if (j != 1) {
      EXPECT_EQ(p(1, j), 0.0);
      EXPECT_EQ(p(j, 1), 0.0);
    }
  EXPECT_TRUE(gro_attest_cov_pd(&s));
  EXPECT_EQ(s.n_override, 1u);
}

TEST_F(GroObcAttest, NullSafety) {
  gro_attest_init(nullptr);
  gro_attest_cfg_default(nullptr);
  gro_attest_request_init(nullptr);
  EXPECT_EQ(gro_attest_cfg_check(nullptr), GRO_ATTEST_CFG_NULL);
  EXPECT_EQ(gro_attest_begin(nullptr, nullptr), GRO_ATTEST_SKIP);
  EXPECT_EQ(gro_attest_update(nullptr, GRO_ATTEST_FHST1, nullptr), GRO_ATTEST_UPD_NULL);
  EXPECT_EQ(gro_attest_set_pm11_diag(nullptr, 0, 1e-6), -1);
  EXPECT_EQ(gro_attest_cov_pd(nullptr), 0);
  gro_attest_cov6(nullptr, nullptr);
  gro_attest_end_nomeas(nullptr);
  // before any begin(): no cycle open, no measurement taken
  gro_attest_meas_t m{};
  m.h1[0] = 1.0;
  m.h2[1] = 1.0;
  m.r1 = m.r2 = 2.35e-9;
  EXPECT_EQ(gro_attest_update(&s, GRO_ATTEST_FHST1, &m), GRO_ATTEST_UPD_BADSENSOR);
}

}  // namespace
