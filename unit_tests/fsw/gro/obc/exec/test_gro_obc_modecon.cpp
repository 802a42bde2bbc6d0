// GRO OBC node: MODECON on the bus (seed Sec 5.2.4.6, Table 5-8; digest I sec 2.2 0x028/0x040-0x048, sec 3.1;
// D-122, D-126, D-127). Expected frames are written from Table 5-8's columns and the bus proposal's field
// meanings, by hand; App. D defaults: B1ON = T, B2ON = F, IGY = 0, FAILW = 0.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "fsw/gro/obc/gro_obc_test_node.hpp"

extern "C" {
#include "gro_icd.h"
#include "gro_obc.h"
}

namespace {

using Node = GroObcTestNode;


gro_icd_obc_cmd_ack_t LastAck(const Node& n)
{
    const auto a = n.frames(GRO_ICD_OBC_CMD_ACK_FRAME_ID);
    gro_icd_obc_cmd_ack_t r{};
    if (!a.empty()) gro_icd_obc_cmd_ack_unpack(&r, a.back().data, 8);
    return r;
}

template <typename T, typename F>
std::vector<T> Frames(const Node& n, uint32_t id, F unpack)
{
    std::vector<T> r;
    for (const auto& f : n.frames(id)) {
        T m{};
        unpack(&m, f.data, 8);
        r.push_back(m);
    }
    return r;
}

// a STEP with IRU samples (gyros in low rate)
void Tick(Node& n, uint32_t k)
{
    n.iru(k, 0);
    n.step(k);
}

}  // namespace

