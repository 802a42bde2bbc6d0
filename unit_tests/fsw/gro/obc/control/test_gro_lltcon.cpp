// Unit tests: GRO OBC low-level thrust control law LLTCON (seed Sec 5.2.4.2, lines 5211-5411; digest E sec 2.2,
// verification ideas LL-1..LL-6). Requirements: GRO-5.2.4.2-R2..R13, R15, GRO-1.2.2-R2. Decisions D-112 (sign of
// E), D-113 (multiple firing, LLCNT, bad data, pairs), D-114 (defaults, predicted TMM figures).
// Where the expected values come from:
//  - LL-1: the filter difference equation evaluated by hand (coefficients 1/(2+sqrt2), 0, (2-sqrt2)/(2+sqrt2)).
//  - LL-3: an independent rule written from the seed's prose (line 5340: "If control is required about one axis,
//    it is performed about that axis. When control is required about two axes, it is alternated between the two.
//    If control is required about three axes, it is alternated in the order of roll, pitch, and then yaw"), i.e.
//    the next requested axis in the cycle X -> Y -> Z -> X after the previous one (none counts as Z); it also
//    equals digest E's golden table. The module implements the printed Boolean equations.
//  - LL-4: the sequences stated in digest E LL-4, derived from the text "the same axis is controlled until C is 1".
//  - pairs: torques from Table 4-1 positions and the 29 deg cant (seed Sec 4.2.5.3) computed here.
//  - closed loop: a rigid-body single-axis model written here with the seed's inertias (Table P-1) and pair
//    torques; the bounds are the paper predictions of D-114.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

extern "C" {
#include "gro_lltcon.h"
}

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

gro_lltcon_input_t In(double ex, double ey, double ez)
{
    gro_lltcon_input_t in{};
    in.e[0] = ex;
    in.e[1] = ey;
    in.e[2] = ez;
    for (int i = 0; i < 3; ++i) in.llf[i] = 1u;
    in.set = 1u;
    return in;
}

// A cfg where S_i = -LKP E_i exactly (LKR = 0, LKP = 1, LPL large): requests follow the sign of E.
gro_lltcon_cfg_t PositionOnlyCfg(double lhy)
{
    gro_lltcon_cfg_t c;
    gro_lltcon_cfg_default(&c);
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 3; ++i) {
            c.set[j].lkp[i] = 1.0;
            c.set[j].lkr[i] = 0.0;
            c.set[j].lpl[i] = 10.0;
            c.set[j].lhy[i] = lhy;
        }
    return c;
}

// Prose rule of LL-3 (see file comment). prev: -1 none, 0 X, 1 Y, 2 Z. Returns the selected axis or -1.
int ProseRule(int prev, bool r, bool p, bool y)
{
    const bool req[3] = {r, p, y};
    const int start = (prev < 0) ? 2 : prev;
    for (int k = 1; k <= 3; ++k) {
        const int a = (start + k) % 3;
        if (req[a]) return a;
    }
    return -1;
}

int AxisOf(uint8_t u, uint8_t v)
{
    if (!u && !v) return -1;
    if (!u && v) return 0;
    if (u && !v) return 1;
    return 2;
}

}  // namespace

