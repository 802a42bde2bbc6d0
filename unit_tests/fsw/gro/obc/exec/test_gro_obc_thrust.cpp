// GRO OBC node: THRUSTR and LLTCON in the executive, OBC_ACT on the bus (seed Sec 5.2.4.2, 5.2.4.3, Table 5-5;
// digest I 0x040; D-113, D-150..D-152). The expected ACT commands come from a separate gro_lltcon state run in
// the test on the node's own inputs (ATTERR's E, GYROCOMP's W, THRUSTR's WC) with Table 5-6's TMM flags
// (LLTINIT, LLF = 1 1 1, j = 1): the test checks the wiring (inputs, order, rate, frame fields), the law itself
// has its own tests (test_gro_lltcon.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "fsw/gro/obc/gro_obc_test_node.hpp"

extern "C" {
#include "gro_icd.h"
#include "gro_lltcon.h"
#include "gro_obc.h"
}

namespace {

using Node = GroObcTestNode;


// IRU counts of tick k with a constant rate on X only: channels 1 and 2 (XA, XB, App. A.7) advance by nx per
// tick, the Y and Z channels stand still; high range (TMM's C.GHR).
void IruX(Node& n, uint32_t k, uint32_t nx)
{
    gro_icd_iru_a_t a{};
    gro_icd_iru_b_t b{};
    a.iru_ch1 = a.iru_ch2 = uint16_t((nx * k) & 0xFFFFu);
    b.iru_pwr_g1 = b.iru_pwr_g2 = b.iru_pwr_g3 = 1;
    b.iru_valid = 1;
    uint8_t d[8];
    n.rx(GRO_ICD_IRU_A_FRAME_ID, d, gro_icd_iru_a_pack(d, &a, 8));
    n.rx(GRO_ICD_IRU_B_FRAME_ID, d, gro_icd_iru_b_pack(d, &b, 8));
}

void Sclk(Node& n, uint32_t k)
{
    gro_icd_sclk_t s{};
    s.sclk_s = 1073000000u + k / 8u;  // whole seconds; the fraction does not matter here
    s.sclk_frac = uint16_t((k % 8u) * 8192u);
    s.sclk_valid = 1;
    uint8_t b[8];
    n.rx(GRO_ICD_SCLK_FRAME_ID, b, gro_icd_sclk_pack(b, &s, 8));
}

std::vector<gro_icd_obc_act_t> Acts(const Node& n)
{
    std::vector<gro_icd_obc_act_t> r;
    for (const auto& f : n.frames(GRO_ICD_OBC_ACT_FRAME_ID)) {
        gro_icd_obc_act_t m{};
        gro_icd_obc_act_unpack(&m, f.data, 8);
        r.push_back(m);
    }
    return r;
}

}  // namespace

// GRO-5.2.4.2-R1, R14, GRO-5.2.4.3-R1, R9 (Table 5-5: THRUSTR, ATTERR, LLTCON every 256 ms in TMM): with a rate on
// X, every 256-ms cycle in TMM sends exactly the OBC_ACT frame of the command a reference LLTCON gives for the
// node's inputs of that cycle - axis code, valve mask (A side, D-113 pairs), on-time, a new ACT_SEQ per frame, LLT_EN
// from C.LLTE, INHIBIT clear - and nothing in a cycle without a command or in an odd frame; X is commanded.
TEST(GroObcThrust, R14_TmmSendsTheLltconCommandEveryCycle)
{
    Node n;
    uint32_t k = 0;
    for (; k < 4; ++k) {
        Sclk(n, k);
        IruX(n, k, 0);
        n.step(k);
    }
    n.gnd_cmd(162, 1);  // THRMAN
    gro_lltcon_state_t ref;
    gro_lltcon_init(&ref);
    int n_cmd = 0, n_x = 0;
    uint8_t last_seq = 0;
    bool have_seq = false;
    for (; k < 4 + 160; ++k) {
        n.out.clear();
        Sclk(n, k);
        IruX(n, k - 4, 40);
        n.step(k);
        const auto acts = Acts(n);
        if (k == 4) {  // the TMM entry cycle: C.LLTE's PE frame, then the first law cycle
            ASSERT_EQ(n.obc->acadmd, 6u);
            ASSERT_GE(acts.size(), 1u);
        }
        if (n.obc->acadmd != 6u || (k % 2u) != 0u) {
            if (k != 4) {
                EXPECT_TRUE(acts.empty()) << "frame " << k;
            }
            continue;
        }
        gro_lltcon_input_t in{};
        for (int i = 0; i < 3; ++i) {
            in.e[i] = n.obc->aerr.e[i];
            in.w[i] = n.obc->gyro.w[i];
            in.wc[i] = n.obc->thr.wc[i];
            in.llf[i] = 1;
        }
        in.set = 1;
        ASSERT_TRUE(n.obc->thr.valid);
        ASSERT_EQ(gro_lltcon_step(&ref, &in), GRO_LLTCON_OK);
        // the LLTCON frame is the last ACT of the cycle (the entry cycle also carries C.LLTE's PE frame first)
        std::vector<gro_icd_obc_act_t> law;
        for (const auto& a : acts)
            if (a.axis_code != 0 || a.valve_mask != 0) law.push_back(a);
        if (ref.out.cmd == GRO_LLT_CMD_NONE) {
            EXPECT_TRUE(law.empty()) << "frame " << k;
            continue;
        }
        ASSERT_EQ(law.size(), 1u) << "frame " << k;
        const auto& a = law[0];
        EXPECT_EQ(a.axis_code, ref.out.cmd) << "frame " << k;
        EXPECT_EQ(a.valve_mask, ref.out.valve_mask) << "frame " << k;
        EXPECT_EQ(a.on_time, 256u);
        EXPECT_EQ(a.llt_en, 1u);  // C.LLTE on TMM entry (Table 5-8)
        EXPECT_EQ(a.inhibit, 0u);
        if (have_seq) {
            EXPECT_NE(a.act_seq, last_seq);
        }
        last_seq = a.act_seq;
        have_seq = true;
        ++n_cmd;
        if (a.axis_code == GRO_LLT_CMD_PX || a.axis_code == GRO_LLT_CMD_NX) ++n_x;
    }
    EXPECT_GT(n_x, 0);
    EXPECT_EQ(n.obc->n_llt_act_sent, uint32_t(n_cmd));
}

