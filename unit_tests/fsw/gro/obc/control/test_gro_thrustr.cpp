// Unit tests: GRO OBC thruster command processing THRUSTR (seed Sec 5.2.4.3, lines 5413-5541; digest E sec 2.3,
// verification ideas TH-1..TH-5). Requirements: GRO-5.2.4.3-R2..R9. Decisions D-110 (ITURN, WC while not turning),
// D-111 (DD_3 sign).
// Expected values: the closed-form rotation of a frame turning at a constant body rate, written here
// independently of the module as direction cosine matrices (Wertz: A(q) maps reference to body components,
// A(q) = (q4^2 - |v|^2) I + 2 v v^T - 2 q4 [v x]; turning by phi about the body axis e gives
// A(t) = A(e, phi) A(q0), A(e, phi) = cos(phi) I + (1 - cos(phi)) e e^T - sin(phi) [e x]), and for TH-4 the exact
// half-angle quaternion (e sin B, cos B). The seed's literal printed form is transcribed below (LiteralStep) to
// show that it fails the same oracle (TH-2).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>

extern "C" {
#include "gro_thrustr.h"
}

namespace {

using Mat3 = std::array<std::array<double, 3>, 3>;

Mat3 DcmOfQuat(const double q[4])
{
    const double v[3] = {q[0], q[1], q[2]};
    const double q4 = q[3];
    const double vv = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    Mat3 a{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) a[i][j] = (i == j ? q4 * q4 - vv : 0.0) + 2.0 * v[i] * v[j];
    // -2 q4 [v x]
    a[0][1] += 2.0 * q4 * v[2];
    a[0][2] -= 2.0 * q4 * v[1];
    a[1][0] -= 2.0 * q4 * v[2];
    a[1][2] += 2.0 * q4 * v[0];
    a[2][0] += 2.0 * q4 * v[1];
    a[2][1] -= 2.0 * q4 * v[0];
    return a;
}

Mat3 EulerAxisDcm(const double e[3], double phi)
{
    const double c = std::cos(phi), s = std::sin(phi);
    Mat3 a{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) a[i][j] = (i == j ? c : 0.0) + (1.0 - c) * e[i] * e[j];
    a[0][1] += s * e[2];
    a[0][2] -= s * e[1];
    a[1][0] -= s * e[2];
    a[1][2] += s * e[0];
    a[2][0] += s * e[1];
    a[2][1] -= s * e[0];
    return a;
}

Mat3 Mul(const Mat3& a, const Mat3& b)
{
    Mat3 r{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k) r[i][j] += a[i][k] * b[k][j];
    return r;
}

double MaxDiff(const Mat3& a, const Mat3& b)
{
    double m = 0.0;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) m = std::max(m, std::fabs(a[i][j] - b[i][j]));
    return m;
}

// Oracle: A(q0) turned for time t at the constant body rate w.
Mat3 Oracle(const double q0[4], const double w[3], double t)
{
    const double n = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    const double e[3] = {w[0] / n, w[1] / n, w[2] / n};
    return Mul(EulerAxisDcm(e, n * t), DcmOfQuat(q0));
}

void Normalise(double q[4])
{
    const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    for (int i = 0; i < 4; ++i) q[i] /= n;
}

