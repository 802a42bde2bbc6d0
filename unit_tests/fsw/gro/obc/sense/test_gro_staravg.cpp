// Unit tests: GRO OBC star data averaging STARAVG (seed Sec 5.2.1.6); digest C sec 2.7, sec 5 T-STARAVG-1..8.
// Requirements: GRO-5.2.1.6-R1..R9.
// Expected values: hand calculations written out in the comments (averages, deviations, counter sequences);
// the H, V register range from fsw/icd/gen/gro_icd_scales.h.
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>

#include "gro_icd_scales.h"

extern "C" {
#include "gro_staravg.h"
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// FHSTn_H / _V hold 12-bit signed counts in an int16 (digest I K17): the DBC range is +-2047 LSB
// (0.069469039 rad / 3.3937e-5 rad = 2047).
constexpr int16_t kCountLimit = static_cast<int16_t>(GRO_ICD_FHST1_FHST1_H_MAX / GRO_ICD_FHST1_FHST1_H_SCALE + 0.5);
static_assert(kCountLimit == 2047, "the hand calculations assume +-2047 counts");
static_assert(GRO_ICD_FHST1_FHST1_V_MAX == GRO_ICD_FHST1_FHST1_H_MAX &&
                  GRO_ICD_FHST2_FHST2_H_MAX == GRO_ICD_FHST1_FHST1_H_MAX &&
                  GRO_ICD_FHST2_FHST2_V_MAX == GRO_ICD_FHST1_FHST1_H_MAX,
              "FHST ranges differ");

gro_staravg_input_t Frame(int16_t h, int16_t v, uint8_t star, int16_t mag = 250, int8_t temp = 20)
{
    gro_staravg_input_t f{};
    f.h = h;
    f.v = v;
    f.star = star;
    f.mag = mag;
    f.temp = temp;
    return f;
}

// Runs one STARAVG cycle with `f` on FHST 1 and an absent star on FHST 2.
void Step1(gro_staravg_state_t &s, const gro_staravg_input_t &f, uint32_t cycle)
{
    const gro_staravg_input_t in[2] = {f, Frame(0, 0, 0)};
    gro_staravg_step(&s, in, cycle);
}

}  // namespace

// GRO-5.2.1.6-R1: every 256 ms = 2 bus ticks of 128 ms.
TEST(GroStaravg, StaravgPeriod_R1)
{
    // Verifies: GRO-5.2.1.6-R1
    EXPECT_EQ(GRO_STARAVG_PERIOD_MS, 256u);
    EXPECT_EQ(GRO_STARAVG_PERIOD_MS / 128u, 2u);
}

// T-STARAVG-1, GRO-5.2.1.6-R2, R3, R4: first call with STRAVG = 0, PRS = 1, (H, V) = (100, 200): history
// seeded -> FHHA = 100, FHVA = 200, IVASD = 1, STRAVG = 1; FHT, FHM captured.
TEST(GroStaravg, FirstCallSeedsHistory_R2_R3)
{
    // Verifies: GRO-5.2.1.6-R2 GRO-5.2.1.6-R3 GRO-5.2.1.6-R4
    gro_staravg_state_t s;
    gro_staravg_init(&s);
    EXPECT_EQ(s.u[0].stravg, 0u);
    Step1(s, Frame(100, 200, 1, 345, -5), 0);
    const gro_staravg_unit_t &u = s.u[0];
    EXPECT_EQ(u.stravg, 1u);
    EXPECT_EQ(u.fhha, 100.0);
    EXPECT_EQ(u.fhva, 200.0);
    EXPECT_EQ(u.ivasd, 1u);
    EXPECT_EQ(u.fhm, 345);
    EXPECT_EQ(u.fht, -5);
    for (int j = 0; j < 3; ++j) {
        EXPECT_EQ(u.tsh[j], 100);
        EXPECT_EQ(u.tsv[j], 200);
        EXPECT_EQ(u.tsprs[j], 1u);
    }
}

