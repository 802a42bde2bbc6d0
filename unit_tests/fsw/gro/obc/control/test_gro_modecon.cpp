// Unit tests: GRO OBC mode control MODECON (seed 000 Sec 5.2.4.6, lines 6015-6530; digest F sec 1.1, 2.3-2.7,
// 6.1 V-MC-01..V-MC-19). Requirements: GRO-5.2.4.6-R4..R31. Expected values are transcribed here from the seed's
// text, independently of the module's tables: Table 5-7 as the printed matrix of letters (seed lines 6210-6222,
// with the reconstruction of the garbled SM row and the standby-timer cell of D-120 marked), Table 5-6 as its
// printed columns (lines 6095-6150), Table 5-8 as its printed X marks (lines 6312-6324). The state machine is
// driven only through the public API.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <limits>
#include <string>

extern "C" {
#include "gro_modecon.h"
}

namespace {

// ------------------------------------------------------------------ Table 5-7 as printed
// [from][to], from 0 = OFS initialisation (Table 5-7 note 4: "the initial transition to SBM is not shown", R4/R9:
// ACADMDA = 1 from ACADMD = 0), to 0 unused. "-" = the diagonal (the mode itself), "" = blank (not allowed).
// Row SM: the OCR prints "G,S | G | G | G | G | G | (blank)" under NPM..VCM; SAFECON never requests NPM (its code,
// seed lines 6240-6246, asks only for 4 or 5, and it does not run in SM), so the S is read as the A of the
// standby timer's SM -> SRPM request (R31, D-120): SM -> NPM "G", SM -> SRPM "G,A".
const char* const kT57[8][8] = {
    /* 0    */ {"", "A", "", "", "", "", "", ""},
    /* SM   */ {"", "-", "G", "G", "G,A", "G", "G", ""},
    /* NPM  */ {"", "G", "-", "G", "G,S", "G,S", "G", ""},
    /* NMM  */ {"", "G", "G", "-", "G,S", "G,S", "G", ""},
    /* SRPM */ {"", "G", "G", "G", "-", "G,A", "G", ""},
    /* SHM  */ {"", "G", "G", "G", "G", "-", "G", ""},
    /* TMM  */ {"", "G", "G", "G", "G", "G,S", "-", "G"},
    /* VCM  */ {"", "G", "", "", "", "G,S", "G,T", "-"},
};
const char kSrcLetter[GRO_MC_NSRC] = {'G', 'A', 'S', 'T'};

bool Allowed(int src, int from, int to)
{
    if (from < 0 || from > 7 || to < 1 || to > 7) {
        return false;
    }
    return std::string(kT57[from][to]).find(kSrcLetter[src]) != std::string::npos;
}

// ------------------------------------------------------------------ Table 5-6 as printed (1 of 2 and 2 of 2)
struct T56Col {
    int gyrinit, fltinit, maginit, wheinit, antinit, lltinit, hltinit, scminit, mominit;
    int cmdant, cmdwhe, cmdmag, cmdbkt, acsint;
    int llf;                      // 1 = "1" printed, 0 = blank
    int istcnt, stravg, tfscan;   // 1 = a value printed (ISTCNT 0, STRAVG 0, TFSCAN 1), 0 = blank
    int aect_j, gcct_j, limkey_j, llt_j;  // 0 = blank
};
// columns SM NPM NMM SRPM SHM TMM VCM (seed lines 6098-6148)
const T56Col kT56[7] = {
    {1, 1, 1, 1, 1, 0, 0, 1, 1, 0, 0, 0, 0, 512, 0, 1, 1, 0, 0, 0, 1, 0},
    {0, 1, 1, 1, 1, 0, 0, 0, 0, 1, 1, 1, 1, 512, 0, 1, 1, 0, 1, 1, 2, 0},
    {0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 1, 0, 0, 512, 0, 0, 0, 0, 2, 2, 3, 0},
    {0, 1, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 512, 0, 1, 1, 1, 0, 3, 4, 0},
    {0, 1, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 512, 0, 1, 1, 1, 0, 4, 5, 0},
    {0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 256, 1, 0, 0, 0, 3, 5, 6, 1},
    {0, 0, 0, 0, 0, 1, 1, 0, 0, 0, 0, 0, 0, 256, 1, 0, 0, 0, 4, 6, 0, 2},
};

// ------------------------------------------------------------------ Table 5-8 as printed
// rows C.LLTD, C.LLTE, C.HLTD, C.RWTZ, C.MGTZ, C.GHR, C.FWRWS, C.FWTHR; columns SM..VCM; 'X' = issued
const char* const kT58[8] = {
    "XXXXX  ",  // C.LLTD
    "     XX",  // C.LLTE
    "XXXXXX ",  // C.HLTD
    "X  XXXX",  // C.RWTZ
    "X XXXXX",  // C.MGTZ
    "X    XX",  // C.GHR
    "XXXX   ",  // C.FWRWS
    "    XXX",  // C.FWTHR
};
const uint32_t kT58Bits[8] = {GRO_MC_C_LLTD, GRO_MC_C_LLTE, GRO_MC_C_HLTD, GRO_MC_C_RWTZ,
                              GRO_MC_C_MGTZ, GRO_MC_C_GHR, GRO_MC_C_FWRWS, GRO_MC_C_FWTHR};
uint32_t T58Expected(int mode)
{
    uint32_t b = 0;
    for (int r = 0; r < 8; ++r) {
        if (kT58[r][mode - 1] == 'X') {
            b |= kT58Bits[r];
        }
    }
    return b;
}
const uint32_t kT58Mask = GRO_MC_C_LLTD | GRO_MC_C_LLTE | GRO_MC_C_HLTD | GRO_MC_C_RWTZ | GRO_MC_C_MGTZ |
                          GRO_MC_C_GHR | GRO_MC_C_FWRWS | GRO_MC_C_FWTHR;

// ------------------------------------------------------------------ helpers
struct Mc {
    gro_modecon_state_t s{};
    gro_modecon_input_t in{};
    Mc()
    {
        gro_modecon_init(&s);
        Step();  // the boot cycle: ACADMDA = 1 -> SM (R4)
    }
    void Step() { gro_modecon_step(&s, &in); }
    // the ground path (legal cells only) to `mode`, RECREQ = 0 so SRPM/SHM complete in their entry cycle
    void GoTo(int mode)
    {
        if (mode == 7) {
            GoTo(6);
        } else if (s.acadmd != 1u && mode != 1) {
            GoTo(1);
        }
        if (s.acadmd == mode) {
            return;
        }
        ASSERT_EQ(gro_modecon_request(&s, GRO_MC_SRC_G, mode), GRO_MC_RSN_OK) << "path to " << mode;
        Step();
        ASSERT_EQ(s.acadmd, mode);
        ASSERT_EQ(s.modex, 0u);
    }
};

// GRO-5.2.4.6-R8..R11 (Table 5-7): the validity predicate for every source, every from 0..7 and every to -1..10
// against the printed matrix; ground: 34 accepted pairs (digest F sec 2.5).
TEST(GroModecon, R8_R11_ValidityPredicateEqualsPrintedTable57)
{
    int n_ground = 0;
    for (int src = 0; src < GRO_MC_NSRC; ++src) {
        for (int from = 0; from <= 7; ++from) {
            for (int to = -1; to <= 10; ++to) {
                const bool want = Allowed(src, from, to);
                EXPECT_EQ(gro_modecon_valid(static_cast<gro_mc_src_t>(src), to, static_cast<uint8_t>(from)) != 0,
                          want)
                    << kSrcLetter[src] << " " << from << " -> " << to;
                if (src == GRO_MC_SRC_G && want) {
                    ++n_ground;
                }
            }
        }
    }
    EXPECT_EQ(n_ground, 34);
}

// GRO-5.2.4.6-R8, R12, R13, R15, R16, R17, R20 (Table 5-7 property test, all 49 cells, ground source): from every
// mode, a ground request for every mode. Allowed cells take effect in the next cycle with PREVMODE = from and the
// Table 5-8 commands of the new mode; the others are refused at once with a reason, counted, and the next cycle
// changes nothing (mode, MODEX, Table 5-6 flags) and issues no command.
TEST(GroModecon, R8_R12_GroundTable57AllCells)
{
    int n_ok = 0, n_refused = 0;
    for (int from = 1; from <= 7; ++from) {
        for (int to = 1; to <= 7; ++to) {
            Mc m;
            m.GoTo(from);
            m.Step();  // a quiet cycle: the entry commands of the path are gone
            const gro_modecon_flags_t f0 = m.s.f;
            const uint32_t rej0 = m.s.n_rejected, can0 = m.s.n_cancelled;
            const gro_mc_reason_t r = gro_modecon_request(&m.s, GRO_MC_SRC_G, to);
            m.Step();
            if (Allowed(GRO_MC_SRC_G, from, to)) {
                ++n_ok;
                EXPECT_EQ(r, GRO_MC_RSN_OK) << from << " -> " << to;
                EXPECT_EQ(m.s.acadmd, to) << from << " -> " << to;
                EXPECT_EQ(m.s.modex, 0u);
                EXPECT_EQ(m.s.prevmode, from);
                EXPECT_EQ(m.s.out.entered, to);
                EXPECT_EQ(m.s.out.cmds & kT58Mask, T58Expected(to)) << from << " -> " << to;
                EXPECT_EQ(m.s.n_rejected, rej0);
            } else {
                ++n_refused;
                EXPECT_EQ(r, from == to ? GRO_MC_RSN_SAME : GRO_MC_RSN_INVALID) << from << " -> " << to;
                EXPECT_EQ(m.s.acadmd, from);
                EXPECT_EQ(m.s.modex, 0u);
                EXPECT_EQ(m.s.out.entered, 0u);
                EXPECT_EQ(m.s.out.cmds, 0u);
                EXPECT_EQ(std::memcmp(&m.s.f, &f0, sizeof(f0)), 0) << "flags changed " << from << " -> " << to;
                EXPECT_EQ(m.s.n_rejected, rej0 + 1u);
                EXPECT_EQ(m.s.last.src, GRO_MC_SRC_G);
                EXPECT_EQ(m.s.last.req, to);
                EXPECT_EQ(m.s.last.from, from);
                EXPECT_EQ(m.s.last.reason, r);
            }
            EXPECT_EQ(m.s.n_cancelled, can0);
        }
    }
    EXPECT_EQ(n_ok, 34);      // 5 + 5 + 5 + 5 + 5 + 6 + 3 letters G in rows SM..VCM
    EXPECT_EQ(n_refused, 15); // 49 - 34: the 7 diagonal cells and 8 blanks
}

// GRO-5.2.4.6-R9..R11: the other sources from every mode. A, S, T requests are made through the same API; an
// allowed cell takes effect in the next cycle, the others are refused with INVALID / SAME and change nothing.
TEST(GroModecon, R9_R11_OtherSourcesAllCells)
{
    for (int src = GRO_MC_SRC_A; src <= GRO_MC_SRC_T; ++src) {
        for (int from = 1; from <= 7; ++from) {
            for (int to = 1; to <= 7; ++to) {
                Mc m;
                m.GoTo(from);
                const gro_mc_reason_t r = gro_modecon_request(&m.s, static_cast<gro_mc_src_t>(src), to);
                m.Step();
                if (Allowed(src, from, to)) {
                    EXPECT_EQ(r, GRO_MC_RSN_OK) << kSrcLetter[src] << " " << from << " -> " << to;
                    EXPECT_EQ(m.s.acadmd, to) << kSrcLetter[src] << " " << from << " -> " << to;
                } else {
                    EXPECT_NE(r, GRO_MC_RSN_OK) << kSrcLetter[src] << " " << from << " -> " << to;
                    EXPECT_EQ(m.s.acadmd, from);
                    EXPECT_EQ(m.s.out.entered, 0u);
                }
            }
        }
    }
}

// GRO-5.2.4.6-R4, R16, R17 (V-MC-01): power-on state; the first cycle enters SM with the SM column of Table 5-6
// and exactly the SM column of Table 5-8.
TEST(GroModecon, R4_BootEntersStandby)
{
    gro_modecon_state_t s{};
    gro_modecon_init(&s);
    EXPECT_EQ(s.acadmd, 0u);
    EXPECT_EQ(s.modex, 0u);
    EXPECT_EQ(s.recreq, 0u);
    EXPECT_EQ(s.req[GRO_MC_SRC_G], 0);
    EXPECT_EQ(s.req[GRO_MC_SRC_A], 1);
    EXPECT_EQ(s.req[GRO_MC_SRC_S], 0);
    EXPECT_EQ(s.req[GRO_MC_SRC_T], 0);
    gro_modecon_step(&s, nullptr);
    EXPECT_EQ(s.acadmd, 1u);
    EXPECT_EQ(s.modex, 0u);
    EXPECT_EQ(s.prevmode, 0u);
    EXPECT_EQ(s.out.entered, 1u);
    EXPECT_EQ(s.out.cmds, GRO_MC_C_LLTD | GRO_MC_C_HLTD | GRO_MC_C_RWTZ | GRO_MC_C_MGTZ | GRO_MC_C_GHR |
                              GRO_MC_C_FWRWS);
    EXPECT_EQ(s.f.gyrinit, 1u);
    EXPECT_EQ(s.f.fltinit, 1u);
    EXPECT_EQ(s.f.scminit, 1u);
    EXPECT_EQ(s.f.mominit, 1u);
    EXPECT_EQ(s.f.acsint_ms, 512u);
    EXPECT_EQ(s.n_rejected + s.n_cancelled, 0u);
    gro_modecon_step(&s, nullptr);  // no re-initiation without a request (R12)
    EXPECT_EQ(s.out.entered, 0u);
    EXPECT_EQ(s.out.cmds, 0u);
}

// GRO-5.2.4.6-R16, R32 (Table 5-6, V-MC-07): on entry to every mode the flags and ACSINT of the printed column,
// and the constants selected by the printed j from DBC arrays loaded with distinct values; blank entries keep
// the value of the previous mode.
TEST(GroModecon, R16_Table56FlagsAndConstantsPerMode)
{
    gro_modecon_cfg_t c;
    gro_modecon_cfg_default(&c);
    for (int j = 0; j < 6; ++j) {
        c.aect[j] = 100.0 + (j + 1);
        c.arct[j] = 150.0 + (j + 1);
        c.gcct[j] = 200.0 + (j + 1);
        c.sgcl[j] = 300u + static_cast<uint32_t>(j + 1);
        c.tgcl[j] = 400u + static_cast<uint32_t>(j + 1);
        c.thgcl[j] = 500u + static_cast<uint32_t>(j + 1);
        c.limkey[j] = 600.0 + (j + 1);
    }
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 2; ++j) {
            const double v = 10.0 * (i + 1) + (j + 1);
            c.lca[i][j] = 1000.0 + v;
            c.lcb[i][j] = 2000.0 + v;
            c.lcc[i][j] = 3000.0 + v;
            c.lkp[i][j] = 4000.0 + v;
            c.lkr[i][j] = 5000.0 + v;
            c.lpl[i][j] = 6000.0 + v;
            c.lhy[i][j] = 7000.0 + v;
        }
    }
    for (int mode = 1; mode <= 7; ++mode) {
        for (int prev = 1; prev <= 6; ++prev) {  // every legal ground entry into `mode`
            if (!Allowed(GRO_MC_SRC_G, prev, mode)) {
                continue;
            }
            Mc m;
            ASSERT_EQ(gro_modecon_load(&m.s, &c), GRO_MODECON_OK);
            m.GoTo(prev);
            const gro_modecon_flags_t before = m.s.f;
            ASSERT_EQ(gro_modecon_request(&m.s, GRO_MC_SRC_G, mode), GRO_MC_RSN_OK);
            m.Step();
            ASSERT_EQ(m.s.acadmd, mode);
            const T56Col& t = kT56[mode - 1];
            const gro_modecon_flags_t& f = m.s.f;
            SCOPED_TRACE("entry " + std::to_string(prev) + " -> " + std::to_string(mode));
            EXPECT_EQ(f.gyrinit, t.gyrinit);
            EXPECT_EQ(f.fltinit, t.fltinit);
            EXPECT_EQ(f.maginit, t.maginit);
            EXPECT_EQ(f.wheinit, t.wheinit);
            EXPECT_EQ(f.antinit, t.antinit);
            EXPECT_EQ(f.lltinit, t.lltinit);
            EXPECT_EQ(f.hltinit, t.hltinit);
            EXPECT_EQ(f.scminit, t.scminit);
            EXPECT_EQ(f.mominit, t.mominit);
            EXPECT_EQ(f.cmdant, t.cmdant);
            EXPECT_EQ(f.cmdwhe, t.cmdwhe);
            EXPECT_EQ(f.cmdmag, t.cmdmag);
            EXPECT_EQ(f.cmdbkt, t.cmdbkt);
            EXPECT_EQ(f.acsint_ms, t.acsint);
            EXPECT_EQ(f.istcnt_zero, t.istcnt);
            EXPECT_EQ(f.stravg_zero, t.stravg);
            EXPECT_EQ(f.tfscan_set, t.tfscan);
            for (int i = 0; i < 3; ++i) {
                EXPECT_EQ(f.llf[i], t.llf ? 1u : before.llf[i]);
            }
            if (t.aect_j) {
                EXPECT_EQ(f.aect, 100.0 + t.aect_j);
                EXPECT_EQ(f.arct, 150.0 + t.aect_j);
            } else {
                EXPECT_EQ(f.aect, before.aect);
                EXPECT_EQ(f.arct, before.arct);
            }
            if (t.gcct_j) {
                EXPECT_EQ(f.gcct, 200.0 + t.gcct_j);
                EXPECT_EQ(f.sgcl, 300u + static_cast<uint32_t>(t.gcct_j));
                EXPECT_EQ(f.tgcl, 400u + static_cast<uint32_t>(t.gcct_j));
                EXPECT_EQ(f.thgcl, 500u + static_cast<uint32_t>(t.gcct_j));
            } else {
                EXPECT_EQ(f.gcct, before.gcct);
                EXPECT_EQ(f.sgcl, before.sgcl);
            }
            if (t.limkey_j) {
                EXPECT_EQ(f.limkey, 600.0 + t.limkey_j);
            } else {  // VCM: blank in the seed, the previous LIMKEY stays (D-124)
                EXPECT_EQ(f.limkey, before.limkey);
            }
            if (t.llt_j) {
                for (int i = 0; i < 3; ++i) {
                    const double v = 10.0 * (i + 1) + t.llt_j;
                    EXPECT_EQ(f.lca[i], 1000.0 + v);
                    EXPECT_EQ(f.lcb[i], 2000.0 + v);
                    EXPECT_EQ(f.lcc[i], 3000.0 + v);
                    EXPECT_EQ(f.lkp[i], 4000.0 + v);
                    EXPECT_EQ(f.lkr[i], 5000.0 + v);
                    EXPECT_EQ(f.lpl[i], 6000.0 + v);
                    EXPECT_EQ(f.lhy[i], 7000.0 + v);
                }
            } else {
                EXPECT_EQ(f.lkp[0], before.lkp[0]);
            }
        }
    }
}

