// Unit tests: GRO OBC high-level (OAT) thrust control law HLTCON (seed Sec 5.2.4.1, lines 4988-5208; digest E
// sec 2.1, verification ideas HL-1..HL-8, CL-1 at unit level). Requirements: GRO-5.2.4.1-R2..R17, GRO-1.2.2-R2.
// Decisions D-112 (sign of E), D-115 (countdown, HLCNT, DELVTB, bad data, bank predicate), D-116 (defaults and
// predicted VCM figures).
// Where the expected values come from: the seed's equations evaluated by hand for chosen gains (HL-1..HL-7);
// OAT torques from Table 4-1 (positions, thrust +Z_B, 444.822 N) computed here (HL-8, closed loop); the closed
// loop's duty cycle from the torque balance with the CM offset and the attitude bound of D-116, both on paper
// before the run.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

extern "C" {
#include "gro_hltcon.h"
}

namespace {

constexpr double kF = 444.822;                                      // N, Sec 4.2.5.4
const double kOatX[4] = {0.381, -0.381, 0.0, 0.0};                  // Table 4-1, A, B, C, D
const double kOatY[4] = {0.0, 0.0, 0.381, -0.381};

// Body torque (X, Y) of the enabled OATs (thrust F along +Z_B) about a centre of mass at (cgx, cgy):
// (r - cg) x (0, 0, F) = ((y - cgy) F, -(x - cgx) F, 0).
void OatTorque(const uint8_t icntl[4], double cgx, double cgy, double t[2])
{
    t[0] = t[1] = 0.0;
    for (int i = 0; i < 4; ++i) {
        if (!icntl[i]) continue;
        t[0] += (kOatY[i] - cgy) * kF;
        t[1] += -(kOatX[i] - cgx) * kF;
    }
}

gro_hltcon_input_t In(double ex, double ey, uint8_t b1 = 1u, uint8_t b2 = 1u)
{
    gro_hltcon_input_t in{};
    in.e[0] = ex;
    in.e[1] = ey;
    in.b1on = b1;
    in.b2on = b2;
    return in;
}

// HKR = 0, HKP = 1: ERR = -E exactly (dead-band tests).
gro_hltcon_cfg_t PositionOnlyCfg()
{
    gro_hltcon_cfg_t c;
    gro_hltcon_cfg_default(&c);
    for (int i = 0; i < 2; ++i) {
        c.hkp[i] = 1.0;
        c.hkr[i] = 0.0;
    }
    return c;
}

void Start(gro_hltcon_state_t& s, const gro_hltcon_cfg_t& c, double delvtg = 100.0)
{
    gro_hltcon_init(&s);
    ASSERT_EQ(gro_hltcon_load(&s, &c), GRO_HLTCON_OK);
    ASSERT_EQ(gro_hltcon_set_delvtg(&s, delvtg), GRO_HLTCON_OK);
}

}  // namespace

// HL-1: GRO-5.2.4.1-R2 (init), R17 (DELVTB, timer counts). RS = W exactly, RS2 = 0, DELVT = DELVTG + DELVK1 -
// ACSINT after the first cycle, DELVTB = DELVTG + DELVK2 = 10 + 1.024 s -> ceil(11.024 / 0.128) = 87 counts.
// Requirements: GRO-5.2.4.1-R2, GRO-5.2.4.1-R17.
TEST(GroHltcon, HL1_InitSetsEstimatorAndCountdown_R2_R17)
{
    gro_hltcon_state_t s;
    gro_hltcon_cfg_t c;
    gro_hltcon_cfg_default(&c);
    Start(s, c, 10.0);
    gro_hltcon_input_t in = In(0.0, 0.0);
    in.w[0] = 3.0e-4;
    in.w[1] = -2.0e-4;
    ASSERT_EQ(gro_hltcon_step(&s, &in), GRO_HLTCON_OK);
    EXPECT_EQ(s.rs[0], 3.0e-4);
    EXPECT_EQ(s.rs[1], -2.0e-4);
    EXPECT_EQ(s.rs2[0], 0.0);
    EXPECT_EQ(s.rs2[1], 0.0);
    EXPECT_EQ(s.hltinit, 0u);
    EXPECT_EQ(s.delvt_ms, 10000 + 256 - 256);
    EXPECT_DOUBLE_EQ(s.delvtb, 11.024);
    EXPECT_EQ(s.timer_load, 87u);
    EXPECT_EQ(s.timer_load_new, 1u);
    ASSERT_EQ(gro_hltcon_step(&s, &in), GRO_HLTCON_OK);
    EXPECT_EQ(s.timer_load_new, 0u);  // TIMER_LOAD only with the init cycle's frame
    EXPECT_EQ(s.delvt_ms, 10000 - 256);
}

