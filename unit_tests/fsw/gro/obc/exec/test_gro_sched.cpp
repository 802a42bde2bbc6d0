// GRO OBC executive schedule (seed Table 5-5, digest F sec 2.2).
// Expected values: Table 5-5 typed here in SECONDS as the digest prints them (blank = 0), converted
// to 128 ms frames in the test; the code under test holds frames.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

extern "C" {
#include "gro_sched.h"
}

namespace {

struct Row {
  const char* name;
  double s[7];  // modes 1 SM .. 7 VCM
};

// GRO-5.2.4.6-R3 (MODECON every 0.256 s in all modes, first), GRO-5.2.1.1.1-R1, GRO-5.2.1.2-R1,
// GRO-5.2.1.3-R1, GRO-5.2.1.4-R1, GRO-5.2.1.5-R1, GRO-5.2.1.6-R1, GRO-5.2.2.1-R1, GRO-5.2.2.2-R1,
// GRO-5.2.2.3-R1: Table 5-5 as printed in digest F sec 2.2.
const Row kTable55[] = {
    {"MODECON", {0.256, 0.256, 0.256, 0.256, 0.256, 0.256, 0.256}},
    {"GYRODAT", {0.256, 0.256, 0.256, 0.256, 0.256, 0.256, 0.256}},
    {"FSSPROC", {32.768, 32.768, 0, 32.768, 32.768, 0, 0}},
    {"MAGPROC", {0.512, 0.512, 0, 0.512, 0.512, 0, 0}},
    {"MOMCOMP", {0.256, 0.256, 0.256, 0.256, 0.256, 0.256, 0.256}},
    {"STARAVG", {0.256, 0.256, 0, 0.256, 0.256, 0, 0}},
    {"KININT", {0.512, 0.512, 0.512, 0.512, 0.512, 0.256, 0.256}},
    {"EPHEM", {2.048, 2.048, 2.048, 2.048, 2.048, 2.048, 2.048}},
    {"ORIENT", {2.048, 2.048, 2.048, 2.048, 2.048, 2.048, 2.048}},
    {"OCCULT", {2.048, 2.048, 2.048, 2.048, 2.048, 2.048, 2.048}},
    {"ATTEST", {32.768, 32.768, 0, 32.768, 32.768, 0, 0}},
    {"STARDAT", {32.768, 32.768, 0, 32.768, 32.768, 0, 0}},
    {"THRUSTR", {0, 0, 0, 0, 0, 0.256, 0.256}},
    {"ATTERR", {0.512, 0.512, 0.512, 0.512, 0.512, 0.256, 0.256}},
    {"HLTCON", {0, 0, 0, 0, 0, 0, 0.256}},
    {"LLTCON", {0, 0, 0, 0, 0, 0.256, 0.256}},
    {"MAGCON", {0.512, 0.512, 0, 0.512, 0.512, 0, 0}},
    {"ANTCON", {0.128, 0.128, 0.128, 0.128, 0.128, 0.128, 0.128}},
    {"WHECON", {0.512, 0.512, 0.512, 0.512, 0.512, 0, 0}},
    {"SAFECON", {0, 0.512, 0.512, 65.536, 65.536, 0.256, 0.256}},
};

}  // namespace

TEST(GroObcSched, Table55PeriodsAndRowOrder) {
  ASSERT_EQ(sizeof(kTable55) / sizeof(kTable55[0]), size_t(GRO_F_COUNT));
  for (int f = 0; f < GRO_F_COUNT; ++f) {
    // row order = execution order (Table 5-5 note 4)
    EXPECT_EQ(std::string(gro_sched_name(gro_func(f))), kTable55[f].name);
    for (int m = 1; m <= 7; ++m) {
      const double frames = kTable55[f].s[m - 1] / 0.128;
      EXPECT_NEAR(double(gro_sched_period(gro_func(f), uint8_t(m))), std::round(frames), 0.0)
          << kTable55[f].name << " mode " << m;
      EXPECT_NEAR(frames, std::round(frames), 1e-9) << "every period is whole frames";
    }
  }
}