// GRO-5.2.4.6-R17 (V-MC-08): the commands issued on entry to each mode are exactly the Table 5-8 column (plus, in
// SRPM/SHM with RECREQ = 0, the hand-over of the same cycle; VCM here with both banks off).
TEST(GroModecon, R17_Table58CommandsPerMode)
{
    const uint32_t handover[8] = {0, 0, 0, 0, GRO_MC_C_FWGYR | GRO_MC_C_FWSRP, GRO_MC_C_FWGYR | GRO_MC_C_FWSH, 0, 0};
    for (int mode = 1; mode <= 7; ++mode) {
        Mc m;
        m.in.b1on = 0;
        m.in.b2on = 0;
        if (mode == 1) {
            m.GoTo(2);
        }
        m.GoTo(mode);
        EXPECT_EQ(m.s.out.cmds, T58Expected(mode) | handover[mode]) << "mode " << mode;
    }
    EXPECT_EQ(T58Expected(2), GRO_MC_C_LLTD | GRO_MC_C_HLTD | GRO_MC_C_FWRWS);  // V-MC-08 examples
    EXPECT_EQ(T58Expected(7), GRO_MC_C_LLTE | GRO_MC_C_RWTZ | GRO_MC_C_MGTZ | GRO_MC_C_GHR | GRO_MC_C_FWTHR);
}