// GRO-5.2.4.6-R4, R17 (V-MC-01 on the bus): the boot's SM entry puts Table 5-8's SM column on the bus: C.LLTD
// (OBC_ACT LLT_EN 0), C.HLTD (OBC_OAT disarmed, no fire bit, timer 0, bank 1 on as App. D's default), C.RWTZ
// (OBC_RW all zero), C.MGTZ (OBC_MTA zero with the zero-command marker), C.GHR (OBC_HW_CMD group 1, gyros 1-3,
// value 0 = high), C.FWRWS (OBC_ACE_MODE ILATCH 0, BMC 0 = release); OBC_TLM_MODE shows SM.
TEST(GroObcModecon, R17_BootStandbyCommandsOnTheBus)
{
    Node n;
    Tick(n, 0);
    const auto act = Frames<gro_icd_obc_act_t>(n, GRO_ICD_OBC_ACT_FRAME_ID, gro_icd_obc_act_unpack);
    ASSERT_EQ(act.size(), 1u);
    EXPECT_EQ(act[0].llt_en, 0u);
    EXPECT_EQ(act[0].valve_mask, 0u);
    EXPECT_EQ(act[0].on_time, 0u);
    const auto oat = Frames<gro_icd_obc_oat_t>(n, GRO_ICD_OBC_OAT_FRAME_ID, gro_icd_obc_oat_unpack);
    ASSERT_EQ(oat.size(), 1u);
    EXPECT_EQ(oat[0].arm, 0u);
    EXPECT_EQ(oat[0].icntl, 0u);
    EXPECT_EQ(oat[0].timer_load, 0u);
    EXPECT_EQ(oat[0].bank1, 1u);
    EXPECT_EQ(oat[0].bank2, 0u);
    const auto rw = Frames<gro_icd_obc_rw_t>(n, GRO_ICD_OBC_RW_FRAME_ID, gro_icd_obc_rw_unpack);
    ASSERT_EQ(rw.size(), 1u);
    EXPECT_EQ(rw[0].rw1_cmd | rw[0].rw2_cmd | rw[0].rw3_cmd | rw[0].rw4_cmd, 0);
    const auto mta = Frames<gro_icd_obc_mta_t>(n, GRO_ICD_OBC_MTA_FRAME_ID, gro_icd_obc_mta_unpack);
    ASSERT_EQ(mta.size(), 1u);
    EXPECT_EQ(mta[0].mta_zero_cmd, 1u);
    EXPECT_EQ(mta[0].mtorq1 | mta[0].mtorq2 | mta[0].mtorq3, 0);
    const auto hw = Frames<gro_icd_obc_hw_cmd_t>(n, GRO_ICD_OBC_HW_CMD_FRAME_ID, gro_icd_obc_hw_cmd_unpack);
    ASSERT_EQ(hw.size(), 1u);
    EXPECT_EQ(hw[0].hw_group, 1u);
    EXPECT_EQ(hw[0].hw_mask, 7u);
    EXPECT_EQ(hw[0].hw_value, 0u);
    const auto ace = Frames<gro_icd_obc_ace_mode_t>(n, GRO_ICD_OBC_ACE_MODE_FRAME_ID, gro_icd_obc_ace_mode_unpack);
    ASSERT_EQ(ace.size(), 1u);
    EXPECT_EQ(ace[0].bmc_req, 0u);
    EXPECT_EQ(ace[0].ilatch_req, 0u);
    EXPECT_EQ(ace[0].ilatch_valid, 1u);
    EXPECT_EQ(ace[0].igf_valid, 0u);
    const auto md = Frames<gro_icd_obc_tlm_mode_t>(n, GRO_ICD_OBC_TLM_MODE_FRAME_ID, gro_icd_obc_tlm_mode_unpack);
    ASSERT_EQ(md.size(), 1u);
    EXPECT_EQ(md[0].mode_acadmd, 1u);
    EXPECT_EQ(md[0].mode_modex, 0u);
    // Table 5-6: the flags of existing functions were handed over (MAGINIT, WHEINIT to MAGCON / WHECON, D-143),
    // the others wait for their control laws
    EXPECT_EQ(n.obc->mc.f.gyrinit, 0u);
    EXPECT_EQ(n.obc->mc.f.fltinit, 0u);
    EXPECT_EQ(n.obc->mc.f.mominit, 0u);
    EXPECT_EQ(n.obc->mc.f.maginit, 0u);
    EXPECT_EQ(n.obc->mc.f.wheinit, 0u);
    EXPECT_EQ(n.obc->mc.f.scminit, 1u);
    // SM: CMDWHE = CMDMAG = 0 (Table 5-6): the laws ran in frame 0 but only MODECON's zero frames went out
    EXPECT_FALSE(n.obc->v.cmdwhe);
    EXPECT_FALSE(n.obc->v.cmdmag);
    EXPECT_EQ(n.obc->whe.n_step, 1u);
    EXPECT_EQ(n.obc->magc.n_step, 1u);
    // no re-entry: the next cycle sends no Table 5-8 frame
    n.out.clear();
    Tick(n, 1);
    Tick(n, 2);
    EXPECT_TRUE(n.frames(GRO_ICD_OBC_ACT_FRAME_ID).empty());
    EXPECT_TRUE(n.frames(GRO_ICD_OBC_ACE_MODE_FRAME_ID).empty());
}