TEST(GroObcSched, DueOnPhaseZeroMultiples) {
  // GRO-5.2.2.1-R1: EPHEM every 2.048 s = 16 frames: frames 0, 16, 32; not 8 or 15.
  for (uint32_t k : {0u, 16u, 32u, 160u}) EXPECT_TRUE(gro_sched_due(GRO_F_EPHEM, 2, k)) << k;
  for (uint32_t k : {1u, 8u, 15u, 17u}) EXPECT_FALSE(gro_sched_due(GRO_F_EPHEM, 2, k)) << k;
  // GRO-5.2.1.2-R1: FSSPROC in SM at 32.768 s = frame 256, never in NMM (blank)
  EXPECT_TRUE(gro_sched_due(GRO_F_FSSPROC, 1, 256));
  EXPECT_FALSE(gro_sched_due(GRO_F_FSSPROC, 1, 128));
  EXPECT_FALSE(gro_sched_due(GRO_F_FSSPROC, 3, 0));
  // count over one 32.768 s major cycle: GYRODAT (0.256 s) runs 128 times in 256 frames
  int n = 0;
  for (uint32_t k = 0; k < 256; ++k) n += gro_sched_due(GRO_F_GYRODAT, 2, k);
  EXPECT_EQ(n, 128);
}

TEST(GroObcSched, BadInputsRunNothing) {
  // mode 0 (before the first MODECON cycle, GRO-5.2.4.6-R4) runs MODECON only
  EXPECT_EQ(gro_sched_period(GRO_F_MODECON, 0), 2u);
  EXPECT_EQ(gro_sched_period(GRO_F_GYRODAT, 0), 0u);
  for (uint8_t m : {uint8_t(8), uint8_t(9), uint8_t(255)}) {
    for (int f = 0; f < GRO_F_COUNT; ++f) EXPECT_EQ(gro_sched_period(gro_func(f), m), 0u);
  }
  EXPECT_EQ(gro_sched_period(gro_func(-1), 2), 0u);
  EXPECT_EQ(gro_sched_period(GRO_F_COUNT, 2), 0u);
  EXPECT_FALSE(gro_sched_due(GRO_F_COUNT, 2, 0));
  EXPECT_EQ(std::string(gro_sched_name(GRO_F_COUNT)), "?");
}

// ------------------------------------------------------------------------------ telemetry schedule
// Expected rates: D-059 and D-069 as the decision log states them, typed here in SECONDS; a frame that
// reports one function goes out each time that function runs (its Table 5-5 period above, per mode).

namespace {

// Table 5-5 period [s] of a row by name (0 = blank), from kTable55 above.
double table55_s(const char* name, int mode) {
  if (mode == 0) return std::string(name) == "MODECON" ? 0.256 : 0.0;  // GRO-5.2.4.6-R4: MODECON only
  for (const Row& r : kTable55)
    if (std::string(r.name) == name) return r.s[mode - 1];
  return -1.0;
}

struct TlmRow {
  gro_tlm t;
  const char* slot;   // Table 5-5 row it follows ("" = end of the frame)
  double every_s;     // D-059 / D-069 period where sent; < 0: "after every run of the slot's function"
  double offset_s;    // phase
  bool mode0;         // also before the first MODECON cycle
};

// D-059: SUN and LOS every 32.768 s, STAR1/2 every 256 ms, RATE after every GYROCOMP, ATT (EPA) every
// 512 ms after KININT, FIELD and WHEEL every 512 ms, POS/TDRE/TDRW/ORIENT/OCCULT every 2.048 s, EXEC/GYRO/
// ERR1/ERR2/CMD_COUNT every 2.048 s at phase 8 frames (1.024 s) in every mode. D-069: the ATTEST frames
// every 32.768 s after ATTEST, AERR every 2.048 s (phase 12 frames = 1.536 s, the node's phase since D-069).
const TlmRow kTlm[] = {
    {GRO_TLM_SUN, "FSSPROC", -1, 0, false},     {GRO_TLM_STAR, "STARAVG", -1, 0, false},
    {GRO_TLM_RATE, "KININT", -1, 0, false},     {GRO_TLM_ATT, "KININT", -1, 0, false},
    {GRO_TLM_SUPPORT, "OCCULT", -1, 0, false},  {GRO_TLM_ATTEST, "ATTEST", -1, 0, false},
    {GRO_TLM_LOS, "STARDAT", -1, 0, false},     {GRO_TLM_AERR, "ATTERR", 2.048, 1.536, false},
    {GRO_TLM_FIELD, "MAGCON", -1, 0, false},    {GRO_TLM_WHEEL, "MAGCON", -1, 0, false},
    {GRO_TLM_HK, "", 2.048, 1.024, true},       {GRO_TLM_MODE, "MODECON", -1, 0, false},
};

}  // namespace