// The seed's THRUSTR as printed (lines 5450-5530): ITURN toggles every pass, WC = WCS while not turning,
// DD_3 = C2 q1 - C1 q2 - C3 q4. Returns nothing; q is DTCP, iturn the saved flag.
void LiteralStep(double q[4], int& iturn, const double w[3], double tsth)
{
    iturn = (iturn == 0) ? 1 : 0;
    if (iturn == 0) return;
    const double b = 0.5 * tsth * std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    const double s = 0.5 * (1.0 - b * b / 6.0 + b * b * b * b / 120.0);
    const double cb = 1.0 - b * b / 2.0 + b * b * b * b / 24.0;
    const double c1 = s * w[0] * tsth, c2 = s * w[1] * tsth, c3 = s * w[2] * tsth;
    const double dd[4] = {c3 * q[1] - c2 * q[2] + c1 * q[3], -c3 * q[0] + c1 * q[2] + c2 * q[3],
                          c2 * q[0] - c1 * q[1] - c3 * q[3], -c1 * q[0] - c2 * q[1] - c3 * q[2]};
    for (int i = 0; i < 4; ++i) q[i] = cb * q[i] + dd[i];
    if (q[3] < 0.0)
        for (int i = 0; i < 4; ++i) q[i] = -q[i];
    const double e = 0.5 * (3.0 - (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]));
    for (int i = 0; i < 4; ++i) q[i] *= e;
}

constexpr double kT = 0.256;

}  // namespace

// TH-1: GRO-5.2.4.3-R2 (init latches DINIT, WCI, TTURN), R3/R4 (no turn while TF <= TTURNS: DTCP held, WC = 0;
// D-110), R8 (WC = WCS once turning).
// Requirements: GRO-5.2.4.3-R2, GRO-5.2.4.3-R3, GRO-5.2.4.3-R4, GRO-5.2.4.3-R8.
TEST(GroThrustr, TH1_InitLatchesAndHoldsUntilTturn_R2_R3_R4_R8)
{
    gro_thrustr_state_t s;
    gro_thrustr_init(&s);
    double q[4] = {0.1, -0.2, 0.3, 0.9};
    Normalise(q);
    const double w[3] = {0.001, -0.002, 0.003};
    ASSERT_EQ(gro_thrustr_set_dinit(&s, q), GRO_THRUSTR_OK);
    ASSERT_EQ(gro_thrustr_set_wci(&s, w), GRO_THRUSTR_OK);
    ASSERT_EQ(gro_thrustr_set_tturn(&s, 100.0), GRO_THRUSTR_OK);
    ASSERT_EQ(s.tcpinit, 1u);  // App. D TCPON default
    for (int k = 0; k <= 10; ++k) {
        ASSERT_EQ(gro_thrustr_step(&s, 90.0 + k * 1.0), GRO_THRUSTR_OK);  // TF 90 .. 100 (= TTURN: not >)
        EXPECT_EQ(s.tcpinit, 0u);
        EXPECT_EQ(s.iturn, 0u);
        for (int i = 0; i < 4; ++i) EXPECT_EQ(s.dtcp[i], q[i]);
        for (int i = 0; i < 3; ++i) {
            EXPECT_EQ(s.wcs[i], w[i]);
            EXPECT_EQ(s.wc[i], 0.0);  // D-110: no commanded rate to a target that does not turn
        }
        EXPECT_EQ(s.tturns, 100.0);
    }
    // A new WCI / TTURN does nothing until the next TCPINIT (the seed latches them at init).
    const double w2[3] = {0.0, 0.0, 0.05};
    ASSERT_EQ(gro_thrustr_set_wci(&s, w2), GRO_THRUSTR_OK);
    ASSERT_EQ(gro_thrustr_step(&s, 100.256), GRO_THRUSTR_OK);
    EXPECT_EQ(s.iturn, 1u);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(s.wc[i], w[i]);  // TH-5 / R8: exactly WCS
}