// T-STARAVG-2, GRO-5.2.1.6-R4, R5, R6: H = 100, 101, 102, 103 (V = 50). Seeded [100,100,100]:
// call 2: (101 + 300)/4 = 100.25; call 3: (102 + 101 + 200)/4 = 100.75; call 4: (103+102+101+100)/4 = 101.5.
// At call 4 the largest |FHHA - sample| = 1.5: STLIM = 1 -> IVASD = 0, STLIM = 2 -> IVASD = 1.
TEST(GroStaravg, FourSampleAverageAndStlim_R4_R5_R6)
{
    // Verifies: GRO-5.2.1.6-R4 GRO-5.2.1.6-R5 GRO-5.2.1.6-R6
    for (double stlim : {1.0, 2.0}) {
        gro_staravg_state_t s;
        gro_staravg_init(&s);
        gro_staravg_cfg_t c = {stlim, 48u};
        ASSERT_EQ(gro_staravg_load(&s, &c), GRO_STARAVG_CFG_OK);
        const double expect[4] = {100.0, 100.25, 100.75, 101.5};
        for (int k = 0; k < 4; ++k) {
            Step1(s, Frame(static_cast<int16_t>(100 + k), 50, 1), static_cast<uint32_t>(k));
            EXPECT_EQ(s.u[0].fhha, expect[k]) << k;
            EXPECT_EQ(s.u[0].fhva, 50.0);
        }
        // calls 1-3: max deviation 0, 0.75, 1.25 (call 3: |100.75 - 102|)
        EXPECT_EQ(s.u[0].ivasd, stlim == 2.0 ? 1u : 0u) << stlim;
        // R6: history after call 4 = [103, 102, 101], j = 3 oldest
        EXPECT_EQ(s.u[0].tsh[0], 103);
        EXPECT_EQ(s.u[0].tsh[1], 102);
        EXPECT_EQ(s.u[0].tsh[2], 101);
        EXPECT_EQ(s.u[0].n_stlim, stlim == 1.0 ? 2u : 0u);  // STLIM 1: calls 3 (1.25) and 4 (1.5)
    }
}

// T-STARAVG-3 (OCR catcher), GRO-5.2.1.6-R4: H = 100 constant, V = 200, 204, 208, 212 -> FHVA = (212 + 208 +
// 204 + 200)/4 = 206. The printed formula with TSH_i3 would give (212 + 208 + 204 + 100)/4 = 181.
TEST(GroStaravg, FhvaUsesVerticalHistory_OCR_R4)
{
    // Verifies: GRO-5.2.1.6-R4
    gro_staravg_state_t s;
    gro_staravg_init(&s);
    gro_staravg_cfg_t c = {100.0, 48u};
    ASSERT_EQ(gro_staravg_load(&s, &c), GRO_STARAVG_CFG_OK);
    for (int k = 0; k < 4; ++k) {
        Step1(s, Frame(100, static_cast<int16_t>(200 + 4 * k), 1), static_cast<uint32_t>(k));
    }
    EXPECT_EQ(s.u[0].fhva, 206.0);
    EXPECT_NE(s.u[0].fhva, 181.0);
    EXPECT_EQ(s.u[0].fhha, 100.0);
    EXPECT_EQ(s.u[0].ivasd, 1u);
}

// T-STARAVG-4, GRO-5.2.1.6-R4, R6: a presence drop at call k -> IVASD = 0 for calls k .. k+3 (the dropped
// flag stays in the 4-sample window), valid again at k+4; FHHA/FHVA hold while invalid.
TEST(GroStaravg, PresenceDropInvalidatesFourCycles_R4)
{
    // Verifies: GRO-5.2.1.6-R4 GRO-5.2.1.6-R6
    gro_staravg_state_t s;
    gro_staravg_init(&s);
    uint32_t cyc = 0;
    for (int k = 0; k < 5; ++k) {
        Step1(s, Frame(10, 20, 1), cyc++);
        ASSERT_EQ(s.u[0].ivasd, 1u);
    }
    Step1(s, Frame(-999, 999, 0), cyc++);  // call k: no star (search-mode garbage)
    EXPECT_EQ(s.u[0].ivasd, 0u);
    for (int k = 1; k <= 3; ++k) {
        Step1(s, Frame(10, 20, 1), cyc++);
        EXPECT_EQ(s.u[0].ivasd, 0u) << k;
        EXPECT_EQ(s.u[0].fhha, 10.0);
        EXPECT_EQ(s.u[0].fhva, 20.0);
    }
    Step1(s, Frame(10, 20, 1), cyc++);  // k + 4
    EXPECT_EQ(s.u[0].ivasd, 1u);
    EXPECT_EQ(s.u[0].fhha, 10.0);
}

