// Unit tests: GRO OBC wheel tachometer processing TACPRO (seed Sec 5.2.1.4; digest C sec 2.5, 5 T-TACH-*).
// Requirements: GRO-5.2.1.4-R1..R8. Expected values: hand calculations in the comments, and for constant wheel
// speeds tach registers written in closed form from the bus definition (digest I sec 1.1, K10: 60 counts per
// wheel revolution, width from fsw/icd/gen/gro_icd_scales.h) with the wheel inertia 0.848035 kg m^2 (seed
// line 3093 via D-049, D-057) as the independent physics. The simulator's tachometer model meets TACPRO only
// in unit_tests/hil/test_gro_sensor_chain.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>

#include "gro_icd_scales.h"
#include "test_rng.hpp"

extern "C" {
#include "gro_tacpro.h"
}

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kIrwSi = 0.848035;                    // kg m^2 (seed line 3093 via D-049)
constexpr double kFtLbfS = 0.3048 * 4.4482216152605;   // N m s per ft lbf s (exact definitions)
const double kKwsSi = kIrwSi * (2.0 * kPi / 60.0) / 0.256;  // N m s per count per 256 ms
// Tach register modulus: TACHn_COUNT is GRO_ICD_TACH_TACHn_COUNT_BITS = 12 bits wide (gro.dbc BO_ 260).
constexpr int32_t kTachModulus = int32_t{1} << GRO_ICD_TACH_TACH1_COUNT_BITS;
static_assert(GRO_ICD_TACH_TACH2_COUNT_BITS == GRO_ICD_TACH_TACH1_COUNT_BITS &&
                  GRO_ICD_TACH_TACH3_COUNT_BITS == GRO_ICD_TACH_TACH1_COUNT_BITS &&
                  GRO_ICD_TACH_TACH4_COUNT_BITS == GRO_ICD_TACH_TACH1_COUNT_BITS,
              "tach widths differ");
static_assert(kTachModulus == 4096, "the hand calculations assume a 12-bit register");

gro_tach_input_t In(uint16_t a, uint16_t b, uint16_t c, uint16_t d)
{
    gro_tach_input_t in{};
    in.count[0] = a;
    in.count[1] = b;
    in.count[2] = c;
    in.count[3] = d;
    for (int i = 0; i < 4; ++i) in.rw_on[i] = 1u;
    in.fresh = 1u;
    return in;
}

}  // namespace

// GRO-5.2.1.4-R3 as a consistency condition (the rad->counts step is in the simulator): CONRW = KWS 0.256/I_rw
// must equal 2 pi/60 rad per count. T-TACH-8: 393 ft lbf s / (6000 rpm = 628.3185 rad/s) = 0.6254789 slug ft^2.
TEST(GroTacpro, DefaultKwsMatchesWheelInertiaAndTach)
{
    const gro_tacpro_cfg_t &c = GRO_TACPRO_CFG_DEFAULT;
    EXPECT_EQ(gro_tacpro_cfg_check(&c), GRO_TACPRO_OK);
    EXPECT_NEAR(kKwsSi, 0.34689851, 1e-8);  // 0.848035 * 0.104719755 / 0.256
    for (int i = 0; i < 4; ++i) {
        EXPECT_NEAR(c.kws[i], kKwsSi / kFtLbfS, 1e-12);
        EXPECT_NEAR(c.kws[i], 0.25585921, 1e-8);
        const double conrw = c.kws[i] * 0.256 / (kIrwSi / kFtLbfS);  // rad per count, I_rw in slug ft^2
        EXPECT_NEAR(conrw, 2.0 * kPi / 60.0, 1e-12);
    }
    const double irw_seed = 393.0 / (6000.0 * 2.0 * kPi / 60.0);  // slug ft^2
    EXPECT_NEAR(irw_seed, 0.6254789, 1e-7);
    EXPECT_NEAR(kIrwSi / kFtLbfS, 0.62547892, 1e-6);  // the seed's I_rw is the same wheel
    EXPECT_NEAR(GRO_FTLBFS_TO_NMS, kFtLbfS, 1e-15);
    EXPECT_EQ(GRO_TACH_MODULUS, kTachModulus);  // "4096 = total range of the tachometer register plus 1"
}

