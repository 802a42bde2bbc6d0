// GRO OBC flight node on the bus (fsw/gro/obc/gro_obc.c): lockstep, executive, inputs, commands,
// telemetry. Expected values are hand calculations from the bus formats (gro.dbc) and the seed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <map>
#include <memory>
#include <vector>

#include "fsw/gro/obc/gro_obc_test_node.hpp"

extern "C" {
#include "gro_icd.h"
#include "gro_icd_scales.h"
#include "gro_obc.h"
#include "gro_obc_version.h"
#include "gro_sched.h"
}

namespace {

constexpr double kArcsec = M_PI / (180.0 * 3600.0);

using Node = GroObcTestNode;

}  // namespace

// Lockstep (DESIGN.md sec 4): PING -> HELLO with the ICD version; STEP(k) -> outputs then DONE_OBC(k) last.
TEST(GroObcNode, HandshakeAndDoneIsLast) {
  Node n;
  gro_icd_ping_t p{};
  p.ping_session = 0xCAFE1234u;
  uint8_t b[8];
  n.rx(GRO_ICD_PING_FRAME_ID, b, gro_icd_ping_pack(b, &p, 8));
  ASSERT_EQ(n.out.size(), 1u);
  gro_icd_hello_obc_t h{};
  ASSERT_EQ(n.out[0].id, uint32_t(GRO_ICD_HELLO_OBC_FRAME_ID));
  gro_icd_hello_obc_unpack(&h, n.out[0].data, n.out[0].dlc);
  EXPECT_EQ(h.hello_session, 0xCAFE1234u);
  EXPECT_EQ(h.hello_icd_version, GRO_OBC_ICD_VERSION);
  for (uint32_t k = 0; k < 20; ++k) {
    n.out.clear();
    n.iru(k, 0);
    n.step(k);
    ASSERT_FALSE(n.out.empty());
    const fsw_can_frame_t& last = n.out.back();
    ASSERT_EQ(last.id, uint32_t(GRO_ICD_DONE_OBC_FRAME_ID)) << k;
    gro_icd_done_obc_t d{};
    gro_icd_done_obc_unpack(&d, last.data, last.dlc);
    EXPECT_EQ(d.done_tick, k);
    EXPECT_EQ(d.done_rx_frames, 3u);  // IRU_A, IRU_B, STEP
    EXPECT_EQ(d.done_tx_frames, n.out.size() - 1);
  }
  // GRO-5.2.4.6-R4: mode 0 at power-on, the first MODECON cycle enters SM (mode 1)
  EXPECT_EQ(n.obc->acadmd, 1u);
}

// GRO-5.2.1.1.1-R3..R7, GRO-5.2.1.1.2-R3, R5..R7 through the node: constant-rate counters in low rate.
// n = 100 counts per 128 ms tick at GSFL = 0.05 arcsec/count (Sec 1.2.1.2) is
// 100 * 0.05" / 0.128 s = 39.0625 arcsec/s = 1.8938e-4 rad/s on every axis (GC = I, THETB = 0).
TEST(GroObcNode, ConstantRateReachesTelemetry) {
  Node n;
  for (uint32_t k = 0; k < 800; ++k) {
    n.iru(k, 100);
    n.step(k);
  }
  const double expect = 100.0 * 0.05 * kArcsec / 0.128;
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(n.obc->gyro.w[i], expect, 1e-9 * expect + 1e-12) << i;
  // OBC_TLM_RATE every 512 ms (4 ticks) in SM, LSB 1e-7 rad/s
  const auto r = n.frames(GRO_ICD_OBC_TLM_RATE_FRAME_ID);
  EXPECT_EQ(r.size(), 200u);
  gro_icd_obc_tlm_rate_t m{};
  gro_icd_obc_tlm_rate_unpack(&m, r.back().data, r.back().dlc);
  EXPECT_EQ(m.w_valid, 1u);
  EXPECT_NEAR(m.w_x * 1e-7, expect, 0.5e-7);
  EXPECT_NEAR(m.w_z * 1e-7, expect, 0.5e-7);
}