// GRO-5.2.4.6-R18 (V-MC-09): VCM entry with the four (B1ON, B2ON) combinations: B2ON -> C.LLTDR and LLF1 = 0,
// B1ON -> C.LLTDP and LLF2 = 0, independently; LLF3 stays 1 (set by the VCM column).
TEST(GroModecon, R18_VcmEntryBankChecks)
{
    for (int b1 = 0; b1 <= 1; ++b1) {
        for (int b2 = 0; b2 <= 1; ++b2) {
            Mc m;
            m.in.b1on = static_cast<uint8_t>(b1);
            m.in.b2on = static_cast<uint8_t>(b2);
            m.GoTo(7);
            SCOPED_TRACE("B1ON " + std::to_string(b1) + " B2ON " + std::to_string(b2));
            EXPECT_EQ((m.s.out.cmds & GRO_MC_C_LLTDR) != 0, b2 == 1);
            EXPECT_EQ((m.s.out.cmds & GRO_MC_C_LLTDP) != 0, b1 == 1);
            EXPECT_EQ(m.s.f.llf[0], b2 ? 0u : 1u);
            EXPECT_EQ(m.s.f.llf[1], b1 ? 0u : 1u);
            EXPECT_EQ(m.s.f.llf[2], 1u);
            EXPECT_EQ(m.s.f.hltinit, 1u);
            // TMM entry (the path) had no bank commands
        }
    }
    Mc m;
    m.in.b1on = 1;
    m.in.b2on = 1;
    m.GoTo(6);
    EXPECT_EQ(m.s.out.cmds & (GRO_MC_C_LLTDR | GRO_MC_C_LLTDP), 0u);
}