// LL-1: GRO-5.2.4.2-R2 (filter states = WC - W at init), R6 (filter). Constant rate error: WF == x from the
// first cycle (unity DC gain, no transient); a step 0 -> x gives WF = LCC x, 3 LCC x, 4 LCC x - LCB LCC x.
// Requirements: GRO-5.2.4.2-R2, GRO-5.2.4.2-R6.
TEST(GroLltcon, LL1_FilterDcGainAndStepResponse_R2_R6)
{
    gro_lltcon_state_t s;
    gro_lltcon_init(&s);
    const double lkr = s.cfg.set[0].lkr[0];
    gro_lltcon_input_t in = In(0.0, 0.0, 0.0);
    in.w[0] = -2.0e-5;  // x = WC - W = 2e-5 rad/s, below the rate dead band (no firing)
    for (int k = 0; k < 20; ++k) {
        ASSERT_EQ(gro_lltcon_step(&s, &in), GRO_LLTCON_OK);
        EXPECT_NEAR(s.s[0], -lkr * 2.0e-5, 1e-15) << k;  // S = SP - LKR WF with SP = 0, WF = x
    }
    const double lcc = 1.0 / (2.0 + std::sqrt(2.0));
    const double lcb = (2.0 - std::sqrt(2.0)) / (2.0 + std::sqrt(2.0));
    gro_lltcon_request_init(&s);
    in.w[0] = 0.0;
    ASSERT_EQ(gro_lltcon_step(&s, &in), GRO_LLTCON_OK);  // init with x = 0
    EXPECT_EQ(s.s[0], 0.0);
    in.w[0] = -1.0e-4;  // step x = 1e-4
    const double wf[3] = {lcc * 1e-4, 3.0 * lcc * 1e-4, 4.0 * lcc * 1e-4 - lcb * lcc * 1e-4};
    for (double expect : wf) {
        ASSERT_EQ(gro_lltcon_step(&s, &in), GRO_LLTCON_OK);
        EXPECT_NEAR(s.s[0], -lkr * expect, 1e-12);
    }
}

// LL-2: GRO-5.2.4.2-R8 relay with hysteresis; R5 (limit) and R7; D-112 sign (S = LKP (-E)).
// Requirements: GRO-5.2.4.2-R5, GRO-5.2.4.2-R7, GRO-5.2.4.2-R8.
TEST(GroLltcon, LL2_RelayThresholdAndHysteresis_R5_R7_R8)
{
    gro_lltcon_state_t s;
    gro_lltcon_init(&s);
    gro_lltcon_cfg_t c = PositionOnlyCfg(0.25);
    ASSERT_EQ(gro_lltcon_load(&s, &c), GRO_LLTCON_OK);
    auto step = [&](double ex) {
        gro_lltcon_input_t in = In(ex, 0.0, 0.0);
        EXPECT_EQ(gro_lltcon_step(&s, &in), GRO_LLTCON_OK);
        return s.out.cmd;
    };
    EXPECT_EQ(step(-0.99), GRO_LLT_CMD_NONE);  // S = 0.99 from rest: never fires
    EXPECT_EQ(s.lh[0], 0u);
    EXPECT_EQ(step(-1.0), GRO_LLT_CMD_NX);     // S = 1.0: LH = 1, CN (S > 0 -> negative rotation)
    EXPECT_EQ(step(-0.75), GRO_LLT_CMD_NX);    // S = 1 - LHY: still firing
    EXPECT_EQ(step(-0.7499999), GRO_LLT_CMD_NONE);  // below 1 - LHY: released
    EXPECT_EQ(s.lh[0], 0u);
    EXPECT_EQ(step(-0.9), GRO_LLT_CMD_NONE);   // inside the hysteresis band from rest
    EXPECT_EQ(step(1.0), GRO_LLT_CMD_PX);      // S = -1: CP
    EXPECT_EQ(step(0.8), GRO_LLT_CMD_PX);
    EXPECT_EQ(step(-0.8), GRO_LLT_CMD_NX);     // LH still 1, sign follows S
    // R5: the position term is limited to LPL: with LPL = 0.9 no position error fires.
    c.set[0].lpl[0] = 0.9;
    ASSERT_EQ(gro_lltcon_load(&s, &c), GRO_LLTCON_OK);
    gro_lltcon_request_init(&s);
    EXPECT_EQ(step(-1e3), GRO_LLT_CMD_NONE);
    EXPECT_NEAR(s.s[0], 0.9, 1e-15);
}