// TH-2: GRO-5.2.4.3-R5, R6, R7 against the exact rotation; D-111. N = 1000 steps at |w| = 0.01 rad/s about a
// generic axis from a generic q0. The literal printed form (toggle + "- C3 DTCP4") misses the same oracle by
// orders of magnitude.
// Requirements: GRO-5.2.4.3-R5, GRO-5.2.4.3-R6, GRO-5.2.4.3-R7.
TEST(GroThrustr, TH2_PropagationMatchesExactRotation_LiteralFails_R5_R6_R7)
{
    double q0[4] = {0.3, -0.5, 0.1, 0.8};
    Normalise(q0);
    double w[3] = {0.004, -0.007, 0.0058};
    const double wn = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    for (double& x : w) x *= 0.01 / wn;  // |w| = 0.01 rad/s
    gro_thrustr_state_t s;
    gro_thrustr_init(&s);
    ASSERT_EQ(gro_thrustr_set_dinit(&s, q0), GRO_THRUSTR_OK);
    ASSERT_EQ(gro_thrustr_set_wci(&s, w), GRO_THRUSTR_OK);
    ASSERT_EQ(gro_thrustr_set_tturn(&s, 0.0), GRO_THRUSTR_OK);
    double lit[4] = {q0[0], q0[1], q0[2], q0[3]};
    int lit_iturn = 0;
    const int n = 1000;
    for (int k = 1; k <= n; ++k) {
        ASSERT_EQ(gro_thrustr_step(&s, k * kT), GRO_THRUSTR_OK);
        LiteralStep(lit, lit_iturn, w, kT);
    }
    const Mat3 want = Oracle(q0, w, n * kT);  // 2.56 rad turned
    EXPECT_LT(MaxDiff(DcmOfQuat(s.dtcp), want), 1e-9);
    EXPECT_GT(MaxDiff(DcmOfQuat(lit), want), 0.1);

    // The DD_3 sign alone (no toggle): yaw turn from identity must give (0, 0, sin(wt/2), cos(wt/2)).
    const double wz[3] = {0.0, 0.0, 0.01};
    double qz[4] = {0.0, 0.0, 0.0, 1.0}, ql[4] = {0.0, 0.0, 0.0, 1.0};
    for (int k = 0; k < n; ++k) {
        gro_thrustr_propagate(qz, wz, kT);
        int always = 0;  // toggles to 1 each call: the literal DD_3 without the toggle's skipped passes
        LiteralStep(ql, always, wz, kT);
    }
    const double half = 0.5 * 0.01 * n * kT;
    EXPECT_NEAR(qz[2], std::sin(half), 1e-10);
    EXPECT_NEAR(qz[3], std::cos(half), 1e-10);
    EXPECT_NEAR(qz[0], 0.0, 1e-15);
    EXPECT_NEAR(qz[1], 0.0, 1e-15);
    EXPECT_GT(std::fabs(ql[2] - std::sin(half)), 0.1);  // printed "- C3 DTCP4" turns the wrong way
}

// TH-3: GRO-5.2.4.3-R6 (q4 >= 0), R7 (normalisation): 1e4 steps at the largest accepted rate.
// Requirements: GRO-5.2.4.3-R6, GRO-5.2.4.3-R7.
TEST(GroThrustr, TH3_NormAndSignOver1e4Steps_R6_R7)
{
    gro_thrustr_state_t s;
    gro_thrustr_init(&s);
    const double w[3] = {0.1, -0.1, 0.1};  // wci_max on every axis
    ASSERT_EQ(gro_thrustr_set_wci(&s, w), GRO_THRUSTR_OK);
    for (int k = 1; k <= 10000; ++k) {
        ASSERT_EQ(gro_thrustr_step(&s, k * kT), GRO_THRUSTR_OK);
        const double nn = std::sqrt(s.dtcp[0] * s.dtcp[0] + s.dtcp[1] * s.dtcp[1] + s.dtcp[2] * s.dtcp[2] +
                                    s.dtcp[3] * s.dtcp[3]);
        ASSERT_LT(std::fabs(nn - 1.0), 1e-9) << k;
        ASSERT_GE(s.dtcp[3], 0.0) << k;
    }
    EXPECT_EQ(s.n_turn, 10000u);
}

