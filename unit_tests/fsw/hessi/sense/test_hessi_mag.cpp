// Unit tests: HESSI magnetometer processing (seed Sec 4.1; digest E-MAG, E-SPIN).
// Requirements: HESSI-4.1.1-R1..R5, HESSI-4.1.2-R1..R6; digest vectors U-01, U-03, U-04.
// Synthetic inputs are closed-form physics: an inertially fixed field B_I seen from a body spinning
// at +Omega about Z_B is B_body(t) = R_z(-Omega t) B_I = (Bx cos Wt + By sin Wt, -Bx sin Wt + By cos Wt, Bz),
// plus a body-fixed offset; the MAG voltage is V = (A F)^-1 B (A = I, F = 1.2e-5 T/V, P-07).
#include <gtest/gtest.h>
#include "test_rng.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

extern "C" {
#include "hessi_mag.h"
}

namespace {

constexpr double kH = 0.125;  // [s]
constexpr double kPi = 3.14159265358979323846;
constexpr double kF = 1.2e-5;  // [T/V], P-07
constexpr double kT0 = 1000.0;  // start time [s]

using testutil::Rng;

// Rotating-field scenario (digest U-04): |B_perp| = amp rotating at omega, offset (ox, oy), Bz.
struct Scenario {
    double omega = 0.5;   // [rad/s]
    double amp = 30e-6;   // [T]
    double ox = 2e-6;     // body-fixed offset [T]
    double oy = -1e-6;    // [T]
    double bz = 20e-6;    // [T]
    double sigma = 0.0;   // MAG noise per axis [T]
    uint64_t seed = 1;
};

void BodyField(const Scenario &sc, double t, double b[3])
{
    const double th = sc.omega * t;
    // B_I = (amp, 0, bz): R_z(-th) * B_I
    b[0] = sc.amp * std::cos(th) + sc.ox;
    b[1] = -sc.amp * std::sin(th) + sc.oy;
    b[2] = sc.bz;
}

class MagRunner {
public:
    explicit MagRunner(const Scenario &sc) : sc_(sc), rng_(sc.seed)
    {
        hessi_params_init(&p_);
        hessi_mag_init(&s_);
    }
    // One cycle at t = kT0 + k*h
    void Step()
    {
        const double t = static_cast<double>(k_) * kH;
        double b[3];
        BodyField(sc_, t, b);
        double v[3];
        for (int i = 0; i < 3; ++i) {
            v[i] = (b[i] + (sc_.sigma > 0.0 ? sc_.sigma * rng_.Gauss() : 0.0)) / kF;
        }
        const double ip[3] = {0.0, 0.0, 0.0};
        hessi_mag_step(&s_, &p_, v, ip, kT0 + t, kH);
        ++k_;
    }
    void Run(long n)
    {
        for (long i = 0; i < n; ++i) {
            Step();
        }
    }
    hessi_params_t p_;
    hessi_mag_state_t s_;
    Scenario sc_;
    Rng rng_;
    long k_ = 0;
};

long CyclesFor(double periods, double omega)
{
    return static_cast<long>(std::ceil(periods * 2.0 * kPi / omega / kH));
}

}  // namespace

// ---------------------------------------------------------------- E-MAG (U-01)

// U-01, HESSI-4.1.1-R1/R2: A = I, F = diag(1.2e-5), zero bias: V = (1, -2, 0.5) V.
TEST(HessiMag, U01_Conversion_HESSI_4_1_1_R1)
{
    hessi_params_t p;
    hessi_params_init(&p);
    hessi_mag_cfg_t cfg;
    hessi_mag_cfg_default(&cfg);
    const double v[3] = {1.0, -2.0, 0.5};
    const double i0[3] = {0.0, 0.0, 0.0};
    double b[3];
    hessi_mag_field(&p, &cfg, v, i0, b);
    EXPECT_NEAR(b[0], 1.2e-5, 1e-18);
    EXPECT_NEAR(b[1], -2.4e-5, 1e-18);
    EXPECT_NEAR(b[2], 6.0e-6, 1e-18);
}