// HL-2: GRO-5.2.4.1-R3, R4, R5 bank gating: a bank off disables its OATs every cycle and freezes its axis.
// Requirements: GRO-5.2.4.1-R3, GRO-5.2.4.1-R4, GRO-5.2.4.1-R5.
TEST(GroHltcon, HL2_BankGating_R3_R4_R5)
{
    gro_hltcon_state_t s;
    Start(s, PositionOnlyCfg());
    gro_hltcon_input_t in = In(0.0, 0.0, 1u, 1u);
    in.w[0] = in.w[1] = 1e-4;
    ASSERT_EQ(gro_hltcon_step(&s, &in), GRO_HLTCON_OK);
    const double rs_p = s.rs[1], rs2_p = s.rs2[1];
    for (int k = 0; k < 5; ++k) {
        gro_hltcon_input_t in2 = In(1.0, 1.0, 0u, 1u);  // B1ON = 0, large errors on both axes
        in2.w[0] = in2.w[1] = 5e-3;
        ASSERT_EQ(gro_hltcon_step(&s, &in2), GRO_HLTCON_OK);
        EXPECT_EQ(s.icntl[0], 0u);
        EXPECT_EQ(s.icntl[1], 0u);
        EXPECT_EQ(s.rs[1], rs_p);
        EXPECT_EQ(s.rs2[1], rs2_p);
        EXPECT_EQ(s.ih[1], 0);
        EXPECT_EQ(s.ih[0], 1);          // roll still controlled (E_X = 1 -> ERR = -1: +torque)
        EXPECT_EQ(s.icntl[3], 0u);      // roll + torque: OAT 4 off
        EXPECT_EQ(s.icntl[2], 1u);
    }
    const double rs_r = s.rs[0];
    gro_hltcon_input_t in3 = In(1.0, 1.0, 1u, 0u);
    in3.w[0] = 7e-3;
    ASSERT_EQ(gro_hltcon_step(&s, &in3), GRO_HLTCON_OK);
    EXPECT_EQ(s.icntl[2], 0u);
    EXPECT_EQ(s.icntl[3], 0u);
    EXPECT_EQ(s.rs[0], rs_r);
    EXPECT_EQ(s.icntl[0], 0u);  // pitch + torque: OAT 1 off
    EXPECT_EQ(s.icntl[1], 1u);
}

// HL-3: GRO-5.2.4.1-R13 dead band from IH = 0 (ERR = -E with HKP = 1, HKR = 0; D-112).
// Requirements: GRO-5.2.4.1-R13.
TEST(GroHltcon, HL3_DeadBandFromRest_R13)
{
    gro_hltcon_cfg_t c = PositionOnlyCfg();
    const double d1 = c.d1[0];
    struct Case {
        double ex, ey;
        int8_t ih0, ih1;
        uint8_t icntl[4];
    };
    const std::vector<Case> cases = {
        {d1, 0.0, 1, 0, {1, 1, 1, 0}},        // roll ERR = -D1: +torque, OAT 4 off
        {-d1, 0.0, -1, 0, {1, 1, 0, 1}},      // roll ERR = +D1: -torque, OAT 3 off
        {0.0, d1, 0, 1, {0, 1, 1, 1}},        // pitch +torque: OAT 1 off
        {0.0, -d1, 0, -1, {1, 0, 1, 1}},      // pitch -torque: OAT 2 off
        {0.999 * d1, -0.999 * d1, 0, 0, {1, 1, 1, 1}},
    };
    for (const Case& k : cases) {
        gro_hltcon_state_t s;
        Start(s, c);
        gro_hltcon_input_t in = In(k.ex, k.ey);
        ASSERT_EQ(gro_hltcon_step(&s, &in), GRO_HLTCON_OK);
        EXPECT_EQ(s.ih[0], k.ih0);
        EXPECT_EQ(s.ih[1], k.ih1);
        for (int i = 0; i < 4; ++i) EXPECT_EQ(s.icntl[i], k.icntl[i]) << k.ex << " " << k.ey << " " << i;
    }
}

