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
