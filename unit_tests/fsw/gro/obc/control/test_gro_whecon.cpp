// Unit tests: GRO OBC wheel control and distribution WHECON (seed Sec 5.2.4.5; digest E sec 2.5, 4 WH-1..WH-8;
// D-101, D-102). Requirements: GRO-5.2.4.5-R2..R19 (R1, the rate and order, belongs to the executive's schedule).
// Expected values: hand calculations in the comments (trapezoid sums, HDIS, count rounding, detection cycle
// counts), closed forms (the Tustin Butterworth's -3 dB point, -A TW = TF with independently built axes), and for
// WH-8 an independent wheel model written here (rigid rotor, Coulomb + viscous friction, 60-count tachometer).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstring>
#include <limits>

#include "gro_icd_scales.h"
#include "test_rng.hpp"

extern "C" {
#include "gro_atterr.h"
#include "gro_whecon.h"
#include "gro_wheel_geom.h"
}

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kT = 0.512;

Eigen::Matrix<double, 3, 4> Axes()
{  // independent of the flight code: +X_B tilted 61 deg towards azimuths 135, 45, 225, -45 deg (Y towards Z)
    const double beta = 61.0 * kPi / 180.0;
    const double az[4] = {135.0, 45.0, 225.0, -45.0};
    Eigen::Matrix<double, 3, 4> a;
    for (int j = 0; j < 4; ++j) {
        const double p = az[j] * kPi / 180.0;
        a.col(j) << std::cos(beta), std::sin(beta) * std::cos(p), std::sin(beta) * std::sin(p);
    }
    return a;
}

gro_whecon_input_t In(double ex = 0, double ey = 0, double ez = 0)
{
    gro_whecon_input_t in{};
    in.e[0] = ex;
    in.e[1] = ey;
    in.e[2] = ez;
    in.failw = 0u;
    in.cmdwhe = 1u;
    in.acsint_ms = 512u;
    return in;
}

// A configuration whose arithmetic is easy to follow by hand: no friction, no bias, no distribution.
gro_whecon_cfg_t PlainCfg()
{
    gro_whecon_cfg_t c = GRO_WHECON_CFG_DEFAULT;
    for (int j = 0; j < 4; ++j) c.tex[j] = 0.0;
    c.hbias = 0.0;
    c.kd = 0.0;
    return c;
}

gro_whecon_state_t Make(const gro_whecon_cfg_t &c)
{
    gro_whecon_state_t s;
    gro_whecon_init(&s);
    EXPECT_EQ(gro_whecon_load(&s, &c), GRO_WHECON_OK);
    return s;
}

}  // namespace

// Module shape: the default table passes its own check; its filter has unity DC gain (digest E sec 2.5 note).
TEST(GroWhecon, DefaultTableValidUnityFilter)
{
    const gro_whecon_cfg_t &c = GRO_WHECON_CFG_DEFAULT;
    EXPECT_EQ(gro_whecon_cfg_check(&c), GRO_WHECON_OK);
    gro_whecon_cfg_t d;
    gro_whecon_cfg_default(&d);
    EXPECT_EQ(d.wkp[2], c.wkp[2]);
    EXPECT_EQ(d.dw[3][1][2], c.dw[3][1][2]);
    EXPECT_EQ(d.cnt_max, c.cnt_max);
    EXPECT_EQ(d.hwet, c.hwet);
    for (int i = 0; i < 3; ++i) {
        const double dc = (c.wca[i] + c.wca1[i] + c.wca2[i]) / (1.0 + c.wcb1[i] + c.wcb2[i]);
        EXPECT_NEAR(dc, 1.0, 1e-9);
    }
}

// GRO-5.2.4.5-R10 (D-102): the default filter is the Tustin 2nd-order Butterworth prewarped at 1 rad/s: its
// gain at 1 rad/s is 1/sqrt(2) exactly, at 0.1 rad/s ~1 (|H| = 1/sqrt(1 + (w/wf)^4) after prewarping:
// tan(0.0256)/tan(0.256) = 0.09785 -> 0.99995). Measured by driving the law with E = a sin(w t) (WKI = 0,
// W = 0, so TE = WKP E) and fitting the steady TF amplitude over whole periods.
TEST(GroWhecon, FilterIsButterworthAtOneRadPerSecondR10)
{
    for (double w : {1.0, 0.1}) {
        gro_whecon_cfg_t c = PlainCfg();
        c.wki[0] = 0.0;
        c.elo[0] = c.vel[0] = c.ethresh = 1.0;
        gro_whecon_state_t s = Make(c);
        const double a = 1e-4;  // TE amplitude 0.0689 ft lbf < TL
        const int n = 40000;
        double sc = 0, ss = 0;
        int m = 0;
        for (int k = 0; k < n; ++k) {
            const double t = k * kT;
            gro_whecon_input_t in = In(a * std::sin(w * t));
            ASSERT_EQ(gro_whecon_step(&s, &in), GRO_WHECON_OK);
            if (k >= n / 2) {
                sc += s.tf[0] * std::cos(w * t);
                ss += s.tf[0] * std::sin(w * t);
                ++m;
            }
        }
        const double amp = 2.0 * std::sqrt(sc * sc + ss * ss) / m / (c.wkp[0] * a);
        const double x = std::tan(w * kT / 2) / std::tan(1.0 * kT / 2);
        EXPECT_NEAR(amp, 1.0 / std::sqrt(1.0 + x * x * x * x), 2e-3) << "w " << w;
    }
}

