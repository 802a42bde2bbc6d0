// Test harness shared by the GRO OBC node tests: one gro_obc_t on a simulated bus. rx() delivers a frame and
// collects everything the node transmits into `out`; step() sends STEP(k); gnd_cmd() one GND_CMD frame; iru()
// the IRU_A/IRU_B pair of a tick with every channel at n*k counts (mod 65536).
#pragma once

#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>

extern "C" {
#include "gro_icd.h"
#include "gro_obc.h"
}

struct GroObcTestNode {
  std::unique_ptr<gro_obc_t> obc = std::make_unique<gro_obc_t>();
  std::vector<fsw_can_frame_t> out;  // every frame the node sent
  GroObcTestNode() { gro_obc_init(obc.get()); }
  void rx(uint32_t id, const uint8_t* d, int len) {
    fsw_can_frame_t f{};
    f.id = id;
    f.dlc = uint8_t(len);
    if (len > 0) std::memcpy(f.data, d, size_t(len));
    gro_obc_rx(obc.get(), &f);
    fsw_can_frame_t o;
    while (gro_obc_tx_pop(obc.get(), &o)) out.push_back(o);
  }
  // one GND_CMD frame (App. D opcode, CMD_SEQ, CMD_TYPE: 3 = I*4, the fixed-value commands; value bits), the
  // first `len` bytes of it (a short frame tests BAD_LENGTH)
  void gnd_cmd(uint16_t op, uint8_t seq, uint8_t type = 3, uint32_t value = 0, int len = 8) {
    gro_icd_gnd_cmd_t c{};
    c.cmd_opcode = op;
    c.cmd_seq = seq;
    c.cmd_type = type;
    c.cmd_value = value;
    uint8_t b[8];
    gro_icd_gnd_cmd_pack(b, &c, 8);
    rx(GRO_ICD_GND_CMD_FRAME_ID, b, len);
  }
  void step(uint32_t k) {
    gro_icd_step_t s{};
    s.step_tick = k;
    uint8_t b[8];
    rx(GRO_ICD_STEP_FRAME_ID, b, gro_icd_step_pack(b, &s, 8));
  }
  // IRU counters for tick k: every channel at n*k counts (mod 65536), gyros in low rate unless low = false
  void iru(uint32_t k, uint32_t n, bool low = true) {
    gro_icd_iru_a_t a{};
    gro_icd_iru_b_t b{};
    const uint16_t c = uint16_t((n * k) & 0xFFFFu);
    a.iru_ch1 = a.iru_ch2 = a.iru_ch3 = a.iru_ch4 = c;
    b.iru_ch5 = b.iru_ch6 = c;
    b.iru_low_g1 = b.iru_low_g2 = b.iru_low_g3 = low ? 1 : 0;
    b.iru_pwr_g1 = b.iru_pwr_g2 = b.iru_pwr_g3 = 1;
    b.iru_valid = 1;
    uint8_t d[8];
    rx(GRO_ICD_IRU_A_FRAME_ID, d, gro_icd_iru_a_pack(d, &a, 8));
    rx(GRO_ICD_IRU_B_FRAME_ID, d, gro_icd_iru_b_pack(d, &b, 8));
  }
  std::vector<fsw_can_frame_t> frames(uint32_t id) const {
    std::vector<fsw_can_frame_t> r;
    for (const auto& f : out)
      if (f.id == id) r.push_back(f);
    return r;
  }
};