// T-STARAVG-7, GRO-5.2.1.6-R5: deviation exactly STLIM is still valid (strict >). H = 100 seeded, then 100,
// 100, 104 -> FHHA = 404/4 = 101, largest deviation |101 - 104| = 3: STLIM = 3 valid, 2.999 invalid.
// A V-only deviation also trips it (V = 50, 50, 50, 58 -> FHVA = 52, deviation 6 > 3).
TEST(GroStaravg, StlimIsStrict_R5)
{
    // Verifies: GRO-5.2.1.6-R5
    for (double stlim : {3.0, 2.999}) {
        gro_staravg_state_t s;
        gro_staravg_init(&s);
        gro_staravg_cfg_t c = {stlim, 48u};
        ASSERT_EQ(gro_staravg_load(&s, &c), GRO_STARAVG_CFG_OK);
        const int16_t h[4] = {100, 100, 100, 104};
        for (int k = 0; k < 4; ++k) {
            Step1(s, Frame(h[k], 0, 1), static_cast<uint32_t>(k));
        }
        EXPECT_EQ(s.u[0].fhha, 101.0);
        EXPECT_EQ(s.u[0].ivasd, stlim == 3.0 ? 1u : 0u) << stlim;
    }
    gro_staravg_state_t s;
    gro_staravg_init(&s);
    gro_staravg_cfg_t c = {3.0, 48u};
    ASSERT_EQ(gro_staravg_load(&s, &c), GRO_STARAVG_CFG_OK);
    const int16_t v[4] = {50, 50, 50, 58};
    for (int k = 0; k < 4; ++k) {
        Step1(s, Frame(0, v[k], 1), static_cast<uint32_t>(k));
    }
    EXPECT_EQ(s.u[0].fhva, 52.0);
    EXPECT_EQ(s.u[0].ivasd, 0u);
}

// T-STARAVG-5, GRO-5.2.1.6-R7, R8: TFSCAN = 1, IBKTK = 5 -> ISTCNT 1, 2, 3, 4, 0, 1, ...; CBT at calls 5 and
// 10 only (one-cycle pulse); IVASD = 0 and STRAVG = 0 on every call.
TEST(GroStaravg, TfovScanBreakTrackPeriod_R7_R8)
{
    // Verifies: GRO-5.2.1.6-R7 GRO-5.2.1.6-R8 GRO-5.2.1.6-R9
    gro_staravg_state_t s;
    gro_staravg_init(&s);
    gro_staravg_cfg_t c = {10.0, 5u};
    ASSERT_EQ(gro_staravg_load(&s, &c), GRO_STARAVG_CFG_OK);
    Step1(s, Frame(1, 2, 1), 0);  // averaging first: STRAVG = 1, IVASD = 1
    ASSERT_EQ(s.u[0].ivasd, 1u);
    ASSERT_EQ(gro_staravg_set_tfscan(&s, 0, 1), 0);
    for (uint32_t call = 1; call <= 12; ++call) {
        Step1(s, Frame(1, 2, 1), call);
        EXPECT_EQ(s.u[0].istcnt, call % 5u) << call;
        EXPECT_EQ(s.u[0].cbt, (call % 5u == 0u) ? 1u : 0u) << call;
        EXPECT_EQ(s.u[0].ivasd, 0u);
        EXPECT_EQ(s.u[0].stravg, 0u);
        EXPECT_EQ(s.u[1].cbt, 0u);  // FHST 2 not scanning
    }
    EXPECT_EQ(s.u[0].n_break_track, 2u);
}

// Decision (>= IBKTK): IBKTK reloaded below the running ISTCNT fires on the next call instead of counting on
// towards a wrap. IBKTK 10, 7 calls -> ISTCNT 7; load IBKTK 3 -> next call ISTCNT 8 >= 3 -> CBT, ISTCNT 0.
TEST(GroStaravg, IbktkReloadBelowCountFiresNextCycle_R7)
{
    // Verifies: GRO-5.2.1.6-R7
    gro_staravg_state_t s;
    gro_staravg_init(&s);
    gro_staravg_cfg_t c = {10.0, 10u};
    ASSERT_EQ(gro_staravg_load(&s, &c), GRO_STARAVG_CFG_OK);
    ASSERT_EQ(gro_staravg_set_tfscan(&s, 1, 1), 0);
    for (uint32_t k = 0; k < 7; ++k) {
        Step1(s, Frame(0, 0, 0), k);
    }
    EXPECT_EQ(s.u[1].istcnt, 7u);
    c.ibktk = 3u;
    ASSERT_EQ(gro_staravg_load(&s, &c), GRO_STARAVG_CFG_OK);
    Step1(s, Frame(0, 0, 0), 7);
    EXPECT_EQ(s.u[1].cbt, 1u);
    EXPECT_EQ(s.u[1].istcnt, 0u);
}