// GRO-5.2.4.5-R3, GRO-5.2.4.5-R4 (WH-3): VEL = 0.1, ETHRESH = 0.01, E = (0.3, 0.4, 0): |E| = 0.5 -> EL = (0.06,
// 0.08, 0)
// -> EE = (0.06, 0.08, 0). |E| <= ETHRESH: EL = ELO = 0.003 -> E = (0.004, -0.003, 0.002) gives EE = (0.003,
// -0.003, 0.002) (the middle one not above its limit).
TEST(GroWhecon, VariableErrorLimitWH3)
{
    gro_whecon_cfg_t c = PlainCfg();
    c.ethresh = 0.01;
    for (int i = 0; i < 3; ++i) {
        c.vel[i] = 0.1;
        c.elo[i] = 0.003;
    }
    gro_whecon_state_t s = Make(c);
    gro_whecon_input_t in = In(0.3, 0.4, 0.0);
    ASSERT_EQ(gro_whecon_step(&s, &in), GRO_WHECON_OK);
    EXPECT_NEAR(s.ee[0], 0.06, 1e-15);
    EXPECT_NEAR(s.ee[1], 0.08, 1e-15);
    EXPECT_EQ(s.ee[2], 0.0);
    in = In(0.004, -0.003, 0.002);
    ASSERT_EQ(gro_whecon_step(&s, &in), GRO_WHECON_OK);
    EXPECT_EQ(s.ee[0], 0.003);
    EXPECT_EQ(s.ee[1], -0.003);
    EXPECT_EQ(s.ee[2], 0.002);
    // negative: direction kept, magnitude VEL
    in = In(-0.3, 0.0, -0.4);
    ASSERT_EQ(gro_whecon_step(&s, &in), GRO_WHECON_OK);
    EXPECT_NEAR(s.ee[0], -0.06, 1e-15);
    EXPECT_NEAR(s.ee[2], -0.08, 1e-15);
}

// GRO-5.2.4.5-R2, GRO-5.2.4.5-R5, GRO-5.2.4.5-R7 (WH-4): trapezoid integrator with PEE = EE on init (no half step):
// step 1 (init) E = 2e-4: IE = 0 + 0.512 (2e-4 + 2e-4)/2 = 1.024e-4; step 2 E = 6e-4: IE = 1.024e-4 + 0.512 (6e-4 +
// 2e-4)/2 = 3.072e-4; then E = 1e-3 held: +5.12e-4 per step until IEL = 0.001 (step 3: 8.192e-4 + ... ->
// 3.072e-4 + 0.512 (1e-3 + 6e-4)/2 = 7.168e-4, step 4: 7.168e-4 + 5.12e-4 = 1.2288e-3 -> clamped 1e-3).
// A new WHEINIT resets PIE to 0 (R2).
TEST(GroWhecon, TrapezoidIntegratorWH4)
{
    gro_whecon_cfg_t c = PlainCfg();
    for (int i = 0; i < 3; ++i) {
        c.iel[i] = 1e-3;
        c.elo[i] = c.vel[i] = 0.1;
    }
    c.ethresh = 0.1;
    gro_whecon_state_t s = Make(c);
    const double es[4] = {2e-4, 6e-4, 1e-3, 1e-3};
    const double ie[4] = {1.024e-4, 3.072e-4, 7.168e-4, 1e-3};
    for (int k = 0; k < 4; ++k) {
        gro_whecon_input_t in = In(es[k], -es[k], 0.0);
        ASSERT_EQ(gro_whecon_step(&s, &in), GRO_WHECON_OK);
        EXPECT_NEAR(s.ie[0], ie[k], 1e-15) << k;
        EXPECT_NEAR(s.ie[1], -ie[k], 1e-15) << k;
        EXPECT_EQ(s.ie[2], 0.0);
    }
    gro_whecon_request_init(&s);
    gro_whecon_input_t in = In(2e-4);
    ASSERT_EQ(gro_whecon_step(&s, &in), GRO_WHECON_OK);
    EXPECT_NEAR(s.ie[0], 1.024e-4, 1e-15);
    // ACSINT = 256 ms (TMM/VCM values): the same step integrates half as much (seconds, digest E item 11)
    in.acsint_ms = 256u;
    gro_whecon_request_init(&s);
    ASSERT_EQ(gro_whecon_step(&s, &in), GRO_WHECON_OK);
    EXPECT_NEAR(s.ie[0], 0.512e-4, 1e-15);
}

// GRO-5.2.4.5-R6, GRO-5.2.4.5-R8, GRO-5.2.4.5-R9, GRO-5.2.4.5-R10 (WH-5): on init the filter states are TE, so with
// unity DC gain TF = TE from the
// first cycle on for a constant TE (no transient): TE_X = WKP E + WKI IE - WKR WW, here with WKI = 0 and W = 1e-5
// limited to WL = 2e-6: TE = 688.6759 x 1e-4 - 7722.263 x 2e-6 = 0.05342233 ft lbf. A demand beyond TL gives
// TF = TL sign (also on init, R9 limits TF1, TF2).
TEST(GroWhecon, FilterInitNoTransientAndTorqueLimitWH5)
{
    gro_whecon_cfg_t c = PlainCfg();
    for (int i = 0; i < 3; ++i) {
        c.wki[i] = 0.0;
        c.wl[i] = 2e-6;
    }
    gro_whecon_state_t s = Make(c);
    for (int k = 0; k < 20; ++k) {
        gro_whecon_input_t in = In(1e-4);
        in.w[0] = 1e-5;
        ASSERT_EQ(gro_whecon_step(&s, &in), GRO_WHECON_OK);
        EXPECT_NEAR(s.te[0], 688.6759e-4 - 7722.263 * 2e-6, 1e-12);
        EXPECT_NEAR(s.tf[0], s.te[0], 1e-12) << k;
    }
    gro_whecon_request_init(&s);
    for (int k = 0; k < 5; ++k) {
        gro_whecon_input_t in = In(0.0, 0.0, -1e-3);  // TE_Z = -1.27 ft lbf
        ASSERT_EQ(gro_whecon_step(&s, &in), GRO_WHECON_OK);
        EXPECT_EQ(s.tf[2], -0.3646) << k;
    }
}