TEST(GroTacpro, ConfigRejects)
{
    gro_tacpro_state_t s;
    gro_tacpro_init(&s);
    gro_tacpro_cfg_t c = GRO_TACPRO_CFG_DEFAULT;
    c.kws[2] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(gro_tacpro_load(&s, &c), GRO_TACPRO_EINVAL);
    c = GRO_TACPRO_CFG_DEFAULT;
    c.kws[0] = 0.0;
    EXPECT_EQ(gro_tacpro_load(&s, &c), GRO_TACPRO_EINVAL);
    c.kws[0] = -0.25;
    EXPECT_EQ(gro_tacpro_load(&s, &c), GRO_TACPRO_EINVAL);
    c.kws[0] = 1e6;
    EXPECT_EQ(gro_tacpro_load(&s, &c), GRO_TACPRO_EINVAL);
    c = GRO_TACPRO_CFG_DEFAULT;
    c.nw_max = 0;
    EXPECT_EQ(gro_tacpro_load(&s, &c), GRO_TACPRO_EINVAL);
    c.nw_max = 2048;
    EXPECT_EQ(gro_tacpro_load(&s, &c), GRO_TACPRO_EINVAL);
    EXPECT_EQ(gro_tacpro_load(&s, nullptr), GRO_TACPRO_EINVAL);
    EXPECT_EQ(s.n_rejected_loads, 7u);
    EXPECT_EQ(s.cfg.kws[0], GRO_TACPRO_CFG_DEFAULT.kws[0]);
    c = GRO_TACPRO_CFG_DEFAULT;
    c.kws[3] = 0.26;
    EXPECT_EQ(gro_tacpro_load(&s, &c), GRO_TACPRO_OK);
    EXPECT_EQ(s.cfg.kws[3], 0.26);
    gro_tacpro_init(nullptr);
    gro_tacpro_step(nullptr, nullptr);
    gro_tacpro_request_init(nullptr);
}

// T-TACH-1, T-TACH-2; GRO-5.2.1.4-R2, R4, R6, R7, R8.
TEST(GroTacpro, MinitThenDifference)
{
    gro_tacpro_state_t s;
    gro_tacpro_init(&s);
    EXPECT_EQ(s.minit, 1u);
    gro_tach_input_t in = In(1000, 10, 2000, 4095);
    gro_tacpro_step(&s, &in);
    EXPECT_EQ(s.minit, 0u);
    for (int i = 0; i < 4; ++i) {
        EXPECT_EQ(s.nw[i], 0);
        EXPECT_EQ(s.hw[i], 0.0);
        EXPECT_EQ(s.hw_valid[i], 1u);
        EXPECT_EQ(s.owhl[i], in.count[i]);
    }
    in = In(1500, 0, 2000, 4095);
    gro_tacpro_step(&s, &in);
    const double kws = GRO_TACPRO_CFG_DEFAULT.kws[0];
    EXPECT_EQ(s.nw[0], 500);
    EXPECT_DOUBLE_EQ(s.hw[0], 500.0 * kws);
    EXPECT_DOUBLE_EQ(s.hw_nms[0], 500.0 * kKwsSi);
    EXPECT_EQ(s.nw[1], -10);
    EXPECT_DOUBLE_EQ(s.hw[1], -10.0 * kws);
    EXPECT_EQ(s.owhl[0], 1500u);
    // MINIT again: the next cycle differences against itself.
    gro_tacpro_request_init(&s);
    in = In(100, 200, 300, 400);
    gro_tacpro_step(&s, &in);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(s.nw[i], 0);
}

// T-TACH-3, -4, -5, -6; GRO-5.2.1.4-R5: sign(NW), not the printed sign(WHL).
TEST(GroTacpro, RolloverUsesSignOfNw)
{
    // Unsigned register 4000 -> 100: raw -3900, |.| > 2047 -> -3900 + 4096 = +196.
    EXPECT_EQ(gro_tach_nw(100, 4000), 196);
    // The printed sign(WHL = 100) = +1 would give -3900 - 4096 = -7996.
    EXPECT_NE(gro_tach_nw(100, 4000), -7996);
    EXPECT_EQ(gro_tach_nw(4000, 100), -196);
    // Signed register: 2000 -> -2000: raw -4000 -> +96; -2000 -> 2000: raw +4000 -> -96.
    EXPECT_EQ(gro_tach_nw(-2000, 2000), 96);
    EXPECT_EQ(gro_tach_nw(2000, -2000), -96);
    // Boundary (strict >): |NW| = 2047 unchanged, 2048 corrected.
    EXPECT_EQ(gro_tach_nw(2047, 0), 2047);
    EXPECT_EQ(gro_tach_nw(0, 2047), -2047);
    EXPECT_EQ(gro_tach_nw(2048, 0), -2048);
    EXPECT_EQ(gro_tach_nw(0, 2048), 2048);
    // Extreme inputs do not overflow.
    EXPECT_EQ(gro_tach_nw(INT32_MAX, INT32_MIN), INT32_MAX);

    gro_tacpro_state_t s;
    gro_tacpro_init(&s);
    gro_tach_input_t in = In(4000, 100, 4095, 0);
    gro_tacpro_step(&s, &in);
    in = In(100, 4000, 5, 4091);
    gro_tacpro_step(&s, &in);
    EXPECT_EQ(s.nw[0], 196);
    EXPECT_EQ(s.nw[1], -196);
    EXPECT_EQ(s.nw[2], 6);   // 4095 -> 5: -4090 + 4096
    EXPECT_EQ(s.nw[3], -5);  // 0 -> 4091: 4091 - 4096
    EXPECT_EQ(s.n_rollover, 4u);
    EXPECT_DOUBLE_EQ(s.hw[0], 196.0 * GRO_TACPRO_CFG_DEFAULT.kws[0]);
}