// U-01, HESSI-4.1.1-R1/R3: C_TQR = diag(4) V/A and I_M = (0.1, 0, 0) A -> B_x drops 4.8e-6 T.
TEST(HessiMag, U01_TqrCompensation_HESSI_4_1_1_R3)
{
    hessi_params_t p;
    hessi_params_init(&p);
    ASSERT_EQ(hessi_params_set(&p, HESSI_P_TQR_COMP11, 4.0), HESSI_PARAM_OK);
    ASSERT_EQ(hessi_params_set(&p, HESSI_P_TQR_COMP22, 4.0), HESSI_PARAM_OK);
    ASSERT_EQ(hessi_params_set(&p, HESSI_P_TQR_COMP33, 4.0), HESSI_PARAM_OK);
    hessi_mag_cfg_t cfg;
    hessi_mag_cfg_default(&cfg);
    const double v[3] = {1.0, -2.0, 0.5};
    const double ip[3] = {0.1, 0.0, 0.0};
    double b[3];
    hessi_mag_field(&p, &cfg, v, ip, b);
    EXPECT_NEAR(b[0], 1.2e-5 - 4.8e-6, 1e-18);
    EXPECT_NEAR(b[1], -2.4e-5, 1e-18);
    EXPECT_NEAR(b[2], 6.0e-6, 1e-18);
}

// HESSI-4.1.1-R2 (TQR_COMPij row-major, row i = MAG axis, column j = rod): COMP12 couples rod Y into MAG X.
TEST(HessiMag, TqrCompIndexOrder_HESSI_4_1_1_R2)
{
    hessi_params_t p;
    hessi_params_init(&p);
    ASSERT_EQ(hessi_params_set(&p, HESSI_P_TQR_COMP12, 2.0), HESSI_PARAM_OK);   // C(1,2)
    ASSERT_EQ(hessi_params_set(&p, HESSI_P_TQR_COMP31, -5.0), HESSI_PARAM_OK);  // C(3,1)
    hessi_mag_cfg_t cfg;
    hessi_mag_cfg_default(&cfg);
    const double v[3] = {0.0, 0.0, 0.0};
    double b[3];
    const double iy[3] = {0.0, 0.1, 0.0};
    hessi_mag_field(&p, &cfg, v, iy, b);
    EXPECT_NEAR(b[0], -2.0 * 0.1 * kF, 1e-20);
    EXPECT_NEAR(b[1], 0.0, 1e-20);
    EXPECT_NEAR(b[2], 0.0, 1e-20);
    const double ix[3] = {0.2, 0.0, 0.0};
    hessi_mag_field(&p, &cfg, v, ix, b);
    EXPECT_NEAR(b[0], 0.0, 1e-20);
    EXPECT_NEAR(b[2], 5.0 * 0.2 * kF, 1e-20);
}

// U-01, HESSI-4.1.1-R1 with OCR-07 (bias in tesla, after scaling) and P-22 (MAG_BIAS_Z).
TEST(HessiMag, U01_BiasInTesla_OCR07_HESSI_4_1_1_R1)
{
    hessi_params_t p;
    hessi_params_init(&p);
    ASSERT_EQ(hessi_params_set(&p, HESSI_P_MAG_BIAS_X, 1e-6), HESSI_PARAM_OK);
    ASSERT_EQ(hessi_params_set(&p, HESSI_P_MAG_BIAS_Y, -2e-6), HESSI_PARAM_OK);
    ASSERT_EQ(hessi_params_set(&p, HESSI_P_MAG_BIAS_Z, 3e-6), HESSI_PARAM_OK);
    hessi_mag_cfg_t cfg;
    hessi_mag_cfg_default(&cfg);
    const double v[3] = {1.0, -2.0, 0.5};
    const double i0[3] = {0.0, 0.0, 0.0};
    double b[3];
    hessi_mag_field(&p, &cfg, v, i0, b);
    EXPECT_NEAR(b[0], 1.2e-5 - 1e-6, 1e-18);
    EXPECT_NEAR(b[1], -2.4e-5 + 2e-6, 1e-18);
    EXPECT_NEAR(b[2], 6.0e-6 - 3e-6, 1e-18);
}

// HESSI-4.1.1-R1/R2: general A and F: B_i = sum_j A_ij F_j V_j (hand calculation).
TEST(HessiMag, AlignmentAndScale_HESSI_4_1_1_R2)
{
    hessi_params_t p;
    hessi_params_init(&p);
    hessi_mag_cfg_t cfg = {{{0.0, -1.0, 0.0}, {1.0, 0.0, 0.0}, {0.0, 0.0, 1.0}}, {1.0e-5, 2.0e-5, 3.0e-5}};
    const double v[3] = {1.0, 2.0, 3.0};
    const double i0[3] = {0.0, 0.0, 0.0};
    double b[3];
    hessi_mag_field(&p, &cfg, v, i0, b);
    EXPECT_NEAR(b[0], -4.0e-5, 1e-18);  // -F_y V_y
    EXPECT_NEAR(b[1], 1.0e-5, 1e-18);   //  F_x V_x
    EXPECT_NEAR(b[2], 9.0e-5, 1e-18);   //  F_z V_z
}