// GRO-5.2.4.5-R11 (WH-1 in use, CL-4 three-wheel): for every FAILW the wheel torques give the body -A TW = TF
// exactly (no distribution, no limit active) and the failed wheel's count is 0 whatever TF (R15, WH-7).
TEST(GroWhecon, SteeringLawEveryFailwR11)
{
    const Eigen::Matrix<double, 3, 4> a = Axes();
    for (uint8_t k = 0; k <= 4; ++k) {
        gro_whecon_state_t s = Make(PlainCfg());
        gro_whecon_input_t in = In(1e-4, -2e-4, 1.5e-4);
        in.failw = k;
        ASSERT_EQ(gro_whecon_step(&s, &in), GRO_WHECON_OK);
        const Eigen::Vector4d tw(s.tw[0], s.tw[1], s.tw[2], s.tw[3]);
        const Eigen::Vector3d body = -a * tw;
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(body[i], s.tf[i], 1e-12) << "FAILW " << int(k);
        EXPECT_GT(std::fabs(s.tf[1]), 0.1);
        if (k > 0) {
            EXPECT_EQ(s.tw[k - 1], 0.0);
            EXPECT_EQ(s.cnt[k - 1], 0);
        }
    }
}

// GRO-5.2.4.5-R12 (WH-2): TF = 0, HW = (10, 0, 0, 10), HBIAS = 0 -> HDIS = (10 + 10)/4 KD = 5 KD, TW = (-5 KD,
// 5 KD, 5 KD, -5 KD), no body torque (A TW = 0). With HBIAS = 50: HDIS = (5 - 50) KD = -45 KD. FAILW != 0: no
// distribution.
TEST(GroWhecon, MomentumDistributionWH2)
{
    gro_whecon_cfg_t c = PlainCfg();
    c.kd = 8.3333e-4;
    gro_whecon_state_t s = Make(c);
    gro_whecon_input_t in = In();
    in.hw[0] = 10.0;
    in.hw[3] = 10.0;
    ASSERT_EQ(gro_whecon_step(&s, &in), GRO_WHECON_OK);
    const double h = 5.0 * 8.3333e-4;
    EXPECT_NEAR(s.hdis, h, 1e-15);
    EXPECT_NEAR(s.tw[0], -h, 1e-15);
    EXPECT_NEAR(s.tw[1], h, 1e-15);
    EXPECT_NEAR(s.tw[2], h, 1e-15);
    EXPECT_NEAR(s.tw[3], -h, 1e-15);
    const Eigen::Vector3d body = Axes() * Eigen::Vector4d(s.tw[0], s.tw[1], s.tw[2], s.tw[3]);
    EXPECT_LT(body.norm(), 1e-15);
    c.hbias = 50.0;
    ASSERT_EQ(gro_whecon_load(&s, &c), GRO_WHECON_OK);
    ASSERT_EQ(gro_whecon_step(&s, &in), GRO_WHECON_OK);
    EXPECT_NEAR(s.hdis, -45.0 * 8.3333e-4, 1e-15);
    in.failw = 3u;
    ASSERT_EQ(gro_whecon_step(&s, &in), GRO_WHECON_OK);
    EXPECT_EQ(s.hdis, 0.0);
    for (double t : s.tw) EXPECT_EQ(t, 0.0);
}

// GRO-5.2.4.5-R13, GRO-5.2.4.5-R14 (WH-6): |TW| <= WTL; friction TEX sign(HW) with sign(0) = +1: HW = 0 -> TCOM =
// TW + TEX,
// HW < 0 -> TW - TEX.
TEST(GroWhecon, WheelLimitAndFrictionWH6)
{
    gro_whecon_cfg_t c = PlainCfg();
    for (int j = 0; j < 4; ++j) c.tex[j] = 0.0528;
    gro_whecon_state_t s = Make(c);
    gro_whecon_input_t in = In(0.0, 0.0, 1.0e-3);  // TF_Z = TL = 0.3646 -> TW = -+0.40424 x 0.3646 = 0.14739
    in.hw[0] = 0.0;
    in.hw[1] = -20.0;
    in.hw[2] = 20.0;
    in.hw[3] = -0.0;
    ASSERT_EQ(gro_whecon_step(&s, &in), GRO_WHECON_OK);
    const double tw = 0.40423670734522440 * 0.3646;
    EXPECT_NEAR(s.tw[0], -tw, 1e-12);
    EXPECT_NEAR(s.tcom[0], -tw + 0.0528, 1e-12);
    EXPECT_NEAR(s.tcom[1], -tw - 0.0528, 1e-12);
    EXPECT_NEAR(s.tcom[2], tw + 0.0528, 1e-12);
    EXPECT_NEAR(s.tcom[3], tw + 0.0528, 1e-12);  // -0.0 >= 0: sign +1
    c.wtl[2] = 0.1;
    ASSERT_EQ(gro_whecon_load(&s, &c), GRO_WHECON_OK);
    ASSERT_EQ(gro_whecon_step(&s, &in), GRO_WHECON_OK);
    EXPECT_EQ(s.tw[2], 0.1);
    for (double t : s.tw) EXPECT_LE(std::fabs(t), 0.5);
}