// HL-4: GRO-5.2.4.1-R11, R12 hysteresis: IH = +1 holds while ERR <= -D3 and releases (no off-pulse that cycle)
// when ERR > -D3; mirror for IH = -1.
// Requirements: GRO-5.2.4.1-R11, GRO-5.2.4.1-R12.
TEST(GroHltcon, HL4_Hysteresis_R11_R12)
{
    gro_hltcon_cfg_t c = PositionOnlyCfg();
    const double d3 = c.d3[1];
    gro_hltcon_state_t s;
    Start(s, c);
    auto step = [&](double ey) {
        gro_hltcon_input_t in = In(0.0, ey);
        EXPECT_EQ(gro_hltcon_step(&s, &in), GRO_HLTCON_OK);
    };
    step(2.0 * c.d1[1]);  // ERR = -2 D1: IH = +1
    EXPECT_EQ(s.ih[1], 1);
    step(d3);             // ERR = -D3: keep
    EXPECT_EQ(s.ih[1], 1);
    EXPECT_EQ(s.icntl[0], 0u);
    step(0.999 * d3);     // ERR > -D3: release, all enabled
    EXPECT_EQ(s.ih[1], 0);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(s.icntl[i], 1u);
    step(-2.0 * c.d1[1]);  // IH = -1
    EXPECT_EQ(s.ih[1], -1);
    step(-d3);             // ERR = D3: keep
    EXPECT_EQ(s.ih[1], -1);
    EXPECT_EQ(s.icntl[1], 0u);
    step(-0.999 * d3);
    EXPECT_EQ(s.ih[1], 0);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(s.icntl[i], 1u);
}

// HL-5: GRO-5.2.4.1-R6..R9 limiters. KRE (W - RS) >> RL1: RS1 = RL1 every cycle; RS2 = k KIRE RL1 until RL2,
// reached after ceil(RL2 / (KIRE RL1)) = ceil(0.3 / 0.05) = 6 cycles; RS_k = RS_{k-1} + RL1 + RS2_k.
// Requirements: GRO-5.2.4.1-R6, GRO-5.2.4.1-R7, GRO-5.2.4.1-R8, GRO-5.2.4.1-R9.
TEST(GroHltcon, HL5_EstimatorLimiters_R6_R7_R8_R9)
{
    gro_hltcon_cfg_t c;
    gro_hltcon_cfg_default(&c);
    for (int i = 0; i < 2; ++i) {
        c.hkp[i] = 0.0;
        c.hkr[i] = 0.0;  // ERR = 0: no off-pulses, IH stays 0
        c.kire[i] = 0.05;
    }
    gro_hltcon_state_t s;
    Start(s, c);
    gro_hltcon_input_t in = In(0.0, 0.0);
    ASSERT_EQ(gro_hltcon_step(&s, &in), GRO_HLTCON_OK);  // init: RS = 0
    in.w[0] = in.w[1] = 0.05;
    double rs = 0.0;
    for (int k = 1; k <= 10; ++k) {
        ASSERT_EQ(gro_hltcon_step(&s, &in), GRO_HLTCON_OK);
        const double rl1 = c.rl1[1];
        const double rs2 = std::min(k * 0.05 * rl1, c.rl2[1]);
        rs = rs + rl1 + rs2;
        EXPECT_NEAR(s.rs2[1], rs2, 1e-18) << k;
        EXPECT_NEAR(s.rs[1], rs, 1e-15) << k;
        if (k >= 7) {  // k = 6 reaches RL2 within rounding, k = 7 is clamped
            EXPECT_EQ(s.rs2[1], c.rl2[1]);
        }
        if (k < 6) {
            EXPECT_LT(s.rs2[1], c.rl2[1]);
        }
    }
}