// T-STARAVG-6, GRO-5.2.1.6-R3, R8: TFSCAN 1 -> 0 re-seeds the history from the first new sample: a history of
// H = 500 before the scan does not leak into the average after it (FHHA = 40 on the first call back).
TEST(GroStaravg, ScanExitReseedsHistory_R3_R8)
{
    // Verifies: GRO-5.2.1.6-R3 GRO-5.2.1.6-R8
    gro_staravg_state_t s;
    gro_staravg_init(&s);
    uint32_t cyc = 0;
    for (int k = 0; k < 4; ++k) {
        Step1(s, Frame(500, -500, 1), cyc++);
    }
    ASSERT_EQ(gro_staravg_set_tfscan(&s, 0, 1), 0);
    Step1(s, Frame(500, -500, 1), cyc++);
    Step1(s, Frame(500, -500, 1), cyc++);
    ASSERT_EQ(gro_staravg_set_tfscan(&s, 0, 0), 0);
    Step1(s, Frame(40, 30, 1), cyc++);
    EXPECT_EQ(s.u[0].stravg, 1u);
    EXPECT_EQ(s.u[0].fhha, 40.0);
    EXPECT_EQ(s.u[0].fhva, 30.0);
    EXPECT_EQ(s.u[0].ivasd, 1u);
    EXPECT_EQ(s.u[0].tsh[2], 40);
}

// T-STARAVG-8, GRO-5.2.1.6-R1, R9: FHST 1 and 2 are independent - FHST 1 scans while FHST 2 averages its own
// data; no value crosses over.
TEST(GroStaravg, TrackersIndependent_R1_R9)
{
    // Verifies: GRO-5.2.1.6-R1 GRO-5.2.1.6-R9
    gro_staravg_state_t s;
    gro_staravg_init(&s);
    gro_staravg_cfg_t c = {10.0, 2u};
    ASSERT_EQ(gro_staravg_load(&s, &c), GRO_STARAVG_CFG_OK);
    ASSERT_EQ(gro_staravg_set_tfscan(&s, 0, 1), 0);
    for (uint32_t k = 0; k < 4; ++k) {
        const gro_staravg_input_t in[2] = {Frame(111, 222, 1, 100, 1),
                                           Frame(static_cast<int16_t>(-10 - static_cast<int>(k)), 7, 1, 400, 30)};
        gro_staravg_step(&s, in, k);
        EXPECT_EQ(s.u[0].cbt, (k % 2u == 1u) ? 1u : 0u);
        EXPECT_EQ(s.u[1].cbt, 0u);
    }
    EXPECT_EQ(s.u[0].ivasd, 0u);
    EXPECT_EQ(s.u[0].fhha, 0.0);  // never averaged
    EXPECT_EQ(s.u[0].fhm, 0);
    EXPECT_EQ(s.u[1].ivasd, 1u);
    EXPECT_EQ(s.u[1].fhha, (-10.0 - 11.0 - 12.0 - 13.0) / 4.0);
    EXPECT_EQ(s.u[1].fhva, 7.0);
    EXPECT_EQ(s.u[1].fhm, 400);
    EXPECT_EQ(s.u[1].fht, 30);
    EXPECT_EQ(s.u[1].istcnt, 0u);
}

// Mode entry (App. D Table 5-6) clears ISTCNT and STRAVG; a cycle-number gap clears STRAVG so the history
// is re-seeded (decision, digest C sec 2.7 [REC]): 4 calls of H = 10, skip cycle 4, H = 90 at cycle 5 ->
// FHHA = 90 (not (90 + 30)/4 = 30).
TEST(GroStaravg, ModeEntryAndCycleGapReseed_R3)
{
    // Verifies: GRO-5.2.1.6-R3 GRO-5.2.1.6-R7
    gro_staravg_state_t s;
    gro_staravg_init(&s);
    for (uint32_t k = 0; k < 4; ++k) {
        Step1(s, Frame(10, 0, 1), k);
    }
    Step1(s, Frame(90, 0, 1), 5);
    EXPECT_EQ(s.u[0].n_gaps, 1u);
    EXPECT_EQ(s.u[0].fhha, 90.0);
    EXPECT_EQ(s.u[0].ivasd, 1u);
    Step1(s, Frame(90, 0, 1), 5);  // a repeated cycle number is a gap too
    EXPECT_EQ(s.u[0].n_gaps, 2u);
    Step1(s, Frame(94, 0, 1), 6);  // consecutive: averaged with the history [90, 90, 90]
    EXPECT_EQ(s.u[0].fhha, 91.0);
    EXPECT_EQ(s.u[0].n_gaps, 2u);
    // wrap of the cycle counter is consecutive
    gro_staravg_state_t w;
    gro_staravg_init(&w);
    Step1(w, Frame(10, 0, 1), 0xFFFFFFFFu);
    Step1(w, Frame(14, 0, 1), 0u);
    EXPECT_EQ(w.u[0].n_gaps, 0u);
    EXPECT_EQ(w.u[0].fhha, 11.0);

    ASSERT_EQ(gro_staravg_set_tfscan(&s, 1, 1), 0);
    Step1(s, Frame(0, 0, 0), 7);
    Step1(s, Frame(0, 0, 0), 8);
    ASSERT_EQ(s.u[1].istcnt, 2u);
    gro_staravg_mode_entry(&s);
    EXPECT_EQ(s.u[1].istcnt, 0u);
    EXPECT_EQ(s.u[0].stravg, 0u);
    EXPECT_EQ(s.u[1].stravg, 0u);
    gro_staravg_mode_entry(nullptr);
}