// GRO-5.2.4.5-R15 (WH-7, MG-3 for RND): RND(2.5) = 3, RND(-2.5) = -3, RND(2.49) = 2, RND(0) = 0; counts are
// RND(TCOM KWC), e.g. TCOM = 0.0528 (friction only, HW >= 0) x 3208.58 = 169.41 -> 169; clamped to cnt_max;
// C.WCT/KWC is the truth-model torque, and in N m it is the bus value counts x the OBC_RW LSB (gro.dbc).
TEST(GroWhecon, CountsRoundedAndClampedWH7)
{
    EXPECT_EQ(gro_whecon_rnd(2.5), 3);
    EXPECT_EQ(gro_whecon_rnd(-2.5), -3);
    EXPECT_EQ(gro_whecon_rnd(2.49), 2);
    EXPECT_EQ(gro_whecon_rnd(-2.49), -2);
    EXPECT_EQ(gro_whecon_rnd(0.0), 0);
    EXPECT_EQ(gro_whecon_rnd(1e12), INT32_MAX);
    gro_whecon_cfg_t c = PlainCfg();
    for (int j = 0; j < 4; ++j) c.tex[j] = 0.0528;
    gro_whecon_state_t s = Make(c);
    gro_whecon_input_t in = In();
    ASSERT_EQ(gro_whecon_step(&s, &in), GRO_WHECON_OK);
    for (int j = 0; j < 4; ++j) {
        EXPECT_EQ(s.cnt[j], 169);
        EXPECT_NEAR(s.wct[j] * 1.3558179483314004, 169 * GRO_ICD_OBC_RW_RW1_CMD_SCALE, 1e-15);
    }
    c.cnt_max = 100;
    ASSERT_EQ(gro_whecon_load(&s, &c), GRO_WHECON_OK);
    in.hw[1] = -1.0;
    ASSERT_EQ(gro_whecon_step(&s, &in), GRO_WHECON_OK);
    EXPECT_EQ(s.cnt[0], 100);
    EXPECT_EQ(s.cnt[1], -100);
    EXPECT_EQ(s.n_cnt_clamped, 4u);
    in.failw = 2u;  // the failed wheel is 0 whatever TCOM
    ASSERT_EQ(gro_whecon_step(&s, &in), GRO_WHECON_OK);
    EXPECT_EQ(s.cnt[1], 0);
    EXPECT_EQ(s.wct[1], 0.0);
}

// GRO-5.2.4.5-R16, GRO-5.2.4.5-R18, GRO-5.2.4.5-R19 (WH-8 stuck wheel; send = CMDWHE): all HW held at 0 (wheels
// not responding) while HDIS commands
// TW = (-0.1, 0.1, 0.1, -0.1) ft lbf (TF = 0, HBIAS = -0.1/KD). HWS = 0.512 (0.1 + 0)/2 = 0.0256 on the first
// cycle (PTW = 0 after init), + 0.0512 per cycle after: |HW - HWS| = 0.0256 + (n - 1) 0.0512 first exceeds
// HWET = 1.5 at n = 30 (1.5104; n = 29: 1.4592) = ceil(HWET / (0.1 x 0.512)) as digest E WH-8 says; ICNT = 64
// does not intervene. With CMDWHE = 0 nothing is flagged.
TEST(GroWhecon, StuckWheelDetectedAtHandCycleWH8)
{
    for (uint8_t cmdwhe : {1u, 0u}) {
        gro_whecon_cfg_t c = PlainCfg();
        c.kd = 1e-3;
        c.hbias = -100.0;  // HDIS = (0 + 100) 1e-3 = 0.1
        gro_whecon_state_t s = Make(c);
        for (int n = 1; n <= 40; ++n) {
            gro_whecon_input_t in = In();
            in.cmdwhe = cmdwhe;
            ASSERT_EQ(gro_whecon_step(&s, &in), GRO_WHECON_OK);
            ASSERT_NEAR(s.tw[1], 0.1, 1e-15);
            const uint8_t expect = (cmdwhe == 1u && n >= 30) ? 0u : 1u;
            for (int j = 0; j < 4; ++j) ASSERT_EQ(s.wok[j], expect) << "n " << n << " cmdwhe " << int(cmdwhe);
            EXPECT_EQ(s.send, cmdwhe);
        }
        // only WHEINIT brings WOK back (R2)
        gro_whecon_request_init(&s);
        gro_whecon_input_t in = In();
        ASSERT_EQ(gro_whecon_step(&s, &in), GRO_WHECON_OK);
        for (int j = 0; j < 4; ++j) EXPECT_EQ(s.wok[j], 1u);
    }
}