// GRO-D-R4, GRO-5.2.4.6-R8, R15, R17, R18: VELCON from SM is refused (NOT_ALLOWED, value in effect 0, counted
// with reason INVALID); THRMAN takes effect at the next MODECON cycle (TMM: C.LLTE, C.GHR, C.FWTHR); then VELCON
// (VCM: C.LLTDP because B1ON, no C.HLTD); then SAFEH (SHM: C.FWTHR, the hand-over BMC 4 with IGF and FAILW in the
// same cycle, no actuator ownership).
TEST(GroObcModecon, R8_GroundModeCommandsTakeEffectOrAreRefused)
{
    Node n;
    Tick(n, 0);
    n.gnd_cmd(170, 1);  // VELCON
    auto a = LastAck(n);
    EXPECT_EQ(a.ack_opcode, 170u);
    EXPECT_EQ(a.ack_status, 7u);  // NOT_ALLOWED
    EXPECT_EQ(a.ack_value, 0u);
    EXPECT_EQ(n.obc->v.acadmdg, 0);
    n.gnd_cmd(162, 2);  // THRMAN
    a = LastAck(n);
    EXPECT_EQ(a.ack_status, 0u);
    EXPECT_EQ(a.ack_value, 6u);
    Tick(n, 1);  // no MODECON in an odd frame
    EXPECT_EQ(n.obc->acadmd, 1u);
    n.out.clear();
    Tick(n, 2);
    EXPECT_EQ(n.obc->acadmd, 6u);
    EXPECT_EQ(n.obc->v.acadmdg, 0);
    auto act = Frames<gro_icd_obc_act_t>(n, GRO_ICD_OBC_ACT_FRAME_ID, gro_icd_obc_act_unpack);
    ASSERT_EQ(act.size(), 1u);
    EXPECT_EQ(act[0].llt_en, 1u);
    EXPECT_EQ(act[0].roll_dis | act[0].pitch_dis, 0u);
    EXPECT_EQ(n.frames(GRO_ICD_OBC_OAT_FRAME_ID).size(), 1u);   // C.HLTD
    EXPECT_EQ(n.frames(GRO_ICD_OBC_HW_CMD_FRAME_ID).size(), 1u);  // C.GHR
    auto ace = Frames<gro_icd_obc_ace_mode_t>(n, GRO_ICD_OBC_ACE_MODE_FRAME_ID, gro_icd_obc_ace_mode_unpack);
    ASSERT_EQ(ace.size(), 1u);
    EXPECT_EQ(ace[0].ilatch_req, 1u);  // C.FWTHR
    EXPECT_EQ(ace[0].bmc_req, 0u);
    auto md = Frames<gro_icd_obc_tlm_mode_t>(n, GRO_ICD_OBC_TLM_MODE_FRAME_ID, gro_icd_obc_tlm_mode_unpack);
    ASSERT_EQ(md.size(), 1u);
    EXPECT_EQ(md[0].mode_acadmd, 6u);
    EXPECT_EQ(md[0].mode_prevmode, 1u);
    EXPECT_EQ(md[0].mode_n_rejected, 1u);
    EXPECT_EQ(md[0].mode_rej_req, 7);
    EXPECT_EQ(md[0].mode_rej_from, 1u);
    EXPECT_EQ(md[0].mode_rej_reason, 3u);  // INVALID
    EXPECT_EQ(md[0].mode_rej_src, 0u);     // ground

    n.gnd_cmd(170, 3);  // VELCON from TMM
    EXPECT_EQ(LastAck(n).ack_status, 0u);
    n.out.clear();
    Tick(n, 3);
    Tick(n, 4);
    EXPECT_EQ(n.obc->acadmd, 7u);
    act = Frames<gro_icd_obc_act_t>(n, GRO_ICD_OBC_ACT_FRAME_ID, gro_icd_obc_act_unpack);
    ASSERT_EQ(act.size(), 1u);
    EXPECT_EQ(act[0].llt_en, 1u);
    EXPECT_EQ(act[0].pitch_dis, 1u);  // B1ON (pitch bank) on by default: C.LLTDP
    EXPECT_EQ(act[0].roll_dis, 0u);   // B2ON off by default
    EXPECT_TRUE(n.frames(GRO_ICD_OBC_OAT_FRAME_ID).empty());  // no C.HLTD on VCM entry
    EXPECT_EQ(n.obc->mc.f.hltinit, 1u);
    EXPECT_EQ(n.obc->mc.f.llf[1], 0u);

    n.gnd_cmd(129, 4);  // SAFEH from VCM
    EXPECT_EQ(LastAck(n).ack_status, 0u);
    n.out.clear();
    Tick(n, 5);
    Tick(n, 6);
    EXPECT_EQ(n.obc->acadmd, 5u);
    EXPECT_EQ(gro_obc_commands_actuators(n.obc.get()), 0);
    ace = Frames<gro_icd_obc_ace_mode_t>(n, GRO_ICD_OBC_ACE_MODE_FRAME_ID, gro_icd_obc_ace_mode_unpack);
    ASSERT_EQ(ace.size(), 1u);
    EXPECT_EQ(ace[0].bmc_req, 4u);  // C.FWSH (RECREQ = 0: no resynchronisation wait)
    EXPECT_EQ(ace[0].ilatch_req, 1u);
    EXPECT_EQ(ace[0].igf_valid, 1u);
    EXPECT_EQ(ace[0].igf_req, 0u);  // IGY = 0 on every axis: channel A, no derived rate
    EXPECT_EQ(ace[0].failw_req, 0u);
    EXPECT_EQ(ace[0].trwd_valid, 0u);
    EXPECT_EQ(ace[0].b_acad | ace[0].b_llt, 0u);
    act = Frames<gro_icd_obc_act_t>(n, GRO_ICD_OBC_ACT_FRAME_ID, gro_icd_obc_act_unpack);
    ASSERT_EQ(act.size(), 1u);
    EXPECT_EQ(act[0].llt_en, 0u);  // C.LLTD
    EXPECT_EQ(act[0].pitch_dis, 0u);
    n.gnd_cmd(129, 5);  // SAFEH in SHM: the current mode
    EXPECT_EQ(LastAck(n).ack_status, 7u);
    EXPECT_EQ(n.obc->mc.n_reason[GRO_MC_RSN_SAME], 1u);
    n.gnd_cmd(161, 6);  // THRCOM: not a MODECON mode (D-121)
    EXPECT_EQ(LastAck(n).ack_status, 7u);
    EXPECT_EQ(n.obc->mc.n_reason[GRO_MC_RSN_RANGE], 1u);
    EXPECT_EQ(n.obc->cmd.rejected_total, 3u);
    EXPECT_EQ(n.obc->cmd.accepted, 3u);  // THRMAN, VELCON, SAFEH
}

