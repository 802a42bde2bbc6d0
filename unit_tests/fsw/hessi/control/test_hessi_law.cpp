// Unit tests: HESSI mode control laws, fsw/hessi/control/hessi_law (seed Sec 6.2-6.4; digest H E-PREC-C,
// E-PREC-F, E-SPINM, E-NORM-P, E-NORM-S; U-12..U-15, D-042). Split from test_hessi_ctrl.cpp (issue 12: tests named
// after the module they test); each law is called directly and, where its input is the controller's filtered
// state, through the mode controller (the Ctl fixture).
// Expected values come from the spec text, from hand calculation, or from independent computations
// in this file (least squares, closed-form transfer functions on the unit circle, kinematics); the
// inputs are hessi_sense_t pictures built here. Deterministic RNG: SplitMix64 (below).
#include <gtest/gtest.h>
#include "test_rng.hpp"

#include <cmath>
#include <complex>
#include <cstdint>
#include <limits>
#include <vector>

extern "C" {
#include "hessi_ctrl.h"
}

#include "fsw/hessi/hessi_ctrl_testutil.hpp"

using namespace hessi_ctrl_test;

// U-12 / HESSI-6.2.1-R1: coarse precession sign. For random B and S with B-dot_z = 0, the torque
// T = Mz*(-B_y, B_x, 0) satisfies T.S_perp >= 0 (precesses H toward the Sun for Omega > 0), and the
// sign term saturates at |Mz| = min(k_P_CSS, M_high).
TEST(HessiLaw, U12_CoarsePrecessionSign_HESSI_6_2_1_R1)
{
    hessi_params_t p;
    hessi_params_init(&p);
    Rng r(12);
    int positive = 0;
    for (int n = 0; n < 20000; ++n) {
        const double b[3] = {r.U(-5e-5, 5e-5), r.U(-5e-5, 5e-5), r.U(-5e-5, 5e-5)};
        const double th = std::acos(r.U(-1.0, 1.0));
        const double ph = r.U(0.0, 2 * kPi);
        const double s[3] = {std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)};
        const double mz = hessi_law_coarse_mz(&p, 0.0, b, s);
        const double t[3] = {-mz * b[1], mz * b[0], 0.0};  // M x B with M = (0, 0, Mz)
        const double tdots = t[0] * s[0] + t[1] * s[1];
        ASSERT_GE(tdots, 0.0);
        positive += (tdots > 0.0) ? 1 : 0;
        const double q = b[0] * s[1] - b[1] * s[0];
        ASSERT_EQ(std::fabs(mz), (q > 0.0 || q < 0.0) ? 60.0 : 0.0);
    }
    EXPECT_GT(positive, 19900);
    // k_P_CSS below the limit, and the damping term: Mz = -k_A*Bdot_z + k_P*sign(.)
    ASSERT_EQ(hessi_params_set(&p, HESSI_P_COARSE_PREC_GAIN, 25.0), HESSI_PARAM_OK);
    const double b[3] = {20e-6, 0.0, 30e-6};
    const double s[3] = {0.0, 0.6, 0.8};  // q = Bx*Sy > 0
    EXPECT_DOUBLE_EQ(hessi_law_coarse_mz(&p, 0.0, b, s), 25.0);
    EXPECT_DOUBLE_EQ(hessi_law_coarse_mz(&p, 1.0e-10, b, s), 25.0 - 10.0);
    EXPECT_DOUBLE_EQ(hessi_law_coarse_mz(&p, -1.0e-9, b, s), 60.0);  // 125 -> limit
    // through the cycle: Precession, SPI_FSS = 0, SPI_CSS = 1 -> coarse law, Mx = My = 0 (Table 5-1);
    // a field with dBz/dt = 1e-10 T/s: BDF2 exact on a ramp, LP DC gain 1 -> Mz -> 25 - 10 = 15
    Ctl k;
    k.p = p;
    k.GoTo(HESSI_CTRL_MODE_PREC, true);
    hessi_sense_t sn = Sense(60 * kDeg, 0.035, 1u, 0u);
    for (int i = 0; i < 3; ++i) {
        sn.s_css[i] = s[i];
    }
    for (int n = 0; n < 800; ++n) {
        sn.bf[0] = b[0];
        sn.bf[1] = b[1];
        sn.bf[2] = b[2] + 1.0e-10 * n * kH;
        k.Step(sn);
        ASSERT_EQ(k.c.law.fine_source, HESSI_LAW_SRC_CSS);
        ASSERT_EQ(k.m[0], 0.0);
        ASSERT_EQ(k.m[1], 0.0);
    }
    EXPECT_NEAR(k.c.law.coarse.bdot_zf, 1.0e-10, 1e-15);
    EXPECT_NEAR(k.m[2], 15.0, 1e-4);
    EXPECT_NEAR(k.i[2], 15.0 * 0.25 / 60.0, 1e-6);
}