// GRO-5.2.4.5-R17 (WH-8 resync): TW = 0.04 on every wheel (HDIS) with HW = 0: without a resync |HW - HWS| would
// pass 1.5 at n = 74 (0.01024 + 73 x 0.02048 = 1.505); ICNT = TRWINT/ACSINT = 32.768/0.512 = 64 resets PHWS = HW
// on cycle 64 (|HW - HWS| 1.30048 < 1.5 on that cycle, before the reset), so HWS restarts: on cycle 65
// HWS = 0 + 0.512 (0.04 + 0.04)/2
// = 0.02048, and nothing is flagged over 640 cycles.
TEST(GroWhecon, ResyncEveryTrwintWH8)
{
    gro_whecon_cfg_t c = PlainCfg();
    c.kd = 1e-3;
    c.hbias = -40.0;
    gro_whecon_state_t s = Make(c);
    for (int n = 1; n <= 640; ++n) {
        gro_whecon_input_t in = In();
        ASSERT_EQ(gro_whecon_step(&s, &in), GRO_WHECON_OK);
        if (n == 1) {
            EXPECT_EQ(s.icnt, 63);
        }
        if (n == 63) {
            EXPECT_NEAR(std::fabs(s.hws[0]), 0.01024 + 62 * 0.02048, 1e-12);
        }
        if (n == 65) {
            EXPECT_NEAR(std::fabs(s.hws[0]), 0.02048, 1e-12);
        }
        for (int j = 0; j < 4; ++j) ASSERT_EQ(s.wok[j], 1u) << n;
    }
}

// GRO-5.2.4.5-R16, GRO-5.2.4.5-R17 (WH-8 "no false WOK = 0 over 1 h with noise"): WHECON drives an independent
// model of the
// four wheels for 7032 cycles (1 h): rotor I_w = 0.62547892 slug ft^2 (seed Sec 5.2.1.4), motor torque =
// counts / KWC held over the cycle, Coulomb friction 0.0528 ft lbf (the simulator's, = TEX) plus viscous 5e-5
// N m s/rad (D-052, not modelled by the law), tachometer 60 counts/rev differenced over the last 256 ms and
// scaled by KWS = 0.25585921 ft lbf s/count (quantisation noise up to one count). E is 5" rms white noise plus a
// 20" slow wander, W 4e-7 rad/s rms (the IRU's angle noise over 0.512 s), so the wheel torques move all the
// time. Wheels start at (60, -55, -45, 50) ft lbf s, away from zero. Expected: no WOK drop (D-102 HWET margin);
// the margin is used: the largest |HW - HWS| seen exceeds one tach count (0.256 ft lbf s).
TEST(GroWhecon, NoFalseWokOverOneHourWithNoiseWH8)
{
    const double iw = 0.62547892, kws = 0.25585921, ftlbf = 1.3558179483314004;
    const double coul = 0.0528, visc = 5e-5 / ftlbf;  // viscous [ft lbf per rad/s]
    gro_whecon_state_t s = Make(GRO_WHECON_CFG_DEFAULT);
    testutil::Rng r(14);
    double h[4] = {60.0, -55.0, -45.0, 50.0}, phi[4] = {0, 0, 0, 0};
    double phi_prev[4];
    for (int j = 0; j < 4; ++j) phi_prev[j] = -h[j] / iw * 0.256;  // the tach has run before t = 0
    const double rad_per_count = 2.0 * kPi / 60.0;
    double max_diff = 0.0;
    const double arcsec = kPi / 648000.0;
    int32_t tw_nonzero = 0;
    for (int k = 0; k < 7032; ++k) {
        gro_whecon_input_t in = In();
        for (int i = 0; i < 3; ++i) {
            in.e[i] = (5.0 * r.Gauss() + 20.0 * std::sin(2 * kPi * k * kT / 600.0 + i)) * arcsec;
            in.w[i] = 4e-7 * r.Gauss();
        }
        for (int j = 0; j < 4; ++j) {  // tach over the last 256 ms
            const double dn = std::floor(phi[j] / rad_per_count) - std::floor(phi_prev[j] / rad_per_count);
            in.hw[j] = kws * dn;
        }
        ASSERT_EQ(gro_whecon_step(&s, &in), GRO_WHECON_OK);
        for (int j = 0; j < 4; ++j) {
            max_diff = std::max(max_diff, std::fabs(in.hw[j] - s.hws[j]));
            if (std::fabs(s.tw[j]) > 0.01) ++tw_nonzero;
            ASSERT_EQ(s.wok[j], 1u) << "cycle " << k << " wheel " << j;
        }
        // propagate the wheels over 0.512 s in 16 steps; tach sample at the end and 256 ms before
        for (int sub = 0; sub < 16; ++sub) {
            for (int j = 0; j < 4; ++j) {
                const double w = h[j] / iw;
                const double torque = s.wct[j] - coul * (h[j] >= 0 ? 1.0 : -1.0) - visc * w;
                h[j] += torque * kT / 16;
                phi[j] += h[j] / iw * kT / 16;
            }
            if (sub == 7)
                for (int j = 0; j < 4; ++j) phi_prev[j] = phi[j];
        }
    }
    EXPECT_EQ(s.n_wok_drop, 0u);
    EXPECT_GT(max_diff, 0.256);
    EXPECT_GT(tw_nonzero, 1000);
}

