/*
 * gro_obc.c - the GRO OBC flight node: the executive (seed Sec 5.1, Table 5-5; D-059, D-069).
 *
 * One minor frame per STEP: the functions of Table 5-5 due in the frame, in row order (gro_sched.h), the
 * ATTEST wiring (Table 5-3 inputs, gro_attest + gro_attmeas) and MODECON with its bus commands, each followed by
 * the telemetry that reports it. The node's other roles: bus receive gro_obc_rx.c, command variables and
 * the DBC patch gro_obc_cmds.c, telemetry packing and the transmit queue gro_obc_tlm.c (shared
 * declarations: gro_obc_priv.h). See gro_obc.h for the design.
 */
#include "gro_obc.h"

#include <math.h>
#include <string.h>

#include "gro_icd.h"
#include "gro_obc_priv.h"
#include "gro_sched.h"

/* ---------------------------------------------------------------- init */

void gro_obc_init(gro_obc_t *obc)
{
    if (obc == NULL) {
        return;
    }
    memset(obc, 0, sizeof(*obc));
    gro_cmd_vars_init(&obc->v);
    gro_cmd_init(&obc->cmd);
    gro_gyro_init(&obc->gyro);
    gro_kinint_init(&obc->kin);
    (void)gro_kinint_set_attitude_f(&obc->kin, obc->v.dinit);
    gro_tacpro_init(&obc->tach);
    gro_magproc_init(&obc->mag);
    gro_fss_init(&obc->fss);
    gro_stardat_init(&obc->stardat);
    gro_staravg_init(&obc->staravg);
    gro_ephem_init(&obc->ephem);
    gro_orient_init(&obc->orient);
    gro_occult_init(&obc->occult);
    gro_attest_init(&obc->att);
    gro_attmeas_init(&obc->attm);
    {
        /* The FHST variances the filter uses are those of STARAVG's four-sample average: 10 arcsec
         * 1 sigma per sample, calibrated over the whole 8 deg FOV (Sec 1.2.1.1), / sqrt(4) = 5 arcsec,
         * near the centre and in the outer zone alike (D-069, D-087: the 7.5 arcsec outer zone made the
         * covariance pessimistic for the two thirds of the updates there; the module defaults are the
         * digest's per-sample values). */
        gro_attmeas_cfg_t cm = obc->attm.cfg;
        cm.rl = GRO_OBC_ATT_RL;
        cm.ru = GRO_OBC_ATT_RU;
        (void)gro_attmeas_load(&obc->attm, &cm);
    }
    gro_atterr_init(&obc->aerr);
    gro_obc_thrust_init(obc);
    obc->qoa[3] = 1.0; /* ACAD = observatory axes until a misalignment is loaded */
    memcpy(obc->epa, obc->kin.epa, sizeof(obc->epa));
    gro_modecon_init(&obc->mc); /* GRO-5.2.4.6-R4: the first MODECON cycle enters SM */
    gro_obc_wheels_init(obc);
    obc->acadmd = obc->mc.acadmd;
    obc->stardat_last = 1u;
    gro_obc_tlm_init(obc);
    /* the variables the functions were initialised with are App. D's defaults: nothing to push */
    obc->applied = obc->v;
}

/* ---------------------------------------------------------------- executive */

/* ---------------------------------------------------------------- MODECON (issue 14, D-120..D-126) */

int gro_obc_commands_actuators(const gro_obc_t *obc)
{
    return (obc != NULL && obc->acadmd != GRO_MODE_SRPM && obc->acadmd != GRO_MODE_SHM) ? 1 : 0;
}

/* OBC_ACT (digest I 0x040; D-113): the PE levels always (C.LLTD / C.LLTE / C.LLTDR / C.LLTDP and the B-side
 * thruster switch, b4), with an LLTCON command's valves, on-time and axis code, or 0, 0, 0 for the levels alone. */
