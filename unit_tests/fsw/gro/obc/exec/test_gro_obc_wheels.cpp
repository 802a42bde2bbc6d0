// GRO OBC node: WHECON and MAGCON in the executive (seed Sec 5.2.4.4, 5.2.4.5, Tables 5-5, 5-6; D-143). The node
// is driven over the bus (IRU at a constant rate, TACH, TAM1); each test runs a reference WHECON / MAGCON of its own
// (the modules' correctness is their own unit tests' job) on the inputs the node's producers held in the law's
// cycle and checks the wiring: the Table 5-5 rate (512 ms), the Table 5-6 gating (CMDWHE / CMDMAG, WHEINIT /
// MAGINIT on entry), the frame fields (gro.dbc OBC_RW, OBC_MTA as sim/gro/gro_sim_bus_in.cpp decodes them).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <vector>

#include "fsw/gro/obc/gro_obc_test_node.hpp"

extern "C" {
#include "gro_icd.h"
#include "gro_magcon.h"
#include "gro_obc.h"
#include "gro_whecon.h"
}

namespace {

using Node = GroObcTestNode;


// one tick: IRU channels at 3 counts per tick (a constant body rate), the four tachometers, TAM1 with a field
void Tick(Node& n, uint32_t k)
{
    n.iru(k, 3);
    gro_icd_tach_t t{};
    // accumulated counts (60 per revolution, modulo 4096): 40, -25, 15, 5 counts per tick = HW of about 20, -13,
    // 8, 3 ft lbf s (gro_tacpro.h: 0.256 ft lbf s per count per 256 ms)
    const int32_t inc[4] = {40, -25, 15, 5};
    t.tach1_count = uint16_t((inc[0] * int32_t(k)) & 4095);
    t.tach2_count = uint16_t((inc[1] * int32_t(k)) & 4095);
    t.tach3_count = uint16_t((inc[2] * int32_t(k)) & 4095);
    t.tach4_count = uint16_t((inc[3] * int32_t(k)) & 4095);
    t.tach1_rwon = t.tach2_rwon = t.tach3_rwon = t.tach4_rwon = 1;
    uint8_t d[8];
    n.rx(GRO_ICD_TACH_FRAME_ID, d, gro_icd_tach_pack(d, &t, 8));
    gro_icd_tam1_t m{};
    m.tam1_x = 1200;
    m.tam1_y = -800;
    m.tam1_z = 500;
    m.tam1_on = 1;
    n.rx(GRO_ICD_TAM1_FRAME_ID, d, gro_icd_tam1_pack(d, &m, 8));
    n.step(k);
}

template <typename T, typename F>
std::vector<T> Frames(const std::vector<fsw_can_frame_t>& v, uint32_t id, F unpack)
{
    std::vector<T> r;
    for (const auto& f : v) {
        if (f.id != id) continue;
        T m{};
        unpack(&m, f.data, 8);
        r.push_back(m);
    }
    return r;
}

}  // namespace