// LL-3: GRO-5.2.4.2-R11 (steps 1-11), all 32 (previous state, R, P, Y) cases against the prose rule; SS one-hot.
// Requirements: GRO-5.2.4.2-R11.
TEST(GroLltcon, LL3_TransitionTruthTableMatchesSeedProse_R11)
{
    const uint8_t uv[4][2] = {{0, 0}, {0, 1}, {1, 0}, {1, 1}};  // none, X, Y, Z
    for (int st = 0; st < 4; ++st)
        for (int req = 0; req < 8; ++req) {
            const bool r = req & 4, p = req & 2, y = req & 1;
            uint8_t u = uv[st][0], v = uv[st][1];
            gro_lltcon_transition(&u, &v, r, p, y);
            const int prev = AxisOf(uv[st][0], uv[st][1]);
            EXPECT_EQ(AxisOf(u, v), ProseRule(prev, r, p, y)) << "prev " << prev << " RPY " << r << p << y;
            const int ss = (!u && v) + (u && !v) + (u && v) + (!u && !v);
            EXPECT_EQ(ss, 1);
        }
}

// LL-4: GRO-5.2.4.2-R10, R12, R13 multiple firing with CSL (D-113 reconstruction of Figure 5-10).
// Requirements: GRO-5.2.4.2-R10, GRO-5.2.4.2-R12, GRO-5.2.4.2-R13.
TEST(GroLltcon, LL4_MultipleFiringSequences_R10_R12_R13)
{
    auto run = [](const std::array<int32_t, 3>& csl, double ex, double ey, double ez, int n) {
        gro_lltcon_state_t s;
        gro_lltcon_init(&s);
        gro_lltcon_cfg_t c = PositionOnlyCfg(0.0);
        EXPECT_EQ(gro_lltcon_load(&s, &c), GRO_LLTCON_OK);
        for (int i = 0; i < 3; ++i) EXPECT_EQ(gro_lltcon_set_csl(&s, i, csl[static_cast<size_t>(i)]), GRO_LLTCON_OK);
        std::vector<int> seq;
        for (int k = 0; k < n; ++k) {
            gro_lltcon_input_t in = In(ex, ey, ez);
            EXPECT_EQ(gro_lltcon_step(&s, &in), GRO_LLTCON_OK);
            seq.push_back(s.out.cmd);
        }
        return seq;
    };
    const int X = GRO_LLT_CMD_NX, Y = GRO_LLT_CMD_NY, Z = GRO_LLT_CMD_NZ;  // E < 0 -> S > 0 -> negative
    EXPECT_EQ(run({3, 0, 0}, -2.0, 0.0, 0.0, 7), (std::vector<int>{X, X, X, X, X, X, X}));
    EXPECT_EQ(run({3, 2, 0}, -2.0, -2.0, 0.0, 10), (std::vector<int>{X, X, X, Y, Y, X, X, X, Y, Y}));
    EXPECT_EQ(run({0, 0, 0}, -2.0, -2.0, 0.0, 6), (std::vector<int>{X, Y, X, Y, X, Y}));
    EXPECT_EQ(run({1, 1, 1}, -2.0, -2.0, -2.0, 7), (std::vector<int>{X, Y, Z, X, Y, Z, X}));
    EXPECT_EQ(run({0, 0, 0}, -2.0, 0.0, -2.0, 4), (std::vector<int>{X, Z, X, Z}));
    // Positive rotation commands for positive errors (D-112).
    EXPECT_EQ(run({0, 0, 0}, 0.0, 2.0, 2.0, 4),
              (std::vector<int>{GRO_LLT_CMD_PY, GRO_LLT_CMD_PZ, GRO_LLT_CMD_PY, GRO_LLT_CMD_PZ}));
}