void gro_obc_send_act(gro_obc_t *obc, uint8_t valve_mask, uint16_t on_time_ms, uint8_t axis_code)
{
    uint8_t buf[8];
    struct gro_icd_obc_act_t a;
    memset(&a, 0, sizeof(a));
    a.act_seq = ++obc->seq_act;
    a.valve_mask = valve_mask;
    a.on_time = on_time_ms;
    a.axis_code = axis_code;
    a.llt_en = obc->pe_llt_en;
    a.roll_dis = obc->pe_roll_dis;
    a.pitch_dis = obc->pe_pitch_dis;
    a.b_side_set = obc->pe_b_side;
    a.inhibit = 0u;
    gro_obc_tx_push(obc, GRO_ICD_OBC_ACT_FRAME_ID, buf, gro_icd_obc_act_pack(buf, &a, sizeof(buf)));
}

void gro_obc_send_rw(gro_obc_t *obc, const int32_t cnt[4])
{
    uint8_t buf[8];
    struct gro_icd_obc_rw_t r;
    memset(&r, 0, sizeof(r));
    if (cnt != NULL) {
        r.rw1_cmd = (int16_t)cnt[0]; /* |cnt| <= cnt_max <= 2047 (gro_whecon_cfg_check) */
        r.rw2_cmd = (int16_t)cnt[1];
        r.rw3_cmd = (int16_t)cnt[2];
        r.rw4_cmd = (int16_t)cnt[3];
    }
    gro_obc_tx_push(obc, GRO_ICD_OBC_RW_FRAME_ID, buf, gro_icd_obc_rw_pack(buf, &r, sizeof(buf)));
}

void gro_obc_send_mta(gro_obc_t *obc, const int32_t cnt[3])
{
    uint8_t buf[8];
    struct gro_icd_obc_mta_t m;
    memset(&m, 0, sizeof(m));
    if (cnt != NULL) {
        m.mtorq1 = (int16_t)cnt[0]; /* |cnt| <= KMD <= 2047 (gro_magcon_cfg_check) */
        m.mtorq2 = (int16_t)cnt[1];
        m.mtorq3 = (int16_t)cnt[2];
    }
    m.mta_tde_side = obc->mta_tde_side;
    m.mta_zero_cmd = (cnt == NULL) ? 1u : 0u;
    m.mta_seq = ++obc->seq_mta;
    gro_obc_tx_push(obc, GRO_ICD_OBC_MTA_FRAME_ID, buf, gro_icd_obc_mta_pack(buf, &m, sizeof(buf)));
}

/* C.HLTD: every OAT off (ARM = 0, no fire bit, timer 0), the bank and per-OAT enables as commanded. */
static void send_hltd(gro_obc_t *obc)
{
    uint8_t buf[8];
    struct gro_icd_obc_oat_t o;
    unsigned i;
    memset(&o, 0, sizeof(o));
    o.bank1 = obc->v.b1on ? 1u : 0u;
    o.bank2 = obc->v.b2on ? 1u : 0u;
    for (i = 0u; i < 4u; ++i) {
        o.chl |= (uint8_t)((obc->v.chl[i] ? 1u : 0u) << i);
    }
    o.timer_load = 0u;
    o.oat_seq = ++obc->seq_oat;
    gro_obc_tx_push(obc, GRO_ICD_OBC_OAT_FRAME_ID, buf, gro_icd_obc_oat_pack(buf, &o, sizeof(buf)));
}

void gro_obc_send_hw_cmd(gro_obc_t *obc, uint8_t group, uint8_t mask, uint8_t value)
{
    uint8_t buf[8];
    struct gro_icd_obc_hw_cmd_t h;
    memset(&h, 0, sizeof(h));
    h.hw_seq = ++obc->seq_hw;
    h.hw_group = group;
    h.hw_mask = mask;
    h.hw_value = value;
    gro_obc_tx_push(obc, GRO_ICD_OBC_HW_CMD_FRAME_ID, buf, gro_icd_obc_hw_cmd_pack(buf, &h, sizeof(buf)));
}