// T-TACH-7; GRO-5.2.1.4-R1, R4..R7: constant wheel speeds (including 6000 rpm and reversed wheels, with many
// register wraps), registers written in closed form from the bus definition (digest I sec 1.1, K10: 60 counts per
// revolution, so a wheel at r rpm advances r counts per second; the fraction is kept, modulo 4096):
//   N_i(t) = (N0_i + floor(r_i t)) mod 4096, t = 0.256 s (k + 1),
// TACPRO every 256 ms: HW = I_rw w within one count of KWS on every cycle, and exactly on average (the count
// carry telescopes: the sum of NW over the run is floor(r t_end) - floor(r t_0)). Speeds, by hand:
//   300 rad/s = 2864.789 rpm -> 733.386 counts per 256 ms; -300 rad/s -> -733.386;
//   6000 rpm -> 6000 * 0.256 = 1536 counts exactly; -123.4 rad/s = -1178.383 rpm -> -301.666.
// Over k = 0..500 from N0 = (4000, 10, 2048, 0) the registers wrap 89, 89, 188 (2048 + 1536 * 501 = 771584
// = 188.4 * 4096) and 36 times: 402 rollover corrections.
// (The simulator's tach through the TACH frame: GroSensorChain.TachSimulatorTacpro.)
TEST(GroTacpro, ClosedFormTachMomentum)
{
    // Verifies: GRO-5.2.1.4-R1 GRO-5.2.1.4-R4 GRO-5.2.1.4-R5 GRO-5.2.1.4-R6 GRO-5.2.1.4-R7
    const double rpm[4] = {300.0 * 60.0 / (2.0 * kPi), -300.0 * 60.0 / (2.0 * kPi), 6000.0,
                           -123.4 * 60.0 / (2.0 * kPi)};
    const int64_t n0[4] = {4000, 10, 2048, 0};
    // counts accumulated up to sample k (not reduced); 256 (k + 1) / 1000 s keeps 6000 rpm exact in binary
    auto counted = [&](int i, int k) {
        return static_cast<int64_t>(std::floor(rpm[i] * 256.0 * (k + 1) / 1000.0));
    };
    auto fl = [](int64_t a) { return (a >= 0) ? a / kTachModulus : -((-a + kTachModulus - 1) / kTachModulus); };
    gro_tacpro_state_t s;
    gro_tacpro_init(&s);
    double sum[4] = {0.0, 0.0, 0.0, 0.0};
    int64_t sum_nw[4] = {0, 0, 0, 0};
    uint32_t wraps[4] = {0u, 0u, 0u, 0u};
    const int n = 500;
    for (int k = 0; k <= n; ++k) {
        gro_tach_input_t in{};
        for (int i = 0; i < 4; ++i) {
            const int64_t c = n0[i] + counted(i, k);
            in.count[i] = static_cast<uint16_t>(((c % kTachModulus) + kTachModulus) % kTachModulus);
            in.rw_on[i] = 1u;
            if (k > 0) wraps[i] += static_cast<uint32_t>(std::llabs(fl(c) - fl(n0[i] + counted(i, k - 1))));
        }
        in.fresh = 1u;
        gro_tacpro_step(&s, &in);
        if (k == 0) continue;  // MINIT cycle
        for (int i = 0; i < 4; ++i) {
            const double w = rpm[i] * 2.0 * kPi / 60.0;  // rad/s
            ASSERT_EQ(s.hw_valid[i], 1u);
            ASSERT_NEAR(s.hw_nms[i], kIrwSi * w, kKwsSi * 1.0000001) << "wheel " << i << " k " << k;
            sum[i] += s.hw_nms[i];
            sum_nw[i] += s.nw[i];
        }
    }
    for (int i = 0; i < 4; ++i) {
        const double w = rpm[i] * 2.0 * kPi / 60.0;
        EXPECT_NEAR(sum[i] / n, kIrwSi * w, 2.0 * kKwsSi / n);
        EXPECT_EQ(sum_nw[i], counted(i, n) - counted(i, 0)) << "wheel " << i;
    }
    EXPECT_EQ(wraps[0], 89u);
    EXPECT_EQ(wraps[1], 89u);
    EXPECT_EQ(wraps[2], 188u);
    EXPECT_EQ(wraps[3], 36u);
    EXPECT_EQ(sum_nw[2], 1536 * n);
    // 6000 rpm = 1536 counts per 256 ms: inside the 2047 window and the 1600 plausibility limit.
    EXPECT_EQ(std::abs(s.nw[2]), 1536);
    EXPECT_EQ(s.n_rollover, wraps[0] + wraps[1] + wraps[2] + wraps[3]);  // 402
    EXPECT_GT(s.n_rollover, 100u);
    EXPECT_EQ(s.n_implausible, 0u);
}