// HL-6: GRO-5.2.4.1-R6..R9 estimator. (a) constant W, no off-pulses: RS -> W geometrically (poles 0.7 +- 0.1j);
// (b) with off-pulses and the truth rate changing by exactly DW IH per cycle: RS == W throughout; (c) a constant
// disturbance d per cycle on top: RS2 -> d and W - RS -> -d (steady state of the recursion, worked in D-116).
// Requirements: GRO-5.2.4.1-R6, GRO-5.2.4.1-R9.
TEST(GroHltcon, HL6_EstimatorTracking_R6_R9)
{
    gro_hltcon_cfg_t c;
    gro_hltcon_cfg_default(&c);
    {
        gro_hltcon_cfg_t z = c;
        z.hkp[1] = z.hkr[1] = 0.0;
        gro_hltcon_state_t s;
        Start(s, z);
        gro_hltcon_input_t in = In(0.0, 0.0, 1u, 0u);
        ASSERT_EQ(gro_hltcon_step(&s, &in), GRO_HLTCON_OK);
        in.w[1] = 2e-4;  // below RL1: linear
        for (int k = 0; k < 80; ++k) ASSERT_EQ(gro_hltcon_step(&s, &in), GRO_HLTCON_OK);
        EXPECT_NEAR(s.rs[1], 2e-4, 1e-14);
    }
    for (double d : {0.0, 2.0e-5}) {
        gro_hltcon_cfg_t p = PositionOnlyCfg();
        gro_hltcon_state_t s;
        Start(s, p);
        double w = 0.0;
        int8_t ih_prev = 0;
        for (int k = 0; k < 200; ++k) {
            // pitch error alternates so IH takes +1, 0, -1; truth w follows the module's previous IH
            const double ey = (k / 10 % 2 == 0 ? 1.0 : -1.0) * 3.0 * p.d1[1];
            if (k > 0) w += p.dw[1] * ih_prev + d;
            gro_hltcon_input_t in = In(0.0, ey, 1u, 0u);
            in.w[1] = w;
            ASSERT_EQ(gro_hltcon_step(&s, &in), GRO_HLTCON_OK);
            ih_prev = s.ih[1];
            if (d == 0.0) {
                EXPECT_NEAR(s.rs[1] - w, 0.0, 1e-15 * (k + 1)) << k;
            }
        }
        if (d != 0.0) {
            EXPECT_NEAR(s.rs2[1], d, 1e-12);
            EXPECT_NEAR(w - s.rs[1], -d, 1e-12);
        }
    }
}

// HL-7: GRO-5.2.4.1-R14, R15 countdown: DELVTG = 10 x 0.256 s, DELVK1 = 0: cycles 1..9 fire, cycle 10 all ICNTL
// = 0 and ACADMDT = 6; with the default DELVK1 = 0.256 s, 10 cycles fire (DELVTG rounded up to whole cycles).
// Requirements: GRO-5.2.4.1-R14, GRO-5.2.4.1-R15, GRO-5.2.4.1-R16.
TEST(GroHltcon, HL7_CountdownEndsInTmmRequest_R14_R15)
{
    for (double k1 : {0.0, 0.256}) {
        gro_hltcon_cfg_t c;
        gro_hltcon_cfg_default(&c);
        c.delvk1 = k1;
        gro_hltcon_state_t s;
        Start(s, c, 10 * 0.256);
        const int firing = (k1 > 0.0) ? 10 : 9;
        for (int n = 1; n <= 14; ++n) {
            gro_hltcon_input_t in = In(0.0, 0.0, 1u, 0u);  // App. D banks: B1ON = T, B2ON = F
            ASSERT_EQ(gro_hltcon_step(&s, &in), GRO_HLTCON_OK);
            if (n <= firing) {
                EXPECT_EQ(s.icntl[0], 1u) << n;
                EXPECT_EQ(s.icntl[1], 1u) << n;
                EXPECT_EQ(s.acadmdt, 0u) << n;
            } else {
                for (int i = 0; i < 4; ++i) EXPECT_EQ(s.icntl[i], 0u) << n;
                EXPECT_EQ(s.acadmdt, GRO_HLT_ACADMDT_TMM) << n;
            }
            EXPECT_EQ(s.icntl[2], 0u);
            EXPECT_EQ(s.icntl[3], 0u);
        }
        EXPECT_EQ(s.hlcnt[0], static_cast<uint32_t>(firing));  // D-115: HLCNT counts enabled cycles
        EXPECT_EQ(s.hlcnt[2], 0u);
        EXPECT_EQ(s.n_burn_cycles, static_cast<uint32_t>(firing));
    }
}