/* TRWD(1..4, k) for axis k as OBC_ACE_TRWD_X/Y/Z (LSB 2^-14, saturated to the field). */
static int16_t trwd_count(double x)
{
    const double c = x / GRO_ICD_OBC_ACE_TRWD_X_TRWD1_SCALE;
    if (!(c > -32768.0)) {
        return (int16_t)-32768;
    }
    if (c > 32767.0) {
        return (int16_t)32767;
    }
    return (int16_t)lround(c);
}

static void send_trwd(gro_obc_t *obc, const double trwd[GRO_MC_WHEELS][GRO_MC_AXES])
{
    static const uint32_t ids[3] = {GRO_ICD_OBC_ACE_TRWD_X_FRAME_ID, GRO_ICD_OBC_ACE_TRWD_Y_FRAME_ID,
                                    GRO_ICD_OBC_ACE_TRWD_Z_FRAME_ID};
    unsigned k;
    for (k = 0u; k < GRO_MC_AXES; ++k) {
        uint8_t buf[8];
        struct gro_icd_obc_ace_trwd_x_t t; /* X, Y and Z have the same layout */
        t.trwd1 = trwd_count(trwd[0][k]);
        t.trwd2 = trwd_count(trwd[1][k]);
        t.trwd3 = trwd_count(trwd[2][k]);
        t.trwd4 = trwd_count(trwd[3][k]);
        gro_obc_tx_push(obc, ids[k], buf, gro_icd_obc_ace_trwd_x_pack(buf, &t, sizeof(buf)));
    }
}

/* The commands MODECON issued this cycle on the bus (Table 5-8, R18, R21, R25..R27; digest I sec 3.1 hand-
 * over order: TRWD, C.RWON_i, then OBC_ACE_MODE with IGF, FAILW and the BMC request, all in one tick). */
static void send_mode_commands(gro_obc_t *obc)
{
    const gro_modecon_out_t *o = &obc->mc.out;
    const uint32_t c = o->cmds;
    if (c == 0u) {
        return;
    }
    if ((c & (GRO_MC_C_LLTD | GRO_MC_C_LLTE | GRO_MC_C_LLTDR | GRO_MC_C_LLTDP | GRO_MC_C_LLTB)) != 0u) {
        if ((c & (GRO_MC_C_LLTD | GRO_MC_C_LLTE)) != 0u) {
            obc->pe_llt_en = (c & GRO_MC_C_LLTE) ? 1u : 0u;
            obc->pe_roll_dis = 0u;
            obc->pe_pitch_dis = 0u;
        }
        if ((c & GRO_MC_C_LLTDR) != 0u) {
            obc->pe_roll_dis = 1u;
        }
        if ((c & GRO_MC_C_LLTDP) != 0u) {
            obc->pe_pitch_dis = 1u;
        }
        if ((c & GRO_MC_C_LLTB) != 0u) {
            obc->pe_b_side = 1u;
        }
        gro_obc_send_act(obc, 0u, 0u, 0u);
    }
    if ((c & GRO_MC_C_HLTD) != 0u) {
        send_hltd(obc);
    }
    if ((c & GRO_MC_C_RWTZ) != 0u) {
        gro_obc_send_rw(obc, NULL);
    }
    if ((c & GRO_MC_C_MGTZ) != 0u) {
        gro_obc_send_mta(obc, NULL);
    }
    if ((c & GRO_MC_C_GHR) != 0u) {
        gro_obc_send_hw_cmd(obc, 1u, 0x07u, 0u); /* IRU range of gyros 1..3 = high (digest I 0x048 example) */
    }
    if ((c & GRO_MC_C_FWRWX) != 0u && o->trwd_valid) {
        send_trwd(obc, o->trwd);
    }
    if ((c & GRO_MC_C_RWON) != 0u) {
        gro_obc_send_hw_cmd(obc, 3u, o->rwon, o->rwon); /* RW power on for the wheels in rwon */
    }
    if ((c & (GRO_MC_C_FWRWS | GRO_MC_C_FWTHR | GRO_MC_C_BSIDE | GRO_MC_C_LLTB | GRO_MC_C_FWGYR |
              GRO_MC_C_FWSRP | GRO_MC_C_FWSH)) != 0u) {
        uint8_t buf[8];
        struct gro_icd_obc_ace_mode_t a;
        unsigned i;
        memset(&a, 0, sizeof(a));
        a.mode_seq = ++obc->seq_ace_mode;
        if ((c & GRO_MC_C_FWSRP) != 0u) {
            a.bmc_req = 1u; /* C.FWSRP */
        } else if ((c & GRO_MC_C_FWSH) != 0u) {
            a.bmc_req = 4u; /* C.FWSH */
        } else if (o->entered != 0u && o->entered != GRO_MODE_SRPM && o->entered != GRO_MODE_SHM) {
            a.bmc_req = 0u; /* an OBC mode: release (digest I K27) */
        } else {
            a.bmc_req = 255u; /* SRPM/SHM entry waiting for SYNCK: no change yet */
        }
        if ((c & (GRO_MC_C_FWRWS | GRO_MC_C_FWTHR)) != 0u) {
            a.ilatch_req = (c & GRO_MC_C_FWTHR) ? 1u : 0u;
            a.ilatch_valid = 1u;
        }
        a.b_acad = (c & GRO_MC_C_BSIDE) ? 1u : 0u;
        a.b_llt = (c & GRO_MC_C_LLTB) ? 1u : 0u;
        if ((c & GRO_MC_C_FWGYR) != 0u) {
            a.igf_valid = 1u;
            for (i = 0u; i < 6u; ++i) {
                a.igf_req |= (uint8_t)((o->igf[i] ? 1u : 0u) << i);
            }
            a.failw_req = o->failw;
        }
        a.trwd_valid = ((c & GRO_MC_C_FWRWX) != 0u && o->trwd_valid) ? 1u : 0u;
        gro_obc_tx_push(obc, GRO_ICD_OBC_ACE_MODE_FRAME_ID, buf, gro_icd_obc_ace_mode_pack(buf, &a, sizeof(buf)));
    }
}