// LL-5: GRO-5.2.4.2-R4 (LLF), R13 (none when SS_4 = 1), R15 (LLCNT, D-113), GRO-1.2.2-R2 (inhibit).
// Requirements: GRO-5.2.4.2-R4, GRO-5.2.4.2-R13, GRO-5.2.4.2-R15, GRO-1.2.2-R2.
TEST(GroLltcon, LL5_LlfNoneInhibitAndLlcnt_R4_R13_R15_Inhibit)
{
    gro_lltcon_state_t s;
    gro_lltcon_init(&s);
    gro_lltcon_cfg_t c = PositionOnlyCfg(0.0);
    ASSERT_EQ(gro_lltcon_load(&s, &c), GRO_LLTCON_OK);
    gro_lltcon_input_t in = In(0.0, 0.0, 0.0);
    ASSERT_EQ(gro_lltcon_step(&s, &in), GRO_LLTCON_OK);
    EXPECT_EQ(s.out.cmd, GRO_LLT_CMD_NONE);
    EXPECT_EQ(s.ss[3], 1u);
    EXPECT_EQ(s.out.valve_mask, 0u);
    for (int k = 0; k < 6; ++k) EXPECT_EQ(s.llcnt[k], 1u);  // R2: LLCNT = 1 at init
    // VCM with B2ON = 1: LLF_X = 0, X never commanded although requested.
    in = In(-5.0, -5.0, 0.0);
    in.set = 2u;
    in.llf[0] = 0u;
    for (int k = 0; k < 10; ++k) {
        ASSERT_EQ(gro_lltcon_step(&s, &in), GRO_LLTCON_OK);
        EXPECT_EQ(s.out.cmd, GRO_LLT_CMD_NY);
        EXPECT_EQ(s.out.valve_mask, 0x09u);  // ACT 1 + 4
        EXPECT_EQ(s.out.on_time_ms, 256u);
    }
    EXPECT_EQ(s.llcnt[GRO_LLT_CMD_NY - 1], 11u);
    EXPECT_EQ(s.llcnt[GRO_LLT_CMD_NX - 1], 1u);
    // Inhibit: the law still chooses, nothing is issued or counted.
    in.inhibit = 1u;
    in.b_side = 1u;
    ASSERT_EQ(gro_lltcon_step(&s, &in), GRO_LLTCON_OK);
    EXPECT_EQ(s.out.cmd, GRO_LLT_CMD_NONE);
    EXPECT_EQ(s.out.law_cmd, GRO_LLT_CMD_NY);
    EXPECT_EQ(s.out.valve_mask, 0u);
    EXPECT_EQ(s.llcnt[GRO_LLT_CMD_NY - 1], 11u);
    EXPECT_EQ(s.n_inhibited, 1u);
    in.inhibit = 0u;
    ASSERT_EQ(gro_lltcon_step(&s, &in), GRO_LLTCON_OK);
    EXPECT_EQ(s.out.valve_mask, 0x90u);  // B side: ACT 5 + 8
}

// GRO-5.2.4.2-R3: CP/CN are reset every pass, so an axis whose LLF drops to 0 while it was firing stops at once
// (its old CN does not survive into the arbitration), and one whose error vanishes stops although C > 1.
// Requirements: GRO-5.2.4.2-R3, GRO-5.2.4.2-R4.
TEST(GroLltcon, FlagsResetEveryPass_R3_R4)
{
    gro_lltcon_state_t s;
    gro_lltcon_init(&s);
    gro_lltcon_cfg_t c = PositionOnlyCfg(0.0);
    ASSERT_EQ(gro_lltcon_load(&s, &c), GRO_LLTCON_OK);
    ASSERT_EQ(gro_lltcon_set_csl(&s, 0, 5), GRO_LLTCON_OK);
    gro_lltcon_input_t in = In(-2.0, 0.0, 0.0);
    ASSERT_EQ(gro_lltcon_step(&s, &in), GRO_LLTCON_OK);
    ASSERT_EQ(s.out.cmd, GRO_LLT_CMD_NX);
    ASSERT_EQ(s.c, 5u);
    in.llf[0] = 0u;
    ASSERT_EQ(gro_lltcon_step(&s, &in), GRO_LLTCON_OK);
    EXPECT_EQ(s.out.cmd, GRO_LLT_CMD_NONE);
    EXPECT_EQ(s.cn[0], 0u);
    EXPECT_EQ(s.ss[3], 1u);
    in = In(-2.0, 0.0, 0.0);
    ASSERT_EQ(gro_lltcon_step(&s, &in), GRO_LLTCON_OK);
    ASSERT_EQ(s.out.cmd, GRO_LLT_CMD_NX);
    in = In(0.0, 0.0, 0.0);  // S = 0 < 1 - LHY: released, C = 5 notwithstanding
    ASSERT_EQ(gro_lltcon_step(&s, &in), GRO_LLTCON_OK);
    EXPECT_EQ(s.out.cmd, GRO_LLT_CMD_NONE);
}