// GRO-5.2.4.6-R7, R15 (V-MC-04): in NPM a ground NMM request and a SAFECON SRPM request in the same cycle: the
// ground wins, the SAFECON request is reported CANCELLED.
TEST(GroModecon, R7_PriorityGroundOverSafecon)
{
    Mc m;
    m.GoTo(2);
    ASSERT_EQ(gro_modecon_request(&m.s, GRO_MC_SRC_S, 4), GRO_MC_RSN_OK);
    ASSERT_EQ(gro_modecon_request(&m.s, GRO_MC_SRC_G, 3), GRO_MC_RSN_OK);
    m.Step();
    EXPECT_EQ(m.s.acadmd, 3u);
    EXPECT_EQ(m.s.n_cancelled, 1u);
    EXPECT_EQ(m.s.n_reason[GRO_MC_RSN_CANCELLED], 1u);
    EXPECT_EQ(m.s.last.src, GRO_MC_SRC_S);
    EXPECT_EQ(m.s.last.req, 4);
    EXPECT_EQ(m.s.last.reason, GRO_MC_RSN_CANCELLED);
    // all four requests are cleared (R14): nothing happens in the next cycle
    m.Step();
    EXPECT_EQ(m.s.acadmd, 3u);
    EXPECT_EQ(m.s.out.entered, 0u);
}