/* Table 5-6 flags for the functions that exist (GRO-5.2.4.6-R16, R33); each one acted on is cleared in the
 * MODECON state, the others stay there for the control laws (gro_obc.h). */
static void apply_entry_flags(gro_obc_t *obc)
{
    gro_modecon_flags_t *f = &obc->mc.f;
    unsigned i;
    if (f->gyrinit) {
        gro_gyro_request_init(&obc->gyro); /* GYRINIT */
        f->gyrinit = 0u;
    }
    if (f->fltinit) {
        gro_gyro_request_fltinit(&obc->gyro); /* FLTINIT (the gyro prefilter restarts with the filter) */
        gro_attest_request_init(&obc->att);   /* FLTINIT (ATTEST A-1) */
        f->fltinit = 0u;
    }
    if (f->mominit) {
        gro_tacpro_request_init(&obc->tach); /* MOMINIT: MINIT of the wheel-momentum processing */
        f->mominit = 0u;
    }
    if (f->istcnt_zero || f->stravg_zero) {
        gro_staravg_mode_entry(&obc->staravg); /* ISTCNT = 0, STRAVG = 0 */
        f->istcnt_zero = 0u;
        f->stravg_zero = 0u;
    }
    if (f->tfscan_set) {
        for (i = 0u; i < GRO_STARAVG_UNITS; ++i) {
            (void)gro_staravg_set_tfscan(&obc->staravg, i, 1u); /* TFSCAN = 1 (SRPM, SHM) */
        }
        f->tfscan_set = 0u;
    }
}

/* MODECON (GRO-5.2.4.6): the cycle, then the Table 5-6 flags and the Table 5-8 commands of an entry. The
 * DW matrices of the TRWD hand-over are WHECON's loaded DBC. SAFECON and HLTCON request through
 * gro_modecon_request. */