// GRO-5.2.1.1.1-R6 through the node: the 16-bit counters wrap every 655 ticks at 100 counts/tick;
// the rate must not jump at the wrap.
TEST(GroObcNode, CounterWrapIsInvisible) {
  Node n;
  double wmin = 1e9, wmax = -1e9;
  for (uint32_t k = 0; k < 2000; ++k) {
    n.iru(k, 100);
    n.step(k);
    if (k > 400 && k % 4 == 0) {
      wmin = std::min(wmin, n.obc->gyro.w[0]);
      wmax = std::max(wmax, n.obc->gyro.w[0]);
    }
  }
  EXPECT_GT(n.obc->gyro.n_wraps, 0u);
  const double expect = 100.0 * 0.05 * kArcsec / 0.128;
  EXPECT_NEAR(wmin, expect, 1e-9 * expect);
  EXPECT_NEAR(wmax, expect, 1e-9 * expect);
}

// GRO-D-R1, GRO-D-R7 through the bus: TAM2 (D156, I*4 fixed 2) is acknowledged ACCEPTED with its value;
// an unknown opcode is acknowledged UNKNOWN_OPCODE; a short frame BAD_LENGTH; MAGPROC then reads TAM 2.
TEST(GroObcNode, GroundCommandsAreAcknowledgedAndApplied) {
  Node n;
  n.gnd_cmd(156, 7, 3, 0);    // TAM2
  n.gnd_cmd(999, 8, 3, 0);    // no such opcode
  n.gnd_cmd(155, 9, 3, 0, 5); // TAM1, truncated
  const auto acks = n.frames(GRO_ICD_OBC_CMD_ACK_FRAME_ID);
  ASSERT_EQ(acks.size(), 3u);
  gro_icd_obc_cmd_ack_t a{};
  gro_icd_obc_cmd_ack_unpack(&a, acks[0].data, 8);
  EXPECT_EQ(a.ack_opcode, 156u);
  EXPECT_EQ(a.ack_seq, 7u);
  EXPECT_EQ(a.ack_status, 0u);  // ACCEPTED
  EXPECT_EQ(a.ack_value, 2u);
  gro_icd_obc_cmd_ack_unpack(&a, acks[1].data, 8);
  EXPECT_EQ(a.ack_seq, 8u);
  EXPECT_EQ(a.ack_status, 1u);  // UNKNOWN_OPCODE
  gro_icd_obc_cmd_ack_unpack(&a, acks[2].data, 8);
  EXPECT_EQ(a.ack_status, 6u);  // BAD_LENGTH
  EXPECT_EQ(n.obc->v.selmag, 2);
  n.iru(0, 0);
  n.step(0);
  EXPECT_EQ(n.obc->mag.cfg.selmag, 2u);  // pushed into MAGPROC at the next cycle
}

// Bad input of every kind is counted and survived: unknown ids, wrong lengths, repeated and
// skipped STEPs, half an IRU sample set, NULL pointers.
TEST(GroObcNode, BadBusInputIsCountedAndSurvived) {
  Node n;
  uint8_t z[8] = {0};
  n.rx(0x7FF, z, 8);
  n.rx(GRO_ICD_TACH_FRAME_ID, z, 3);
  n.rx(GRO_ICD_STEP_FRAME_ID, z, 2);
  EXPECT_EQ(n.obc->err.unknown_id, 1u);
  EXPECT_EQ(n.obc->err.bad_dlc, 2u);
  n.step(0);
  n.step(0);  // repeat: answered, not rerun
  EXPECT_EQ(n.obc->err.step_repeat, 1u);
  EXPECT_EQ(n.frames(GRO_ICD_DONE_OBC_FRAME_ID).size(), 2u);
  n.step(5);  // ticks 1..4 missing
  EXPECT_EQ(n.obc->err.step_skip, 4u);
  gro_icd_iru_a_t a{};
  uint8_t b[8];
  n.rx(GRO_ICD_IRU_A_FRAME_ID, b, gro_icd_iru_a_pack(b, &a, 8));
  n.step(6);
  EXPECT_EQ(n.obc->err.iru_partial, 1u);
  gro_obc_rx(nullptr, nullptr);
  fsw_can_frame_t f{};
  gro_obc_rx(n.obc.get(), nullptr);
  EXPECT_EQ(gro_obc_tx_pop(nullptr, &f), 0);
  EXPECT_EQ(gro_obc_tx_pop(n.obc.get(), nullptr), 0);
  // the node still runs
  n.out.clear();
  n.step(7);
  EXPECT_EQ(n.out.back().id, uint32_t(GRO_ICD_DONE_OBC_FRAME_ID));
}