// GRO-5.2.4.6-R7 (priority order A > S > T, and an invalid higher request falls through, V-MC-05).
TEST(GroModecon, R7_PriorityOrderAndFallThrough)
{
    {  // VCM: S = 5 and T = 6 together: S wins, T cancelled
        Mc m;
        m.GoTo(7);
        ASSERT_EQ(gro_modecon_request(&m.s, GRO_MC_SRC_T, 6), GRO_MC_RSN_OK);
        ASSERT_EQ(gro_modecon_request(&m.s, GRO_MC_SRC_S, 5), GRO_MC_RSN_OK);
        m.Step();
        EXPECT_EQ(m.s.acadmd, 5u);
        EXPECT_EQ(m.s.last.src, GRO_MC_SRC_T);
        EXPECT_EQ(m.s.last.reason, GRO_MC_RSN_CANCELLED);
    }
    {  // SRPM: A = 5 (Sun timeout) against S... S may not request from SRPM; A against G = 1: G wins
        Mc m;
        m.GoTo(4);
        ASSERT_EQ(gro_modecon_request(&m.s, GRO_MC_SRC_A, 5), GRO_MC_RSN_OK);
        ASSERT_EQ(gro_modecon_request(&m.s, GRO_MC_SRC_G, 1), GRO_MC_RSN_OK);
        m.Step();
        EXPECT_EQ(m.s.acadmd, 1u);
        EXPECT_EQ(m.s.last.src, GRO_MC_SRC_A);
        EXPECT_EQ(m.s.last.reason, GRO_MC_RSN_CANCELLED);
    }
    {  // NPM: an invalid ground VCM request is refused (INVALID) and a valid SAFECON SHM request is honoured
        Mc m;
        m.GoTo(2);
        EXPECT_EQ(gro_modecon_request(&m.s, GRO_MC_SRC_G, 7), GRO_MC_RSN_INVALID);
        EXPECT_EQ(gro_modecon_request(&m.s, GRO_MC_SRC_S, 5), GRO_MC_RSN_OK);
        m.Step();
        EXPECT_EQ(m.s.acadmd, 5u);
        EXPECT_EQ(m.s.n_reason[GRO_MC_RSN_INVALID], 1u);
        EXPECT_EQ(m.s.n_cancelled, 0u);
    }
}

// GRO-5.2.4.6-R12, R15 and bad input: a requested mode outside 1..7 (0, -1, 8 THRCOM, 9 ORBCON, 100), a ground
// request for the current mode: refused with the reason, counted, nothing changes.
TEST(GroModecon, R12_BadRequestsRefusedAndCounted)
{
    Mc m;
    m.GoTo(2);
    const gro_modecon_flags_t f0 = m.s.f;
    const int32_t bad[] = {0, -1, 8, 9, 100, std::numeric_limits<int32_t>::min()};
    uint32_t n = 0;
    for (int32_t r : bad) {
        for (int src = 0; src < GRO_MC_NSRC; ++src) {
            EXPECT_EQ(gro_modecon_request(&m.s, static_cast<gro_mc_src_t>(src), r), GRO_MC_RSN_RANGE) << r;
            ++n;
            EXPECT_EQ(m.s.last.req, r);
            EXPECT_EQ(m.s.last.reason, GRO_MC_RSN_RANGE);
        }
    }
    EXPECT_EQ(gro_modecon_request(&m.s, GRO_MC_SRC_G, 2), GRO_MC_RSN_SAME);
    ++n;
    EXPECT_EQ(gro_modecon_request(&m.s, static_cast<gro_mc_src_t>(7), 3), GRO_MC_RSN_RANGE);  // no such source
    ++n;
    m.Step();
    EXPECT_EQ(m.s.acadmd, 2u);
    EXPECT_EQ(m.s.out.cmds, 0u);
    EXPECT_EQ(std::memcmp(&m.s.f, &f0, sizeof(f0)), 0);
    EXPECT_EQ(m.s.n_rejected, n);
    EXPECT_EQ(m.s.n_events, n);
    EXPECT_EQ(m.s.n_reason[GRO_MC_RSN_SAME], 1u);
}