// DESIGN.md Sec 7, P-07: the calibration is a validated table; a bad load is rejected whole and
// counted, and the step then runs on the calibration that was in effect (here A = rotation, F given).
TEST(HessiMag, CalibrationLoadValidatedWhole_HESSI_4_1_1_R2)
{
    hessi_mag_state_t s;
    hessi_mag_init(&s);
    EXPECT_EQ(hessi_mag_cfg_check(&s.cfg), HESSI_MAG_OK);
    EXPECT_DOUBLE_EQ(s.cfg.F[0], 1.2e-5);  // P-07 default
    EXPECT_DOUBLE_EQ(s.cfg.A[1][1], 1.0);
    EXPECT_EQ(hessi_mag_cfg_check(nullptr), HESSI_MAG_EINVAL);

    const hessi_mag_cfg_t rot = {{{0.0, -1.0, 0.0}, {1.0, 0.0, 0.0}, {0.0, 0.0, 1.0}}, {1.0e-5, 2.0e-5, 3.0e-5}};
    hessi_mag_cfg_t bad = rot;
    bad.A[2][0] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(hessi_mag_load(&s, &bad), HESSI_MAG_EINVAL);
    bad = rot;
    bad.F[1] = 0.0;  // F must be > 0
    EXPECT_EQ(hessi_mag_load(&s, &bad), HESSI_MAG_EINVAL);
    bad = rot;
    bad.A[1][0] = 0.0;  // row 1 (the body y axis) zero: det A = 0
    bad.A[1][1] = 0.0;
    EXPECT_EQ(hessi_mag_load(&s, &bad), HESSI_MAG_EINVAL);
    EXPECT_EQ(s.n_rejected_loads, 3u);
    EXPECT_DOUBLE_EQ(s.cfg.F[1], 1.2e-5);  // nothing changed

    EXPECT_EQ(hessi_mag_load(&s, &rot), HESSI_MAG_OK);
    EXPECT_EQ(s.n_rejected_loads, 3u);
    hessi_params_t p;
    hessi_params_init(&p);
    const double v[3] = {1.0, 2.0, 3.0};
    const double i0[3] = {0.0, 0.0, 0.0};
    hessi_mag_step(&s, &p, v, i0, 0.0, kH);
    EXPECT_NEAR(s.b[0], -4.0e-5, 1e-18);  // hand calculation as in AlignmentAndScale
    EXPECT_NEAR(s.b[1], 1.0e-5, 1e-18);
    EXPECT_NEAR(s.b[2], 9.0e-5, 1e-18);
    hessi_mag_reset(&s);  // processing reset keeps the calibration and the load counter
    EXPECT_DOUBLE_EQ(s.cfg.F[2], 3.0e-5);
    EXPECT_EQ(s.n_rejected_loads, 3u);
    EXPECT_EQ(s.n_cycles, 0u);
}

// HESSI-4.1.1-R4/R5: B_f is LP_{A_LP_MAG}(B); first sample initialises (P-16).
TEST(HessiMag, FilterOnField_HESSI_4_1_1_R4)
{
    hessi_params_t p;
    hessi_params_init(&p);
    hessi_mag_state_t s;
    hessi_mag_init(&s);  // default calibration (P-07)
    const double i0[3] = {0.0, 0.0, 0.0};
    const double v1[3] = {1.0, 2.0, 3.0};
    hessi_mag_step(&s, &p, v1, i0, 0.0, kH);
    for (int i = 0; i < 3; ++i) {
        EXPECT_DOUBLE_EQ(s.bf[i], s.b[i]);
        EXPECT_NEAR(s.b[i], v1[i] * kF, 1e-18);
    }
    const double v2[3] = {-1.0, 0.0, 4.0};
    hessi_mag_step(&s, &p, v2, i0, kH, kH);
    const double ah = 15.708 * kH;  // P-02 default
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(s.bf[i], (v1[i] * kF + ah * v2[i] * kF) / (1.0 + ah), 1e-18);
    }
    EXPECT_NEAR(s.b_perp, std::hypot(s.bf[0], s.bf[1]), 1e-20);
    EXPECT_EQ(s.omega_valid, 0u);
    EXPECT_DOUBLE_EQ(s.omega_hat, 0.0);
}