static void run_modecon(gro_obc_t *obc)
{
    gro_modecon_input_t in;
    unsigned i;
    memset(&in, 0, sizeof(in));
    in.sunprs = (obc->fss.valid && obc->fss.sunprs) ? 1u : 0u;
    in.b1on = obc->v.b1on ? 1u : 0u;
    in.b2on = obc->v.b2on ? 1u : 0u;
    in.failw = obc->v.failw;
    for (i = 0u; i < GRO_MC_AXES; ++i) {
        in.igy[i] = obc->v.igy[i];
    }
    in.dw = gro_obc_wheels_dw(obc);
    gro_modecon_step(&obc->mc, &in);
    obc->acadmd = obc->mc.acadmd;
    obc->v.acadmdg = 0; /* R14: the ground request is consumed */
    if (obc->mc.out.entered != 0u) {
        apply_entry_flags(obc);
        gro_obc_thrust_mode_entry(obc); /* prefilter off in TMM / VCM (D-153) */
        gro_obc_wheels_mode_entry(obc); /* WHECON table, CMDWHE / CMDMAG, WHEINIT / MAGINIT */
    }
    send_mode_commands(obc);
}

/* ACSINT as MODECON set it on the last mode entry (GRO-5.2.4.6-R32: 512 ms in modes 1-5, 256 ms in 6-7). */
uint32_t gro_obc_acsint_ms(const gro_obc_t *obc)
{
    return (obc->mc.f.acsint_ms != 0u) ? (uint32_t)obc->mc.f.acsint_ms : 512u;
}

/* STARDAT alone (ATTEST did not run this cycle) on the FHST that gro_attmeas_stardat_alone_unit picks
 * (the OBC's FHST selection rules all live in gro_attmeas, D-075); returns the unit used or -1. */
static int run_stardat(gro_obc_t *obc)
{
    gro_stardat_input_t in;
    uint8_t usable[2];
    unsigned m;
    int unit;
    for (m = 0u; m < 2u; ++m) {
        usable[m] = (uint8_t)((obc->staravg.u[m].ivasd != 0u && obc->occult.ocstat[m] == 0u) ? 1u : 0u);
    }
    unit = gro_attmeas_stardat_alone_unit(usable, obc->stardat_last);
    if (unit < 0) {
        return -1;
    }
    m = (unsigned)unit;
    memset(&in, 0, sizeof(in));
    in.h[m] = obc->staravg.u[m].fhha;
    in.v[m] = obc->staravg.u[m].fhva;
    in.ts[m] = (double)obc->staravg.u[m].fht;
    in.is[m] = (double)obc->staravg.u[m].fhm;
    in.bes[0] = obc->mag.be[0];
    in.bes[1] = obc->mag.be[1];
    in.bes[2] = obc->mag.be[2];
    in.mds[0] = obc->mag.md[0];
    in.mds[1] = obc->mag.md[1];
    in.mds[2] = obc->mag.md[2];
    gro_stardat_step(&obc->stardat, &in, m);
    obc->stardat_last = (uint8_t)m;
    return unit;
}

/* ---------------------------------------------------------------- ATTEST (D-069) */

/* Table 5-3 inputs as the producing functions left them in this frame. An output its producer
 * does not hold as valid is handed over as NaN, which ATTEST saves as missing (and counts). */