// LL-6: GRO-5.2.4.2-R6..R8 direction with the default gains; D-112. A positive body rate is damped by a
// negative rotation; a positive attitude error (commanded ahead of actual) needs a positive rotation.
// Requirements: GRO-5.2.4.2-R6, GRO-5.2.4.2-R7, GRO-5.2.4.2-R8.
TEST(GroLltcon, LL6_DirectionRateAndPosition_R6_R7_R8_D112)
{
    for (int ax = 0; ax < 3; ++ax) {
        gro_lltcon_state_t s;
        gro_lltcon_init(&s);
        gro_lltcon_input_t in = In(0.0, 0.0, 0.0);
        in.w[ax] = 0.01;
        ASSERT_EQ(gro_lltcon_step(&s, &in), GRO_LLTCON_OK);
        EXPECT_EQ(s.out.cmd, 2 + 2 * ax);  // C.LLTN
        gro_lltcon_init(&s);
        in = In(0.0, 0.0, 0.0);
        in.e[ax] = 0.05;  // 2.9 deg > the 0.5 deg dead band
        ASSERT_EQ(gro_lltcon_step(&s, &in), GRO_LLTCON_OK);
        EXPECT_EQ(s.out.cmd, 1 + 2 * ax);  // C.LLTP
    }
}

// D-113 pair table: the default valve masks give torque about the commanded axis with the commanded sign and
// none about the others (Table 4-1 positions, cant 29 deg, theta = 0, both sides).
// Requirements: GRO-5.2.4.2-R13.
TEST(GroLltcon, PairMasksTorqueTheCommandedAxis)
{
    const double pos[8][3] = {{1.659, 1.546, -0.475},  {-1.659, 1.546, -0.475}, {-1.659, -1.546, -0.475},
                              {1.659, -1.546, -0.475}, {1.659, 1.463, -0.475},  {-1.659, 1.463, -0.475},
                              {-1.659, -1.463, -0.475}, {1.659, -1.463, -0.475}};
    const double az[8] = {0.0, kPi, kPi, 0.0, 0.0, kPi, kPi, 0.0};  // theta, 180 - theta, 180 + theta, -theta
    const double f = 22.241, phi = 29.0 * kDeg;
    gro_lltcon_cfg_t c;
    gro_lltcon_cfg_default(&c);
    for (int side = 0; side < 2; ++side)
        for (int k = 0; k < 6; ++k) {
            double t[3] = {0.0, 0.0, 0.0};
            for (int n = 0; n < 8; ++n) {
                if (!(c.pair_mask[side][k] & (1u << n))) continue;
                const double u[3] = {std::cos(az[n]) * std::sin(phi), std::sin(az[n]) * std::sin(phi),
                                     std::cos(phi)};
                const double* r = pos[n];
                t[0] += f * (r[1] * u[2] - r[2] * u[1]);
                t[1] += f * (r[2] * u[0] - r[0] * u[2]);
                t[2] += f * (r[0] * u[1] - r[1] * u[0]);
            }
            const int axis = k / 2;
            const double sign = (k % 2 == 0) ? 1.0 : -1.0;
            EXPECT_GT(sign * t[axis], 30.0) << side << " " << k;
            for (int o = 0; o < 3; ++o) {
                if (o != axis) {
                    EXPECT_NEAR(t[o], 0.0, 1e-9) << side << " " << k;
                }
            }
        }
}