// GRO-5.2.4.5-R8 with ATTERR's sign (D-101): the body turned +0.01 rad about Z from a held command gives
// ATTERR E_Z = -2 sin(0.005) < 0 (commanded minus actual); WHECON then asks for a negative Z body torque and the
// wheel torques produce it (-A TW along -Z): restoring, with the printed signs.
TEST(GroWhecon, AtterrSignGivesRestoringTorqueR8)
{
    gro_atterr_state_t ae;
    gro_atterr_init(&ae);
    const double d[4] = {0, 0, 0, 1}, qoa[4] = {0, 0, 0, 1};
    const double epa[4] = {0, 0, std::sin(0.005), std::cos(0.005)};  // GCI -> body rotated +0.01 rad about Z
    ASSERT_EQ(gro_atterr_step(&ae, 2u, d, nullptr, qoa, epa), GRO_ATTERR_OK);
    EXPECT_NEAR(ae.e[2], -2.0 * std::sin(0.005), 1e-12);
    gro_whecon_cfg_t c = PlainCfg();
    c.ethresh = 0.1;
    for (int i = 0; i < 3; ++i) c.elo[i] = c.vel[i] = 0.1;
    gro_whecon_state_t s = Make(c);
    gro_whecon_input_t in = In(ae.e[0], ae.e[1], ae.e[2]);
    ASSERT_EQ(gro_whecon_step(&s, &in), GRO_WHECON_OK);
    EXPECT_LT(s.tf[2], 0.0);
    const Eigen::Vector3d body = -Axes() * Eigen::Vector4d(s.wct[0], s.wct[1], s.wct[2], s.wct[3]);
    EXPECT_LT(body[2], -0.3);
    EXPECT_LT(std::fabs(body[0]), 1e-3);
    EXPECT_LT(std::fabs(body[1]), 1e-3);
    // a positive Z rate alone also gives a negative torque (damping)
    gro_whecon_request_init(&s);
    in = In();
    in.w[2] = 1e-4;
    ASSERT_EQ(gro_whecon_step(&s, &in), GRO_WHECON_OK);
    EXPECT_LT(s.tf[2], 0.0);
}

// Bad input (D-101): NaN / inf in E, W or HW, |HW| > hw_max, ACSINT not 256/512: the step is skipped, commands
// zeroed, every law state unchanged (a twin that never saw the bad input stays identical), counted.
// FAILW > 4: the last accepted FAILW is used, counted.
TEST(GroWhecon, BadInputZeroedStateKept)
{
    gro_whecon_state_t s = Make(GRO_WHECON_CFG_DEFAULT), twin = Make(GRO_WHECON_CFG_DEFAULT);
    gro_whecon_input_t good = In(1e-5, -2e-5, 3e-5);
    good.hw[0] = 20.0;
    good.hw[1] = -30.0;
    good.hw[2] = 25.0;
    good.hw[3] = -10.0;
    for (int k = 0; k < 5; ++k) {
        ASSERT_EQ(gro_whecon_step(&s, &good), GRO_WHECON_OK);
        ASSERT_EQ(gro_whecon_step(&twin, &good), GRO_WHECON_OK);
    }
    ASSERT_NE(s.cnt[0], 0);
    for (int bad = 0; bad < 6; ++bad) {
        gro_whecon_input_t in = good;
        if (bad == 0) in.e[1] = kNaN;
        if (bad == 1) in.w[2] = kInf;
        if (bad == 2) in.hw[3] = kNaN;
        if (bad == 3) in.hw[0] = 451.0;
        if (bad == 4) in.acsint_ms = 300u;
        if (bad == 5) in.e[0] = -kInf;
        EXPECT_EQ(gro_whecon_step(&s, &in), GRO_WHECON_EINVAL) << bad;
        for (int j = 0; j < 4; ++j) {
            EXPECT_EQ(s.cnt[j], 0);
            EXPECT_EQ(s.wct[j], 0.0);
        }
        EXPECT_EQ(s.send, 0u);
        EXPECT_EQ(s.cmd_valid, 0u);
    }
    EXPECT_EQ(s.n_bad_input, 5u);
    EXPECT_EQ(s.n_bad_acsint, 1u);
    ASSERT_EQ(gro_whecon_step(&s, &good), GRO_WHECON_OK);
    ASSERT_EQ(gro_whecon_step(&twin, &good), GRO_WHECON_OK);
    for (int j = 0; j < 4; ++j) {
        EXPECT_EQ(s.cnt[j], twin.cnt[j]);
        EXPECT_EQ(s.hws[j], twin.hws[j]);
    }
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(s.ie[i], twin.ie[i]);
        EXPECT_EQ(s.tf[i], twin.tf[i]);
    }
    EXPECT_EQ(s.icnt, twin.icnt);
    // FAILW out of range
    gro_whecon_input_t f = good;
    f.failw = 2u;
    ASSERT_EQ(gro_whecon_step(&s, &f), GRO_WHECON_OK);
    f.failw = 5u;
    ASSERT_EQ(gro_whecon_step(&s, &f), GRO_WHECON_OK);
    EXPECT_EQ(s.failw, 2u);
    EXPECT_EQ(s.cnt[1], 0);
    EXPECT_EQ(s.n_bad_failw, 1u);
    EXPECT_EQ(gro_whecon_step(&s, nullptr), GRO_WHECON_EINVAL);
    EXPECT_EQ(gro_whecon_step(nullptr, &good), GRO_WHECON_EINVAL);
}