// HL-8: GRO-5.2.4.1-R11..R13 polarity against the Table 4-1 geometry (CM at the origin), D-112: a positive E
// (commanded ahead) gives a positive body torque on that axis, 169.48 N m.
// Requirements: GRO-5.2.4.1-R11, GRO-5.2.4.1-R12, GRO-5.2.4.1-R13.
TEST(GroHltcon, HL8_OffPulsePolarityFromTable41_R11_R12_R13)
{
    const double arm_torque = kF * 0.381;  // 169.477 N m
    for (int ax = 0; ax < 2; ++ax)
        for (double sgn : {1.0, -1.0}) {
            gro_hltcon_state_t s;
            Start(s, PositionOnlyCfg());
            gro_hltcon_input_t in = In(ax == 0 ? sgn * 0.01 : 0.0, ax == 1 ? sgn * 0.01 : 0.0);
            ASSERT_EQ(gro_hltcon_step(&s, &in), GRO_HLTCON_OK);
            double t[2];
            OatTorque(s.icntl, 0.0, 0.0, t);
            EXPECT_NEAR(t[ax], sgn * arm_torque, 1e-9) << ax << " " << sgn;
            EXPECT_NEAR(t[1 - ax], 0.0, 1e-9);
        }
}

// GRO-1.2.2-R2 inhibit: the law runs, nothing is enabled, HLCNT does not count.
// Requirements: GRO-1.2.2-R2, GRO-5.2.4.1-R15.
TEST(GroHltcon, InhibitForcesAllOatsOff_R1_2_2_R2)
{
    gro_hltcon_state_t s;
    Start(s, PositionOnlyCfg());
    gro_hltcon_input_t in = In(0.0, 0.01);
    in.inhibit = 1u;
    ASSERT_EQ(gro_hltcon_step(&s, &in), GRO_HLTCON_OK);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(s.icntl[i], 0u);
    EXPECT_EQ(s.law_icntl[0], 0u);
    EXPECT_EQ(s.law_icntl[1], 1u);
    EXPECT_EQ(s.ih[1], 1);
    EXPECT_EQ(s.hlcnt[1], 0u);
    EXPECT_EQ(s.delvt_ms, 100256 - 256);
}

// D-115: the bank predicate (a burn with both banks off is refused by the caller); stepping anyway enables
// nothing and is counted; timer counts.
// Requirements: GRO-5.2.4.1-R4, GRO-5.2.4.1-R17.
TEST(GroHltcon, BurnPredicateAndTimerCounts)
{
    EXPECT_EQ(gro_hltcon_burn_allowed(0u, 0u), 0);
    EXPECT_EQ(gro_hltcon_burn_allowed(1u, 0u), 1);
    EXPECT_EQ(gro_hltcon_burn_allowed(0u, 1u), 1);
    EXPECT_EQ(gro_hltcon_burn_allowed(1u, 1u), 1);
    EXPECT_EQ(gro_hltcon_burn_allowed(2u, 0u), 0);
    gro_hltcon_state_t s;
    Start(s, PositionOnlyCfg());
    gro_hltcon_input_t in = In(0.01, 0.01, 0u, 0u);
    ASSERT_EQ(gro_hltcon_step(&s, &in), GRO_HLTCON_OK);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(s.icntl[i], 0u);
    EXPECT_EQ(s.n_no_bank, 1u);
    EXPECT_EQ(gro_hltcon_timer_counts(0.128), 1u);
    EXPECT_EQ(gro_hltcon_timer_counts(0.129), 2u);
    EXPECT_EQ(gro_hltcon_timer_counts(0.256), 2u);
    EXPECT_EQ(gro_hltcon_timer_counts(1.0e6), 65534u);
    EXPECT_EQ(gro_hltcon_timer_counts(std::numeric_limits<double>::quiet_NaN()), 0u);
    EXPECT_EQ(gro_hltcon_timer_counts(-1.0), 0u);
}