// Bad data (D-113): NaN / inf in E, W or WC of an axis: no request from it, its state held, counted; other
// axes still served. Bad set / LLF: the cycle is refused.
// Requirements: GRO-5.2.4.2-R4.
TEST(GroLltcon, BadInputCountedNoFiringStateHeld)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    gro_lltcon_state_t s;
    gro_lltcon_init(&s);
    gro_lltcon_input_t in = In(0.0, 0.0, 0.0);
    ASSERT_EQ(gro_lltcon_step(&s, &in), GRO_LLTCON_OK);
    const double pre1 = s.pre1[0], pwf1 = s.pwf1[0];
    in = In(nan, 0.0, 0.0);
    in.w[0] = 0.05;
    ASSERT_EQ(gro_lltcon_step(&s, &in), GRO_LLTCON_OK);
    EXPECT_EQ(s.out.cmd, GRO_LLT_CMD_NONE);
    in = In(0.0, 0.0, 0.0);
    in.w[0] = inf;
    ASSERT_EQ(gro_lltcon_step(&s, &in), GRO_LLTCON_OK);
    in.w[0] = 0.0;
    in.wc[0] = -inf;
    in.w[1] = 0.05;  // Y is healthy and requests
    ASSERT_EQ(gro_lltcon_step(&s, &in), GRO_LLTCON_OK);
    EXPECT_EQ(s.out.cmd, GRO_LLT_CMD_NY);
    EXPECT_EQ(s.n_bad_input, 3u);
    EXPECT_EQ(s.pre1[0], pre1);
    EXPECT_EQ(s.pwf1[0], pwf1);

    const uint32_t fired = s.n_fired;
    in = In(-5.0, 0.0, 0.0);
    in.set = 3u;
    EXPECT_EQ(gro_lltcon_step(&s, &in), GRO_LLTCON_EINVAL);
    in.set = 0u;
    EXPECT_EQ(gro_lltcon_step(&s, &in), GRO_LLTCON_EINVAL);
    in.set = 1u;
    in.llf[2] = 2u;
    EXPECT_EQ(gro_lltcon_step(&s, &in), GRO_LLTCON_EINVAL);
    EXPECT_EQ(gro_lltcon_step(&s, nullptr), GRO_LLTCON_EINVAL);
    EXPECT_EQ(s.n_bad_mode, 4u);
    EXPECT_EQ(s.out.cmd, GRO_LLT_CMD_NONE);
    EXPECT_EQ(s.n_fired, fired);
}

// _load and CSL commands: out-of-range values refused, counted, state unchanged.
TEST(GroLltcon, LoadAndCslRejectOutOfRangeStateUnchanged)
{
    gro_lltcon_state_t s;
    gro_lltcon_init(&s);
    gro_lltcon_cfg_t good;
    gro_lltcon_cfg_default(&good);
    ASSERT_EQ(gro_lltcon_cfg_check(&good), GRO_LLTCON_OK);
    EXPECT_EQ(gro_lltcon_cfg_check(nullptr), GRO_LLTCON_EINVAL);
    std::vector<gro_lltcon_cfg_t> bad(12, good);
    bad[0].set[0].lkp[0] = -1.0;
    bad[1].set[1].lkr[2] = std::numeric_limits<double>::quiet_NaN();
    bad[2].set[0].lhy[1] = 1.0;
    bad[3].set[0].lhy[1] = -0.1;
    bad[4].set[1].lcb[0] = 1.0;                      // pole on the unit circle
    bad[5].set[0].lca[0] = 1.5;                       // unstable, and DC gain not 1
    bad[5].set[0].lcc[0] = (1.0 + 1.5 + bad[5].set[0].lcb[0]) / 4.0;
    bad[6].set[0].lcc[0] = 0.3;                       // DC gain 1.024
    bad[7].pair_mask[0][2] = 0u;
    bad[8].pair_mask[1][0] = 0x03u;                   // A-side bits in the B table
    bad[9].on_time_ms = 0u;
    bad[10].on_time_ms = 4096u;
    bad[11].set[1].lpl[2] = 2.0e6;
    for (const auto& b : bad) {
        EXPECT_EQ(gro_lltcon_load(&s, &b), GRO_LLTCON_EINVAL);
        EXPECT_EQ(s.cfg.set[0].lkp[0], good.set[0].lkp[0]);
        EXPECT_EQ(s.cfg.set[0].lhy[1], good.set[0].lhy[1]);
        EXPECT_EQ(s.cfg.on_time_ms, 256u);
    }
    EXPECT_EQ(s.n_rejected_loads, 12u);
    EXPECT_EQ(gro_lltcon_set_csl(&s, 0, -1), GRO_LLTCON_EINVAL);
    EXPECT_EQ(gro_lltcon_set_csl(&s, 1, 65536), GRO_LLTCON_EINVAL);
    EXPECT_EQ(gro_lltcon_set_csl(&s, 3, 1), GRO_LLTCON_EINVAL);
    EXPECT_EQ(s.n_rejected_loads, 15u);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(s.cfg.csl[i], 0u);
    EXPECT_EQ(gro_lltcon_set_csl(&s, 2, 65535), GRO_LLTCON_OK);
    EXPECT_EQ(s.cfg.csl[2], 65535u);
}