// GRO-5.2.1.4-R4..R7: the same closed-form registers for random wheel speeds over the whole +-6000 rpm range
// (<= 1536 counts per cycle, inside the 1600 plausibility limit) and random starting registers (the test RNG,
// SplitMix64): HW = I_rw w within one KWS count every cycle, sum of NW exact, one rollover per register wrap.
TEST(GroTacpro, ClosedFormRandomSpeeds)
{
    // Verifies: GRO-5.2.1.4-R4 GRO-5.2.1.4-R5 GRO-5.2.1.4-R6 GRO-5.2.1.4-R7
    testutil::Rng rng(0x7AC4u);
    auto fl = [](int64_t a) { return (a >= 0) ? a / kTachModulus : -((-a + kTachModulus - 1) / kTachModulus); };
    for (int run = 0; run < 20; ++run) {
        double rpm[4];
        int64_t n0[4];
        for (int i = 0; i < 4; ++i) {
            rpm[i] = rng.U(-6000.0, 6000.0);
            n0[i] = static_cast<int64_t>(rng.Next() % static_cast<uint64_t>(kTachModulus));
        }
        auto counted = [&](int i, int k) {
            return static_cast<int64_t>(std::floor(rpm[i] * 256.0 * (k + 1) / 1000.0));
        };
        gro_tacpro_state_t s;
        gro_tacpro_init(&s);
        int64_t sum_nw[4] = {0, 0, 0, 0};
        uint32_t wraps = 0;
        const int n = 200;
        for (int k = 0; k <= n; ++k) {
            gro_tach_input_t in{};
            for (int i = 0; i < 4; ++i) {
                const int64_t c = n0[i] + counted(i, k);
                in.count[i] = static_cast<uint16_t>(c - fl(c) * kTachModulus);
                in.rw_on[i] = 1u;
                if (k > 0) wraps += static_cast<uint32_t>(std::llabs(fl(c) - fl(n0[i] + counted(i, k - 1))));
            }
            in.fresh = 1u;
            gro_tacpro_step(&s, &in);
            if (k == 0) continue;  // MINIT cycle
            for (int i = 0; i < 4; ++i) {
                ASSERT_EQ(s.hw_valid[i], 1u);
                ASSERT_NEAR(s.hw_nms[i], kIrwSi * rpm[i] * 2.0 * kPi / 60.0, kKwsSi * 1.0000001)
                    << "run " << run << " wheel " << i << " k " << k;
                sum_nw[i] += s.nw[i];
            }
        }
        for (int i = 0; i < 4; ++i) EXPECT_EQ(sum_nw[i], counted(i, n) - counted(i, 0)) << "run " << run;
        EXPECT_EQ(s.n_rollover, wraps) << "run " << run;
        EXPECT_EQ(s.n_implausible, 0u) << "run " << run;
    }
}