static void attest_inputs(const gro_obc_t *obc, gro_attest_input_t *in)
{
    const double nan = (double)NAN;
    unsigned i;
    memset(in, 0, sizeof(*in));
    for (i = 0u; i < 2u; ++i) {
        const gro_staravg_unit_t *u = &obc->staravg.u[i];
        in->fhha[i] = u->fhha;
        in->fhva[i] = u->fhva;
        in->fhm[i] = u->fhm;
        in->fht[i] = u->fht;
        in->ivasd[i] = u->ivasd ? 1u : 0u;
        in->ocstat[i] = obc->occult.ocstat[i] ? 1u : 0u;
    }
    for (i = 0u; i < 4u; ++i) {
        in->epa[i] = obc->kin.valid ? obc->kin.epa[i] : nan;
    }
    for (i = 0u; i < 3u; ++i) {
        in->be[i] = obc->mag.be[i]; /* STARDAT's field correction: a stale field is still the best one */
        in->md[i] = obc->mag.md[i];
        in->grop[i] = obc->ephem.valid ? obc->ephem.grop[i] : nan;
        in->grov[i] = obc->ephem.valid ? obc->ephem.grov[i] : nan;
        in->si[i] = obc->ephem.valid ? obc->ephem.si[i] : nan;
        in->ve[i] = obc->ephem.valid ? obc->ephem.ve[i] : nan;
        in->w[i] = obc->gyro.rates_valid ? obc->gyro.w[i] : nan;
    }
    in->sunprs = (obc->fss.valid && obc->fss.sunprs) ? 1u : 0u;
    in->hn = obc->fss.hn ? 1u : 0u;
    in->ta = obc->fss.ta;
    in->tb = obc->fss.tb;
    in->tu = obc->sclk_valid ? obc->sclk_s : nan;
}

static void run_attest(gro_obc_t *obc)
{
    gro_attest_input_t in;
    gro_attmeas_input_t mi;
    gro_stardat_input_t sd;
    const gro_attest_saved_t *sv = &obc->att.saved;
    gro_attest_begin_t rc;
    unsigned i, j;

    attest_inputs(obc, &in);
    rc = gro_attest_begin(&obc->att, &in);
    obc->att_init = obc->att.init_done;
    if (obc->att.init_done) {
        gro_attmeas_reset(&obc->attm); /* NFAIL = 0, LSTID = 0, NFOV = NFOVO, FSS = 0 */
    }
    if (rc != GRO_ATTEST_RUN) {
        return;
    }
    memset(&mi, 0, sizeof(mi));
    memset(&sd, 0, sizeof(sd));
    for (i = 0u; i < 4u; ++i) {
        mi.sepa[i] = sv->sepa[i];
    }
    for (i = 0u; i < 3u; ++i) {
        mi.rxs[i] = sv->rxs[i];
        mi.vxs[i] = sv->vxs[i];
        mi.vexs[i] = sv->vexs[i];
        mi.wu[i] = sv->wu[i];
        mi.sixs[i] = sv->sixs[i];
        sd.bes[i] = sv->bes[i];
        sd.mds[i] = sv->mds[i];
        for (j = 0u; j < 3u; ++j) {
            mi.pm11[i][j] = obc->att.pm11[i + 3u * j]; /* column storage (gro_attest.h) */
        }
    }
    for (i = 0u; i < 2u; ++i) {
        mi.staru[i] = sv->staru[i];
        mi.ocstats[i] = sv->ocstats[i];
        sd.h[i] = sv->fhhas[i];
        sd.v[i] = sv->fhvas[i];
        sd.ts[i] = (double)sv->fhts[i];
        sd.is[i] = (double)sv->fhms[i];
    }
    mi.sunps = sv->sunps;
    mi.head = sv->head;
    mi.xpc = sv->xpc;
    mi.ypc = sv->ypc;
    mi.cmdbkt = obc->v.cmdbkt ? 1u : 0u;

    obc->att_ran = 1u;
    if (gro_attmeas_process(&obc->attm, &mi, &obc->stardat, &sd, &obc->attm_out) == GRO_ATTMEAS_OK &&
        obc->attm_out.vsd) {
        gro_attest_meas_t m;
        for (i = 0u; i < 6u; ++i) {
            m.h1[i] = obc->attm_out.h[0][i];
            m.h2[i] = obc->attm_out.h[1][i];
        }
        m.z1 = obc->attm_out.z[0];
        m.z2 = obc->attm_out.z[1];
        m.r1 = obc->attm_out.r[0];
        m.r2 = obc->attm_out.r[1];
        if (gro_attest_update(&obc->att, (gro_attest_sensor_t)obc->attm_out.sensor, &m) == GRO_ATTEST_UPD_BADMEAS) {
            gro_attest_end_nomeas(&obc->att);
        }
    } else {
        gro_attest_end_nomeas(&obc->att);
    }
    /* offset pointing (R27): a raised break-track request goes to the tracker now */
    for (i = 0u; i < 2u; ++i) {
        if (obc->attm.cbt[i].pending) {
            gro_obc_send_fhst_cmd(obc, i, 1u, obc->attm.cbt[i].h, obc->attm.cbt[i].v);
            gro_attmeas_cbt_ack(&obc->attm, i);
        }
    }
}