// GRO-5.2.4.5-R2, R19, Table 5-5 (WHECON 512 ms in NPM), Table 5-6 (CMDWHE 0 in SM, 1 in NPM; WHEINIT on entry):
// no law frame in SM; after NORPNT one OBC_RW per 512 ms (frames 4m) whose counts are those of a reference WHECON
// (NPM table = the default, WHEINIT at the NPM entry) stepped on ATTERR's E, GYROCOMP's W and TACPRO's HW of the cycle.
TEST(GroObcWheels, R19_NpmSendsWheconCountsEvery512ms)
{
    Node n;
    gro_whecon_state_t ref;  // runs every WHECON cycle from boot (WHEINIT need not clear every state, R2)
    gro_whecon_init(&ref);
    int nonzero = 0, sent = 0;
    for (uint32_t k = 0; k < 200; ++k) {
        if (k == 40) n.gnd_cmd(74, 1);  // NORPNT after 5 s in SM
        n.out.clear();
        Tick(n, k);
        const auto rw = Frames<gro_icd_obc_rw_t>(n.out, GRO_ICD_OBC_RW_FRAME_ID, gro_icd_obc_rw_unpack);
        const bool npm = n.obc->acadmd == 2u;
        if (k % 2u == 0u && n.obc->mc.out.entered == 2u) gro_whecon_request_init(&ref);  // MODECON ran in k
        if (k % 4u != 0u) {
            EXPECT_TRUE(rw.empty()) << "k " << k;
            continue;
        }
        gro_whecon_input_t in{};
        for (int i = 0; i < 3; ++i) {
            in.e[i] = n.obc->aerr.e[i];
            in.w[i] = n.obc->gyro.w[i];
        }
        for (int j = 0; j < 4; ++j) in.hw[j] = n.obc->tach.hw[j];
        in.failw = 0;
        in.cmdwhe = npm ? 1 : 0;
        in.acsint_ms = 512;
        ASSERT_EQ(gro_whecon_step(&ref, &in), GRO_WHECON_OK) << "k " << k;
        if (!npm) {
            // SM: only the boot entry's C.RWTZ (all zero) in frame 0
            EXPECT_EQ(rw.size(), k == 0 ? 1u : 0u) << "k " << k;
            continue;
        }
        ASSERT_EQ(rw.size(), 1u) << "k " << k;
        ++sent;
        EXPECT_EQ(rw[0].rw1_cmd, ref.cnt[0]) << "k " << k;
        EXPECT_EQ(rw[0].rw2_cmd, ref.cnt[1]) << "k " << k;
        EXPECT_EQ(rw[0].rw3_cmd, ref.cnt[2]) << "k " << k;
        EXPECT_EQ(rw[0].rw4_cmd, ref.cnt[3]) << "k " << k;
        if (rw[0].rw1_cmd != 0 || rw[0].rw2_cmd != 0 || rw[0].rw3_cmd != 0 || rw[0].rw4_cmd != 0) ++nonzero;
    }
    EXPECT_EQ(n.obc->whe.n_step, 50u);  // every 512 ms in SM and NPM alike (Table 5-5)
    uint32_t k = 200;
    EXPECT_GE(sent, 38);
    EXPECT_GT(nonzero, sent / 2);  // the constant rate makes the law torque: the comparison is not 0 == 0
    // back to SM (STAND): the entry's C.RWTZ, then no law frame
    n.gnd_cmd(153, 2);
    n.out.clear();
    for (uint32_t e = k + 40; k < e; ++k) Tick(n, k);
    EXPECT_EQ(n.obc->acadmd, 1u);
    const auto rw = Frames<gro_icd_obc_rw_t>(n.out, GRO_ICD_OBC_RW_FRAME_ID, gro_icd_obc_rw_unpack);
    ASSERT_EQ(rw.size(), 1u);
    EXPECT_EQ(rw[0].rw1_cmd | rw[0].rw2_cmd | rw[0].rw3_cmd | rw[0].rw4_cmd, 0);
}