// TH-4: GRO-5.2.4.3-R5 series accuracy. One step from identity about X with half-angle B: exact result
// (sin B, 0, 0, cos B). Hand bound: the series drop B^6/720 in cos and B^7/5040 in sin, normalisation
// first order: error < B^6/720 (1.4e-9 at B = 0.1).
// Requirements: GRO-5.2.4.3-R5.
TEST(GroThrustr, TH4_SeriesAccuracyOneStep_R5)
{
    for (double b : {1e-4, 1e-3, 0.01, 0.05, 0.1}) {
        const double w[3] = {2.0 * b / kT, 0.0, 0.0};
        double q[4] = {0.0, 0.0, 0.0, 1.0};
        gro_thrustr_propagate(q, w, kT);
        const double bound = std::pow(b, 6) / 720.0 + 1e-16;
        EXPECT_NEAR(q[0], std::sin(b), bound) << b;
        EXPECT_NEAR(q[3], std::cos(b), bound) << b;
        EXPECT_EQ(q[1], 0.0);
        EXPECT_EQ(q[2], 0.0);
    }
}

// TH-5: GRO-5.2.4.3-R8, R9: after TTURN, WC equals WCS exactly every cycle; TCPON re-initialises DTCP.
// Requirements: GRO-5.2.4.3-R8, GRO-5.2.4.3-R2.
TEST(GroThrustr, TH5_WcEqualsWcsAfterTturnAndTcponRestarts_R8_R2)
{
    gro_thrustr_state_t s;
    gro_thrustr_init(&s);
    const double w[3] = {-0.003, 0.0021, 0.0};
    ASSERT_EQ(gro_thrustr_set_wci(&s, w), GRO_THRUSTR_OK);
    ASSERT_EQ(gro_thrustr_set_tturn(&s, 5.0), GRO_THRUSTR_OK);
    for (int k = 0; k < 100; ++k) {
        const double tf = 4.0 + k * kT;
        ASSERT_EQ(gro_thrustr_step(&s, tf), GRO_THRUSTR_OK);
        for (int i = 0; i < 3; ++i) EXPECT_EQ(s.wc[i], tf > 5.0 ? w[i] : 0.0);
    }
    EXPECT_GT(std::fabs(s.dtcp[0]), 1e-3);  // it turned
    gro_thrustr_request_init(&s);           // TCPON
    ASSERT_EQ(gro_thrustr_step(&s, 1000.0), GRO_THRUSTR_OK);
    // DINIT identity, turned by one step 0.256 s at w (TF > TTURNS): q = (0.5 w T, ...) to first order
    EXPECT_NEAR(s.dtcp[0], 0.5 * w[0] * kT, 1e-9);
    EXPECT_NEAR(s.dtcp[1], 0.5 * w[1] * kT, 1e-9);
    EXPECT_EQ(gro_thrustr_set_tcpinit(&s, 0u), GRO_THRUSTR_OK);
    EXPECT_EQ(s.tcpinit, 0u);
    EXPECT_EQ(gro_thrustr_set_tcpinit(&s, 2u), GRO_THRUSTR_EINVAL);
}