// Bad input is normal input: a NaN voltage skips the cycle and is counted.
TEST(HessiMag, NonFiniteInputSkipsCycle)
{
    hessi_params_t p;
    hessi_params_init(&p);
    hessi_mag_state_t s;
    hessi_mag_init(&s);
    const double i0[3] = {0.0, 0.0, 0.0};
    const double v1[3] = {1.0, 2.0, 3.0};
    hessi_mag_step(&s, &p, v1, i0, 0.0, kH);
    const hessi_mag_state_t before = s;
    const double vbad[3] = {1.0, std::numeric_limits<double>::quiet_NaN(), 3.0};
    hessi_mag_step(&s, &p, vbad, i0, kH, kH);
    EXPECT_EQ(s.n_bad_input, 1u);
    EXPECT_EQ(s.n_cycles, before.n_cycles);
    for (int i = 0; i < 3; ++i) {
        EXPECT_DOUBLE_EQ(s.bf[i], before.bf[i]);
    }
    hessi_mag_step(&s, &p, v1, i0, 2 * kH, 0.0);  // h = 0
    EXPECT_EQ(s.n_bad_input, 2u);
}

// ---------------------------------------------------------------- crossing time (U-03)

// U-03, HESSI-4.1.2-R2: B_old = +1e-6, B = -3e-6 -> t_cross = t_c - 0.09375 s.
TEST(HessiMag, U03_CrossTimeFormula_HESSI_4_1_2_R2)
{
    EXPECT_NEAR(hessi_mag_cross_time(500.0, -3e-6, 1e-6, kH), 500.0 - 0.09375, 1e-12);
    EXPECT_DOUBLE_EQ(hessi_mag_cross_time(500.0, 1e-6, 1e-6, kH), 500.0);  // degenerate guard
}

// U-03 through the estimator, HESSI-4.1.2-R1/R2: the same two samples confirm a crossing at t_c - 0.09375.
TEST(HessiMag, U03_CrossTimeInEstimator_HESSI_4_1_2_R1_R2)
{
    hessi_spin_axis_t ax{};
    const double hys = 6.7e-7;
    hessi_spin_axis_step(&ax, 5e-6, 99.75, kH, hys);   // acquire Schmitt +1
    EXPECT_EQ(ax.schmitt, 1);
    hessi_spin_axis_step(&ax, 1e-6, 99.875, kH, hys);  // B_old = +1e-6
    EXPECT_EQ(ax.n_cross, 0u);
    hessi_spin_axis_step(&ax, -3e-6, 100.0, kH, hys);  // B = -3e-6 beyond -hys: confirmed
    EXPECT_EQ(ax.n_cross, 1u);
    EXPECT_EQ(ax.schmitt, -1);
    EXPECT_NEAR(ax.t_cross_old1, 100.0 - 0.09375, 1e-12);
    EXPECT_DOUBLE_EQ(ax.b_old, -3e-6);  // HESSI-4.1.2-R4
}

// HESSI-4.1.2-R6 (P-14): inside the hysteresis band no crossing is confirmed; the confirmed time is
// the raw crossing interpolated between the straddling samples (exact for a linear ramp).
TEST(HessiMag, HysteresisConfirmsRawCrossing_HESSI_4_1_2_R6)
{
    hessi_spin_axis_t ax{};
    const double hys = 6.7e-7;
    // linear ramp b(t) = 2e-6 - 4e-6 * (t - 10): zero at t = 10.5 s
    auto b = [](double t) { return 2e-6 - 4e-6 * (t - 10.0); };
    double t = 10.0;
    int flips_at = -1;
    for (int k = 0; k < 12; ++k, t += kH) {
        const uint32_t before = ax.n_cross;
        hessi_spin_axis_step(&ax, b(t), t, kH, hys);
        if (ax.n_cross != before && flips_at < 0) {
            flips_at = k;
        }
    }
    // b < -6.7e-7 first at t = 10.75 -> b = -1e-6 (k = 6); the sample at 10.625 (-5e-7) is in the band
    EXPECT_EQ(flips_at, 6);
    EXPECT_EQ(ax.n_cross, 1u);
    EXPECT_NEAR(ax.t_cross_old1, 10.5, 1e-12);
}