// D-115 bad data: NaN / inf in E, W or WC of an axis: no off-pulse on it, estimator held, IH = 0, counted; the
// countdown continues. Bad flags refuse the cycle with every ICNTL 0.
// Requirements: GRO-5.2.4.1-R5.
TEST(GroHltcon, BadInputNoOffPulseStateHeld)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    gro_hltcon_state_t s;
    Start(s, PositionOnlyCfg());
    gro_hltcon_input_t in = In(0.0, 0.01);
    ASSERT_EQ(gro_hltcon_step(&s, &in), GRO_HLTCON_OK);
    ASSERT_EQ(s.ih[1], 1);
    const double rs = s.rs[1], rs2 = s.rs2[1];
    const int64_t t0 = s.delvt_ms;
    in = In(0.0, 0.01);
    in.w[1] = nan;
    ASSERT_EQ(gro_hltcon_step(&s, &in), GRO_HLTCON_OK);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(s.icntl[i], 1u);
    EXPECT_EQ(s.ih[1], 0);
    EXPECT_EQ(s.rs[1], rs);
    EXPECT_EQ(s.rs2[1], rs2);
    in.w[1] = 0.0;
    in.e[1] = std::numeric_limits<double>::infinity();
    in.wc[0] = nan;
    ASSERT_EQ(gro_hltcon_step(&s, &in), GRO_HLTCON_OK);
    EXPECT_EQ(s.n_bad_input, 3u);
    EXPECT_EQ(s.delvt_ms, t0 - 2 * 256);
    in = In(0.0, 0.0, 2u, 1u);
    EXPECT_EQ(gro_hltcon_step(&s, &in), GRO_HLTCON_EINVAL);
    EXPECT_EQ(gro_hltcon_step(&s, nullptr), GRO_HLTCON_EINVAL);
    EXPECT_EQ(s.n_bad_flags, 2u);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(s.icntl[i], 0u);
    EXPECT_EQ(s.delvt_ms, t0 - 2 * 256);
}

TEST(GroHltcon, LoadAndDelvtgRejectOutOfRangeStateUnchanged)
{
    gro_hltcon_state_t s;
    gro_hltcon_init(&s);
    gro_hltcon_cfg_t good;
    gro_hltcon_cfg_default(&good);
    ASSERT_EQ(gro_hltcon_cfg_check(&good), GRO_HLTCON_OK);
    EXPECT_EQ(gro_hltcon_cfg_check(nullptr), GRO_HLTCON_EINVAL);
    std::vector<gro_hltcon_cfg_t> bad(10, good);
    bad[0].hkp[0] = -1.0;
    bad[1].d3[1] = 2.0 * good.d1[1];  // D3 > D1
    bad[2].dw[0] = 0.2;
    bad[3].kre[1] = 0.0;
    bad[4].kire[0] = 1.5;
    bad[5].rl2[1] = std::numeric_limits<double>::quiet_NaN();
    bad[6].delvk1 = -0.1;
    bad[7].delvk2 = 61.0;
    bad[8].acsint_ms = 0u;
    bad[9].hkr[1] = std::numeric_limits<double>::infinity();
    for (const auto& b : bad) {
        EXPECT_EQ(gro_hltcon_load(&s, &b), GRO_HLTCON_EINVAL);
        EXPECT_EQ(s.cfg.hkp[0], good.hkp[0]);
        EXPECT_EQ(s.cfg.d3[1], good.d3[1]);
        EXPECT_EQ(s.cfg.delvk2, good.delvk2);
    }
    EXPECT_EQ(s.n_rejected_loads, 10u);
    for (double t : {0.0, -1.0, 8388.0, std::numeric_limits<double>::quiet_NaN()})
        EXPECT_EQ(gro_hltcon_set_delvtg(&s, t), GRO_HLTCON_EINVAL);
    EXPECT_EQ(s.n_rejected_loads, 14u);
    EXPECT_EQ(s.delvtg, 0.0);
    EXPECT_EQ(gro_hltcon_set_delvtg(&s, 8000.0), GRO_HLTCON_OK);
    gro_hltcon_cfg_t big = good;
    big.delvk2 = 0.0;
    big.delvk1 = 60.0;  // 8000 + 60 fits; 8340 + 60 would not
    EXPECT_EQ(gro_hltcon_load(&s, &big), GRO_HLTCON_OK);
    EXPECT_EQ(gro_hltcon_set_delvtg(&s, 8340.0), GRO_HLTCON_EINVAL);
}