// D-122: two ground requests before one cycle: the later one replaces the earlier, which is reported SUPERSEDED.
TEST(GroModecon, D122_NewerGroundRequestSupersedes)
{
    Mc m;
    ASSERT_EQ(gro_modecon_request(&m.s, GRO_MC_SRC_G, 3), GRO_MC_RSN_OK);
    ASSERT_EQ(gro_modecon_request(&m.s, GRO_MC_SRC_G, 2), GRO_MC_RSN_OK);
    EXPECT_EQ(m.s.n_cancelled, 1u);
    EXPECT_EQ(m.s.last.reason, GRO_MC_RSN_SUPERSEDED);
    EXPECT_EQ(m.s.last.req, 3);
    m.Step();
    EXPECT_EQ(m.s.acadmd, 2u);
}

// GRO-5.2.4.6-R6, R21, R24, R25, R26 (V-MC-06, V-MC-11): SRPM entry with RECREQ = 1 and SYNCTM = 1.024 s (N = 4):
// the B-side command in the entry cycle, the hand-over exactly in the 4th cycle, RECREQ = 0 after entry; a ground
// request while MODEX != 0 is BUSY and the transition still completes; the Sun test starts after MODEX = 0.
TEST(GroModecon, R21_R25_SrpmHandoverAfterSync)
{
    Mc m;
    gro_modecon_cfg_t c = m.s.cfg;
    c.synctm_s = 1.024;
    c.aqtbl = 1000u;
    ASSERT_EQ(gro_modecon_load(&m.s, &c), GRO_MODECON_OK);
    m.GoTo(2);
    m.in.igy[0] = -1;
    m.in.igy[1] = 0;
    m.in.igy[2] = 1;
    gro_modecon_set_recreq(&m.s);
    ASSERT_EQ(gro_modecon_request(&m.s, GRO_MC_SRC_S, 4), GRO_MC_RSN_OK);
    m.Step();  // cycle 1: entry
    EXPECT_EQ(m.s.acadmd, 4u);
    EXPECT_EQ(m.s.modex, 4u);
    EXPECT_EQ(m.s.recreq, 0u);
    EXPECT_NE(m.s.out.cmds & GRO_MC_C_BSIDE, 0u);
    EXPECT_EQ(m.s.out.cmds & GRO_MC_C_LLTB, 0u);  // B-side thrusters only for SHM
    EXPECT_EQ(m.s.out.cmds & (GRO_MC_C_FWGYR | GRO_MC_C_FWSRP), 0u);
    EXPECT_EQ(gro_modecon_request(&m.s, GRO_MC_SRC_G, 2), GRO_MC_RSN_BUSY);
    m.Step();  // cycle 2
    EXPECT_EQ(m.s.out.cmds & (GRO_MC_C_FWGYR | GRO_MC_C_FWSRP), 0u);
    m.Step();  // cycle 3
    EXPECT_EQ(m.s.out.cmds & (GRO_MC_C_FWGYR | GRO_MC_C_FWSRP), 0u);
    EXPECT_EQ(m.s.aqtbk, 0u);  // no Sun test while MODEX != 0
    m.Step();  // cycle 4: the hand-over
    EXPECT_EQ(m.s.out.cmds, GRO_MC_C_FWGYR | GRO_MC_C_FWSRP);
    EXPECT_EQ(m.s.modex, 0u);
    EXPECT_EQ(m.s.acadmd, 4u);
    const uint8_t igf[6] = {1, 0, 0, 0, 0, 1};  // V-MC-15: IGY = (-1, 0, 1)
    for (int i = 0; i < 6; ++i) {
        EXPECT_EQ(m.s.out.igf[i], igf[i]) << i;
    }
    EXPECT_EQ(m.s.aqtbk, 1u);  // Sun absent: the test ran in the hand-over cycle, after MODEX = 0
    EXPECT_EQ(m.s.n_reason[GRO_MC_RSN_BUSY], 1u);
}