// Bad input (issue 14 "DINIT that is not a unit quaternion"): refused, counted, state unchanged.
// Requirements: GRO-5.2.4.3-R2.
TEST(GroThrustr, BadDinitWciTturnRefusedStateUnchanged)
{
    gro_thrustr_state_t s;
    gro_thrustr_init(&s);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    const double bad_q[][4] = {{0.0, 0.0, 0.0, 1.1},   {0.0, 0.0, 0.0, 0.0}, {nan, 0.0, 0.0, 1.0},
                               {0.0, inf, 0.0, 1.0},    {0.5, 0.5, 0.5, 0.5 + 1e-5}};
    for (const auto& q : bad_q) EXPECT_EQ(gro_thrustr_set_dinit(&s, q), GRO_THRUSTR_EINVAL);
    EXPECT_EQ(gro_thrustr_set_dinit(&s, nullptr), GRO_THRUSTR_EINVAL);
    EXPECT_EQ(s.n_rejected_dinit, 6u);
    EXPECT_EQ(s.dinit[3], 1.0);
    EXPECT_EQ(s.dinit[0], 0.0);
    const double good[4] = {0.5, 0.5, 0.5, 0.5};
    EXPECT_EQ(gro_thrustr_set_dinit(&s, good), GRO_THRUSTR_OK);

    const double bad_w[][3] = {{0.1000001, 0.0, 0.0}, {0.0, nan, 0.0}, {0.0, 0.0, -inf}};
    for (const auto& w : bad_w) EXPECT_EQ(gro_thrustr_set_wci(&s, w), GRO_THRUSTR_EINVAL);
    EXPECT_EQ(s.n_rejected_wci, 3u);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(s.wci[i], 0.0);

    EXPECT_EQ(gro_thrustr_set_tturn(&s, -1.0), GRO_THRUSTR_EINVAL);
    EXPECT_EQ(gro_thrustr_set_tturn(&s, nan), GRO_THRUSTR_EINVAL);
    EXPECT_EQ(s.n_rejected_tturn, 2u);
    EXPECT_EQ(s.tturn, 0.0);

    // TF NaN: outputs held, counted.
    ASSERT_EQ(gro_thrustr_step(&s, 10.0), GRO_THRUSTR_OK);
    const gro_thrustr_state_t before = s;
    EXPECT_EQ(gro_thrustr_step(&s, nan), GRO_THRUSTR_EINVAL);
    EXPECT_EQ(gro_thrustr_step(&s, inf), GRO_THRUSTR_EINVAL);
    EXPECT_EQ(s.n_bad_tf, 2u);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(s.dtcp[i], before.dtcp[i]);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(s.wc[i], before.wc[i]);
}

TEST(GroThrustr, LoadRejectsOutOfRangeStateUnchanged)
{
    gro_thrustr_state_t s;
    gro_thrustr_init(&s);
    gro_thrustr_cfg_t c;
    gro_thrustr_cfg_default(&c);
    EXPECT_EQ(gro_thrustr_cfg_check(&c), GRO_THRUSTR_OK);
    EXPECT_EQ(gro_thrustr_cfg_check(nullptr), GRO_THRUSTR_EINVAL);
    const gro_thrustr_cfg_t bad[] = {
        {0.0, 0.1, 1e-6},  {-0.256, 0.1, 1e-6}, {2.1, 0.1, 1e-6}, {0.256, 0.11, 1e-6},
        {0.256, -0.1, 1e-6}, {0.256, 0.1, 0.0}, {0.256, 0.1, 0.02},
        {std::numeric_limits<double>::quiet_NaN(), 0.1, 1e-6},
        {2.048, 0.1, 1e-6},  // 0.5 * 2.048 * sqrt(3) * 0.1 = 0.177 rad > GRO_THRUSTR_B_MAX
    };
    for (const auto& b : bad) {
        EXPECT_EQ(gro_thrustr_load(&s, &b), GRO_THRUSTR_EINVAL);
        EXPECT_EQ(s.cfg.tsth, 0.256);
        EXPECT_EQ(s.cfg.wci_max, 0.1);
        EXPECT_EQ(s.cfg.qnorm_tol, 1e-6);
    }
    EXPECT_EQ(s.n_rejected_loads, sizeof(bad) / sizeof(bad[0]));
    // A held WCI above the new limit refuses the load.
    const double w[3] = {0.05, 0.0, 0.0};
    ASSERT_EQ(gro_thrustr_set_wci(&s, w), GRO_THRUSTR_OK);
    const gro_thrustr_cfg_t tighter = {0.256, 0.01, 1e-6};
    EXPECT_EQ(gro_thrustr_load(&s, &tighter), GRO_THRUSTR_EINVAL);
    const gro_thrustr_cfg_t ok = {0.512, 0.05, 1e-5};
    EXPECT_EQ(gro_thrustr_load(&s, &ok), GRO_THRUSTR_OK);
    EXPECT_EQ(s.cfg.tsth, 0.512);
}