TEST(GroObcSched, TelemetryRowsAtTheDecidedRates) {
  ASSERT_EQ(sizeof(kTlm) / sizeof(kTlm[0]), size_t(GRO_TLM_COUNT));
  // the decided rates where the decision log gives a number (D-059: 32.768 s, 0.256 s, 0.512 s, 2.048 s)
  EXPECT_NEAR(table55_s("FSSPROC", 1), 32.768, 0.0);
  EXPECT_NEAR(table55_s("STARAVG", 1), 0.256, 0.0);
  EXPECT_NEAR(table55_s("KININT", 1), 0.512, 0.0);
  EXPECT_NEAR(table55_s("MAGCON", 1), 0.512, 0.0);
  EXPECT_NEAR(table55_s("OCCULT", 1), 2.048, 0.0);
  for (int i = 0; i < GRO_TLM_COUNT; ++i) {
    const TlmRow& e = kTlm[i];
    ASSERT_EQ(int(e.t), i) << "rows in queue order";
    const gro_tlm_row_t* r = gro_tlm_row(e.t);
    ASSERT_NE(r, nullptr);
    EXPECT_EQ(gro_tlm_row_check(r), GRO_TLM_ROW_OK) << r->name;
    if (e.slot[0] == '\0') {
      EXPECT_EQ(r->slot, GRO_F_COUNT) << r->name;
    } else {
      EXPECT_EQ(std::string(gro_sched_name(r->slot)), e.slot) << r->name;
    }
    EXPECT_NEAR(r->offset_ms / 1000.0, e.offset_s, 1e-12) << r->name;
    for (int m = 0; m <= 7; ++m) {
      double want_s;
      if (e.every_s < 0) {
        want_s = table55_s(e.slot, m);  // after every run of its function
      } else if (m == 0) {
        want_s = e.mode0 ? e.every_s : 0.0;
      } else {
        want_s = (e.slot[0] == '\0' || table55_s(e.slot, m) > 0) ? e.every_s : 0.0;
      }
      EXPECT_NEAR(r->period_ms[m] / 1000.0, want_s, 1e-12) << r->name << " mode " << m;
      EXPECT_EQ(gro_tlm_period(r, uint8_t(m)), uint32_t(std::lround(want_s / 0.128))) << r->name << " mode " << m;
    }
  }
}