// GRO-5.2.4.6-R21, R25 (V-MC-12, V-MC-13): SRPM with RECREQ = 0 hands over in the entry cycle; SHM with RECREQ = 1
// switches the electronics and the thrusters to B and sends C.FWSH (never C.FWSRP).
TEST(GroModecon, R21_R25_ShmHandover)
{
    Mc m;
    m.GoTo(2);
    gro_modecon_set_recreq(&m.s);
    ASSERT_EQ(gro_modecon_request(&m.s, GRO_MC_SRC_S, 5), GRO_MC_RSN_OK);
    m.Step();
    EXPECT_EQ(m.s.out.cmds & (GRO_MC_C_BSIDE | GRO_MC_C_LLTB), GRO_MC_C_BSIDE | GRO_MC_C_LLTB);
    // default SYNCTM = 2.048 s = 8 cycles (D-125): entry + 7 more
    int handover_cycle = 1;
    while (m.s.modex != 0u && handover_cycle < 20) {
        m.Step();
        ++handover_cycle;
        EXPECT_EQ(m.s.out.cmds & GRO_MC_C_FWSRP, 0u);
    }
    EXPECT_EQ(handover_cycle, 8);
    EXPECT_NE(m.s.out.cmds & GRO_MC_C_FWSH, 0u);
    EXPECT_EQ(m.s.out.cmds & GRO_MC_C_FWRWX, 0u);
    Mc n;
    n.GoTo(2);
    n.in.igy[0] = 1;
    n.in.igy[1] = 1;
    n.in.igy[2] = 0;
    ASSERT_EQ(gro_modecon_request(&n.s, GRO_MC_SRC_G, 4), GRO_MC_RSN_OK);
    n.Step();
    EXPECT_EQ(n.s.out.cmds & (GRO_MC_C_FWGYR | GRO_MC_C_FWSRP | GRO_MC_C_BSIDE), GRO_MC_C_FWGYR | GRO_MC_C_FWSRP);
    const uint8_t igf[6] = {0, 0, 0, 1, 1, 0};  // V-MC-15: IGY = (1, 1, 0)
    for (int i = 0; i < 6; ++i) {
        EXPECT_EQ(n.s.out.igf[i], igf[i]) << i;
    }
}

// GRO-5.2.4.6-R25, R27 (V-MC-14): SRPM entry with FAILW = 3: C.RWON 1, 2, 4 (not 3), C.FWRWX with TRWD = DW[3],
// FAILW = 3 to the ACE; FAILW = 0: no RWON, no TRWD; no DW loaded: the hand-over without the matrix, counted.
TEST(GroModecon, R25_R27_FailedWheelHandover)
{
    double dw[5][4][3];
    for (int i = 0; i < 5; ++i) {
        for (int j = 0; j < 4; ++j) {
            for (int k = 0; k < 3; ++k) {
                dw[i][j][k] = 100.0 * i + 10.0 * j + k;
            }
        }
    }
    Mc m;
    m.in.dw = dw;
    m.in.failw = 3;
    m.GoTo(4);
    EXPECT_NE(m.s.out.cmds & GRO_MC_C_FWRWX, 0u);
    EXPECT_NE(m.s.out.cmds & GRO_MC_C_RWON, 0u);
    EXPECT_EQ(m.s.out.rwon, 0x1u | 0x2u | 0x8u);
    EXPECT_EQ(m.s.out.failw, 3u);
    EXPECT_EQ(m.s.out.trwd_valid, 1u);
    for (int j = 0; j < 4; ++j) {
        for (int k = 0; k < 3; ++k) {
            EXPECT_EQ(m.s.out.trwd[j][k], 300.0 + 10.0 * j + k);
        }
    }
    Mc z;
    z.in.dw = dw;
    z.GoTo(4);
    EXPECT_EQ(z.s.out.cmds & (GRO_MC_C_FWRWX | GRO_MC_C_RWON), 0u);
    EXPECT_EQ(z.s.out.trwd_valid, 0u);
    EXPECT_NE(z.s.out.cmds & GRO_MC_C_FWSRP, 0u);  // D-126: C.FWSRP on every SRPM entry
    Mc nd;
    nd.in.failw = 2;
    nd.GoTo(4);
    EXPECT_NE(nd.s.out.cmds & GRO_MC_C_FWRWX, 0u);
    EXPECT_EQ(nd.s.out.trwd_valid, 0u);
    EXPECT_EQ(nd.s.n_no_dw, 1u);
    EXPECT_EQ(nd.s.out.rwon, 0x1u | 0x4u | 0x8u);
    Mc shm;  // SHM: no wheel reconfiguration even with a failed wheel
    shm.in.dw = dw;
    shm.in.failw = 3;
    shm.GoTo(5);
    EXPECT_EQ(shm.s.out.cmds & (GRO_MC_C_FWRWX | GRO_MC_C_RWON | GRO_MC_C_FWSRP), 0u);
    EXPECT_NE(shm.s.out.cmds & GRO_MC_C_FWSH, 0u);
}

// GRO-5.2.4.6-R29, R30 (V-MC-16) with AQTAL = 3, AQTBL = 5: Sun absent 6 cycles -> ACADMDA = 5 and RECREQ = 1 on
// the 6th, SHM (with the B side) in the next; absent 3, present 4, absent 5 -> no SHM; flicker absent 3, present
// 1, absent 3 -> SHM.
TEST(GroModecon, R29_R30_SunAcquisitionTimeout)
{
    auto srpm = [](Mc& m) {
        gro_modecon_cfg_t c = m.s.cfg;
        c.aqtal = 3u;
        c.aqtbl = 5u;
        ASSERT_EQ(gro_modecon_load(&m.s, &c), GRO_MODECON_OK);
        m.in.sunprs = 1;
        m.GoTo(4);  // the entry (hand-over) cycle already ran one Sun test with the Sun present
        m.s.aqtak = 0u;  // start the patterns from zero counts
    };
    auto run = [](Mc& m, int n, int sun) {
        m.in.sunprs = static_cast<uint8_t>(sun);
        for (int i = 0; i < n; ++i) {
            m.Step();
        }
    };
    {
        Mc m;
        srpm(m);
        run(m, 5, 0);
        EXPECT_EQ(m.s.req[GRO_MC_SRC_A], 0);
        EXPECT_EQ(m.s.recreq, 0u);
        run(m, 1, 0);
        EXPECT_EQ(m.s.req[GRO_MC_SRC_A], 5);
        EXPECT_EQ(m.s.recreq, 1u);
        EXPECT_EQ(m.s.acadmd, 4u);
        run(m, 1, 0);
        EXPECT_EQ(m.s.acadmd, 5u);
        EXPECT_NE(m.s.out.cmds & GRO_MC_C_BSIDE, 0u);
        EXPECT_NE(m.s.out.cmds & GRO_MC_C_LLTB, 0u);
    }
    {
        Mc m;
        srpm(m);
        run(m, 3, 0);
        run(m, 4, 1);
        EXPECT_EQ(m.s.aqtbk, 0u);
        run(m, 5, 0);
        run(m, 1, 1);
        EXPECT_EQ(m.s.acadmd, 4u);
        EXPECT_EQ(m.s.req[GRO_MC_SRC_A], 0);
    }
    {
        Mc m;
        srpm(m);
        run(m, 3, 0);
        run(m, 1, 1);
        run(m, 3, 0);  // AQTBK = 6 > 5
        EXPECT_EQ(m.s.req[GRO_MC_SRC_A], 5);
        run(m, 1, 0);
        EXPECT_EQ(m.s.acadmd, 5u);
    }
}