// U-13 / HESSI-6.2.2-R4: de-weighting w(theta): w(0) = 0, w(pi/2) = 1, w(pi) = 0, w(pi/4) = 0.5,
// w(3pi/4) = 0.5; out-of-range and non-finite arguments are safe.
TEST(HessiLaw, U13_DeweightValues_HESSI_6_2_2_R4)
{
    EXPECT_DOUBLE_EQ(hessi_law_deweight(0.0), 0.0);
    EXPECT_DOUBLE_EQ(hessi_law_deweight(kPi / 2), 1.0);
    EXPECT_NEAR(hessi_law_deweight(kPi), 0.0, 1e-15);
    EXPECT_DOUBLE_EQ(hessi_law_deweight(kPi / 4), 0.5);
    EXPECT_DOUBLE_EQ(hessi_law_deweight(3 * kPi / 4), 0.5);
    EXPECT_DOUBLE_EQ(hessi_law_deweight(kPi / 3), 2.0 / 3.0);
    EXPECT_EQ(hessi_law_deweight(-0.1), 0.0);
    EXPECT_NEAR(hessi_law_deweight(4.0), 0.0, 1e-15);
    EXPECT_EQ(hessi_law_deweight(std::numeric_limits<double>::quiet_NaN()), 0.0);
}

// U-13 / HESSI-6.2.2-R4, HESSI-6.4.1-R4, P-17: Mz equals w(theta) times the least-squares solution of
// Mz*(-B_yf, B_xf) = tau, computed here independently (normal equation, atan2 angle); it minimises
// the torque residual; the limit and the guards hold.
TEST(HessiLaw, U13_FineMzLeastSquares_HESSI_6_2_2_R4)
{
    Rng r(13);
    for (int n = 0; n < 5000; ++n) {
        const double b[3] = {r.U(-5e-5, 5e-5), r.U(-5e-5, 5e-5), r.U(-5e-5, 5e-5)};
        const double sf[2] = {r.U(-0.01, 0.01), r.U(-0.01, 0.01)};
        const double tau[2] = {r.U(-1e-3, 1e-3), r.U(-1e-3, 1e-3)};
        const double b2 = b[0] * b[0] + b[1] * b[1];
        if (b2 < 1e-12) {
            continue;
        }
        // least squares: A = (-By, Bx)^T, Mz = A.tau / A.A
        const double ls = (-b[1] * tau[0] + b[0] * tau[1]) / b2;
        const double th = ThetaRef(b[0], b[1], sf[0], sf[1]);
        double theta = -1, w = -1, mu = 0;
        const double mz = hessi_law_fine_mz(b, sf, tau, 1e9, &theta, &w, &mu);
        ASSERT_NEAR(theta, th, 1e-7);
        ASSERT_NEAR(w, WRef(th), 1e-7);
        ASSERT_NEAR(mz, WRef(th) * ls, 1e-6 * std::fabs(ls) + 1e-12);
        ASSERT_DOUBLE_EQ(mu, mz);
        // optimality of the undeweighted solution
        auto res = [&](double m) { return std::hypot(-m * b[1] - tau[0], m * b[0] - tau[1]); };
        ASSERT_LE(res(ls), res(ls * 1.001) + 1e-18);
        ASSERT_LE(res(ls), res(ls * 0.999) + 1e-18);
        // limits
        for (double lim : {60.0, 30.0}) {
            const double ml = hessi_law_fine_mz(b, sf, tau, lim, nullptr, nullptr, nullptr);
            ASSERT_LE(std::fabs(ml), lim);
            ASSERT_DOUBLE_EQ(ml, std::max(-lim, std::min(lim, mz)));
        }
    }
    // guards (P-17): |B_perp|^2 < 1e-14 -> 0; S_perp = 0 -> theta = pi/2, w = 1
    const double tau[2] = {1e-4, -2e-4};
    const double b_small[3] = {5e-8, 5e-8, 3e-5};
    const double s0[2] = {0.0, 0.0};
    EXPECT_EQ(hessi_law_fine_mz(b_small, s0, tau, 60.0, nullptr, nullptr, nullptr), 0.0);
    const double b[3] = {3e-5, 0.0, 1e-5};
    double theta = 0, w = 0;
    const double mz = hessi_law_fine_mz(b, s0, tau, 60.0, &theta, &w, nullptr);
    EXPECT_DOUBLE_EQ(theta, kPi / 2);
    EXPECT_DOUBLE_EQ(w, 1.0);
    EXPECT_DOUBLE_EQ(mz, (3e-5 * -2e-4) / 9e-10);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double tn[2] = {nan, 0.0};
    EXPECT_EQ(hessi_law_fine_mz(b, s0, tn, 60.0, nullptr, nullptr, nullptr), 0.0);
}