// CL-1 at unit level (D-116): pitch axis of a rigid body (I_yy = 82440 kg m^2, Table P-1), all four OATs, CM
// 5 mm off along +X, default gains. Torques from Table 4-1 here. ICNTL of cycle k acts 128 ms after the sample
// for one cycle. Paper figures (D-116), written before the run: off-pulse duty of OAT 2 = 8.896 / (8.896 +
// 162.80) = 5.18 % (the torque balance: all on +0.020 F, B off -0.366 F); |E_Y| <= D1 + HKR DW / 2 + 2.9e-4
// rad = 2.30e-3 rad; roll undisturbed: no roll off-pulse; burn length DELVTG + DELVK1 = whole cycles.
// Requirements: GRO-5.2.4.1-R6, GRO-5.2.4.1-R10, GRO-5.2.4.1-R13, GRO-1.2.1.8-R1, GRO-1.2.2.7-R1.
TEST(GroHltcon, ClosedLoopCmOffsetDutyAndExcursion_D116)
{
    const double iyy = 82440.0, T = 0.256, delay = 0.128, cgx = 0.005;
    gro_hltcon_state_t s;
    gro_hltcon_cfg_t c;
    gro_hltcon_cfg_default(&c);
    Start(s, c, 1200.0);
    double th = 0.0, w = 0.0, tq_prev = 0.0, e_max = 0.0;
    uint32_t off0 = 0;
    const int settle = 200, n = 4000;
    for (int k = 0; k < settle + n; ++k) {
        gro_hltcon_input_t in = In(0.0, -th);
        in.w[1] = w;
        ASSERT_EQ(gro_hltcon_step(&s, &in), GRO_HLTCON_OK);
        ASSERT_EQ(s.acadmdt, 0u);
        double t2[2];
        OatTorque(s.icntl, cgx, 0.0, t2);
        EXPECT_NEAR(t2[0], 0.0, 1e-9);  // roll balanced
        const double a0 = tq_prev / iyy, a1 = t2[1] / iyy;
        th += w * delay + 0.5 * a0 * delay * delay;
        w += a0 * delay;
        th += w * (T - delay) + 0.5 * a1 * (T - delay) * (T - delay);
        w += a1 * (T - delay);
        tq_prev = t2[1];
        e_max = std::max(e_max, std::fabs(th));
        if (k == settle - 1) off0 = s.n_offpulse[1];
    }
    const double duty = static_cast<double>(s.n_offpulse[1] - off0) / n;
    EXPECT_NEAR(duty, 8.896 / (8.896 + 162.80), 1e-3);
    EXPECT_LE(e_max, 2.30e-3);
    EXPECT_EQ(s.n_offpulse[0], 0u);
    EXPECT_EQ(s.n_offpulse[2], 0u);
    EXPECT_EQ(s.n_offpulse[3], 0u);
    RecordProperty("duty_oat2", std::to_string(duty));
    RecordProperty("e_max_rad", std::to_string(e_max));
}