// HESSI-4.1.2-R6: noise chatter around zero. Literal sign test (hys = 0) counts every sign change;
// with B_HYS only one crossing is confirmed, at the last raw crossing (hand calculation).
TEST(HessiMag, HysteresisSuppressesChatter_HESSI_4_1_2_R1_R6)
{
    const double seq[] = {1e-6, -1e-7, 2e-7, -1e-7, -2e-6};
    hessi_spin_axis_t lit{};
    hessi_spin_axis_t hys{};
    double t = 0.0;
    for (double bv : seq) {
        hessi_spin_axis_step(&lit, bv, t, kH, 0.0);
        hessi_spin_axis_step(&hys, bv, t, kH, 6.7e-7);
        t += kH;
    }
    EXPECT_EQ(lit.n_cross, 3u);
    EXPECT_EQ(hys.n_cross, 1u);
    // last raw crossing between samples 2 (+2e-7 at 0.25 s) and 3 (-1e-7 at 0.375 s):
    // t = 0.375 - (-1e-7)(0.125)/(-1e-7 - 2e-7) = 0.375 - 0.125/3
    EXPECT_NEAR(hys.t_cross_old1, 0.375 - kH / 3.0, 1e-12);
}

// ---------------------------------------------------------------- spin estimator (U-04)

// U-04 noise-free, HESSI-4.1.2-R3/R5 (P = 2 pi, full period, OCR-01): |err| < 1e-4 Omega after 2.5 periods.
TEST(HessiMag, U04_NoiseFree_HESSI_4_1_2_R3_R5)
{
    for (double om : {0.035, 0.5, 1.5708, 2.0}) {
        Scenario sc;
        sc.omega = om;
        MagRunner r(sc);
        r.Run(CyclesFor(2.5, om));
        SCOPED_TRACE(om);
        ASSERT_EQ(r.s_.omega_valid, 1u);
        EXPECT_LT(std::fabs(r.s_.omega_hat - om), 1e-4 * om);
        EXPECT_EQ(r.s_.n_gated, 0u);
        EXPECT_EQ(r.s_.axis[0].valid, 1u);
        EXPECT_EQ(r.s_.axis[1].valid, 1u);
        // HESSI-4.1.2-R5: both valid -> average of the two axes
        EXPECT_DOUBLE_EQ(r.s_.omega_hat, 0.5 * (r.s_.axis[0].omega + r.s_.axis[1].omega));
    }
}

// U-04 with MAG noise sigma = 1.33e-7 T (4 mG 3-sigma), HESSI-4.1.2-R3/R6: |err| < 1e-2 Omega.
TEST(HessiMag, U04_WithNoise_HESSI_4_1_2_R3_R6)
{
    for (double om : {0.035, 0.5, 1.5708, 2.0}) {
        for (uint64_t seed : {11ull, 12ull, 13ull}) {
            Scenario sc;
            sc.omega = om;
            sc.sigma = 1.33e-7;
            sc.seed = seed;
            MagRunner r(sc);
            r.Run(CyclesFor(2.5, om));
            SCOPED_TRACE(::testing::Message() << "omega " << om << " seed " << seed);
            ASSERT_EQ(r.s_.omega_valid, 1u);
            EXPECT_LT(std::fabs(r.s_.omega_hat - om), 1e-2 * om);
        }
    }
}

// U-04 / OCR-01: the full-period form cancels a body-fixed offset; the literal P = pi on consecutive
// crossings would alternate. Closed form for Bx = A cos(Wt) + ox: zeros at Wt = +-acos(-ox/A) + 2 pi n,
// so half-period intervals are 2 phi0/W and (2 pi - 2 phi0)/W.
TEST(HessiMag, U04_FullPeriodCancelsOffset_OCR01_HESSI_4_1_2_R3)
{
    const double om = 0.5;
    const double amp = 30e-6;
    const double ox = 2e-6;
    const double phi0 = std::acos(-ox / amp);
    const double half_a = 2.0 * phi0 / om;
    const double half_b = (2.0 * kPi - 2.0 * phi0) / om;
    const double lit_a = kPi / half_a;  // literal P = pi estimates
    const double lit_b = kPi / half_b;
    EXPECT_GT(std::fabs(lit_a - om), 0.03 * om);  // documents the alternation (about +-4 %)
    EXPECT_GT(std::fabs(lit_b - om), 0.03 * om);
    EXPECT_LT((lit_a - om) * (lit_b - om), 0.0);

    Scenario sc;
    sc.omega = om;
    MagRunner r(sc);
    r.Run(CyclesFor(2.5, om));
    // every full-period value on the x axis is accurate (the x axis carries the +2 uT offset)
    EXPECT_EQ(r.s_.axis[0].valid, 1u);
    EXPECT_LT(std::fabs(r.s_.axis[0].omega - om), 1e-4 * om);
    EXPECT_GE(r.s_.axis[0].n_accept, 2u);
}