// Bad input: |H| or |V| > 2047 -> stored as not present (never averaged, counted); bad setter arguments;
// NULL input (counted, history re-seeded); invalid configurations refused.
TEST(GroStaravg, StaravgBadInputsCountedAndSurvived)
{
    // Verifies: GRO-5.2.1.6-R2 GRO-5.2.1.6-R4
    EXPECT_EQ(GRO_STARAVG_MAX_COUNT, kCountLimit);
    gro_staravg_state_t s;
    gro_staravg_init(&s);
    uint32_t cyc = 0;
    for (int k = 0; k < 4; ++k) {
        Step1(s, Frame(5, 5, 1), cyc++);
    }
    Step1(s, Frame(3000, 5, 1), cyc++);
    EXPECT_EQ(s.u[0].n_bad_input, 1u);
    EXPECT_EQ(s.u[0].ivasd, 0u);
    EXPECT_EQ(s.u[0].tsprs[0], 0u);
    EXPECT_EQ(s.u[0].fhha, 5.0);
    Step1(s, Frame(5, -32768, 1), cyc++);
    Step1(s, Frame(static_cast<int16_t>(-kCountLimit - 1), 5, 1), cyc++);  // -2048
    EXPECT_EQ(s.u[0].n_bad_input, 3u);
    Step1(s, Frame(kCountLimit, static_cast<int16_t>(-kCountLimit), 1), cyc++);  // the register limits are legal
    EXPECT_EQ(s.u[0].n_bad_input, 3u);
    EXPECT_EQ(s.u[0].tsprs[0], 1u);

    EXPECT_EQ(gro_staravg_set_tfscan(&s, 2, 1), -1);
    EXPECT_EQ(gro_staravg_set_tfscan(&s, 0, 2), -1);
    EXPECT_EQ(gro_staravg_set_tfscan(nullptr, 0, 1), -1);
    EXPECT_EQ(s.n_bad_input, 2u);
    EXPECT_EQ(s.u[0].tfscan, 0u);
    gro_staravg_step(&s, nullptr, cyc++);
    EXPECT_EQ(s.n_bad_input, 3u);
    EXPECT_EQ(s.u[0].stravg, 0u);
    EXPECT_EQ(s.u[0].ivasd, 0u);
    gro_staravg_step(nullptr, nullptr, 0);
    gro_staravg_init(nullptr);

    const gro_staravg_cfg_t bad[] = {{kNaN, 48u}, {-1.0, 48u}, {5000.0, 48u},
                                     {std::numeric_limits<double>::infinity(), 48u}, {10.0, 0u}, {10.0, 70000u}};
    for (const auto &b : bad) {
        EXPECT_NE(gro_staravg_load(&s, &b), GRO_STARAVG_CFG_OK);
    }
    EXPECT_EQ(gro_staravg_load(&s, nullptr), GRO_STARAVG_CFG_NULL);
    EXPECT_EQ(s.n_load_rejected, 7u);
    EXPECT_EQ(s.cfg.stlim, GRO_STARAVG_STLIM_DEFAULT);
    EXPECT_EQ(s.cfg.ibktk, GRO_STARAVG_IBKTK_DEFAULT);
    const gro_staravg_cfg_t edge[] = {{0.0, 1u}, {4094.0, 65535u}};
    for (const auto &e : edge) {
        EXPECT_EQ(gro_staravg_load(&s, &e), GRO_STARAVG_CFG_OK);
    }
}