// U-14 / HESSI-6.4.1-R3: pointing hysteresis (gamma_high 1.745e-3, gamma_low 8.725e-4, start
// point_check = 1), fed gamma_f directly, exactly the listed sequence.
TEST(HessiLaw, U14_PointingHysteresisSequence_HESSI_6_4_1_R3)
{
    hessi_params_t p;
    hessi_params_init(&p);
    struct StepCase {
        double g;
        uint8_t on;
    };
    uint8_t pc = 1u;
    for (const StepCase &sc : {StepCase{5e-4, 0u}, StepCase{1.2e-3, 0u}, StepCase{1.8e-3, 1u},
                               StepCase{1.0e-3, 1u}, StepCase{8.0e-4, 0u}, StepCase{1.5e-3, 0u}}) {
        EXPECT_EQ(hessi_law_point_hysteresis(&p, sc.g, &pc), sc.on) << sc.g;
        EXPECT_EQ(pc, sc.on);
    }
    pc = 1u;
    EXPECT_EQ(hessi_law_point_hysteresis(&p, 1.0e-3, &pc), 1u);  // initial pc = 1 -> on
    pc = 0u;
    EXPECT_EQ(hessi_law_point_hysteresis(&p, 1.745e-3, &pc), 1u);  // >= high
    pc = 1u;
    EXPECT_EQ(hessi_law_point_hysteresis(&p, 8.725e-4, &pc), 1u);  // >= low with pc = 1
    // in the cycle: Normal at 0.07 deg (between the bounds) -> on with POINT_CHECK = 1 at entry, off with 0
    for (double pcheck : {1.0, 0.0}) {
        Ctl k;
        ASSERT_EQ(hessi_params_set(&k.p, HESSI_P_POINT_CHECK, pcheck), HESSI_PARAM_OK);
        k.GoTo(HESSI_CTRL_MODE_NORMAL);
        for (int n = 0; n < 20; ++n) {
            ASSERT_EQ(k.Step(Sense(0.07 * kDeg, 1.5708)), HESSI_CTRL_MODE_NORMAL);
            ASSERT_EQ(k.c.law.point_on, pcheck > 0.5 ? 1u : 0u);
            ASSERT_EQ(k.c.law.point_check, pcheck > 0.5 ? 1u : 0u);
            if (pcheck < 0.5) {
                ASSERT_EQ(k.m[2], 0.0);
            }
        }
        if (pcheck > 0.5) {
            EXPECT_GT(std::fabs(k.m[2]), 0.0);
        }
    }
}