/* GYROCOMP then KININT, at the KININT rate (GRO-5.2.1.1.2-R1, GRO-5.2.3.2-R1..R3, K-9; D-069): the last
 * ATTEST update (SE1..6) enters KININT, a new drift estimate THETB goes to GYROCOMP at once. */
static void run_kinint(gro_obc_t *obc)
{
    gro_gyrocomp(&obc->gyro, gro_obc_acsint_ms(obc));
    if (obc->gyro.rates_valid) {
        double se[6];
        if (gro_attest_take(&obc->att, se)) { /* UPDATE = 1: SE1..6 for this KININT (R3) */
            (void)gro_kinint_set_estimate(&obc->kin, se, 1u);
        }
        (void)gro_kinint_step(&obc->kin, obc->gyro.theta, gro_obc_acsint_ms(obc));
        memcpy(obc->epa, obc->kin.epa, sizeof(obc->epa));
        if (obc->kin.thetb_changed) { /* K-9: the new drift compensation goes to GYROCOMP */
            (void)gro_gyro_set_bias(&obc->gyro, obc->kin.thetb);
            obc->thetb_updated = 1u;
        }
    }
}

/* STARAVG (GRO-5.2.1.6) and the break-track pulses to the trackers: CBT from STARAVG, or the rising edge
 * of the ground's C<i>BREAK (D-059). */
static void run_staravg(gro_obc_t *obc, uint32_t k)
{
    unsigned i;
    gro_staravg_step(&obc->staravg, obc->fhst_in, k / 2u);
    for (i = 0; i < 2u; ++i) {
        /* CBT (to the Truth Model): a break-track pulse from STARAVG or the ground (C1BREAK) */
        const uint8_t ground = (obc->v.cbt[i] && !obc->cbt_ground_prev[i]) ? 1u : 0u;
        obc->cbt_ground_prev[i] = obc->v.cbt[i] ? 1u : 0u;
        if (obc->staravg.u[i].cbt || ground) {
            gro_obc_send_fhst_cmd(obc, i, 1u, 0, 0);
        }
    }
}

/* ATTERR against the commanded attitude D = DCMD1..4 (modes 1-5) or THRUSTR's DTCP (modes 6, 7) with QOA
 * (GRO-5.2.3.3-R3; D-069, D-152). */
static void run_atterr(gro_obc_t *obc, uint8_t mode)
{
    double d[4];
    unsigned i;
    for (i = 0u; i < 4u; ++i) {
        d[i] = (double)obc->v.dcmd[i];
    }
    (void)gro_atterr_step(&obc->aerr, mode, d, gro_obc_thrust_dtcp(obc), obc->qoa, obc->epa);
}

/* Table 5-5 row f, due in minor frame k in ACAD mode `mode` (seed Sec 5.1, Table 5-5; D-059, D-069).
 * THRUSTR and LLTCON are in gro_obc_thrust.c, WHECON and MAGCON in gro_obc_wheels.c; the rows of HLTCON, ANTCON,
 * SAFECON do nothing yet. */
