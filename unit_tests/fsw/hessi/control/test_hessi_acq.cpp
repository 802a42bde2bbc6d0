// Unit tests: HESSI Acquisition mode modified B-dot law (seed Sec 6.1; digest E-ACQ, U-11).
// Requirements: HESSI-6.1-R1, HESSI-6.1-R2, HESSI-6.1-R3; OCR-02, OCR-25/P-12, P-06, P-16.
// Synthetic fields are closed form: for a body rotating at constant omega, an inertially fixed
// B_I is seen as B_body(t) = R(-|omega| t, omega_hat) B_I (Rodrigues), so dB/dt = -omega x B.
// Steady-state responses of LP o BDF2 to a rotating field are computed in closed form with complex
// transfer functions evaluated on the unit circle (independent of the code under test).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <limits>

extern "C" {
#include "hessi_acq.h"
}

namespace {

constexpr double kH = 0.125;  // [s]
using cd = std::complex<double>;

struct V3 {
    double x, y, z;
};
V3 Cross(const V3 &a, const V3 &b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double Dot(const V3 &a, const V3 &b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
double Norm(const V3 &a) { return std::sqrt(Dot(a, a)); }

// B_body(t) for a body spinning at constant w (rad/s) and inertial field bi: Rodrigues with angle -|w| t.
V3 BodyField(const V3 &w, const V3 &bi, double t)
{
    const double wn = Norm(w);
    if (wn == 0.0) {
        return bi;
    }
    const V3 n = {w.x / wn, w.y / wn, w.z / wn};
    const double th = -wn * t;
    const double c = std::cos(th);
    const double s = std::sin(th);
    const V3 nxv = Cross(n, bi);
    const double nv = Dot(n, bi);
    return {bi.x * c + nxv.x * s + n.x * nv * (1 - c), bi.y * c + nxv.y * s + n.y * nv * (1 - c),
            bi.z * c + nxv.z * s + n.z * nv * (1 - c)};
}

// Closed-form transfer functions at z (digest Sec 2): LP_a (unity DC gain) and BDF2.
cd Hlp(double a, cd z) { return a * kH * z / ((1.0 + a * kH) * z - 1.0); }
cd Dbdf2(cd z) { return (3.0 * z * z - 4.0 * z + 1.0) / (2.0 * kH * z * z); }

}  // namespace

// U-11 / HESSI-6.1-R1, R2: omega = (0, 0, Omega_A), B inertially fixed. In complex form
// c = Bx + j By = A e^{-j Omega t}. Before the low-pass the law error vanishes (BDF2 error only):
// D(z0) c + j Omega_A c ~ 0 ("M ~ 0" of the digest). After the a_f_low low-pass printed in the seed the
// residual is the filter lag, e = (H D + j Omega_A) c ~ (Omega_A^2/a_f_low) c, which times k_A = 1e11
// saturates M at M_high, antiparallel to B_perp: T_z = 0 to first order (spin not disturbed).
TEST(HessiAcq, U11_EquilibriumAtOmegaA_HESSI_6_1_R1_R2)
{
    hessi_params_t p;
    hessi_params_init(&p);
    const double oma = p.v[HESSI_P_ACQ_SPIN_COM];  // 0.035 rad/s
    const double af = p.v[HESSI_P_A_F_LOW];        // 1.0 rad/s
    const double ka = p.v[HESSI_P_ACQ_GAIN];
    const V3 w = {0.0, 0.0, oma};
    const V3 bi = {30e-6, 0.0, 20e-6};
    hessi_acq_state_t s;
    hessi_acq_reset(&s);
    const long n = static_cast<long>(300.0 / kH);
    double m[3] = {0, 0, 0};
    double cur[3] = {0, 0, 0};
    V3 b{};
    double t = 0.0;
    for (long k = 0; k <= n; ++k) {
        t = static_cast<double>(k) * kH;
        b = BodyField(w, bi, t);
        const double bf[3] = {b.x, b.y, b.z};
        hessi_acq_step(&s, &p, bf, kH, m, cur);
    }
    const cd z0 = std::exp(cd(0.0, -oma * kH));  // signal z0^k
    const cd c(b.x, b.y);
    // BDF2 output: closed form, and the raw law error ~ 0 (relative 1e-5, BDF2 error (W h)^2/3 = 6.4e-6)
    const cd d = Dbdf2(z0) * c;
    EXPECT_NEAR(s.bdot_raw[0], d.real(), 1e-9 * std::abs(d));
    EXPECT_NEAR(s.bdot_raw[1], d.imag(), 1e-9 * std::abs(d));
    EXPECT_NEAR(s.bdot_raw[2], 0.0, 1e-12 * std::abs(d));  // Bz constant up to input rounding
    EXPECT_LT(std::abs(d + cd(0.0, oma) * c), 1e-5 * oma * std::abs(c));
    // after the low-pass: closed-form residual
    const cd e = (Hlp(af, z0) * Dbdf2(z0) + cd(0.0, oma)) * c;
    const cd bdf = Hlp(af, z0) * Dbdf2(z0) * c;
    EXPECT_NEAR(s.bdot_f[0], bdf.real(), 1e-8 * std::abs(bdf));
    EXPECT_NEAR(s.bdot_f[1], bdf.imag(), 1e-8 * std::abs(bdf));
    EXPECT_NEAR(std::abs(e), oma * oma / af * std::abs(c), 0.01 * oma * oma / af * std::abs(c));
    // M = sat(-k_A e): |k_A e| ~ 3.7e3 A m^2 >> 60, so M = -60 e/|e|, Mz = 0
    ASSERT_GT(ka * std::abs(e), 60.0);
    const cd mc = -60.0 * e / std::abs(e);
    EXPECT_NEAR(m[0], mc.real(), 1e-6);
    EXPECT_NEAR(m[1], mc.imag(), 1e-6);
    EXPECT_NEAR(m[2], 0.0, 1e-9);
    EXPECT_EQ(s.saturated, 1u);
    // residual torque is transverse: T_z = Mx By - My Bx ~ 0 relative to |M||B_perp|
    const double tz = m[0] * b.y - m[1] * b.x;
    EXPECT_LT(std::fabs(tz), 0.05 * 60.0 * std::abs(c));
}

// U-11 / HESSI-6.1-R1/R3: omega = (0.05, 0, Omega_A): T = M x B does negative work on omega - omega_A.
TEST(HessiAcq, U11_NegativeWorkOnRateError_HESSI_6_1_R1_R3)
{
    hessi_params_t p;
    hessi_params_init(&p);
    const double oma = p.v[HESSI_P_ACQ_SPIN_COM];
    const V3 w = {0.05, 0.0, oma};
    const V3 dw = {0.05, 0.0, 0.0};  // omega - omega_A
    // B_I chosen with a moderate component along omega so that (dw x B) never vanishes
    const V3 bi = {0.0, 30e-6, 20e-6};
    hessi_acq_state_t s;
    hessi_acq_reset(&s);
    int checked = 0;
    for (long k = 0; k < static_cast<long>(600.0 / kH); ++k) {
        const double t = static_cast<double>(k) * kH;
        const V3 b = BodyField(w, bi, t);
        const double bf[3] = {b.x, b.y, b.z};
        double m[3];
        double cur[3];
        hessi_acq_step(&s, &p, bf, kH, m, cur);
        if (t >= 30.0) {  // LP transient (pole 0.889) settled
            const V3 mv = {m[0], m[1], m[2]};
            const V3 tq = Cross(mv, b);
            EXPECT_LT(Dot(tq, dw), 0.0) << "t=" << t;
            EXPECT_LE(Norm(mv), 60.0 * (1.0 + 1e-12));
            ++checked;
        }
    }
    EXPECT_GT(checked, 4000);
}

// HESSI-6.1-R3, P-12/OCR-25: vector limit preserves the direction of -k_A e and |M| <= TQR_SAT_HIGH;
// below the limit M = -k_A e exactly.
TEST(HessiAcq, U11_SaturationPreservesDirection_HESSI_6_1_R3)
{
    for (double mhigh : {60.0, 25.0, 100.0}) {
        hessi_params_t p;
        hessi_params_init(&p);
        ASSERT_EQ(hessi_params_set(&p, HESSI_P_TQR_SAT_HIGH, mhigh), HESSI_PARAM_OK);
        const double oma = p.v[HESSI_P_ACQ_SPIN_COM];
        const double ka = p.v[HESSI_P_ACQ_GAIN];
        hessi_acq_state_t s;
        hessi_acq_reset(&s);
        const V3 w = {0.02, -0.04, 0.1};
        const V3 bi = {10e-6, -25e-6, 30e-6};
        for (long k = 0; k < 400; ++k) {
            const V3 b = BodyField(w, bi, static_cast<double>(k) * kH);
            const double bf[3] = {b.x, b.y, b.z};
            double m[3];
            double cur[3];
            hessi_acq_step(&s, &p, bf, kH, m, cur);
            // independent recomputation of the unsaturated law from the exposed B-dot_f
            const double e[3] = {s.bdot_f[0] - oma * bf[1], s.bdot_f[1] + oma * bf[0], s.bdot_f[2]};
            const double mu[3] = {-ka * e[0], -ka * e[1], -ka * e[2]};
            const double nu = std::sqrt(mu[0] * mu[0] + mu[1] * mu[1] + mu[2] * mu[2]);
            const double nm = std::sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
            EXPECT_LE(nm, mhigh * (1.0 + 1e-12));
            ASSERT_GT(nu, mhigh);
            for (int i = 0; i < 3; ++i) {
                EXPECT_NEAR(m[i], mu[i] * mhigh / nu, 1e-9 * mhigh);
            }
        }
    }
    // linear zone: tiny gain -> no limiting, M = -k_A e
    hessi_params_t p;
    hessi_params_init(&p);
    ASSERT_EQ(hessi_params_set(&p, HESSI_P_ACQ_GAIN, 1.0e6), HESSI_PARAM_OK);
    hessi_acq_state_t s;
    hessi_acq_reset(&s);
    const V3 w = {0.01, 0.0, 0.05};
    const V3 bi = {0.0, 30e-6, 20e-6};
    for (long k = 0; k < 100; ++k) {
        const V3 b = BodyField(w, bi, static_cast<double>(k) * kH);
        const double bf[3] = {b.x, b.y, b.z};
        double m[3];
        hessi_acq_step(&s, &p, bf, kH, m, nullptr);
        const double e[3] = {s.bdot_f[0] - 0.035 * bf[1], s.bdot_f[1] + 0.035 * bf[0], s.bdot_f[2]};
        for (int i = 0; i < 3; ++i) {
            EXPECT_NEAR(m[i], -1.0e6 * e[i], 1e-15);
        }
        EXPECT_EQ(s.saturated, 0u);
    }
}

// HESSI-6.1-R3, P-06: I = SF_TQR * M; with the defaults |M| <= 60 gives |I| <= 0.25 A, and the
// per-rod clip +-TQR_I_MAX holds for any SF_TQR.
TEST(HessiAcq, U11_CurrentScaleAndClip_HESSI_6_1_R3)
{
    const V3 w = {0.06, 0.03, 0.0524};
    const V3 bi = {20e-6, -15e-6, 25e-6};
    struct Case {
        double sf;
        double imax;
    };
    for (const Case &c : {Case{0.25 / 60.0, 0.25}, Case{0.01, 0.25}, Case{0.01, 0.1}}) {
        hessi_params_t p;
        hessi_params_init(&p);
        ASSERT_EQ(hessi_params_set(&p, HESSI_P_SF_TQR, c.sf), HESSI_PARAM_OK);
        ASSERT_EQ(hessi_params_set(&p, HESSI_P_TQR_I_MAX, c.imax), HESSI_PARAM_OK);
        hessi_acq_state_t s;
        hessi_acq_reset(&s);
        bool any_clip = false;
        for (long k = 0; k < 800; ++k) {
            const V3 b = BodyField(w, bi, static_cast<double>(k) * kH);
            const double bf[3] = {b.x, b.y, b.z};
            double m[3];
            double cur[3];
            hessi_acq_step(&s, &p, bf, kH, m, cur);
            for (int i = 0; i < 3; ++i) {
                EXPECT_LE(std::fabs(cur[i]), c.imax);
                const double lin = c.sf * m[i];
                if (std::fabs(lin) <= c.imax) {
                    EXPECT_DOUBLE_EQ(cur[i], lin);
                } else {
                    EXPECT_DOUBLE_EQ(cur[i], std::copysign(c.imax, lin));
                    any_clip = true;
                }
            }
        }
        if (c.sf * 60.0 > c.imax * (1.0 + 1e-9)) {
            EXPECT_TRUE(any_clip);
            EXPECT_GT(s.n_clip, 0u);
        }
    }
}

// P-16, HESSI-6.1-R2: after reset the first derivative is 0 (no x/h spike); M is then the pure
// feed-forward -k_A (-Omega_A By, Omega_A Bx, 0), limited to 60.
TEST(HessiAcq, ResetStartsDerivativeAtZero_P16_HESSI_6_1_R2)
{
    hessi_params_t p;
    hessi_params_init(&p);
    hessi_acq_state_t s;
    hessi_acq_reset(&s);
    const double bf[3] = {3e-5, -4e-5, 1e-5};
    double m[3];
    double cur[3];
    hessi_acq_step(&s, &p, bf, kH, m, cur);
    for (int i = 0; i < 3; ++i) {
        EXPECT_DOUBLE_EQ(s.bdot_raw[i], 0.0);
        EXPECT_DOUBLE_EQ(s.bdot_f[i], 0.0);
    }
    // -k_A * (-Omega_A*By, Omega_A*Bx, 0) = k_A*Omega_A*(By, -Bx, 0) direction (-4, -3, 0)/5
    EXPECT_NEAR(m[0], 60.0 * (-4.0 / 5.0), 1e-9);
    EXPECT_NEAR(m[1], 60.0 * (-3.0 / 5.0), 1e-9);
    EXPECT_NEAR(m[2], 0.0, 1e-12);
    EXPECT_NEAR(cur[0], (0.25 / 60.0) * m[0], 1e-12);
    // a second reset (mode re-entry) behaves identically even after other inputs
    const double bf2[3] = {-1e-5, 2e-5, 5e-5};
    hessi_acq_step(&s, &p, bf2, kH, m, cur);
    hessi_acq_reset(&s);
    hessi_acq_step(&s, &p, bf, kH, m, cur);
    EXPECT_DOUBLE_EQ(s.bdot_raw[0], 0.0);
    EXPECT_NEAR(m[0], -48.0, 1e-9);
}

// HESSI-6.1-R2 (OCR-02): unity DC gain of the B-dot filter: a field ramp of constant slope gives
// B-dot_f -> slope (the printed numerator without h would give 8x).
TEST(HessiAcq, BdotFilterUnityDcGain_OCR02_HESSI_6_1_R2)
{
    hessi_params_t p;
    hessi_params_init(&p);
    ASSERT_EQ(hessi_params_set(&p, HESSI_P_ACQ_GAIN, 0.0), HESSI_PARAM_OK);
    hessi_acq_state_t s;
    hessi_acq_reset(&s);
    const double slope[3] = {1e-7, -2e-7, 3e-7};  // [T/s]
    for (long k = 0; k < 2000; ++k) {
        const double t = static_cast<double>(k) * kH;
        const double bf[3] = {1e-5 + slope[0] * t, slope[1] * t, -2e-5 + slope[2] * t};
        hessi_acq_step(&s, &p, bf, kH, nullptr, nullptr);
    }
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(s.bdot_f[i], slope[i], 1e-12 * std::fabs(slope[i]) + 1e-20);
    }
}

// Bad input is normal input: non-finite B_f or h <= 0 -> zero outputs, counted, state held.
TEST(HessiAcq, BadInputGivesZeroOutput)
{
    hessi_params_t p;
    hessi_params_init(&p);
    hessi_acq_state_t s;
    hessi_acq_reset(&s);
    const double good[3] = {1e-5, 2e-5, 3e-5};
    double m[3];
    double cur[3];
    hessi_acq_step(&s, &p, good, kH, m, cur);
    const double bad[3] = {1e-5, std::numeric_limits<double>::infinity(), 3e-5};
    hessi_acq_step(&s, &p, bad, kH, m, cur);
    for (int i = 0; i < 3; ++i) {
        EXPECT_DOUBLE_EQ(m[i], 0.0);
        EXPECT_DOUBLE_EQ(cur[i], 0.0);
    }
    hessi_acq_step(&s, &p, good, -1.0, m, cur);
    EXPECT_EQ(s.n_bad_input, 2u);
    EXPECT_EQ(s.n_cycles, 1u);
    // state was held: next good sample equal to the first -> derivative uses taps (good, good)
    hessi_acq_step(&s, &p, good, kH, m, cur);
    EXPECT_DOUBLE_EQ(s.bdot_raw[0], 0.0);
}