// HESSI-4.1.2-R5 / P-14: only one axis valid -> Omega_hat = that axis. B_y offset 40 uT > 30 uT
// amplitude, so B_yf never crosses zero.
TEST(HessiMag, U04_SingleAxisValid_HESSI_4_1_2_R5_R6)
{
    Scenario sc;
    sc.omega = 0.5;
    sc.ox = 0.0;
    sc.oy = 40e-6;
    MagRunner r(sc);
    r.Run(CyclesFor(3.0, sc.omega));
    ASSERT_EQ(r.s_.omega_valid, 1u);
    EXPECT_EQ(r.s_.axis[1].valid, 0u);
    EXPECT_EQ(r.s_.axis[1].n_cross, 0u);
    EXPECT_EQ(r.s_.axis[0].valid, 1u);
    EXPECT_DOUBLE_EQ(r.s_.omega_hat, r.s_.axis[0].omega);
    EXPECT_LT(std::fabs(r.s_.omega_hat - 0.5), 1e-4 * 0.5);
}

// HESSI-4.1.2-R6 (P-14): validity needs a full period: after the first crossing pair no estimate.
TEST(HessiMag, U04_ValidOnlyAfterFullPeriod_HESSI_4_1_2_R6)
{
    Scenario sc;
    sc.omega = 0.5;
    MagRunner r(sc);
    while (r.s_.axis[0].n_cross < 2u && r.k_ < 1000) {
        r.Step();
        if (r.s_.axis[0].n_cross < 2u) {
            EXPECT_EQ(r.s_.axis[0].valid, 0u);
        }
    }
    EXPECT_EQ(r.s_.axis[0].valid, 0u);  // two crossings = half a period: not yet
    while (r.s_.axis[0].n_cross < 3u && r.k_ < 1000) {
        r.Step();
    }
    EXPECT_EQ(r.s_.axis[0].valid, 1u);
    EXPECT_EQ(r.s_.axis[0].n_accept, 1u);
}

// HESSI-4.1.2-R6 (P-14 plausibility): a 3 rad/s spin gives full-period values > 2 rad/s, all rejected.
TEST(HessiMag, U04_ImplausibleRateRejected_HESSI_4_1_2_R6)
{
    Scenario sc;
    sc.omega = 3.0;
    MagRunner r(sc);
    r.Run(CyclesFor(4.0, sc.omega));
    EXPECT_EQ(r.s_.omega_valid, 0u);
    EXPECT_DOUBLE_EQ(r.s_.omega_hat, 0.0);
    EXPECT_GT(r.s_.axis[0].n_reject + r.s_.axis[1].n_reject, 4u);
    EXPECT_EQ(r.s_.axis[0].n_accept + r.s_.axis[1].n_accept, 0u);
    EXPECT_GT(r.s_.crossings, 8u);
}

// U-04 gate, HESSI-4.1.2-R6 (P-14): |B_perp| = 3 uT < B_PERP_MIN = 5 uT -> no update, no estimate.
TEST(HessiMag, U04_GateNoEstimate_HESSI_4_1_2_R6)
{
    Scenario sc;
    sc.omega = 0.5;
    sc.amp = 3e-6;
    sc.ox = 0.0;
    sc.oy = 0.0;
    MagRunner r(sc);
    const long n = CyclesFor(5.0, sc.omega);
    r.Run(n);
    EXPECT_EQ(r.s_.omega_valid, 0u);
    EXPECT_EQ(r.s_.crossings, 0u);
    EXPECT_EQ(r.s_.n_gated, static_cast<uint32_t>(n));
    EXPECT_EQ(r.s_.gated, 1u);
}