// GRO-5.2.4.6-R19, R31, D-120 (V-MC-10): SBTIMEL = N: ACADMDA = 4 on the (N+1)-th SM cycle after entry, SRPM in the
// next cycle; re-entering SM resets the count.
TEST(GroModecon, R31_StandbyTimer)
{
    gro_modecon_state_t s{};
    gro_modecon_init(&s);
    gro_modecon_cfg_t c = s.cfg;
    c.sbtimel = 4u;
    ASSERT_EQ(gro_modecon_load(&s, &c), GRO_MODECON_OK);
    gro_modecon_step(&s, nullptr);  // entry into SM: SBTIMEK = 0, then the first SM count (MODEX = 0 already)
    EXPECT_EQ(s.acadmd, 1u);
    EXPECT_EQ(s.sbtimek, 1u);
    for (int i = 0; i < 3; ++i) {
        gro_modecon_step(&s, nullptr);
    }
    EXPECT_EQ(s.sbtimek, 4u);
    EXPECT_EQ(s.req[GRO_MC_SRC_A], 0);
    gro_modecon_step(&s, nullptr);  // SBTIMEK = 5 > 4
    EXPECT_EQ(s.req[GRO_MC_SRC_A], 4);
    gro_modecon_step(&s, nullptr);
    EXPECT_EQ(s.acadmd, 4u);
    EXPECT_EQ(s.prevmode, 1u);
    EXPECT_EQ(gro_modecon_request(&s, GRO_MC_SRC_G, 1), GRO_MC_RSN_OK);
    gro_modecon_step(&s, nullptr);
    EXPECT_EQ(s.acadmd, 1u);
    EXPECT_EQ(s.sbtimek, 1u);  // reset on entry (R19)
}

// GRO-5.2.4.6-R11, R10 (V-MC-17, V-MC-18): HLTCON's TMM request only from VCM; SAFECON's SRPM not from TMM.
TEST(GroModecon, R10_R11_HltconAndSafeconCells)
{
    Mc m;
    m.GoTo(7);
    ASSERT_EQ(gro_modecon_request(&m.s, GRO_MC_SRC_T, 6), GRO_MC_RSN_OK);
    m.Step();
    EXPECT_EQ(m.s.acadmd, 6u);
    EXPECT_EQ(gro_modecon_request(&m.s, GRO_MC_SRC_S, 4), GRO_MC_RSN_INVALID);
    Mc n;
    n.GoTo(2);
    EXPECT_EQ(gro_modecon_request(&n.s, GRO_MC_SRC_T, 6), GRO_MC_RSN_INVALID);
    n.Step();
    EXPECT_EQ(n.s.acadmd, 2u);
}

// Validated load: a bad table is refused entirely, counted, and the active table stays.
TEST(GroModecon, LoadRejectsBadTables)
{
    gro_modecon_state_t s{};
    gro_modecon_init(&s);
    const gro_modecon_cfg_t before = s.cfg;
    gro_modecon_cfg_t c = s.cfg;
    c.aect[2] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(gro_modecon_load(&s, &c), GRO_MODECON_EINVAL);
    c = before;
    c.lkp[1][1] = -1.0;
    EXPECT_EQ(gro_modecon_load(&s, &c), GRO_MODECON_EINVAL);
    c = before;
    c.synctm_s = 61.0;
    EXPECT_EQ(gro_modecon_load(&s, &c), GRO_MODECON_EINVAL);
    c = before;
    c.sbtimel = GRO_MC_COUNT_MAX + 1u;
    EXPECT_EQ(gro_modecon_load(&s, &c), GRO_MODECON_EINVAL);
    EXPECT_EQ(gro_modecon_load(&s, nullptr), GRO_MODECON_EINVAL);
    EXPECT_EQ(s.n_rejected_loads, 5u);
    EXPECT_EQ(std::memcmp(&s.cfg, &before, sizeof(before)), 0);
    c = before;
    c.lca[0][0] = -0.5;  // filter constants may be negative
    EXPECT_EQ(gro_modecon_load(&s, &c), GRO_MODECON_OK);
    EXPECT_EQ(gro_modecon_cfg_check(&GRO_MODECON_CFG_DEFAULT), GRO_MODECON_OK);
}

}  // namespace