// U-15 / HESSI-6.4.2-R1, HESSI-6.3-R1, P-12, P-18: spin hysteresis (0.1 / 0.05 rad/s) on |dOmega|;
// minimum-norm law T_z = k_S*dOmega (M perpendicular to B_perp); joint limit M_low_S = 10 preserves the
// direction; SPIN_CTRL_ECLIPSE_ONLY = 1 runs spin control only while no Sun sensor sees the Sun.
TEST(HessiLaw, U15_SpinHysteresisAndLaw_HESSI_6_4_2_R1_HESSI_6_3_R1)
{
    hessi_params_t p;
    hessi_params_init(&p);
    struct StepCase {
        double d;
        uint8_t on;
    };
    uint8_t sc = 1u;
    for (const StepCase &c : {StepCase{0.03, 0u}, StepCase{0.07, 0u}, StepCase{0.11, 1u},
                              StepCase{-0.06, 1u}, StepCase{0.04, 0u}, StepCase{-0.08, 0u},
                              StepCase{-0.1, 1u}}) {
        EXPECT_EQ(hessi_law_spin_hysteresis(&p, c.d, &sc), c.on) << c.d;
        EXPECT_EQ(sc, c.on);
    }
    sc = 1u;
    EXPECT_EQ(hessi_law_spin_hysteresis(&p, 0.06, &sc), 1u);  // initial sc = 1 -> on
    // law: unsaturated minimum norm, and the joint limit
    const double b[3] = {2e-5, -3e-5, 4e-5};
    const double b2 = b[0] * b[0] + b[1] * b[1];
    double m[2];
    hessi_law_spin_mxy(1.0, 1e-4, b, 1e9, m);
    EXPECT_NEAR(m[0] * b[1] - m[1] * b[0], 1e-4, 1e-16);  // T_z = Mx By - My Bx = k_S dOmega
    EXPECT_NEAR(m[0] * b[0] + m[1] * b[1], 0.0, 1e-16);    // no component along B_perp
    EXPECT_NEAR(std::hypot(m[0], m[1]), 1e-4 / std::sqrt(b2), 1e-9);
    hessi_law_spin_mxy(1.0, 0.12, b, 10.0, m);
    EXPECT_NEAR(std::hypot(m[0], m[1]), 10.0, 1e-12);
    EXPECT_NEAR(m[0] / m[1], -b[1] / b[0], 1e-12);  // direction of (By, -Bx)
    EXPECT_GT(m[0] * b[1] - m[1] * b[0], 0.0);      // spins up for dOmega > 0
    const double bs[3] = {5e-8, 5e-8, 1e-5};
    hessi_law_spin_mxy(1.0, 0.12, bs, 10.0, m);  // P-17 guard
    EXPECT_EQ(m[0], 0.0);
    EXPECT_EQ(m[1], 0.0);
    // in the cycle, Normal: sequence of dOmega with joint |M_xy| = 10 when on
    {
        Ctl k;
        k.GoTo(HESSI_CTRL_MODE_NORMAL, true);
        for (const StepCase &c : {StepCase{0.12, 1u}, StepCase{0.07, 1u}, StepCase{0.04, 0u},
                                  StepCase{0.07, 0u}, StepCase{-0.11, 1u}}) {
            k.Step(Sense(0.02 * kDeg, kOmegaS - c.d));
            EXPECT_EQ(k.c.law.spin_check, c.on) << c.d;
            EXPECT_EQ(k.c.law.spin_on, c.on);
            const double mxy = std::hypot(k.m[0], k.m[1]);
            EXPECT_NEAR(mxy, c.on ? 10.0 : 0.0, 1e-9);
            if (c.on != 0u) {
                const double tz = k.m[0] * (-15e-6) - k.m[1] * 20e-6;
                EXPECT_GT(tz * c.d, 0.0);
            }
        }
    }
    // Spin mode: |M_xy| <= M_high = 60 jointly, always on (no hysteresis)
    {
        Ctl k;
        k.GoTo(HESSI_CTRL_MODE_SPIN, true);
        k.Step(Sense(0.02 * kDeg, 0.035));
        EXPECT_NEAR(std::hypot(k.m[0], k.m[1]), 60.0, 1e-9);
        k.Step(Sense(0.02 * kDeg, kOmegaS - 1e-5));
        const double bb = 20e-6 * 20e-6 + 15e-6 * 15e-6;
        EXPECT_NEAR(k.m[0], 1e-5 * -15e-6 / bb, 1e-9);
        EXPECT_NEAR(k.m[1], -1e-5 * 20e-6 / bb, 1e-9);
    }
    // P-18: eclipse-only spin control
    {
        Ctl k;
        ASSERT_EQ(hessi_params_set(&k.p, HESSI_P_SPIN_CTRL_ECLIPSE_ONLY, 1.0), HESSI_PARAM_OK);
        k.GoTo(HESSI_CTRL_MODE_NORMAL, true);
        hessi_sense_t sun = Sense(0.02 * kDeg, kOmegaS - 0.12);
        k.Step(sun);
        EXPECT_EQ(k.c.law.spin_on, 0u);
        EXPECT_EQ(k.m[0], 0.0);
        EXPECT_EQ(k.m[1], 0.0);
        hessi_sense_t css_only = sun;  // any Sun sensor in view counts
        css_only.spi_fss = 0u;
        css_only.spi_sas = 0u;
        k.Step(css_only);
        EXPECT_EQ(k.c.law.spin_on, 0u);
        hessi_sense_t ecl = css_only;
        ecl.spi_css = 0u;
        k.Step(ecl);
        EXPECT_EQ(k.c.law.spin_on, 1u);
        EXPECT_NEAR(std::hypot(k.m[0], k.m[1]), 10.0, 1e-9);
        EXPECT_EQ(k.m[2], 0.0);  // no pointing in eclipse
    }
}