// U-04 gate, HESSI-4.1.2-R6: after a valid estimate, a 3 uT field holds it exactly, clears the
// crossing history, raises the stale flag after 600 s, and the estimate recovers afterwards.
TEST(HessiMag, U04_GateHoldsEstimate_HESSI_4_1_2_R6)
{
    Scenario sc;
    sc.omega = 0.5;
    sc.ox = 0.0;
    sc.oy = 0.0;
    MagRunner r(sc);
    r.Run(CyclesFor(2.5, sc.omega));
    ASSERT_EQ(r.s_.omega_valid, 1u);
    EXPECT_EQ(r.s_.stale, 0u);

    r.sc_.amp = 3e-6;  // field now within ~6 deg of the spin axis
    while (r.s_.gated == 0u && r.k_ < 100000) {
        r.Step();
    }
    const double held = r.s_.omega_hat;
    const uint32_t crossings = r.s_.crossings;
    EXPECT_EQ(r.s_.axis[0].n_hist, 0u);
    EXPECT_EQ(r.s_.axis[1].n_hist, 0u);
    const long ngate = static_cast<long>(700.0 / kH);  // > 600 s staleness limit
    r.Run(ngate);
    EXPECT_EQ(r.s_.gated, 1u);
    EXPECT_DOUBLE_EQ(r.s_.omega_hat, held);
    EXPECT_EQ(r.s_.omega_valid, 1u);
    EXPECT_EQ(r.s_.crossings, crossings);
    EXPECT_GE(r.s_.n_gated, static_cast<uint32_t>(ngate));
    EXPECT_EQ(r.s_.stale, 1u);
    EXPECT_LT(std::fabs(held - 0.5), 1e-4 * 0.5);

    // back to 30 uT at a different rate: history was cleared, so the new rate is measured cleanly
    r.sc_.amp = 30e-6;
    r.sc_.omega = 0.45;  // the phase jump at the switch is harmless: the history restarts
    r.Run(CyclesFor(2.5, 0.45));
    EXPECT_EQ(r.s_.gated, 0u);
    EXPECT_EQ(r.s_.stale, 0u);
    EXPECT_LT(std::fabs(r.s_.omega_hat - 0.45), 1e-3 * 0.45);
}

// U-04 hysteresis, HESSI-4.1.2-R6 (P-14): at Omega_A = 0.035 rad/s with MAG noise, the literal sign
// test (B_HYS = 0) produces spurious rates; with B_HYS = 6.7e-7 T every accepted value is within 1 %.
TEST(HessiMag, U04_HysteresisSuppressesSpuriousRates_HESSI_4_1_2_R6)
{
    const double om = 0.035;
    int spurious_lit = 0;
    int spurious_hys = 0;
    int accepted_hys = 0;
    for (uint64_t seed : {21ull, 22ull, 23ull, 24ull, 25ull}) {
        for (int mode = 0; mode < 2; ++mode) {
            Scenario sc;
            sc.omega = om;
            sc.sigma = 1.33e-7;
            sc.seed = seed;
            MagRunner r(sc);
            if (mode == 0) {
                ASSERT_EQ(hessi_params_set(&r.p_, HESSI_P_SPIN_EST_HYST, 0.0), HESSI_PARAM_OK);
            }
            uint32_t acc[2] = {0u, 0u};
            const long n = CyclesFor(10.0, om);
            for (long k = 0; k < n; ++k) {
                r.Step();
                for (int c = 0; c < 2; ++c) {
                    if (r.s_.axis[c].n_accept != acc[c]) {
                        acc[c] = r.s_.axis[c].n_accept;
                        const bool bad = std::fabs(r.s_.axis[c].omega - om) > 1e-2 * om;
                        if (mode == 0) {
                            spurious_lit += bad ? 1 : 0;
                        } else {
                            spurious_hys += bad ? 1 : 0;
                            ++accepted_hys;
                        }
                    }
                }
            }
            const uint32_t rej = r.s_.axis[0].n_reject + r.s_.axis[1].n_reject;
            if (mode == 0) {
                spurious_lit += static_cast<int>(rej);
            } else {
                spurious_hys += static_cast<int>(rej);
            }
        }
    }
    EXPECT_GT(spurious_lit, 0);
    EXPECT_EQ(spurious_hys, 0);
    EXPECT_GE(accepted_hys, 5 * 2 * 15);  // ~19 full-period values per axis per run
}