// Closed loop on an independent single-axis rigid-body model per axis (D-114 predictions, digest E CL-2 at unit
// level): TMM with the default gains, 0.3 deg/s on every axis at E = 0. The command of cycle k fires the pair for
// 256 ms starting 128 ms after the sample (R14's latest time). Bounds written before the run (D-114):
//   every rate first within the rate dead band 2 dw by 29.9 s + 10 % (one axis per cycle: Z reaches zero after
//   X's 24.8 and Y's 30.1 reversal pulses and its own 62.0, 116.9 cycles);
//   peak |attitude| <= omega0^2 / (2 alpha / 3) + 2 T omega0 = (2.29, 2.75, 7.29) deg;
//   after 200 s: |E| <= 0.5 deg + 3 dw * 2 T, |rate| <= 3 dw.
// Requirements: GRO-5.2.4.2-R5, GRO-5.2.4.2-R6, GRO-5.2.4.2-R7, GRO-5.2.4.2-R8, GRO-5.2.4.2-R9, GRO-1.2.2.6-R1.
TEST(GroLltcon, ClosedLoopTmmRateDampingAndLimitCycle_D114)
{
    const double inertia[3] = {54696.0, 82440.0, 100991.0};
    const double torque[3] = {60.14687, 74.78664, 33.33996};  // pairs, computed in PairMasksTorqueTheCommandedAxis
    const double T = 0.256, delay = 0.128;
    double th[3] = {0.0, 0.0, 0.0}, w[3];
    for (double& x : w) x = 0.3 * kDeg;
    double peak[3] = {0.0, 0.0, 0.0}, late_e[3] = {0.0, 0.0, 0.0}, late_w[3] = {0.0, 0.0, 0.0};
    double first_in[3] = {-1.0, -1.0, -1.0};
    gro_lltcon_state_t s;
    gro_lltcon_init(&s);
    double acc_prev[3] = {0.0, 0.0, 0.0};  // torque of the pulse still running from the previous cycle
    for (int k = 0; k < 1563; ++k) {  // 400 s
        const double t = k * T;
        gro_lltcon_input_t in = In(-th[0], -th[1], -th[2]);  // commanded 0: E = cmd - act = -theta
        for (int i = 0; i < 3; ++i) in.w[i] = w[i];
        ASSERT_EQ(gro_lltcon_step(&s, &in), GRO_LLTCON_OK);
        double acc_new[3] = {0.0, 0.0, 0.0};
        if (s.out.cmd != GRO_LLT_CMD_NONE) {
            const int ax = (s.out.cmd - 1) / 2;
            acc_new[ax] = ((s.out.cmd % 2) ? 1.0 : -1.0) * torque[ax] / inertia[ax];
        }
        // [t, t + delay): previous pulse; [t + delay, t + T): the new one (exact piecewise integration).
        for (int i = 0; i < 3; ++i) {
            th[i] += w[i] * delay + 0.5 * acc_prev[i] * delay * delay;
            w[i] += acc_prev[i] * delay;
            th[i] += w[i] * (T - delay) + 0.5 * acc_new[i] * (T - delay) * (T - delay);
            w[i] += acc_new[i] * (T - delay);
            acc_prev[i] = acc_new[i];
            peak[i] = std::max(peak[i], std::fabs(th[i]));
            const double dw = torque[i] * T / inertia[i];
            if (first_in[i] < 0.0 && std::fabs(w[i]) < 2.0 * dw) first_in[i] = t + T;
            if (t > 200.0) {
                late_e[i] = std::max(late_e[i], std::fabs(th[i]));
                late_w[i] = std::max(late_w[i], std::fabs(w[i]));
            }
        }
    }
    const double peak_bound[3] = {2.29 * kDeg, 2.75 * kDeg, 7.29 * kDeg};
    for (int i = 0; i < 3; ++i) {
        const double dw = torque[i] * T / inertia[i];
        EXPECT_GT(first_in[i], 0.0) << i;
        EXPECT_LE(first_in[i], 29.9 * 1.1) << i;
        EXPECT_LE(peak[i], peak_bound[i]) << i;
        EXPECT_LE(late_e[i], 0.5 * kDeg + 3.0 * dw * 2.0 * T) << i;
        EXPECT_LE(late_w[i], 3.0 * dw) << i;
        const std::string a = "axis" + std::to_string(i);
        RecordProperty(a + "_peak_deg", std::to_string(peak[i] / kDeg));
        RecordProperty(a + "_first_in_band_s", std::to_string(first_in[i]));
        RecordProperty(a + "_late_e_deg", std::to_string(late_e[i] / kDeg));
        RecordProperty(a + "_late_w_over_dw", std::to_string(late_w[i] / dw));
    }
}