// D-042 (deviation from E-SPINM), HESSI-5.3-R1, HESSI-6.3-R1: the Spin-mode Sun-hold gate withholds
// (Mx, My) when the spin law's transverse torque -k_S*dOmega*B_z*B_perp/b2 points away from S_perp and
// beta >= 1 deg (POINT_SPIN2NORM/2 within 2*DRATE_SPIN2NORM of Omega_S); in eclipse while
// Omega_hat < 0.3 rad/s or near the band. Mz (the fine law) is not affected.
TEST(HessiLaw, SpinSunHoldGate_D042)
{
    hessi_params_t p;
    hessi_params_init(&p);
    const double b[3] = {20e-6, -15e-6, 25e-6};
    const double bn[3] = {20e-6, -15e-6, -25e-6};
    const double bp = std::hypot(b[0], b[1]);
    auto sun = [&](double beta, double sign, double side, double s[3]) {
        // S_perp along sign*B_perp (side = 0) or perpendicular to it (side = 1)
        const double ux = side > 0.5 ? -b[1] / bp : sign * b[0] / bp;
        const double uy = side > 0.5 ? b[0] / bp : sign * b[1] / bp;
        s[0] = std::sin(beta) * ux;
        s[1] = std::sin(beta) * uy;
        s[2] = std::cos(beta);
    };
    double s[3];
    const double far = kOmegaS - 0.5;  // dOmega = 0.5 rad/s
    sun(2.0 * kDeg, +1.0, 0.0, s);     // transverse torque along -B_perp: away from the Sun
    EXPECT_EQ(hessi_law_spin_gate(&p, far, 0.5, b, 1u, s, 2.0 * kDeg), 1u);
    EXPECT_EQ(hessi_law_spin_gate(&p, far, 0.5, b, 1u, s, 0.9 * kDeg), 0u);   // beta < 1 deg
    EXPECT_EQ(hessi_law_spin_gate(&p, far, 0.5, bn, 1u, s, 2.0 * kDeg), 0u);  // B_z < 0: toward
    EXPECT_EQ(hessi_law_spin_gate(&p, -far, 0.5, b, 1u, s, 2.0 * kDeg), 0u);  // spin-down: toward
    sun(2.0 * kDeg, -1.0, 0.0, s);
    EXPECT_EQ(hessi_law_spin_gate(&p, far, 0.5, b, 1u, s, 2.0 * kDeg), 0u);  // toward the Sun
    sun(2.0 * kDeg, +1.0, 1.0, s);
    EXPECT_EQ(hessi_law_spin_gate(&p, far, 0.5, b, 1u, s, 2.0 * kDeg), 0u);  // sideways
    // near the band (|dOmega| < 2*DRATE_SPIN2NORM = 0.1): gate at POINT_SPIN2NORM/2 = 0.1 deg
    sun(0.15 * kDeg, +1.0, 0.0, s);
    EXPECT_EQ(hessi_law_spin_gate(&p, 0.08, 1.49, b, 1u, s, 0.15 * kDeg), 1u);
    EXPECT_EQ(hessi_law_spin_gate(&p, 0.12, 1.45, b, 1u, s, 0.15 * kDeg), 0u);
    EXPECT_EQ(hessi_law_spin_gate(&p, 0.08, 1.49, b, 1u, s, 0.05 * kDeg), 0u);
    // eclipse: withheld while slow or near the band
    EXPECT_EQ(hessi_law_spin_gate(&p, kOmegaS - 0.2, 0.2, b, 0u, s, 0.0), 1u);
    EXPECT_EQ(hessi_law_spin_gate(&p, kOmegaS - 0.5, 0.5, b, 0u, s, 0.0), 0u);
    EXPECT_EQ(hessi_law_spin_gate(&p, 0.08, 1.49, b, 0u, s, 0.0), 1u);
    // in the cycle: Spin at Omega_A, beta = 2 deg, S_perp at azimuth 0.3 (B_perp . S_perp > 0)
    {
        Ctl k;
        k.GoTo(HESSI_CTRL_MODE_SPIN, true);
        hessi_sense_t sa = Sense(2.0 * kDeg, 0.035);
        k.Step(sa);
        EXPECT_EQ(k.c.law.spin_on, 0u);
        EXPECT_EQ(k.m[0], 0.0);
        EXPECT_EQ(k.m[1], 0.0);
        EXPECT_GT(std::fabs(k.m[2]), 1.0);  // the fine law still runs
        sa.bf[2] = sa.b[2] = -25e-6;         // now the transverse torque helps
        k.Step(sa);
        EXPECT_EQ(k.c.law.spin_on, 1u);
        EXPECT_NEAR(std::hypot(k.m[0], k.m[1]), 60.0, 1e-9);
        hessi_sense_t ecl = Sense(2.0 * kDeg, 0.035, 1u, 0u);  // eclipse at Omega_A
        k.Step(ecl);
        EXPECT_EQ(k.c.law.spin_on, 0u);
        EXPECT_EQ(std::hypot(k.m[0], k.m[1]), 0.0);
        ecl.omega_hat = 0.5;  // eclipse at 0.5 rad/s: the spec's law
        k.Step(ecl);
        EXPECT_EQ(k.c.law.spin_on, 1u);
        EXPECT_NEAR(std::hypot(k.m[0], k.m[1]), 60.0, 1e-9);
    }
}