// Validated load: each out-of-range gain or limit is rejected whole, the active table unchanged, counted.
TEST(GroWhecon, LoadRejectsOutOfRange)
{
    gro_whecon_state_t s;
    gro_whecon_init(&s);
    gro_whecon_cfg_t active = GRO_WHECON_CFG_DEFAULT;
    active.wkp[0] = 700.0;
    ASSERT_EQ(gro_whecon_load(&s, &active), GRO_WHECON_OK);
    const gro_whecon_state_t before = s;
    int n = 0;
    auto reject = [&](const char *what, void (*mut)(gro_whecon_cfg_t &)) {
        gro_whecon_cfg_t c = GRO_WHECON_CFG_DEFAULT;
        mut(c);
        EXPECT_EQ(gro_whecon_cfg_check(&c), GRO_WHECON_EINVAL) << what;
        EXPECT_EQ(gro_whecon_load(&s, &c), GRO_WHECON_EINVAL) << what;
        ++n;
        EXPECT_EQ(std::memcmp(&s.cfg, &before.cfg, sizeof s.cfg), 0) << what;
    };
    reject("WKP NaN", [](gro_whecon_cfg_t &c) { c.wkp[1] = kNaN; });
    reject("WKP <= 0", [](gro_whecon_cfg_t &c) { c.wkp[0] = 0.0; });
    reject("WKR < 0", [](gro_whecon_cfg_t &c) { c.wkr[2] = -1.0; });
    reject("WKI < 0", [](gro_whecon_cfg_t &c) { c.wki[0] = -1e-3; });
    reject("ELO 0", [](gro_whecon_cfg_t &c) { c.elo[1] = 0.0; });
    reject("ETHRESH inf", [](gro_whecon_cfg_t &c) { c.ethresh = kInf; });
    reject("WL 1 rad/s", [](gro_whecon_cfg_t &c) { c.wl[0] = 1.0; });
    reject("TL 2 ft lbf", [](gro_whecon_cfg_t &c) { c.tl[2] = 2.0; });
    reject("unstable filter", [](gro_whecon_cfg_t &c) { c.wcb2[1] = 1.2; });
    reject("filter pole at z = 1", [](gro_whecon_cfg_t &c) { c.wcb1[0] = -1.8; c.wcb2[0] = 0.8; });
    reject("DW_2 row 2 not zero", [](gro_whecon_cfg_t &c) { c.dw[2][1][0] = 0.1; });
    reject("DW too large", [](gro_whecon_cfg_t &c) { c.dw[0][0][0] = 7.0; });
    reject("WTL 0", [](gro_whecon_cfg_t &c) { c.wtl[3] = 0.0; });
    reject("TEX < 0", [](gro_whecon_cfg_t &c) { c.tex[0] = -0.01; });
    reject("KWC 0", [](gro_whecon_cfg_t &c) { c.kwc[2] = 0.0; });
    reject("KD > 0.1", [](gro_whecon_cfg_t &c) { c.kd = 0.2; });
    reject("HWET 0", [](gro_whecon_cfg_t &c) { c.hwet = 0.0; });
    reject("TRWINT 0.1 s", [](gro_whecon_cfg_t &c) { c.trwint = 0.1; });
    reject("cnt_max 3000", [](gro_whecon_cfg_t &c) { c.cnt_max = 3000; });
    reject("HBIAS NaN", [](gro_whecon_cfg_t &c) { c.hbias = kNaN; });
    EXPECT_EQ(s.n_rejected_loads, static_cast<uint32_t>(n));
    EXPECT_EQ(s.cfg.wkp[0], 700.0);
    EXPECT_EQ(gro_whecon_load(&s, nullptr), GRO_WHECON_EINVAL);
}

// CL-4 at module level, GRO-5.2.4.5-R7, GRO-5.2.4.5-R8, GRO-5.2.4.5-R10, GRO-5.2.4.5-R11, GRO-5.2.4.5-R15 with the
// D-102 defaults (TEX = 0: the body model here
// has no wheel friction): a rigid body with the Table P-1 principal inertias (small angles, E = -theta, W = omega
// exact), driven by the quantised wheel torques -A C.WCT (1.3558179 N m per ft lbf) held over each 0.512 s cycle.
// (a) Constant disturbance (0.02, 0.05, -0.03) N m: the integrator removes the error (a P-D loop would hold
// d/WKP = 0.05 / (1038 x 1.3558) rad = 7.3" on Y) down to the count quantisation: half a count on each wheel,
// 0.5 x 4.2256e-4 N m x sum_j |a_jy| (2.474) = 5.2e-4 N m, over WKP_Y = 1407 N m/rad is 0.076": |E| < 0.08"
// after 3000 s.
// (b) Gravity-gradient-like disturbance 0.0909 N m at 2n = 2.288e-3 rad/s on Y: the steady error amplitude is the
// D-103 linear-model figure 11.44 "/(N m) x 0.0909 = 1.040" (tools/analysis/gro_whecon_loop_model.py, delay 0),
// asserted to 10 % (the model has no quantisation).
TEST(GroWhecon, ClosedLoopDisturbanceRejectionCL4)
{
    const double inertia[3] = {54696.0, 82440.0, 100991.0};
    const double ftlbf = 1.3558179483314004, arcsec = kPi / 648000.0;
    const Eigen::Matrix<double, 3, 4> a = Axes();
    for (int kase = 0; kase < 2; ++kase) {
        gro_whecon_cfg_t c = GRO_WHECON_CFG_DEFAULT;
        for (int j = 0; j < 4; ++j) c.tex[j] = 0.0;
        gro_whecon_state_t s = Make(c);
        double th[3] = {0, 0, 0}, om[3] = {0, 0, 0};
        double hw[4] = {60.0, -50.0, -50.0, 60.0};
        double amp = 0.0, emax = 0.0;
        const int n = 20000;
        for (int k = 0; k < n; ++k) {
            gro_whecon_input_t in = In(-th[0], -th[1], -th[2]);
            for (int i = 0; i < 3; ++i) in.w[i] = om[i];
            for (int j = 0; j < 4; ++j) in.hw[j] = hw[j];
            ASSERT_EQ(gro_whecon_step(&s, &in), GRO_WHECON_OK);
            const Eigen::Vector4d wct(s.wct[0], s.wct[1], s.wct[2], s.wct[3]);
            const Eigen::Vector3d u = -a * wct * ftlbf;
            for (int j = 0; j < 4; ++j) hw[j] += s.wct[j] * kT;
            const int sub = 8;
            for (int q = 0; q < sub; ++q) {
                const double t = (k + (q + 0.5) / sub) * kT;
                const double d[3] = {kase == 0 ? 0.02 : 0.0,
                                     kase == 0 ? 0.05 : 0.0909 * std::sin(2.288e-3 * t),
                                     kase == 0 ? -0.03 : 0.0};
                for (int i = 0; i < 3; ++i) {
                    const double acc = (u[i] + d[i]) / inertia[i];
                    th[i] += om[i] * kT / sub + 0.5 * acc * (kT / sub) * (kT / sub);
                    om[i] += acc * kT / sub;
                }
            }
            if (k * kT > 3000.0) {
                for (int i = 0; i < 3; ++i) emax = std::max(emax, std::fabs(th[i]) / arcsec);
                if (kase == 1) amp = std::max(amp, std::fabs(th[1]) / arcsec);
            }
        }
        if (kase == 0) {
            EXPECT_LT(emax, 0.08);
        } else {
            EXPECT_NEAR(amp, 1.040, 0.104);
        }
    }
}