// D-127: GYnLO / GYnHI reach the IRU as OBC_HW_CMD group 1 (bit 1 = low) for gyro n.
TEST(GroObcModecon, D127_GyroRangeCommandsReachTheIru)
{
    Node n;
    Tick(n, 0);
    n.out.clear();
    n.gnd_cmd(40, 1);  // GY1LO
    n.gnd_cmd(41, 2);  // GY2HI
    n.gnd_cmd(44, 3);  // GY3LO
    const auto hw = Frames<gro_icd_obc_hw_cmd_t>(n, GRO_ICD_OBC_HW_CMD_FRAME_ID, gro_icd_obc_hw_cmd_unpack);
    ASSERT_EQ(hw.size(), 3u);
    EXPECT_EQ(hw[0].hw_group, 1u);
    EXPECT_EQ(hw[0].hw_mask, 1u);
    EXPECT_EQ(hw[0].hw_value, 1u);
    EXPECT_EQ(hw[1].hw_mask, 2u);
    EXPECT_EQ(hw[1].hw_value, 0u);
    EXPECT_EQ(hw[2].hw_mask, 4u);
    EXPECT_EQ(hw[2].hw_value, 4u);
}

// GRO-5.2.4.6-R2, R25, R26, R27 on the bus: SRPM entry with FAILW = 3 (A005) and IGY = (1, 0, 0) (XCHANB):
// C.RWON 1, 2, 4 as OBC_HW_CMD group 3 (mask = value = 0b1011), then OBC_ACE_MODE with BMC 1 (C.FWSRP), ILATCH 0
// (C.FWRWS), IGF = (0, 0, 0, 1, 0, 0) -> bits 0b001000, FAILW 3; WHECON's DW_3 goes to MODECON (D-143): TRWD_VALID 1
// and OBC_ACE_TRWD_X/Y/Z with TRWD(j, k) = DW_3(j, k), checked on the pyramid axes of gro_wheel_geom.h written out
// here (alpha 45 deg, beta 61 deg): wheel 3 carries nothing and sum_j a_j TRWD(j, k) = -e_k (A DW = -I).
TEST(GroObcModecon, R25_SrpmHandoverWithFailedWheel)
{
    Node n;
    Tick(n, 0);
    n.gnd_cmd(205, 1, 3, 3);  // A005 FAILW (I*4) = 3
    n.gnd_cmd(175, 2, 1, 0);  // D175 XCHANB (Byte)
    n.gnd_cmd(154, 3);  // SUNREF
    ASSERT_EQ(LastAck(n).ack_status, 0u);
    n.out.clear();
    Tick(n, 1);
    Tick(n, 2);
    EXPECT_EQ(n.obc->acadmd, 4u);
    const auto hw = Frames<gro_icd_obc_hw_cmd_t>(n, GRO_ICD_OBC_HW_CMD_FRAME_ID, gro_icd_obc_hw_cmd_unpack);
    ASSERT_EQ(hw.size(), 1u);  // no C.GHR on SRPM entry: only C.RWON
    EXPECT_EQ(hw[0].hw_group, 3u);
    EXPECT_EQ(hw[0].hw_mask, 0x0Bu);
    EXPECT_EQ(hw[0].hw_value, 0x0Bu);
    const auto ace = Frames<gro_icd_obc_ace_mode_t>(n, GRO_ICD_OBC_ACE_MODE_FRAME_ID, gro_icd_obc_ace_mode_unpack);
    ASSERT_EQ(ace.size(), 1u);
    EXPECT_EQ(ace[0].bmc_req, 1u);
    EXPECT_EQ(ace[0].ilatch_req, 0u);
    EXPECT_EQ(ace[0].ilatch_valid, 1u);
    EXPECT_EQ(ace[0].igf_valid, 1u);
    EXPECT_EQ(ace[0].igf_req, 0x08u);
    EXPECT_EQ(ace[0].failw_req, 3u);
    EXPECT_EQ(ace[0].trwd_valid, 1u);
    EXPECT_EQ(n.obc->mc.n_no_dw, 0u);
    {
        const double ca = std::cos(45.0 * M_PI / 180.0), sa = std::sin(45.0 * M_PI / 180.0);
        const double cb = std::cos(61.0 * M_PI / 180.0), sb = std::sin(61.0 * M_PI / 180.0);
        const double a[4][3] = {{cb, -ca * sb, sa * sb}, {cb, sa * sb, ca * sb}, {cb, -sa * sb, -ca * sb},
                                {cb, ca * sb, -sa * sb}};
        const uint32_t ids[3] = {GRO_ICD_OBC_ACE_TRWD_X_FRAME_ID, GRO_ICD_OBC_ACE_TRWD_Y_FRAME_ID,
                                 GRO_ICD_OBC_ACE_TRWD_Z_FRAME_ID};
        for (int k = 0; k < 3; ++k) {
            const auto t = Frames<gro_icd_obc_ace_trwd_x_t>(n, ids[k], gro_icd_obc_ace_trwd_x_unpack);
            ASSERT_EQ(t.size(), 1u) << "axis " << k;
            const double lsb = GRO_ICD_OBC_ACE_TRWD_X_TRWD1_SCALE;
            const double d[4] = {t[0].trwd1 * lsb, t[0].trwd2 * lsb, t[0].trwd3 * lsb, t[0].trwd4 * lsb};
            EXPECT_EQ(t[0].trwd3, 0) << "axis " << k;
            for (int i = 0; i < 3; ++i) {
                double s = 0.0;
                for (int j = 0; j < 4; ++j) s += a[j][i] * d[j];
                EXPECT_NEAR(s, (i == k) ? -1.0 : 0.0, 4.0 * lsb) << "axis " << k << " row " << i;
            }
        }
    }
    // the hand-over frames follow the C.RWON frame (digest I sec 3.1 order)
    size_t i_hw = 0, i_ace = 0;
    for (size_t i = 0; i < n.out.size(); ++i) {
        if (n.out[i].id == GRO_ICD_OBC_HW_CMD_FRAME_ID) i_hw = i;
        if (n.out[i].id == GRO_ICD_OBC_ACE_MODE_FRAME_ID) i_ace = i;
    }
    EXPECT_LT(i_hw, i_ace);
    EXPECT_EQ(gro_obc_commands_actuators(n.obc.get()), 0);
}