// GRO-5.2.4.4-R2, R13, Table 5-5 (MAGCON 512 ms in NPM), Table 5-6 (CMDMAG 1 in NPM only; MAGINIT on entry): one
// OBC_MTA per 512 ms in NPM with a reference MAGCON's counts (BE from MAGPROC, HW from TACPRO), a new MTA_SEQ each,
// ZERO_CMD 0, TDE side A; none in SM; a ground CMDMAG 0 (A012) sends one zero frame and stops them.
TEST(GroObcWheels, R13_NpmSendsMagconCountsAndCmdmagStopsThem)
{
    Node n;
    gro_magcon_state_t ref;  // runs every MAGCON cycle from boot
    gro_magcon_init(&ref);
    int sent = 0, nonzero = 0;
    uint8_t seq_prev = 0;
    for (uint32_t k = 0; k < 200; ++k) {
        if (k == 40) n.gnd_cmd(74, 1);  // NORPNT
        n.out.clear();
        Tick(n, k);
        const auto mt = Frames<gro_icd_obc_mta_t>(n.out, GRO_ICD_OBC_MTA_FRAME_ID, gro_icd_obc_mta_unpack);
        const bool npm = n.obc->acadmd == 2u;
        if (k % 2u == 0u && n.obc->mc.out.entered != 0u) gro_magcon_request_init(&ref);  // MAGINIT: SM, NPM entry
        if (k % 4u != 0u) {
            EXPECT_TRUE(mt.empty()) << "k " << k;
            continue;
        }
        gro_magcon_input_t in{};
        for (int i = 0; i < 3; ++i) in.be[i] = n.obc->mag.be[i];
        in.be_valid = n.obc->mag.be_valid;
        for (int j = 0; j < 4; ++j) in.hw[j] = n.obc->tach.hw[j];
        in.failw = 0;
        in.cmdmag = npm ? 1 : 0;
        (void)gro_magcon_step(&ref, &in);
        if (!npm) {
            EXPECT_EQ(mt.size(), k == 0 ? 1u : 0u) << "k " << k;  // the boot's C.MGTZ only
            continue;
        }
        ASSERT_TRUE(n.obc->mag.be_valid);
        ASSERT_EQ(mt.size(), 1u) << "k " << k;
        ++sent;
        EXPECT_EQ(mt[0].mtorq1, ref.cnt[0]) << "k " << k;
        EXPECT_EQ(mt[0].mtorq2, ref.cnt[1]) << "k " << k;
        EXPECT_EQ(mt[0].mtorq3, ref.cnt[2]) << "k " << k;
        EXPECT_EQ(mt[0].mta_zero_cmd, 0u);
        EXPECT_EQ(mt[0].mta_tde_side, 0u);
        if (sent > 1) {
            EXPECT_EQ(uint8_t(mt[0].mta_seq), uint8_t(seq_prev + 1u));
        }
        seq_prev = mt[0].mta_seq;
        if (mt[0].mtorq1 != 0 || mt[0].mtorq2 != 0 || mt[0].mtorq3 != 0) ++nonzero;
    }
    uint32_t k = 200;
    EXPECT_GE(sent, 38);
    EXPECT_GT(nonzero, sent / 2);
    // CMDMAG 0 from the ground (A012, L*1 = CMD_TYPE 2): one zero frame in the next MAGCON cycle, then none
    n.gnd_cmd(212, 2, 2, 0);
    EXPECT_EQ(n.out.back().id, GRO_ICD_OBC_CMD_ACK_FRAME_ID);
    n.out.clear();
    for (uint32_t e = k + 40; k < e; ++k) Tick(n, k);
    EXPECT_EQ(n.obc->acadmd, 2u);
    const auto mt = Frames<gro_icd_obc_mta_t>(n.out, GRO_ICD_OBC_MTA_FRAME_ID, gro_icd_obc_mta_unpack);
    ASSERT_EQ(mt.size(), 1u);
    EXPECT_EQ(mt[0].mtorq1 | mt[0].mtorq2 | mt[0].mtorq3, 0);
    // the wheels keep going
    EXPECT_FALSE(Frames<gro_icd_obc_rw_t>(n.out, GRO_ICD_OBC_RW_FRAME_ID, gro_icd_obc_rw_unpack).empty());
}

// D-102, D-143: NMM entry loads the NMM WHECON table, NPM entry the default (NPM) table.
TEST(GroObcWheels, NmmAndNpmEntriesLoadTheirWheconTables)
{
    Node n;
    gro_whecon_cfg_t nmm, npm;
    gro_whecon_cfg_nmm(&nmm);
    gro_whecon_cfg_default(&npm);
    ASSERT_NE(nmm.wkp[0], npm.wkp[0]);  // the two tables differ where the test looks
    uint32_t k = 0;
    for (; k < 8; ++k) Tick(n, k);
    n.gnd_cmd(73, 1);  // NORMAN
    for (uint32_t e = k + 8; k < e; ++k) Tick(n, k);
    ASSERT_EQ(n.obc->acadmd, 3u);
    EXPECT_EQ(n.obc->whe.cfg.wkp[0], nmm.wkp[0]);
    EXPECT_EQ(n.obc->whe.cfg.wki[1], nmm.wki[1]);
    EXPECT_EQ(n.obc->whe.cfg.vel[2], nmm.vel[2]);
    n.gnd_cmd(74, 2);  // NORPNT
    for (uint32_t e = k + 8; k < e; ++k) Tick(n, k);
    ASSERT_EQ(n.obc->acadmd, 2u);
    EXPECT_EQ(n.obc->whe.cfg.wkp[0], npm.wkp[0]);
    EXPECT_EQ(n.obc->whe.cfg.wki[1], npm.wki[1]);
    EXPECT_EQ(n.obc->whe.cfg.vel[2], npm.vel[2]);
}