// Telemetry rates chosen for the OBC (D-059): EXEC/GYRO/ERR/CMD_COUNT every 2.048 s (16 ticks, phase 8),
// FIELD and WHEEL every 512 ms, STAR1/2 every 256 ms, POS/TDRS/ORIENT/OCCULT every 2.048 s,
// SUN and LOS every 32.768 s (256 ticks).
TEST(GroObcNode, TelemetryRates) {
  Node n;
  for (uint32_t k = 0; k < 512; ++k) {
    n.iru(k, 10);
    n.step(k);
  }
  const std::map<uint32_t, size_t> expect = {
      {GRO_ICD_OBC_TLM_EXEC_FRAME_ID, 32},   {GRO_ICD_OBC_TLM_GYRO_FRAME_ID, 32},
      {GRO_ICD_OBC_TLM_ERR1_FRAME_ID, 32},   {GRO_ICD_OBC_TLM_ERR2_FRAME_ID, 32},
      {GRO_ICD_OBC_CMD_COUNT_FRAME_ID, 32},  {GRO_ICD_OBC_TLM_FIELD_FRAME_ID, 128},
      {GRO_ICD_OBC_TLM_WHEEL_FRAME_ID, 128}, {GRO_ICD_OBC_TLM_STAR1_FRAME_ID, 256},
      {GRO_ICD_OBC_TLM_STAR2_FRAME_ID, 256}, {GRO_ICD_OBC_TLM_POS_FRAME_ID, 32},
      {GRO_ICD_OBC_TLM_ORIENT_FRAME_ID, 32}, {GRO_ICD_OBC_TLM_OCCULT_FRAME_ID, 32},
      {GRO_ICD_OBC_TLM_SUN_FRAME_ID, 2},     {GRO_ICD_OBC_TLM_LOS_FRAME_ID, 2},
      {GRO_ICD_OBC_TLM_RATE_FRAME_ID, 128},   {GRO_ICD_OBC_TLM_ATT_FRAME_ID, 128},
  };
  for (const auto& [id, count] : expect) EXPECT_EQ(n.frames(id).size(), count) << std::hex << id;
  EXPECT_EQ(n.obc->tx_dropped, 0u);
  // the telemetry schedule passed its init check: every row is sent
  EXPECT_EQ(n.obc->err.tlm_rows_bad, 0u);
  EXPECT_EQ(n.obc->tlm_rows_ok, (1u << GRO_TLM_COUNT) - 1u);
}

// Queue order inside a frame (seed Table 5-5 note 4; D-059, D-069): each function's telemetry right after
// it, in Table 5-5 row order (FSSPROC, STARAVG, KININT, OCCULT, ATTEST, STARDAT, ATTERR, MAGCON), the
// housekeeping group last, DONE_OBC after everything.
TEST(GroObcNode, TelemetryQueueOrderInAFrame) {
  Node n;
  std::map<uint32_t, std::vector<uint32_t>> order;  // frame -> OBC_TLM_* / CMD_COUNT ids in queue order
  for (uint32_t k = 0; k <= 256; ++k) {
    n.out.clear();
    n.iru(k, 10);
    n.step(k);
    if (k != 8 && k != 12 && k != 256) continue;
    for (const auto& f : n.out)
      if ((f.id >= 0x300u && f.id <= 0x316u) || f.id == uint32_t(GRO_ICD_OBC_CMD_COUNT_FRAME_ID)) order[k].push_back(f.id);
    EXPECT_EQ(n.out.back().id, uint32_t(GRO_ICD_DONE_OBC_FRAME_ID)) << k;
  }
  const std::vector<uint32_t> f8 = {GRO_ICD_OBC_TLM_STAR1_FRAME_ID, GRO_ICD_OBC_TLM_STAR2_FRAME_ID,
                                    GRO_ICD_OBC_TLM_RATE_FRAME_ID,  GRO_ICD_OBC_TLM_ATT_FRAME_ID,
                                    GRO_ICD_OBC_TLM_FIELD_FRAME_ID, GRO_ICD_OBC_TLM_WHEEL_FRAME_ID,
                                    GRO_ICD_OBC_TLM_EXEC_FRAME_ID,  GRO_ICD_OBC_TLM_GYRO_FRAME_ID,
                                    GRO_ICD_OBC_TLM_ERR1_FRAME_ID,  GRO_ICD_OBC_TLM_ERR2_FRAME_ID,
                                    GRO_ICD_OBC_CMD_COUNT_FRAME_ID};
  const std::vector<uint32_t> f12 = {GRO_ICD_OBC_TLM_STAR1_FRAME_ID, GRO_ICD_OBC_TLM_STAR2_FRAME_ID,
                                     GRO_ICD_OBC_TLM_RATE_FRAME_ID,  GRO_ICD_OBC_TLM_ATT_FRAME_ID,
                                     GRO_ICD_OBC_TLM_AERR_FRAME_ID,  GRO_ICD_OBC_TLM_FIELD_FRAME_ID,
                                     GRO_ICD_OBC_TLM_WHEEL_FRAME_ID};
  const std::vector<uint32_t> f256 = {
      GRO_ICD_OBC_TLM_SUN_FRAME_ID,   GRO_ICD_OBC_TLM_STAR1_FRAME_ID,  GRO_ICD_OBC_TLM_STAR2_FRAME_ID,
      GRO_ICD_OBC_TLM_RATE_FRAME_ID,  GRO_ICD_OBC_TLM_ATT_FRAME_ID,    GRO_ICD_OBC_TLM_POS_FRAME_ID,
      GRO_ICD_OBC_TLM_TDRE_FRAME_ID,  GRO_ICD_OBC_TLM_TDRW_FRAME_ID,   GRO_ICD_OBC_TLM_ORIENT_FRAME_ID,
      GRO_ICD_OBC_TLM_OCCULT_FRAME_ID, GRO_ICD_OBC_TLM_AEST_FRAME_ID,  GRO_ICD_OBC_TLM_ASIG_FRAME_ID,
      GRO_ICD_OBC_TLM_BSIG_FRAME_ID,  GRO_ICD_OBC_TLM_THETB_FRAME_ID,  GRO_ICD_OBC_TLM_ARES_FRAME_ID,
      GRO_ICD_OBC_TLM_LOS_FRAME_ID,   GRO_ICD_OBC_TLM_FIELD_FRAME_ID,  GRO_ICD_OBC_TLM_WHEEL_FRAME_ID};
  EXPECT_EQ(order[8], f8);
  EXPECT_EQ(order[12], f12);
  EXPECT_EQ(order[256], f256);
}