static void run_row(gro_obc_t *obc, enum gro_func f, uint8_t mode, uint32_t k)
{
    switch (f) {
    case GRO_F_MODECON:
        run_modecon(obc);
        break;
    case GRO_F_GYRODAT:
        gro_gyrod(&obc->gyro);
        break;
    case GRO_F_FSSPROC:
        gro_fss_step(&obc->fss, &obc->fss_in, obc->v.hn);
        break;
    case GRO_F_MAGPROC:
        gro_magproc_step(&obc->mag, &obc->mag_in);
        obc->mag_in.tam_fresh[0] = 0u;
        obc->mag_in.tam_fresh[1] = 0u;
        obc->mag_in.dpm_fresh = 0u;
        break;
    case GRO_F_MOMCOMP:
        gro_tacpro_step(&obc->tach, &obc->tach_in);
        obc->tach_in.fresh = 0u;
        break;
    case GRO_F_STARAVG:
        run_staravg(obc, k);
        break;
    case GRO_F_KININT:
        run_kinint(obc);
        break;
    case GRO_F_EPHEM:
        if (obc->sclk_valid) {
            gro_ephem_step(&obc->ephem, obc->sclk_s);
        }
        break;
    case GRO_F_ORIENT:
        if (obc->ephem.valid) {
            (void)gro_orient_step(&obc->orient, obc->epa, obc->qoa, obc->ephem.grop);
        }
        break;
    case GRO_F_OCCULT:
        if (obc->orient.valid) {
            (void)gro_occult_step(&obc->occult, obc->orient.geoaz_rad, obc->orient.geoel_rad, obc->ephem.grop);
        }
        break;
    case GRO_F_ATTEST:
        if (gro_attest_mode_runs((int32_t)mode)) {
            const uint32_t before = obc->stardat.n_computed;
            run_attest(obc); /* calls STARDAT for the FHSTs it tries */
            obc->los_fresh = (obc->stardat.n_computed != before) ? 1u : 0u;
        }
        break;
    case GRO_F_STARDAT:
        if (!obc->att_ran) {
            /* ATTEST off or without an attitude: STARDAT alone */
            obc->los_fresh = (run_stardat(obc) >= 0) ? 1u : 0u;
        }
        break;
    case GRO_F_ATTERR:
        run_atterr(obc, mode);
        break;
    case GRO_F_MAGCON:
        gro_obc_run_magcon(obc);
        break;
    case GRO_F_WHECON:
        gro_obc_run_whecon(obc);
        break;
    case GRO_F_THRUSTR:
        gro_obc_run_thrustr(obc);
        break;
    case GRO_F_LLTCON:
        gro_obc_run_lltcon(obc, mode);
        break;
    case GRO_F_HLTCON:
    case GRO_F_ANTCON:
    case GRO_F_SAFECON:
    case GRO_F_COUNT:
    default:
        break;
    }
}

/* One minor frame k (seed Sec 5.1, Table 5-5 note 4; D-059): the tick-k IRU sample, the command variables,
 * then every Table 5-5 row due in frame k in row order, each row's slot followed by the telemetry the
 * schedule puts there (gro_sched.h); MODECON runs in the current mode, the rows after it in the mode it
 * set. */
void gro_obc_cycle(gro_obc_t *obc, uint32_t k)
{
    uint8_t mode;
    int fi;
    obc->frame = k;
    obc->att_ran = 0u;
    obc->los_fresh = 0u;

    /* the tick-k IRU sample set (64 ms in the seed; the bus carries one set per 128 ms tick) */
    if (obc->iru_have_a && obc->iru_have_b) {
        gro_gyro_sample(&obc->gyro, &obc->iru);
    } else if (obc->iru_have_a || obc->iru_have_b) {
        obc->err.iru_partial++;
    }
    obc->iru_have_a = 0u;
    obc->iru_have_b = 0u;

    gro_obc_apply_variables(obc);

    mode = obc->acadmd;
    for (fi = 0; fi < (int)GRO_F_COUNT; ++fi) {
        const enum gro_func f = (enum gro_func)fi;
        if (gro_sched_due(f, mode, k)) {
            run_row(obc, f, mode, k);
        }
        if (f == GRO_F_MODECON) {
            mode = obc->acadmd;
        }
        gro_obc_tlm_slot(obc, f, mode, k);
    }
    gro_obc_tlm_slot(obc, GRO_F_COUNT, mode, k);
}

const fsw_node_ops_t GRO_OBC_OPS = {"gro_obc", gro_obc_rx, gro_obc_tx_pop};