namespace {

uint32_t FloatBits(float f)
{
    uint32_t b;
    std::memcpy(&b, &f, sizeof(b));
    return b;
}

// DBCSEL id (A063, I*4) then DBCPATCH x (A064, R*4); returns the DBCPATCH acknowledgement
gro_icd_obc_cmd_ack_t Patch(Node& n, int32_t id, float x, uint8_t& seq)
{
    n.gnd_cmd(263, seq++, 3, uint32_t(id));
    n.gnd_cmd(264, seq++, 4, FloatBits(x));
    const auto a = n.frames(GRO_ICD_OBC_CMD_ACK_FRAME_ID);
    gro_icd_obc_cmd_ack_t r{};
    if (!a.empty()) gro_icd_obc_cmd_ack_unpack(&r, a.back().data, 8);
    return r;
}

}  // namespace

// GRO-D-R5, GRO-D-R7, D-146: a control-law gain patched from the ground takes effect through the validated load:
// WKP_X (item 701) doubled in NPM changes the next OBC_RW counts to those of a reference WHECON given the same
// table change at the same cycle (and away from those of one without it).
TEST(GroObcWheels, D146_GainPatchChangesTheNextWheelCommand)
{
    Node n;
    gro_whecon_state_t ref, unpatched;
    gro_whecon_init(&ref);
    uint8_t seq = 1;
    int differ = 0, compared = 0;
    for (uint32_t k = 0; k < 160; ++k) {
        if (k == 8) n.gnd_cmd(74, seq++);  // NORPNT
        if (k == 81) {                  // between two WHECON cycles (80, 84)
            unpatched = ref;
            gro_whecon_cfg_t c = ref.cfg;
            const float x = float(2.0 * c.wkp[0]);
            const auto a = Patch(n, 701, x, seq);
            EXPECT_EQ(a.ack_opcode, 264u);
            EXPECT_EQ(a.ack_status, 0u);
            EXPECT_EQ(n.obc->whe.cfg.wkp[0], double(x));
            EXPECT_EQ(n.obc->whe_tab[GRO_OBC_WHE_TAB_NPM].wkp[0], double(x));
            c.wkp[0] = double(x);
            ASSERT_EQ(gro_whecon_load(&ref, &c), GRO_WHECON_OK);
        }
        n.out.clear();
        Tick(n, k);
        if (k % 2u == 0u && n.obc->mc.out.entered == 2u) gro_whecon_request_init(&ref);
        if (k % 4u != 0u) continue;
        gro_whecon_input_t in{};
        for (int i = 0; i < 3; ++i) {
            in.e[i] = n.obc->aerr.e[i];
            in.w[i] = n.obc->gyro.w[i];
        }
        for (int j = 0; j < 4; ++j) in.hw[j] = n.obc->tach.hw[j];
        in.cmdwhe = n.obc->acadmd == 2u ? 1 : 0;
        in.acsint_ms = 512;
        ASSERT_EQ(gro_whecon_step(&ref, &in), GRO_WHECON_OK);
        if (k > 81) {
            ASSERT_EQ(gro_whecon_step(&unpatched, &in), GRO_WHECON_OK);
            const auto rw = Frames<gro_icd_obc_rw_t>(n.out, GRO_ICD_OBC_RW_FRAME_ID, gro_icd_obc_rw_unpack);
            ASSERT_EQ(rw.size(), 1u) << "k " << k;
            EXPECT_EQ(rw[0].rw1_cmd, ref.cnt[0]) << "k " << k;
            EXPECT_EQ(rw[0].rw2_cmd, ref.cnt[1]) << "k " << k;
            EXPECT_EQ(rw[0].rw3_cmd, ref.cnt[2]) << "k " << k;
            EXPECT_EQ(rw[0].rw4_cmd, ref.cnt[3]) << "k " << k;
            ++compared;
            if (rw[0].rw1_cmd != unpatched.cnt[0] || rw[0].rw2_cmd != unpatched.cnt[1]) ++differ;
        }
    }
    EXPECT_GE(compared, 19);
    EXPECT_GT(differ, 0);  // the gain reached the command
}