// Seed Sec 5.2.3 ("During thruster maneuver mode ... The gyro data prefilter is disabled"; the same for VCM), D-153:
// the prefilter is bypassed on TMM entry and the ground's FLTRON (App. D default on) is back on SM entry.
TEST(GroObcThrust, D153_PrefilterBypassedInTmm)
{
    Node n;
    n.iru(0, 0);
    n.step(0);
    EXPECT_EQ(n.obc->gyro.cfg.fltron, 1u);
    n.gnd_cmd(162, 1);  // THRMAN
    n.iru(1, 0);
    n.step(1);
    n.iru(2, 0);
    n.step(2);
    ASSERT_EQ(n.obc->acadmd, 6u);
    EXPECT_EQ(n.obc->gyro.cfg.fltron, 0u);
    n.gnd_cmd(28, 2, 2);  // FLTRON (L*1) in TMM: recorded, the prefilter stays bypassed
    n.iru(3, 0);
    n.step(3);
    EXPECT_EQ(n.obc->gyro.cfg.fltron, 0u);
    n.gnd_cmd(153, 3);  // STAND
    n.iru(4, 0);
    n.step(4);
    ASSERT_EQ(n.obc->acadmd, 1u);
    EXPECT_EQ(n.obc->gyro.cfg.fltron, 1u);
}

// GRO-5.2.4.6-R1, Table 5-5 (no LLTCON row in SM): the same rate in Standby sends no valve command, ever.
TEST(GroObcThrust, R1_NoActCommandInStandby)
{
    Node n;
    for (uint32_t k = 0; k < 200; ++k) {
        Sclk(n, k);
        IruX(n, k, 40);
        n.step(k);
    }
    ASSERT_EQ(n.obc->acadmd, 1u);
    for (const auto& a : Acts(n)) {
        EXPECT_EQ(a.valve_mask, 0u);
        EXPECT_EQ(a.axis_code, 0u);
    }
    EXPECT_EQ(n.obc->n_llt_act_sent, 0u);
    EXPECT_EQ(n.obc->llt.n_step, 0u);
}

// D-150, D-111 (issue 14 bad input): Q1..Q4 that are not a unit quaternion are refused by THRUSTR (counted, DINIT
// unchanged); a unit set becomes DINIT.
TEST(GroObcThrust, D150_NonUnitDinitRefusedAndCounted)
{
    Node n;
    n.iru(0, 0);
    n.step(0);
    auto f32 = [](float x) {
        uint32_t b;
        std::memcpy(&b, &x, 4);
        return b;
    };
    n.gnd_cmd(105, 1, 4, f32(0.5f));  // Q1 = 0.5 with Q4 = 1 from App. D: |q| = 1.118
    n.iru(1, 0);
    n.step(1);
    EXPECT_EQ(n.obc->thr.n_rejected_dinit, 1u);
    EXPECT_EQ(n.obc->thr.dinit[0], 0.0);
    EXPECT_EQ(n.obc->thr.dinit[3], 1.0);
    n.gnd_cmd(108, 2, 4, f32(std::sqrt(0.75f)));  // Q4 = sqrt(0.75): (0.5, 0, 0, 0.866) is unit
    n.iru(2, 0);
    n.step(2);
    EXPECT_EQ(n.obc->thr.n_rejected_dinit, 1u);
    EXPECT_NEAR(n.obc->thr.dinit[0], 0.5, 1e-7);
    EXPECT_NEAR(n.obc->thr.dinit[3], std::sqrt(0.75), 1e-7);
}