// Bad input: counts above 4095, stale frames, implausible jumps, flags.
TEST(GroTacpro, BadInputCountedAndSurvived)
{
    gro_tacpro_state_t s;
    gro_tacpro_init(&s);
    gro_tach_input_t in = In(100, 100, 100, 100);
    gro_tacpro_step(&s, &in);
    in = In(200, 200, 200, 200);
    gro_tacpro_step(&s, &in);
    const double hw_prev = s.hw[0];
    ASSERT_GT(hw_prev, 0.0);
    // Count beyond 12 bits on wheel 1: HW held, re-seeded next cycle.
    in = In(5000, 300, 300, 300);
    gro_tacpro_step(&s, &in);
    EXPECT_EQ(s.n_bad_count, 1u);
    EXPECT_EQ(s.hw_valid[0], 0u);
    EXPECT_EQ(s.hw[0], hw_prev);
    in = In(400, 400, 400, 400);
    gro_tacpro_step(&s, &in);
    EXPECT_EQ(s.nw[0], 0);  // re-seeded
    EXPECT_EQ(s.nw[1], 100);
    // Stale frame: everything held, all wheels re-seed (a 512-ms gap can alias).
    const double hw1 = s.hw[1];
    gro_tach_input_t stale = In(0, 0, 0, 0);
    stale.fresh = 0u;
    gro_tacpro_step(&s, &stale);
    gro_tacpro_step(&s, nullptr);
    stale.fresh = 9u;
    gro_tacpro_step(&s, &stale);
    EXPECT_EQ(s.n_stale, 3u);
    EXPECT_EQ(s.hw[1], hw1);
    in = In(1500, 500, 500, 500);
    gro_tacpro_step(&s, &in);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(s.nw[i], 0);
    // A jump of 1800 counts (> 6000 rpm) is implausible: HW held, OWHL re-referenced.
    in = In(3300, 600, 600, 600);
    gro_tacpro_step(&s, &in);
    EXPECT_EQ(s.n_implausible, 1u);
    EXPECT_EQ(s.hw_valid[0], 0u);
    EXPECT_EQ(s.hw[0], 0.0);
    in = In(3310, 700, 700, 700);
    gro_tacpro_step(&s, &in);
    EXPECT_EQ(s.nw[0], 10);
    // RWON = 0: the wheel is coasting, the tach still counts: processed and counted.
    in = In(3320, 800, 800, 800);
    in.rw_on[2] = 0u;
    gro_tacpro_step(&s, &in);
    EXPECT_EQ(s.n_wheel_off, 1u);
    EXPECT_EQ(s.nw[2], 100);
    for (int i = 0; i < 4; ++i) EXPECT_TRUE(std::isfinite(s.hw[i]));
}

// Module shape (issue 12): gro_tacpro_cfg_default gives the const default, which the validated load accepts; a NaN
// KWS and an nw_max above the R5 rollover limit of 2047 counts are rejected whole, the active table kept, counted.
// GRO-5.2.1.4-R5, GRO-5.2.1.4-R6.
TEST(GroTacpro, CfgDefaultAndValidatedLoad)
{
    gro_tacpro_state_t s;
    gro_tacpro_init(&s);
    gro_tacpro_cfg_t c;
    gro_tacpro_cfg_default(&c);
    // Hand value: KWS = 0.848035 kg m^2 * (2 pi/60) / 0.256 s / 1.3558179 = 0.25585921 ft lbf s per count.
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(c.kws[i], 0.25585921, 1e-8);
    EXPECT_EQ(c.nw_max, 1600);
    EXPECT_EQ(gro_tacpro_cfg_check(&c), GRO_TACPRO_OK);
    EXPECT_EQ(gro_tacpro_load(&s, &c), GRO_TACPRO_OK);
    EXPECT_EQ(s.n_rejected_loads, 0u);

    gro_tacpro_cfg_t bad = c;
    bad.kws[2] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(gro_tacpro_cfg_check(&bad), GRO_TACPRO_EINVAL);
    EXPECT_EQ(gro_tacpro_load(&s, &bad), GRO_TACPRO_EINVAL);
    bad = c;
    bad.nw_max = 2048;  // > 2047: a step could not be told from a rollover (R5)
    EXPECT_EQ(gro_tacpro_cfg_check(&bad), GRO_TACPRO_EINVAL);
    EXPECT_EQ(gro_tacpro_load(&s, &bad), GRO_TACPRO_EINVAL);
    EXPECT_EQ(s.n_rejected_loads, 2u);
    EXPECT_EQ(s.cfg.nw_max, 1600);
    EXPECT_TRUE(std::isfinite(s.cfg.kws[2]));
    gro_tacpro_cfg_default(nullptr);  // ignored
}