// D-042, HESSI-6.3-R1 (E-SPINM): SPIN_SUN_GATE_BETA = 0 restores the spec's Spin-mode law exactly - no gate in
// any of the cases the default gates. Expected (Mx, My) from the seed's formula by hand, with the test field
// B_f = (20, -15, 25) uT (B_xf^2 + B_yf^2 = 6.25e-10 T^2, |B_perp| = 25 uT), k_S = SPIN_GAIN = 1, M_high = 60:
//   Mx = k_S dOmega B_yf / b2,  My = -k_S dOmega B_xf / b2, joint limit |M_xy| <= 60
//   dOmega = 1.57 - 0.035 = 1.535 rad/s: unsaturated |M| = 1.535 / 25e-6 = 61400 -> scaled to 60 along
//     (B_yf, -B_xf)/|B_perp| = (-0.6, -0.8): (Mx, My) = (-36, -48) A.m2
//   dOmega = 1e-5 rad/s (near the band, where the default gates at POINT_SPIN2NORM/2 = 0.1 deg):
//     Mx = 1e-5 * -15e-6 / 6.25e-10 = -0.24, My = -1e-5 * 20e-6 / 6.25e-10 = -0.32 A.m2
TEST(HessiLaw, SpinSunHoldGateZeroIsTheSpec_D042_HESSI_6_3_R1)
{
    hessi_params_t p;
    hessi_params_init(&p);
    EXPECT_EQ(p.v[HESSI_P_SPIN_SUN_GATE_BETA], 0.0175) << "default = the gate before it was a parameter (1.0 deg)";
    ASSERT_EQ(hessi_params_set(&p, HESSI_P_SPIN_SUN_GATE_BETA, 0.0), HESSI_PARAM_OK);
    EXPECT_EQ(hessi_params_set(&p, HESSI_P_SPIN_SUN_GATE_BETA, -0.001), HESSI_PARAM_OUT_OF_RANGE);
    EXPECT_EQ(hessi_params_set(&p, HESSI_P_SPIN_SUN_GATE_BETA, 0.2), HESSI_PARAM_OUT_OF_RANGE);
    const double b[3] = {20e-6, -15e-6, 25e-6};
    double s[3];
    SunAt(2.0 * kDeg, 0.3, s);
    // every case SpinSunHoldGate_D042 gates (sunlit away, near the band, eclipse slow / near): none at 0
    EXPECT_EQ(hessi_law_spin_gate(&p, kOmegaS - 0.5, 0.5, b, 1u, s, 2.0 * kDeg), 0u);
    EXPECT_EQ(hessi_law_spin_gate(&p, 0.08, 1.49, b, 1u, s, 0.15 * kDeg), 0u);
    EXPECT_EQ(hessi_law_spin_gate(&p, kOmegaS - 0.2, 0.2, b, 0u, s, 0.0), 0u);
    EXPECT_EQ(hessi_law_spin_gate(&p, 0.08, 1.49, b, 0u, s, 0.0), 0u);
    for (double gate : {0.0175, 0.0}) {
        Ctl k;
        ASSERT_EQ(hessi_params_set(&k.p, HESSI_P_SPIN_SUN_GATE_BETA, gate), HESSI_PARAM_OK);
        k.GoTo(HESSI_CTRL_MODE_SPIN, true);
        k.Step(Sense(2.0 * kDeg, 0.035));  // Omega_A, beta 2 deg, side torque away from the Sun
        if (gate > 0.0) {
            EXPECT_EQ(k.m[0], 0.0);
            EXPECT_EQ(k.m[1], 0.0);
        } else {
            EXPECT_NEAR(k.m[0], -36.0, 1e-9);
            EXPECT_NEAR(k.m[1], -48.0, 1e-9);
            EXPECT_EQ(k.c.law.spin_on, 1u);
        }
        k.Step(Sense(2.0 * kDeg, kOmegaS - 1e-5));  // near the band
        if (gate > 0.0) {
            EXPECT_EQ(k.m[0], 0.0);
        } else {
            EXPECT_NEAR(k.m[0], -0.24, 1e-9);
            EXPECT_NEAR(k.m[1], -0.32, 1e-9);
        }
        k.Step(Sense(2.0 * kDeg, 0.035, 1u, 0u));  // eclipse at Omega_A
        if (gate > 0.0) {
            EXPECT_EQ(std::hypot(k.m[0], k.m[1]), 0.0);
        } else {
            EXPECT_NEAR(k.m[0], -36.0, 1e-9);
            EXPECT_NEAR(k.m[1], -48.0, 1e-9);
        }
    }
}
