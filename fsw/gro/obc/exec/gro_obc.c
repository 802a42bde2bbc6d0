/*
 * gro_obc.c - the GRO OBC flight node: the executive (seed Sec 5.1, Table 5-5; D-059, D-069).
 *
 * One minor frame per STEP: the functions of Table 5-5 due in the frame, in row order (gro_sched.h), the
 * ATTEST wiring (Table 5-3 inputs, gro_attest + gro_attmeas) and the MODECON stand-in, each followed by
 * the telemetry that reports it. The node's other roles: bus receive gro_obc_rx.c, command variables and
 * the DBC patch gro_obc_cmds.c, telemetry packing and the transmit queue gro_obc_tlm.c (shared
 * declarations: gro_obc_priv.h). See gro_obc.h for the design.
 */
#include "gro_obc.h"

#include <math.h>
#include <string.h>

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
    obc->qoa[3] = 1.0; /* ACAD = observatory axes until a misalignment is loaded */
    memcpy(obc->epa, obc->kin.epa, sizeof(obc->epa));
    obc->acadmd = 0u;  /* GRO-5.2.4.6-R4: the first MODECON cycle enters SM */
    obc->stardat_last = 1u;
    gro_obc_tlm_init(obc);
    /* the variables the functions were initialised with are App. D's defaults: nothing to push */
    obc->applied = obc->v;
}

/* ---------------------------------------------------------------- executive */

/* Stand-in for MODECON until mode control exists: the first cycle enters SM with the SM entry
 * flags of Table 5-6 (GRO-5.2.4.6-R4, R19). */
static void modecon_minimal(gro_obc_t *obc)
{
    if (obc->acadmd == 0u) {
        obc->acadmd = 1u;
        gro_gyro_request_init(&obc->gyro);    /* GYRINIT = 1 */
        gro_gyro_request_fltinit(&obc->gyro); /* FLTINIT = 1 */
        gro_attest_request_init(&obc->att);    /* FLTINIT = 1 (ATTEST A-1) */
        gro_tacpro_request_init(&obc->tach);  /* MINIT = 1 */
        gro_staravg_mode_entry(&obc->staravg); /* ISTCNT = 0, STRAVG = 0 */
    }
}

static uint32_t acsint_ms(uint8_t mode)
{
    return (mode >= 6u) ? 256u : 512u; /* GRO-5.2.4.6-R32 */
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
static void run_kinint(gro_obc_t *obc, uint8_t mode)
{
    gro_gyrocomp(&obc->gyro, acsint_ms(mode));
    if (obc->gyro.rates_valid) {
        double se[6];
        if (gro_attest_take(&obc->att, se)) { /* UPDATE = 1: SE1..6 for this KININT (R3) */
            (void)gro_kinint_set_estimate(&obc->kin, se, 1u);
        }
        (void)gro_kinint_step(&obc->kin, obc->gyro.theta, acsint_ms(mode));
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

/* ATTERR against the commanded attitude D = DCMD1..4 with QOA (GRO-5.2.3.3; D-069). */
static void run_atterr(gro_obc_t *obc, uint8_t mode)
{
    double d[4];
    unsigned i;
    for (i = 0u; i < 4u; ++i) {
        d[i] = (double)obc->v.dcmd[i];
    }
    (void)gro_atterr_step(&obc->aerr, mode, d, NULL, obc->qoa, obc->epa);
}

/* Table 5-5 row f, due in minor frame k in ACAD mode `mode` (seed Sec 5.1, Table 5-5; D-059, D-069).
 * Rows of later issues (THRUSTR, HLTCON, LLTCON, MAGCON, ANTCON, WHECON, SAFECON) do nothing yet. */
static void run_row(gro_obc_t *obc, enum gro_func f, uint8_t mode, uint32_t k)
{
    switch (f) {
    case GRO_F_MODECON:
        modecon_minimal(obc);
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
        run_kinint(obc, mode);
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
    case GRO_F_THRUSTR:
    case GRO_F_HLTCON:
    case GRO_F_LLTCON:
    case GRO_F_MAGCON:
    case GRO_F_ANTCON:
    case GRO_F_WHECON:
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