// D-102 NMM table (GRO-5.2.4.5-R3, GRO-5.2.4.5-R4, GRO-5.2.4.5-R6, GRO-5.2.4.5-R8, GRO-5.2.4.5-R10,
// GRO-5.2.4.5-R13): a 90 deg eigen-axis slew about Z (the weakest axis,
// Izz = 100 991 kg m^2, TL/Izz = 4.895e-6 rad/s^2), rigid body, E_Z = -2 sin(theta/2) as ATTERR gives it, wheels
// absorbing the momentum. Derived: the error-limited coast rate is sigma VEL = 0.015 x 0.0333 = 5.0e-4 rad/s
// (reached after ~102 s at TL); braking from it needs (5e-4)^2 / (2 x 4.895e-6) = 0.0255 rad < VEL, so the
// approach stays linear and overdamped (poles -0.0164, -0.175 1/s): no overshoot; the slew takes about
// (pi/2 - VEL)/5e-4 + 102 s + 5/0.0164 s = 3379 s. Asserted: peak rate <= 5.0e-4 x 1.05 (the 5 % for the filter's
// lag while the rate loop catches the coast), overshoot < 1e-4 rad, |theta| < 1e-4 rad by 4000 s; the default
// (NPM) table reaches less than a third of the way in the same time (D-102 finding, 1.2e-4 rad/s).
TEST(GroWhecon, NmmTableSlewsNinetyDegreesWithoutOvershoot)
{
    const double izz = 100991.0, ftlbf = 1.3558179483314004;
    const Eigen::Matrix<double, 3, 4> a = Axes();
    double th_end[2] = {0, 0};
    for (int table = 0; table < 2; ++table) {
        gro_whecon_cfg_t c;
        if (table == 0) {
            gro_whecon_cfg_nmm(&c);
        } else {
            gro_whecon_cfg_default(&c);
        }
        for (int j = 0; j < 4; ++j) c.tex[j] = 0.0;
        ASSERT_EQ(gro_whecon_cfg_check(&c), GRO_WHECON_OK);
        gro_whecon_state_t s = Make(c);
        double th = kPi / 2, om = 0.0, wmax = 0.0, over = 0.0, t_in = -1.0;
        double hw[4] = {60.0, -50.0, -50.0, 60.0};
        for (int k = 0; k < static_cast<int>(4000.0 / kT); ++k) {
            gro_whecon_input_t in = In(0.0, 0.0, -2.0 * std::sin(th / 2));
            in.w[2] = om;
            for (int j = 0; j < 4; ++j) in.hw[j] = hw[j];
            ASSERT_EQ(gro_whecon_step(&s, &in), GRO_WHECON_OK);
            const Eigen::Vector3d u = -a * Eigen::Vector4d(s.wct[0], s.wct[1], s.wct[2], s.wct[3]) * ftlbf;
            for (int j = 0; j < 4; ++j) hw[j] += s.wct[j] * kT;
            const double acc = u[2] / izz;
            th += om * kT + 0.5 * acc * kT * kT;
            om += acc * kT;
            wmax = std::max(wmax, std::fabs(om));
            over = std::max(over, -th);
            if (std::fabs(th) < 1e-4 && t_in < 0) t_in = k * kT;
        }
        th_end[table] = th;
        if (table == 0) {
            EXPECT_LE(wmax, 5.0e-4 * 1.05);
            EXPECT_GT(wmax, 5.0e-4 * 0.95);
            EXPECT_LT(over, 1e-4);
            EXPECT_LT(std::fabs(th), 1e-4);
            EXPECT_GT(t_in, 0.0);
        }
    }
    EXPECT_GT(th_end[1], (2.0 / 3.0) * kPi / 2);
}