// VCM yaw hold at unit level (D-114): set j = 2, LLF = (0, 0, 1) (both OAT banks on), a constant yaw disturbance
// of 14 N m (the largest OAT disturbance torque of Sec 1.2.1.8) on I_zz = 100991 kg m^2, pulses 128 ms late.
// Paper figures (D-114), written before the run: the mean pulse torque balances the disturbance, so C.LLTN_Z in
// 14 / 33.34 = 42.0 % of the cycles (+-0.5 %) and never C.LLTP_Z once settled; S stays within [0.15, 1.42]
// and the rate within +-1e-4 rad/s (two cycles of overshoot on each side), so |E_Z| <= (1.42 + 5916 x 1e-4) /
// LKP = 1.0 deg.
// Requirements: GRO-5.2.4.2-R4, GRO-5.2.4.2-R9, GRO-1.2.2.7-R1.
TEST(GroLltcon, ClosedLoopVcmYawAgainstOatDisturbance_D114)
{
    const double izz = 100991.0, tz = 33.33996, td = 14.0, T = 0.256, delay = 0.128;
    double th = 0.0, w = 0.0, acc_prev = td / izz, e_max = 0.0;
    int n_neg = 0, n_pos = 0;
    const int settle = 400, n = 4000;
    gro_lltcon_state_t s;
    gro_lltcon_init(&s);
    for (int k = 0; k < settle + n; ++k) {
        gro_lltcon_input_t in = In(0.0, 0.0, -th);
        in.set = 2u;
        in.llf[0] = in.llf[1] = 0u;
        in.w[2] = w;
        ASSERT_EQ(gro_lltcon_step(&s, &in), GRO_LLTCON_OK);
        ASSERT_TRUE(s.out.cmd == GRO_LLT_CMD_NONE || s.out.cmd == GRO_LLT_CMD_PZ || s.out.cmd == GRO_LLT_CMD_NZ);
        double u = 0.0;
        if (s.out.cmd == GRO_LLT_CMD_NZ) u = -tz;
        if (s.out.cmd == GRO_LLT_CMD_PZ) u = tz;
        const double acc_new = (td + u) / izz;
        th += w * delay + 0.5 * acc_prev * delay * delay;
        w += acc_prev * delay;
        th += w * (T - delay) + 0.5 * acc_new * (T - delay) * (T - delay);
        w += acc_new * (T - delay);
        acc_prev = acc_new;
        e_max = std::max(e_max, std::fabs(th));
        if (k >= settle) {
            n_neg += (s.out.cmd == GRO_LLT_CMD_NZ);
            n_pos += (s.out.cmd == GRO_LLT_CMD_PZ);
        }
    }
    const double duty = static_cast<double>(n_neg) / n;
    EXPECT_NEAR(duty, td / tz, 0.005);
    EXPECT_EQ(n_pos, 0);
    EXPECT_LE(e_max, 1.0 * kDeg);
    RecordProperty("yaw_duty", std::to_string(duty));
    RecordProperty("yaw_e_max_deg", std::to_string(e_max / kDeg));
}