// Scales from the dictionary (issue 12): the flight tables whose default is a nominal bus LSB take it from
// gro.dbc. Expected values: the DBC's own numbers, typed here from fsw/icd/gro.dbc.
TEST(GroObcNode, TableDefaultsAreTheDbcScales) {
  // FSSPROC AF11/AF21 = offset, AF12/AF22 = LSB of every head and axis (FSS_Hn_ALPHA/BETA: 7.628e-05, -0.62487)
  gro_fss_cfg_t fc;
  gro_fss_cfg_default(&fc);
  const double fss_scale[2][2] = {{GRO_ICD_FSS_FSS_H1_ALPHA_SCALE, GRO_ICD_FSS_FSS_H1_BETA_SCALE},
                                  {GRO_ICD_FSS_FSS_H2_ALPHA_SCALE, GRO_ICD_FSS_FSS_H2_BETA_SCALE}};
  const double fss_offset[2][2] = {{GRO_ICD_FSS_FSS_H1_ALPHA_OFFSET, GRO_ICD_FSS_FSS_H1_BETA_OFFSET},
                                   {GRO_ICD_FSS_FSS_H2_ALPHA_OFFSET, GRO_ICD_FSS_FSS_H2_BETA_OFFSET}};
  for (int k = 0; k < 2; ++k) {
    for (int i = 0; i < 2; ++i) {
      EXPECT_EQ(fss_scale[k][i], 7.628e-05);
      EXPECT_EQ(fss_offset[k][i], -0.62487);
      EXPECT_EQ(fc.af[k][i][1], fss_scale[k][i]);
      EXPECT_EQ(fc.af[k][i][0], fss_offset[k][i]);
    }
  }
  EXPECT_EQ(fc.a_conv, 7.628e-05);
  // STARDAT KST = the FHSTn_H/V LSB, 3.3937e-05 rad (7 arcsec)
  gro_stardat_cfg_t sc;
  gro_stardat_cfg_default(&sc);
  for (double lsb : {GRO_ICD_FHST1_FHST1_H_SCALE, GRO_ICD_FHST1_FHST1_V_SCALE, GRO_ICD_FHST2_FHST2_H_SCALE,
                     GRO_ICD_FHST2_FHST2_V_SCALE})
    EXPECT_EQ(sc.kst, lsb);
  EXPECT_EQ(sc.kst, 3.3937e-05);
  // MAGPROC: TAM LSB -3.315e-08 T; the DPM LSB is 1/1.02228 (the XTDE gain), which gro.dbc prints as 0.97821
  gro_magproc_state_t ms;
  gro_magproc_init(&ms);
  for (double lsb : {GRO_ICD_TAM1_TAM1_X_SCALE, GRO_ICD_TAM1_TAM1_Y_SCALE, GRO_ICD_TAM1_TAM1_Z_SCALE,
                     GRO_ICD_TAM2_TAM2_X_SCALE, GRO_ICD_TAM2_TAM2_Y_SCALE, GRO_ICD_TAM2_TAM2_Z_SCALE})
    EXPECT_EQ(ms.cfg.tam_lsb_t, lsb);
  EXPECT_EQ(ms.cfg.tam_lsb_t, -3.315e-08);
  EXPECT_DOUBLE_EQ(ms.cfg.dpm_lsb_am2, 1.0 / 1.02228);
  EXPECT_NEAR(ms.cfg.dpm_lsb_am2, GRO_ICD_MTA_DPM_DPM_X_SCALE, 0.5e-5);  // the DBC's 5 significant digits
  EXPECT_NE(ms.cfg.dpm_lsb_am2, GRO_ICD_MTA_DPM_DPM_X_SCALE);
  // ORIENT GEOAZ/GEOEL counts: the OBC_TLM_ORIENT LSB 1e-4 rad
  EXPECT_EQ(GRO_ORIENT_LSB_RAD, 1e-4);
  EXPECT_EQ(GRO_ORIENT_LSB_RAD, GRO_ICD_OBC_TLM_ORIENT_GEOEL_SCALE);
  // GYROD NGS = 2^16, the IRU counters' width; TACPRO modulus 4096 = 2^12, the TACHn_COUNT width
  EXPECT_EQ(GRO_IRU_COUNTER_MODULUS, 65536);
  for (unsigned b : {GRO_ICD_IRU_A_IRU_CH1_BITS, GRO_ICD_IRU_A_IRU_CH2_BITS, GRO_ICD_IRU_A_IRU_CH3_BITS,
                     GRO_ICD_IRU_A_IRU_CH4_BITS, GRO_ICD_IRU_B_IRU_CH5_BITS, GRO_ICD_IRU_B_IRU_CH6_BITS})
    EXPECT_EQ(b, 16u);
  EXPECT_EQ(GRO_TACH_MODULUS, 4096);
  for (unsigned b : {GRO_ICD_TACH_TACH1_COUNT_BITS, GRO_ICD_TACH_TACH2_COUNT_BITS, GRO_ICD_TACH_TACH3_COUNT_BITS,
                     GRO_ICD_TACH_TACH4_COUNT_BITS})
    EXPECT_EQ(b, 12u);
  // SCLK_FRAC: 16 bits of binary fraction, 2^-16 s; gro.dbc prints the scale rounded to 1.525878906e-05
  EXPECT_EQ(GRO_ICD_SCLK_SCLK_FRAC_BITS, 16u);
  EXPECT_NEAR(GRO_ICD_SCLK_SCLK_FRAC_SCALE, std::ldexp(1.0, -16), 5e-15);  // half a unit of its 10th digit
  EXPECT_NE(GRO_ICD_SCLK_SCLK_FRAC_SCALE, std::ldexp(1.0, -16));
  // STAR2 and FHST2_CMD are packed through the STAR1 / FHST1_CMD structs: same layout and scales
  EXPECT_EQ(GRO_ICD_OBC_TLM_STAR2_STAR2_FHHA_SCALE, GRO_ICD_OBC_TLM_STAR1_STAR1_FHHA_SCALE);
  EXPECT_EQ(GRO_ICD_OBC_TLM_STAR2_STAR2_FHVA_SCALE, GRO_ICD_OBC_TLM_STAR1_STAR1_FHVA_SCALE);
  EXPECT_EQ(GRO_ICD_OBC_TLM_STAR2_STAR2_FHHA_BITS, GRO_ICD_OBC_TLM_STAR1_STAR1_FHHA_BITS);
  EXPECT_EQ(GRO_ICD_OBC_TLM_STAR2_STAR2_FHVA_BITS, GRO_ICD_OBC_TLM_STAR1_STAR1_FHVA_BITS);
  EXPECT_EQ(sizeof(gro_icd_obc_tlm_star2_t), sizeof(gro_icd_obc_tlm_star1_t));
  EXPECT_EQ(GRO_ICD_OBC_FHST2_CMD_SCTHRES_BITS, GRO_ICD_OBC_FHST1_CMD_SCTHRES_BITS);
  EXPECT_EQ(sizeof(gro_icd_obc_fhst2_cmd_t), sizeof(gro_icd_obc_fhst1_cmd_t));
}