TEST(GroObcSched, TelemetryDueOnItsPhase) {
  const gro_tlm_row_t* hk = gro_tlm_row(GRO_TLM_HK);
  const gro_tlm_row_t* aerr = gro_tlm_row(GRO_TLM_AERR);
  const gro_tlm_row_t* sun = gro_tlm_row(GRO_TLM_SUN);
  // housekeeping: frames 8, 24, 40 (2.048 s apart, phase 1.024 s), also in mode 0; not 0 or 16
  for (uint8_t m : {uint8_t(0), uint8_t(1), uint8_t(6)}) {
    for (uint32_t k : {8u, 24u, 40u, 1608u}) EXPECT_TRUE(gro_tlm_due(hk, m, k)) << int(m) << " " << k;
    for (uint32_t k : {0u, 7u, 9u, 16u}) EXPECT_FALSE(gro_tlm_due(hk, m, k)) << int(m) << " " << k;
  }
  // AERR: frames 12, 28; never before the first MODECON cycle (ATTERR does not run in mode 0)
  for (uint32_t k : {12u, 28u, 268u}) EXPECT_TRUE(gro_tlm_due(aerr, 2, k)) << k;
  for (uint32_t k : {0u, 8u, 16u}) EXPECT_FALSE(gro_tlm_due(aerr, 2, k)) << k;
  EXPECT_FALSE(gro_tlm_due(aerr, 0, 12));
  // SUN with FSSPROC: frame 256 in SM, never in NMM (blank in Table 5-5)
  EXPECT_TRUE(gro_tlm_due(sun, 1, 256));
  EXPECT_FALSE(gro_tlm_due(sun, 1, 128));
  EXPECT_FALSE(gro_tlm_due(sun, 3, 256));
  // out of range
  EXPECT_EQ(gro_tlm_row(GRO_TLM_COUNT), nullptr);
  EXPECT_EQ(gro_tlm_period(hk, 8), 0u);
  EXPECT_EQ(gro_tlm_period(nullptr, 1), 0u);
  EXPECT_FALSE(gro_tlm_due(nullptr, 1, 8));
}

TEST(GroObcSched, TelemetryRowCheckRefusesBadRows) {
  auto row = [](gro_func slot, uint32_t offset_ms, uint32_t period_ms) {
    gro_tlm_row_t r{"test", slot, offset_ms, {0, 0, 0, 0, 0, 0, 0, 0}};
    for (int m = 1; m <= 7; ++m) r.period_ms[m] = period_ms;
    return r;
  };
  gro_tlm_row_t r = row(GRO_F_COUNT, 1024, 2048);
  EXPECT_EQ(gro_tlm_row_check(&r), GRO_TLM_ROW_OK);
  r = row(GRO_F_COUNT, 2048, 2048);  // offset = period
  EXPECT_EQ(gro_tlm_row_check(&r), GRO_TLM_ROW_OFFSET);
  r = row(GRO_F_COUNT, 0, 1000);  // 1 s is not a whole number of 128 ms frames
  EXPECT_EQ(gro_tlm_row_check(&r), GRO_TLM_ROW_FRAMES);
  r = row(GRO_F_COUNT, 64, 2048);  // half a frame
  EXPECT_EQ(gro_tlm_row_check(&r), GRO_TLM_ROW_FRAMES);
  r = row(GRO_F_COUNT, 0, 0);
  EXPECT_EQ(gro_tlm_row_check(&r), GRO_TLM_ROW_NEVER);
  r = row(gro_func(GRO_F_COUNT + 1), 0, 2048);
  EXPECT_EQ(gro_tlm_row_check(&r), GRO_TLM_ROW_SLOT);
  EXPECT_EQ(gro_tlm_row_check(nullptr), GRO_TLM_ROW_NULL);
  // the reporting frame must not go out in a frame its function did not run in (Table 5-5):
  r = row(GRO_F_EPHEM, 0, 1024);  // EPHEM every 2.048 s, reported every 1.024 s
  EXPECT_EQ(gro_tlm_row_check(&r), GRO_TLM_ROW_PRODUCER);
  r = row(GRO_F_EPHEM, 1024, 4096);  // phase between two EPHEM runs
  EXPECT_EQ(gro_tlm_row_check(&r), GRO_TLM_ROW_PRODUCER);
  r = row(GRO_F_FSSPROC, 0, 32768);  // sent in NMM, where FSSPROC is blank
  EXPECT_EQ(gro_tlm_row_check(&r), GRO_TLM_ROW_PRODUCER);
  r.period_ms[3] = r.period_ms[6] = r.period_ms[7] = 0;
  EXPECT_EQ(gro_tlm_row_check(&r), GRO_TLM_ROW_OK);
  r.period_ms[0] = 32768;  // before the first MODECON cycle only MODECON runs
  EXPECT_EQ(gro_tlm_row_check(&r), GRO_TLM_ROW_PRODUCER);
}