// GRO-D-R5, D-146 bad input: a patch that makes the table invalid is refused in its acknowledgement (OUT_OF_RANGE 2,
// the value in effect as the ack value), counted, and changes nothing: WKP_X = -1 (WKP > 0), TL_Z = 2 ft lbf (<= 1),
// KMD 3000 and 10.5 counts (integer 1..2047), KM_2 = 0 (> 0). Valid ones take effect: KMD 1000, an NMM-table item
// (751) stored and loaded on the next NMM entry only.
TEST(GroObcWheels, D146_InvalidPatchesRefusedAndCounted)
{
    Node n;
    uint8_t seq = 1;
    for (uint32_t k = 0; k < 4; ++k) Tick(n, k);
    const gro_whecon_cfg_t before = n.obc->whe.cfg;
    const gro_magcon_cfg_t mbefore = n.obc->magc.cfg;
    struct Bad {
        int32_t id;
        float x;
        double in_effect;
    } bad[] = {{701, -1.0f, before.wkp[0]},
               {711, 2.0f, before.tl[2]},
               {784, 3000.0f, double(mbefore.kmd)},
               {784, 10.5f, double(mbefore.kmd)},
               {782, 0.0f, mbefore.km[1]}};
    uint32_t nrej = 0;
    for (const auto& b : bad) {
        const auto a = Patch(n, b.id, b.x, seq);
        EXPECT_EQ(a.ack_status, 2u) << "item " << b.id;
        EXPECT_EQ(a.ack_value, FloatBits(float(b.in_effect))) << "item " << b.id;
        EXPECT_EQ(n.obc->n_ctl_patch_rejected, ++nrej);
    }
    EXPECT_EQ(std::memcmp(&n.obc->whe.cfg, &before, sizeof(before)), 0);
    EXPECT_EQ(std::memcmp(&n.obc->whe_tab[GRO_OBC_WHE_TAB_NPM], &before, sizeof(before)), 0);
    EXPECT_EQ(std::memcmp(&n.obc->magc.cfg, &mbefore, sizeof(mbefore)), 0);
    EXPECT_EQ(n.obc->err.dbc_patch_unknown, 0u);
    // valid: KMD 1000
    auto a = Patch(n, 784, 1000.0f, seq);
    EXPECT_EQ(a.ack_status, 0u);
    EXPECT_EQ(n.obc->magc.cfg.kmd, 1000);
    // NMM table WKP_Y (752): stored, the active (NPM) table untouched, loaded on NMM entry
    gro_whecon_cfg_t nmm;
    gro_whecon_cfg_nmm(&nmm);
    a = Patch(n, 752, float(0.5 * nmm.wkp[1]), seq);
    EXPECT_EQ(a.ack_status, 0u);
    EXPECT_EQ(n.obc->whe_tab[GRO_OBC_WHE_TAB_NMM].wkp[1], double(float(0.5 * nmm.wkp[1])));
    EXPECT_EQ(n.obc->whe.cfg.wkp[1], before.wkp[1]);
    n.gnd_cmd(73, seq++);  // NORMAN
    for (uint32_t k = 4; k < 12; ++k) Tick(n, k);
    ASSERT_EQ(n.obc->acadmd, 3u);
    EXPECT_EQ(n.obc->whe.cfg.wkp[1], double(float(0.5 * nmm.wkp[1])));
    EXPECT_EQ(n.obc->whe.cfg.wkp[0], nmm.wkp[0]);
    EXPECT_EQ(n.obc->n_ctl_patch_rejected, nrej);
}
