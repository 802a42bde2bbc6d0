// GRO fixed-head star tracker bus frames (sim/gro/gro_fhst_frames.hpp): FHST1/FHST2 telemetry and OBC_FHSTn_CMD
// commands against fsw/icd/gro.dbc (digest I sec 1.1). Expected bytes are worked out by hand below.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <stdexcept>

#include "gro/gro_fhst_frames.hpp"

namespace {

namespace fh = sim::fhst;

}  // namespace

// fsw/icd/gro.dbc FHST1/FHST2 and OBC_FHSTn_CMD layouts (digest I sec 1.1), bytes by hand, little-endian:
//   H 514 = 0x0202, V -257 = 0xFEFF, MAG -146 = 0xFF6E; b6 = STAR 1 + TRACK 2 + SHUTTER 8 + POWER 16 + THRESH 2<<6
//   = 0x9B; b7 = 20 degC.  Command: seq 5; b1 = BREAK 1 + OFFSET 2 + SHUTTER 4 + POWER 8 + SCTHRES 1<<4 = 0x1F;
//   RFOV_H 600 = 0x0258, RFOV_V -300 = 0xFED4.
TEST(GroFhst, BusFramesFollowTheDbc) {
  fh::FhstSample s;
  s.h = 514;
  s.v = -257;
  s.mag = -146;
  s.star_present = s.track = s.shutter_open = s.power = true;
  s.threshold = 2;
  s.temperature_C = 20;
  const sim::CanFrame f = fh::encode_fhst_frame(1, s);
  EXPECT_EQ(f.id, 0x110u);
  EXPECT_EQ(f.dlc, 8);
  const std::uint8_t want[8] = {0x02, 0x02, 0xFF, 0xFE, 0x6E, 0xFF, 0x9B, 0x14};
  for (int i = 0; i < 8; ++i) EXPECT_EQ(f.data[i], want[i]) << i;
  const sim::CanFrame f2 = fh::encode_fhst_frame(2, s);
  EXPECT_EQ(f2.id, 0x111u);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(f2.data[i], want[i]) << i;
  EXPECT_THROW(fh::encode_fhst_frame(0, s), std::invalid_argument);

  sim::CanFrame c;
  c.id = 0x046;
  c.dlc = 8;
  const std::uint8_t cb[8] = {5, 0x1F, 0x58, 0x02, 0xD4, 0xFE, 0, 0};
  std::copy(cb, cb + 8, c.data);
  fh::FhstCommand cmd;
  int unit = 0;
  ASSERT_TRUE(fh::decode_fhst_command(c, cmd, unit));
  EXPECT_EQ(unit, 1);
  EXPECT_EQ(cmd.seq, 5);
  EXPECT_TRUE(cmd.break_track);
  EXPECT_TRUE(cmd.offset_mode);
  EXPECT_TRUE(cmd.shutter_open);
  EXPECT_TRUE(cmd.power);
  EXPECT_EQ(cmd.threshold, 1);
  EXPECT_EQ(cmd.rfov_h, 600);
  EXPECT_EQ(cmd.rfov_v, -300);
  c.id = 0x047;
  ASSERT_TRUE(fh::decode_fhst_command(c, cmd, unit));
  EXPECT_EQ(unit, 2);
  c.id = 0x048;
  EXPECT_FALSE(fh::decode_fhst_command(c, cmd, unit));
}
