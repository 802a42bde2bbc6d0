/*
 * gro_obc.c - the GRO OBC flight node: bus I/O, executive, command handling, telemetry.
 * See gro_obc.h for the design (D-059). The functions themselves live in their own files.
 */
#include "gro_obc.h"

#include <math.h>
#include <string.h>

#include "gro_icd.h"
#include "gro_obc_version.h"
#include "gro_sched.h"
#include "gro_vec.h"

/* ---------------------------------------------------------------- small helpers */

static uint16_t sat_u16(uint32_t v)
{
    return (v > 65535u) ? (uint16_t)65535u : (uint16_t)v;
}

static uint8_t sat_u8(uint32_t v)
{
    return (v > 255u) ? (uint8_t)255u : (uint8_t)v;
}

/* value / lsb rounded and clamped to a signed field of `bits` bits; NaN -> 0 */
static int32_t to_sbits(double value, double lsb, unsigned bits)
{
    const double hi = ldexp(1.0, (int)bits - 1) - 1.0;
    const double lo = -ldexp(1.0, (int)bits - 1);
    double r;
    if (!isfinite(value) || !(lsb > 0.0)) {
        return 0;
    }
    r = floor(value / lsb + 0.5);
    if (r > hi) {
        r = hi;
    }
    if (r < lo) {
        r = lo;
    }
    return (int32_t)r;
}

/* value / lsb rounded and clamped to an unsigned field of `bits` bits; NaN -> 0 */
static uint32_t to_ubits(double value, double lsb, unsigned bits)
{
    const double hi = ldexp(1.0, (int)bits) - 1.0;
    double r;
    if (!isfinite(value) || !(lsb > 0.0)) {
        return 0u;
    }
    r = floor(value / lsb + 0.5);
    if (r > hi) {
        r = hi;
    }
    if (r < 0.0) {
        r = 0.0;
    }
    return (uint32_t)r;
}

static void tx_push(gro_obc_t *obc, uint32_t id, const uint8_t *data, int len)
{
    fsw_can_frame_t *f;
    if (len < 0 || len > (int)FSW_CAN_MAX_DLC) {
        return;
    }
    if (obc->tx_count >= GRO_OBC_TXQ_LEN) {
        obc->tx_dropped++;
        return;
    }
    f = &obc->txq[(obc->tx_head + obc->tx_count) % GRO_OBC_TXQ_LEN];
    f->id = id;
    f->dlc = (uint8_t)len;
    memset(f->data, 0, sizeof(f->data));
    memcpy(f->data, data, (size_t)len);
    obc->tx_count++;
}

static uint8_t flag01(gro_obc_t *obc, uint8_t v)
{
    if (v > 1u) {
        obc->err.bad_flags++;
        return 0u;
    }
    return v;
}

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
         * 1 sigma per sample (Sec 1.2.1.1) / sqrt(4) = 5 arcsec near the centre, and 7.5 arcsec for
         * the digest's 15 arcsec outer zone (D-069; the module defaults are the digest's per-sample
         * values). */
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
    /* the variables the functions were initialised with are App. D's defaults: nothing to push */
    obc->applied = obc->v;
}

/* ---------------------------------------------------------------- receive */

static void rx_iru_a(gro_obc_t *obc, const uint8_t *d, uint8_t n)
{
    struct gro_icd_iru_a_t m;
    (void)gro_icd_iru_a_unpack(&m, d, n);
    /* channel map (gro.dbc IRU_A): ch1 XA, ch2 XB, ch3 YA, ch4 YB */
    obc->iru.ng[0][0] = m.iru_ch1;
    obc->iru.ng[0][1] = m.iru_ch2;
    obc->iru.ng[1][0] = m.iru_ch3;
    obc->iru.ng[1][1] = m.iru_ch4;
    obc->iru_have_a = 1u;
}

static void rx_iru_b(gro_obc_t *obc, const uint8_t *d, uint8_t n)
{
    struct gro_icd_iru_b_t m;
    (void)gro_icd_iru_b_unpack(&m, d, n);
    obc->iru.ng[2][0] = m.iru_ch5; /* ZA */
    obc->iru.ng[2][1] = m.iru_ch6; /* ZB */
    obc->iru.low_range[0] = flag01(obc, m.iru_low_g1) ? GRO_SENSTA_LOW : GRO_SENSTA_HIGH;
    obc->iru.low_range[1] = flag01(obc, m.iru_low_g2) ? GRO_SENSTA_LOW : GRO_SENSTA_HIGH;
    obc->iru.low_range[2] = flag01(obc, m.iru_low_g3) ? GRO_SENSTA_LOW : GRO_SENSTA_HIGH;
    obc->iru.power[0] = flag01(obc, m.iru_pwr_g1);
    obc->iru.power[1] = flag01(obc, m.iru_pwr_g2);
    obc->iru.power[2] = flag01(obc, m.iru_pwr_g3);
    obc->iru.valid = flag01(obc, m.iru_valid);
    obc->iru_have_b = 1u;
}

static void rx_tach(gro_obc_t *obc, const uint8_t *d, uint8_t n)
{
    struct gro_icd_tach_t m;
    (void)gro_icd_tach_unpack(&m, d, n);
    obc->tach_in.count[0] = m.tach1_count;
    obc->tach_in.count[1] = m.tach2_count;
    obc->tach_in.count[2] = m.tach3_count;
    obc->tach_in.count[3] = m.tach4_count;
    obc->tach_in.rw_on[0] = flag01(obc, m.tach1_rwon);
    obc->tach_in.rw_on[1] = flag01(obc, m.tach2_rwon);
    obc->tach_in.rw_on[2] = flag01(obc, m.tach3_rwon);
    obc->tach_in.rw_on[3] = flag01(obc, m.tach4_rwon);
    obc->tach_in.fresh = 1u;
}

static void rx_fss(gro_obc_t *obc, const uint8_t *d, uint8_t n)
{
    struct gro_icd_fss_t m;
    (void)gro_icd_fss_unpack(&m, d, n);
    obc->fss_in.alpha[0] = m.fss_h1_alpha;
    obc->fss_in.beta[0] = m.fss_h1_beta;
    obc->fss_in.prs[0] = flag01(obc, m.fss_h1_prs);
    obc->fss_in.alpha[1] = m.fss_h2_alpha;
    obc->fss_in.beta[1] = m.fss_h2_beta;
    obc->fss_in.prs[1] = flag01(obc, m.fss_h2_prs);
}

static void rx_tam(gro_obc_t *obc, unsigned unit, const uint8_t *d, uint8_t n)
{
    if (unit == 0u) {
        struct gro_icd_tam1_t m;
        (void)gro_icd_tam1_unpack(&m, d, n);
        obc->mag_in.tam[0][0] = m.tam1_x;
        obc->mag_in.tam[0][1] = m.tam1_y;
        obc->mag_in.tam[0][2] = m.tam1_z;
        obc->mag_in.tam_on[0] = m.tam1_on;
        obc->mag_in.tam_sat[0][0] = m.tam1_sat_x;
        obc->mag_in.tam_sat[0][1] = m.tam1_sat_y;
        obc->mag_in.tam_sat[0][2] = m.tam1_sat_z;
    } else {
        struct gro_icd_tam2_t m;
        (void)gro_icd_tam2_unpack(&m, d, n);
        obc->mag_in.tam[1][0] = m.tam2_x;
        obc->mag_in.tam[1][1] = m.tam2_y;
        obc->mag_in.tam[1][2] = m.tam2_z;
        obc->mag_in.tam_on[1] = m.tam2_on;
        obc->mag_in.tam_sat[1][0] = m.tam2_sat_x;
        obc->mag_in.tam_sat[1][1] = m.tam2_sat_y;
        obc->mag_in.tam_sat[1][2] = m.tam2_sat_z;
    }
    obc->mag_in.tam_fresh[unit] = 1u; /* flags are range-checked by MAGPROC itself */
}

static void rx_dpm(gro_obc_t *obc, const uint8_t *d, uint8_t n)
{
    struct gro_icd_mta_dpm_t m;
    (void)gro_icd_mta_dpm_unpack(&m, d, n);
    obc->mag_in.dpm[0] = m.dpm_x;
    obc->mag_in.dpm[1] = m.dpm_y;
    obc->mag_in.dpm[2] = m.dpm_z;
    obc->mag_in.dpm_side = m.dpm_tde_side;
    obc->mag_in.dpm_fresh = 1u;
}

static void rx_fhst(gro_obc_t *obc, unsigned unit, const uint8_t *d, uint8_t n)
{
    gro_staravg_input_t *in = &obc->fhst_in[unit];
    if (unit == 0u) {
        struct gro_icd_fhst1_t m;
        (void)gro_icd_fhst1_unpack(&m, d, n);
        in->h = m.fhst1_h;
        in->v = m.fhst1_v;
        in->mag = m.fhst1_mag;
        in->temp = m.fhst1_temp;
        in->star = flag01(obc, m.fhst1_star);
    } else {
        struct gro_icd_fhst2_t m;
        (void)gro_icd_fhst2_unpack(&m, d, n);
        in->h = m.fhst2_h;
        in->v = m.fhst2_v;
        in->mag = m.fhst2_mag;
        in->temp = m.fhst2_temp;
        in->star = flag01(obc, m.fhst2_star);
    }
}

static void rx_sclk(gro_obc_t *obc, const uint8_t *d, uint8_t n)
{
    struct gro_icd_sclk_t m;
    (void)gro_icd_sclk_unpack(&m, d, n);
    if (flag01(obc, m.sclk_valid) == 0u) {
        obc->err.sclk_invalid++;
        obc->sclk_valid = 0u;
        return;
    }
    obc->sclk_s = (double)m.sclk_s + ldexp((double)m.sclk_frac, -16);
    obc->sclk_valid = 1u;
}

/* ---------------------------------------------------------------- commands */

static void send_ack(gro_obc_t *obc)
{
    uint8_t buf[8];
    struct gro_icd_obc_cmd_ack_t a;
    a.ack_opcode = obc->cmd.ack.opcode;
    a.ack_seq = obc->cmd.ack.seq;
    a.ack_status = obc->cmd.ack.status;
    a.ack_value = obc->cmd.ack.value_bits;
    tx_push(obc, GRO_ICD_OBC_CMD_ACK_FRAME_ID, buf, gro_icd_obc_cmd_ack_pack(buf, &a, sizeof(buf)));
    obc->cmd_ack_sent = obc->cmd.ack_count;
}

/* GRO-D-R7: every GND_CMD frame, whatever its length, is decoded and acknowledged. */
static void rx_command(gro_obc_t *obc, const fsw_can_frame_t *frame)
{
    (void)gro_cmd_apply(&obc->cmd, &obc->v, frame->data, frame->dlc);
    if (obc->cmd.ack_count != obc->cmd_ack_sent) {
        send_ack(obc);
    }
}

/* ATTEST / ATTERR command variables (D-069). Loads go through the modules' validated loads; a
 * refused one leaves the active tables unchanged and is counted in err.att_load_rejected. */
static void load_attest_cfg(gro_obc_t *obc, const gro_attest_cfg_t *ca, const gro_attmeas_cfg_t *cm)
{
    if (gro_attest_cfg_check(ca) != GRO_ATTEST_CFG_OK || gro_attmeas_cfg_check(cm) != GRO_ATTMEAS_CFG_OK) {
        obc->err.att_load_rejected++;
        return;
    }
    (void)gro_attest_load(&obc->att, ca);
    (void)gro_attmeas_load(&obc->attm, cm);
}

static void apply_attest_variables(gro_obc_t *obc)
{
    gro_cmd_vars_t *v = &obc->v;
    const gro_cmd_vars_t *a = &obc->applied;
    gro_attest_cfg_t ca = obc->att.cfg;
    gro_attmeas_cfg_t cm = obc->attm.cfg;
    int change = 0;
    unsigned i;
    for (i = 0u; i < 3u; ++i) {
        /* App. D VG/VR: 0 (the App. D value) keeps the ATTEST default; a commanded value is loaded */
        if (memcmp(&v->vg[i], &a->vg[i], sizeof(float)) != 0) {
            ca.vg[i] = (v->vg[i] > 0.0f) ? (double)v->vg[i] : GRO_ATTEST_VG_DEFAULT;
            change = 1;
        }
        if (memcmp(&v->vr[i], &a->vr[i], sizeof(float)) != 0) {
            ca.vr[i] = (v->vr[i] > 0.0f) ? (double)v->vr[i] : GRO_ATTEST_VR_DEFAULT;
            change = 1;
        }
        if (memcmp(&v->pm11[4u * i], &a->pm11[4u * i], sizeof(float)) != 0) { /* PM111, PM115, PM119: diagonal override */
            if (gro_attest_set_pm11_diag(&obc->att, i, (double)v->pm11[4u * i]) != 0) {
                obc->err.att_load_rejected++;
            }
        }
    }
    if (v->aeoff != a->aeoff) {
        ca.aeoff = v->aeoff ? 1u : 0u;
        change = 1;
    }
    if (memcmp(v->att_st, a->att_st, sizeof(v->att_st)) != 0) {
        for (i = 0u; i < 4u; ++i) {
            ca.st[i] = v->att_st[i];
            cm.st[i] = v->att_st[i]; /* the two modules always share ST1..ST4 */
        }
        change = 1;
    }
    if (v->att_load_pend) {
        ca.pa0 = v->att_dbc[0];
        ca.pg0 = v->att_dbc[1];
        ca.tpsnom = v->att_dbc[2];
        ca.tpd = v->att_dbc[3];
        ca.tpmax = v->att_dbc[4];
        cm.rl = v->att_dbc[5];
        cm.ru = v->att_dbc[6];
        cm.rlm = v->att_dbc[7];
        cm.ks = v->att_dbc[8];
        cm.vlow = v->att_dbc[9];
        cm.vhigh = v->att_dbc[10];
        cm.rf = v->att_dbc[11];
        cm.tmd = v->att_dbc[12];
        cm.scp11i = v->att_int[0];
        cm.nfalim = (uint8_t)((v->att_int[1] >= 0 && v->att_int[1] <= 255) ? v->att_int[1] : 255);
        v->att_load_pend = false;
        change = 1;
    }
    if (change) {
        load_attest_cfg(obc, &ca, &cm);
    }
    if (v->att_init_pend) {
        gro_attest_request_init(&obc->att); /* FLTINIT = 1 */
        v->att_init_pend = false;
    }
}

/* Generic DBC patch (App. D additions DBCSEL, DBCPATCH; D-070): the ATTEST DBCs that have no command of
 * their own. A patch changes one item in a copy of the active tables, which are loaded only if the whole
 * set validates (gro_attest_cfg_check, gro_attmeas_cfg_check); a refused patch is counted in
 * err.att_load_rejected, an id no module owns in err.dbc_patch_unknown. Integer items must be integral.
 * The FSS head axes stay ROM (one component at a time cannot keep the triad orthonormal). */
static int patch_int(double x, double lo, double hi, int32_t *out)
{
    if (!isfinite(x) || x < lo || x > hi || floor(x) < x) {
        return 0;
    }
    *out = (int32_t)x;
    return 1;
}

static void apply_dbc_patch(gro_obc_t *obc)
{
    gro_cmd_vars_t *v = &obc->v;
    gro_attest_cfg_t ca = obc->att.cfg;
    gro_attmeas_cfg_t cm = obc->attm.cfg;
    const int32_t id = v->dbc_patch_id;
    const double x = (double)v->dbc_patch_value;
    int32_t n = 0;
    int ok = 1;
    v->dbc_patch_pend = false;
    if (id == GRO_OBC_PATCH_CI) {
        cm.ci = x;
    } else if (id == GRO_OBC_PATCH_RSN) {
        cm.rsn = x;
    } else if (id == GRO_OBC_PATCH_XPC_LO) {
        cm.xpc_lo = x;
    } else if (id == GRO_OBC_PATCH_XPC_HI) {
        cm.xpc_hi = x;
    } else if (id == GRO_OBC_PATCH_YPC_LO) {
        cm.ypc_lo = x;
    } else if (id == GRO_OBC_PATCH_YPC_HI) {
        cm.ypc_hi = x;
    } else if (id == GRO_OBC_PATCH_NCAMAX) {
        ok = patch_int(x, 1.0, (double)GRO_STAR_TABLE_N, &n); /* the ROM catalogue's length */
        cm.ncamax = (uint32_t)n;
    } else if (id == GRO_OBC_PATCH_TFMOD) {
        ca.tfmod = x;
    } else if (id >= GRO_OBC_PATCH_MAXFOV && id < GRO_OBC_PATCH_MAXFOV + 2) {
        ok = patch_int(x, 1.0, (double)GRO_ATTMEAS_NFOV, &n);
        cm.maxfov[id - GRO_OBC_PATCH_MAXFOV] = (uint8_t)n;
        ca.maxfov[id - GRO_OBC_PATCH_MAXFOV] = (uint8_t)n;
    } else if (id >= GRO_OBC_PATCH_NFOVO && id < GRO_OBC_PATCH_NFOVO + 2) {
        ok = patch_int(x, 1.0, (double)GRO_ATTMEAS_NFOV, &n);
        cm.nfovo[id - GRO_OBC_PATCH_NFOVO] = (uint8_t)n;
        ca.nfovo[id - GRO_OBC_PATCH_NFOVO] = (uint8_t)n;
    } else if (id >= GRO_OBC_PATCH_OVRFOV && id < GRO_OBC_PATCH_OVRFOV + 2) {
        ok = patch_int(x, 0.0, 1.0, &n);
        cm.ovrfov[id - GRO_OBC_PATCH_OVRFOV] = (uint8_t)n;
    } else if (id >= GRO_OBC_PATCH_TFSCAN && id < GRO_OBC_PATCH_TFSCAN + 2) {
        ok = patch_int(x, 0.0, 1.0, &n);
        cm.tfscan[id - GRO_OBC_PATCH_TFSCAN] = (uint8_t)n;
    } else if (id >= GRO_OBC_PATCH_HRFOV && id < GRO_OBC_PATCH_HRFOV + 2 * GRO_ATTMEAS_NFOV) {
        const int32_t k = id - GRO_OBC_PATCH_HRFOV;
        ok = patch_int(x, -(double)GRO_ATTMEAS_MAX_RFOV, (double)GRO_ATTMEAS_MAX_RFOV, &n);
        cm.hrfov[k / GRO_ATTMEAS_NFOV][k % GRO_ATTMEAS_NFOV] = (int16_t)n;
    } else if (id >= GRO_OBC_PATCH_VRFOV && id < GRO_OBC_PATCH_VRFOV + 2 * GRO_ATTMEAS_NFOV) {
        const int32_t k = id - GRO_OBC_PATCH_VRFOV;
        ok = patch_int(x, -(double)GRO_ATTMEAS_MAX_RFOV, (double)GRO_ATTMEAS_MAX_RFOV, &n);
        cm.vrfov[k / GRO_ATTMEAS_NFOV][k % GRO_ATTMEAS_NFOV] = (int16_t)n;
    } else {
        obc->err.dbc_patch_unknown++;
        return;
    }
    if (!ok) {
        obc->err.att_load_rejected++;
        return;
    }
    load_attest_cfg(obc, &ca, &cm);
}

/* Push command variables that changed since the last cycle into the functions. Each push goes
 * through the function's own validated setter; a refused push is counted there. */
static void apply_variables(gro_obc_t *obc)
{
    gro_cmd_vars_t *v = &obc->v;
    gro_cmd_vars_t *a = &obc->applied;
    int i;
    for (i = 0; i < 3; ++i) {
        if (v->igy[i] != a->igy[i]) {
            /* another channel has another drift: ATTEST re-learns this axis' drift (D-069) */
            if (gro_gyro_set_channel(&obc->gyro, i, v->igy[i]) == 0) {
                (void)gro_attest_reset_bias_axis(&obc->att, (unsigned)i);
            }
        }
    }
    apply_attest_variables(obc);
    if (memcmp(v->dinit, a->dinit, sizeof(v->dinit)) != 0) { /* a Q1..Q4 command arrived */
        /* Q1..Q4 load the attitude estimate; a non-unit set is refused and counted by KININT */
        (void)gro_kinint_set_attitude_f(&obc->kin, v->dinit);
        memcpy(obc->epa, obc->kin.epa, sizeof(obc->epa));
    }
    if (v->fltron != a->fltron) {
        (void)gro_gyro_set_prefilter(&obc->gyro, v->fltron ? 1u : 0u);
    }
    if (v->selmag != a->selmag || v->magfig != a->magfig) {
        (void)gro_magproc_select(&obc->mag, (uint8_t)v->selmag, (uint8_t)v->magfig);
    }
    if (v->b0 != a->b0 || v->m0 != a->m0) {
        gro_magproc_config_t c = obc->mag.cfg;
        c.b0 = v->b0;
        c.m0 = v->m0;
        (void)gro_magproc_load_config(&obc->mag, &c);
    }
    if (v->dbc_patch_pend) {
        apply_dbc_patch(obc);
    }
    if (v->eph_load_pend) {
        /* EPHLOAD: commit the staged element set (D-059); gro_ephem_load validates it */
        gro_ephem_set_t set;
        set.el.a_km = v->eph_el[0];
        set.el.e = v->eph_el[1];
        set.el.i_rad = v->eph_el[2];
        set.el.raan_rad = v->eph_el[3];
        set.el.argp_rad = v->eph_el[4];
        set.el.m0_rad = v->eph_el[5];
        set.el.epoch_s = v->eph_el[6];
        set.opts = (v->eph_body == GRO_EPHEM_GRO) ? (unsigned)GRO_FASTOX_OPT_J2 : 0u;
        if (gro_ephem_load(&obc->ephem, v->eph_body, &set) != GRO_APPC_OK) {
            obc->err.eph_load_rejected++;
        }
        v->eph_load_pend = false;
    }
    *a = *v;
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

/* STARDAT on the tracker with a valid average that waited longest (ATTEST's selection rule,
 * GRO-5.2.3 later); returns the unit used or -1. */
static int run_stardat(gro_obc_t *obc)
{
    gro_stardat_input_t in;
    unsigned first = (obc->stardat_last == 0u) ? 1u : 0u;
    unsigned k;
    memset(&in, 0, sizeof(in));
    for (k = 0; k < 2u; ++k) {
        const unsigned m = (first + k) % 2u;
        const gro_staravg_unit_t *u = &obc->staravg.u[m];
        if (u->ivasd == 0u || obc->occult.ocstat[m] != 0u) {
            continue;
        }
        in.h[m] = u->fhha;
        in.v[m] = u->fhva;
        in.ts[m] = (double)u->fht;
        in.is[m] = (double)u->fhm;
        in.bes[0] = obc->mag.be[0];
        in.bes[1] = obc->mag.be[1];
        in.bes[2] = obc->mag.be[2];
        in.mds[0] = obc->mag.md[0];
        in.mds[1] = obc->mag.md[1];
        in.mds[2] = obc->mag.md[2];
        gro_stardat_step(&obc->stardat, &in, m);
        obc->stardat_last = (uint8_t)m;
        return (int)m;
    }
    return -1;
}

static void send_fhst_cmd(gro_obc_t *obc, unsigned unit, uint8_t brk, int16_t rfov_h, int16_t rfov_v)
{
    uint8_t buf[8];
    struct gro_icd_obc_fhst1_cmd_t c; /* FHST2_CMD has the same layout */
    memset(&c, 0, sizeof(c));
    obc->fhst_cmd_seq[unit] = (uint8_t)(obc->fhst_cmd_seq[unit] + 1u);
    c.fhst_seq = obc->fhst_cmd_seq[unit];
    c.break_track = brk;
    /* ATTEST offset pointing (R27): a non-zero HRFOV/VRFOV searches the 1.5 deg RFOV there; (0, 0),
     * the first entry, is the normal whole-field search (D-069) */
    c.offset_mode = (rfov_h != 0 || rfov_v != 0) ? 1u : 0u;
    c.shutter_open = obc->v.scshut[unit] ? 1u : 0u;
    c.fhst_power = 1u;
    c.scthres = (uint8_t)((obc->v.scthres[unit] >= 0 && obc->v.scthres[unit] <= 3) ? obc->v.scthres[unit] : 0);
    c.rfov_h = rfov_h;
    c.rfov_v = rfov_v;
    if (unit == 0u) {
        tx_push(obc, GRO_ICD_OBC_FHST1_CMD_FRAME_ID, buf, gro_icd_obc_fhst1_cmd_pack(buf, &c, sizeof(buf)));
    } else {
        struct gro_icd_obc_fhst2_cmd_t c2;
        memcpy(&c2, &c, sizeof(c2));
        tx_push(obc, GRO_ICD_OBC_FHST2_CMD_FRAME_ID, buf, gro_icd_obc_fhst2_cmd_pack(buf, &c2, sizeof(buf)));
    }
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
            send_fhst_cmd(obc, i, 1u, obc->attm.cbt[i].h, obc->attm.cbt[i].v);
            gro_attmeas_cbt_ack(&obc->attm, i);
        }
    }
}

/* ---------------------------------------------------------------- telemetry */

static void tlm_rate(gro_obc_t *obc)
{
    uint8_t buf[8];
    struct gro_icd_obc_tlm_rate_t m;
    m.w_x = to_sbits(obc->gyro.w[0], 1e-7, 21);
    m.w_y = to_sbits(obc->gyro.w[1], 1e-7, 21);
    m.w_z = to_sbits(obc->gyro.w[2], 1e-7, 21);
    m.w_valid = obc->gyro.rates_valid ? 1u : 0u;
    tx_push(obc, GRO_ICD_OBC_TLM_RATE_FRAME_ID, buf, gro_icd_obc_tlm_rate_pack(buf, &m, sizeof(buf)));
}

static void tlm_att(gro_obc_t *obc)
{
    uint8_t buf[8];
    struct gro_icd_obc_tlm_att_t m;
    m.epa1 = to_sbits(obc->epa[0], 1e-6, 21);
    m.epa2 = to_sbits(obc->epa[1], 1e-6, 21);
    m.epa3 = to_sbits(obc->epa[2], 1e-6, 21);
    m.epa_valid = obc->gyro.rates_valid ? 1u : 0u;
    tx_push(obc, GRO_ICD_OBC_TLM_ATT_FRAME_ID, buf, gro_icd_obc_tlm_att_pack(buf, &m, sizeof(buf)));
}

static void tlm_sun(gro_obc_t *obc)
{
    uint8_t buf[8];
    struct gro_icd_obc_tlm_sun_t m;
    m.fss_ta = to_sbits(obc->fss.ta, 1e-7, 24);
    m.fss_tb = to_sbits(obc->fss.tb, 1e-7, 24);
    m.fss_hn = obc->fss.hn ? 1u : 0u;
    m.fss_sunprs = obc->fss.sunprs ? 1u : 0u;
    m.fss_valid = obc->fss.valid ? 1u : 0u;
    m.fss_computed = (uint8_t)(obc->fss.n_computed & 0xFFu);
    tx_push(obc, GRO_ICD_OBC_TLM_SUN_FRAME_ID, buf, gro_icd_obc_tlm_sun_pack(buf, &m, sizeof(buf)));
}

static void tlm_field_wheel(gro_obc_t *obc)
{
    uint8_t buf[8];
    struct gro_icd_obc_tlm_field_t f;
    struct gro_icd_obc_tlm_wheel_t w;
    f.be_x = to_sbits(obc->mag.be[0], 1e-6, 20);
    f.be_y = to_sbits(obc->mag.be[1], 1e-6, 20);
    f.be_z = to_sbits(obc->mag.be[2], 1e-6, 20);
    f.be_valid = obc->mag.be_valid ? 1u : 0u;
    f.be_selmag = (uint8_t)(obc->mag.cfg.selmag & 3u);
    f.be_magfig = (uint8_t)(obc->mag.cfg.magfig & 1u);
    tx_push(obc, GRO_ICD_OBC_TLM_FIELD_FRAME_ID, buf, gro_icd_obc_tlm_field_pack(buf, &f, sizeof(buf)));
    w.hw1 = (int16_t)to_sbits(obc->tach.hw_nms[0], 0.02, 16);
    w.hw2 = (int16_t)to_sbits(obc->tach.hw_nms[1], 0.02, 16);
    w.hw3 = (int16_t)to_sbits(obc->tach.hw_nms[2], 0.02, 16);
    w.hw4 = (int16_t)to_sbits(obc->tach.hw_nms[3], 0.02, 16);
    tx_push(obc, GRO_ICD_OBC_TLM_WHEEL_FRAME_ID, buf, gro_icd_obc_tlm_wheel_pack(buf, &w, sizeof(buf)));
}

static void tlm_star(gro_obc_t *obc)
{
    uint8_t buf[8];
    unsigned i;
    for (i = 0; i < 2u; ++i) {
        const gro_staravg_unit_t *u = &obc->staravg.u[i];
        struct gro_icd_obc_tlm_star1_t m;
        m.star1_fhha = (int16_t)to_sbits(u->fhha, 0.25, 16);
        m.star1_fhva = (int16_t)to_sbits(u->fhva, 0.25, 16);
        m.star1_fhm = u->fhm;
        m.star1_ivasd = u->ivasd ? 1u : 0u;
        m.star1_cbt = u->cbt ? 1u : 0u;
        m.star1_tfscan = u->tfscan ? 1u : 0u;
        m.star1_ocstat = obc->occult.ocstat[i] ? 1u : 0u;
        m.star1_istcnt = sat_u8(u->istcnt);
        if (i == 0u) {
            tx_push(obc, GRO_ICD_OBC_TLM_STAR1_FRAME_ID, buf, gro_icd_obc_tlm_star1_pack(buf, &m, sizeof(buf)));
        } else {
            struct gro_icd_obc_tlm_star2_t m2;
            memcpy(&m2, &m, sizeof(m2)); /* identical layout (gro.dbc) */
            tx_push(obc, GRO_ICD_OBC_TLM_STAR2_FRAME_ID, buf, gro_icd_obc_tlm_star2_pack(buf, &m2, sizeof(buf)));
        }
    }
}

/* fresh = 1 when STARDAT ran on a valid average in this cycle: the line of sight is then this cycle's */
static void tlm_los(gro_obc_t *obc, int fresh)
{
    uint8_t buf[8];
    struct gro_icd_obc_tlm_los_t m;
    m.los_xsc = to_sbits(obc->stardat.xsc, 1e-8, 24);
    m.los_ysc = to_sbits(obc->stardat.ysc, 1e-8, 24);
    m.los_fhst = obc->stardat.fhst ? 1u : 0u;
    m.los_valid = (fresh && obc->stardat.valid) ? 1u : 0u;
    m.los_is = (int16_t)to_sbits(obc->stardat.is, 1.0, 14);
    tx_push(obc, GRO_ICD_OBC_TLM_LOS_FRAME_ID, buf, gro_icd_obc_tlm_los_pack(buf, &m, sizeof(buf)));
}

static void tlm_support(gro_obc_t *obc)
{
    uint8_t buf[8];
    struct gro_icd_obc_tlm_pos_t p;
    struct gro_icd_obc_tlm_tdre_t e;
    struct gro_icd_obc_tlm_tdrw_t w;
    struct gro_icd_obc_tlm_orient_t o;
    struct gro_icd_obc_tlm_occult_t c;
    const double km = 1000.0;
    p.grop_x = to_sbits(obc->ephem.grop[0] * km, 10.0, 21);
    p.grop_y = to_sbits(obc->ephem.grop[1] * km, 10.0, 21);
    p.grop_z = to_sbits(obc->ephem.grop[2] * km, 10.0, 21);
    p.grop_valid = obc->ephem.valid ? 1u : 0u;
    tx_push(obc, GRO_ICD_OBC_TLM_POS_FRAME_ID, buf, gro_icd_obc_tlm_pos_pack(buf, &p, sizeof(buf)));
    e.tdrep_x = to_sbits(obc->ephem.tdrep[0] * km, 50.0, 21);
    e.tdrep_y = to_sbits(obc->ephem.tdrep[1] * km, 50.0, 21);
    e.tdrep_z = to_sbits(obc->ephem.tdrep[2] * km, 50.0, 21);
    tx_push(obc, GRO_ICD_OBC_TLM_TDRE_FRAME_ID, buf, gro_icd_obc_tlm_tdre_pack(buf, &e, sizeof(buf)));
    w.tdrwp_x = to_sbits(obc->ephem.tdrwp[0] * km, 50.0, 21);
    w.tdrwp_y = to_sbits(obc->ephem.tdrwp[1] * km, 50.0, 21);
    w.tdrwp_z = to_sbits(obc->ephem.tdrwp[2] * km, 50.0, 21);
    tx_push(obc, GRO_ICD_OBC_TLM_TDRW_FRAME_ID, buf, gro_icd_obc_tlm_tdrw_pack(buf, &w, sizeof(buf)));
    o.geoaz = obc->orient.geoaz_cnt; /* GRO-5.2.2.2-R6: LSB 1e-4 rad */
    o.geoel = obc->orient.geoel_cnt;
    o.ra_z = (uint16_t)to_ubits(obc->orient.ra_z_rad, 1e-4, 16);
    o.dec_z = (int16_t)to_sbits(obc->orient.dec_z_rad, 1e-4, 16);
    tx_push(obc, GRO_ICD_OBC_TLM_ORIENT_FRAME_ID, buf, gro_icd_obc_tlm_orient_pack(buf, &o, sizeof(buf)));
    c.ra_x = (uint16_t)to_ubits(obc->orient.ra_x_rad, 1e-4, 16);
    c.dec_x = (int16_t)to_sbits(obc->orient.dec_x_rad, 1e-4, 16);
    c.eang = (uint16_t)to_ubits(obc->occult.eang_rad, 1e-4, 16);
    c.ocstat1 = obc->occult.ocstat[0] ? 1u : 0u;
    c.ocstat2 = obc->occult.ocstat[1] ? 1u : 0u;
    c.orient_valid = obc->orient.valid ? 1u : 0u;
    tx_push(obc, GRO_ICD_OBC_TLM_OCCULT_FRAME_ID, buf, gro_icd_obc_tlm_occult_pack(buf, &c, sizeof(buf)));
}

static double sqrt_pos(double v)
{
    return (isfinite(v) && v > 0.0) ? sqrt(v) : 0.0;
}

/* ATTEST frames, every 32.768 s after the cycle (gro.dbc OBC_TLM_AEST..ARES) */
static void tlm_attest(gro_obc_t *obc)
{
    uint8_t buf[8];
    const double as = 1.0 / GRO_ATTEST_ARCSEC_RAD;
    const gro_attest_state_t *at = &obc->att;
    const gro_attmeas_meas_t *mo = &obc->attm_out;
    struct gro_icd_obc_tlm_aest_t e;
    struct gro_icd_obc_tlm_asig_t a;
    struct gro_icd_obc_tlm_bsig_t b;
    struct gro_icd_obc_tlm_thetb_t t;
    struct gro_icd_obc_tlm_ares_t r;
    const int ran = obc->att_ran;
    /* the filter's view: VSD = a measurement was processed (gro_attest_update took it), UPDATE = it was
     * applied (IENUPD = 1 and P stayed positive definite) and waits for the next KININT */
    const int used = ran && at->vsd && mo->vsd;

    e.ae_cycles = (uint16_t)(at->n_cycles & 0xFFFFu);
    e.ae_updates = (uint16_t)(at->n_updates & 0xFFFFu);
    e.ae_sensor = (uint8_t)((used && mo->sensor < 3u) ? mo->sensor : 3u);
    e.ae_vsd = used ? 1u : 0u;
    e.ae_update = (used && at->update) ? 1u : 0u;
    e.ae_init = obc->att_init ? 1u : 0u;
    e.ae_tries = (uint8_t)(ran ? (mo->tries & 3u) : 0u);
    e.ae_aeoff = at->cfg.aeoff ? 1u : 0u;
    e.ae_reason1 = (uint8_t)(ran ? (mo->reason[0] & 15u) : 0u);
    e.ae_reason2 = (uint8_t)(ran ? (mo->reason[1] & 15u) : 0u);
    e.ae_hr = (uint16_t)((used && mo->sensor < 2u && mo->hr < 16384u) ? mo->hr : 0u);
    e.ae_fhst_next = obc->attm.fhst ? 1u : 0u;
    e.ae_run = (uint8_t)(ran ? 1u : 0u);
    tx_push(obc, GRO_ICD_OBC_TLM_AEST_FRAME_ID, buf, gro_icd_obc_tlm_aest_pack(buf, &e, sizeof(buf)));

    a.ae_sig_ax = (uint16_t)to_ubits(sqrt_pos(at->pm11[0]) * as, 0.01, 16);
    a.ae_sig_ay = (uint16_t)to_ubits(sqrt_pos(at->pm11[4]) * as, 0.01, 16);
    a.ae_sig_az = (uint16_t)to_ubits(sqrt_pos(at->pm11[8]) * as, 0.01, 16);
    a.ae_n_idfail = (uint8_t)((obc->attm.n_id_fail + obc->attm.n_id_ambig) & 0xFFu);
    a.ae_n_nosensor = (uint8_t)(at->n_nomeas & 0xFFu);
    tx_push(obc, GRO_ICD_OBC_TLM_ASIG_FRAME_ID, buf, gro_icd_obc_tlm_asig_pack(buf, &a, sizeof(buf)));

    b.ae_sig_bx = (uint16_t)to_ubits(sqrt_pos(at->pm22[0]) * as, 1e-5, 16);
    b.ae_sig_by = (uint16_t)to_ubits(sqrt_pos(at->pm22[4]) * as, 1e-5, 16);
    b.ae_sig_bz = (uint16_t)to_ubits(sqrt_pos(at->pm22[8]) * as, 1e-5, 16);
    b.ae_vs1 = (uint16_t)to_ubits(ran ? mo->vs1 * as : 0.0, 0.1, 16);
    tx_push(obc, GRO_ICD_OBC_TLM_BSIG_FRAME_ID, buf, gro_icd_obc_tlm_bsig_pack(buf, &b, sizeof(buf)));

    t.thetb_x = to_sbits(obc->kin.thetb[0], 2e-11, 21);
    t.thetb_y = to_sbits(obc->kin.thetb[1], 2e-11, 21);
    t.thetb_z = to_sbits(obc->kin.thetb[2], 2e-11, 21);
    t.thetb_updated = obc->thetb_updated ? 1u : 0u;
    obc->thetb_updated = 0u;
    tx_push(obc, GRO_ICD_OBC_TLM_THETB_FRAME_ID, buf, gro_icd_obc_tlm_thetb_pack(buf, &t, sizeof(buf)));

    r.ae_z1 = (int16_t)to_sbits(used ? mo->z[0] * as : 0.0, 0.01, 16);
    r.ae_z2 = (int16_t)to_sbits(used ? mo->z[1] * as : 0.0, 0.01, 16);
    r.ae_sig_r = (uint16_t)to_ubits(used ? sqrt_pos(mo->r[0]) * as : 0.0, 0.01, 16);
    r.ae_n_badmeas = (uint8_t)((at->n_bad_meas + at->n_not_pd) & 0xFFu);
    r.ae_n_loadrej = (uint8_t)(obc->err.att_load_rejected & 0xFFu);
    tx_push(obc, GRO_ICD_OBC_TLM_ARES_FRAME_ID, buf, gro_icd_obc_tlm_ares_pack(buf, &r, sizeof(buf)));
}

static void tlm_atterr(gro_obc_t *obc)
{
    uint8_t buf[8];
    struct gro_icd_obc_tlm_aerr_t m;
    m.aerr_x = to_sbits(obc->aerr.e[0], 1e-6, 21);
    m.aerr_y = to_sbits(obc->aerr.e[1], 1e-6, 21);
    m.aerr_z = to_sbits(obc->aerr.e[2], 1e-6, 21);
    m.aerr_valid = obc->aerr.valid ? 1u : 0u;
    tx_push(obc, GRO_ICD_OBC_TLM_AERR_FRAME_ID, buf, gro_icd_obc_tlm_aerr_pack(buf, &m, sizeof(buf)));
}

static void tlm_housekeeping(gro_obc_t *obc)
{
    uint8_t buf[8];
    struct gro_icd_obc_tlm_exec_t x;
    struct gro_icd_obc_tlm_gyro_t g;
    struct gro_icd_obc_tlm_err1_t e1;
    struct gro_icd_obc_tlm_err2_t e2;
    struct gro_icd_obc_cmd_count_t cc;
    x.exec_frame = obc->frame;
    x.exec_acadmd = (uint8_t)(obc->acadmd & 15u);
    x.exec_acadmdg = (uint8_t)((obc->v.acadmdg >= 0 && obc->v.acadmdg <= 15) ? obc->v.acadmdg : 15);
    x.exec_sclk_valid = obc->sclk_valid ? 1u : 0u;
    x.exec_ephem_valid = obc->ephem.valid ? 1u : 0u;
    x.exec_rates_valid = obc->gyro.rates_valid ? 1u : 0u;
    x.exec_be_valid = obc->mag.be_valid ? 1u : 0u;
    x.exec_mode_req_pending = (obc->v.acadmdg != 0 && obc->v.acadmdg != (int32_t)obc->acadmd) ? 1u : 0u;
    x.exec_tx_dropped = sat_u16(obc->tx_dropped);
    tx_push(obc, GRO_ICD_OBC_TLM_EXEC_FRAME_ID, buf, gro_icd_obc_tlm_exec_pack(buf, &x, sizeof(buf)));

    g.igy_x = (uint8_t)(obc->gyro.igy[0] + 1);
    g.igy_y = (uint8_t)(obc->gyro.igy[1] + 1);
    g.igy_z = (uint8_t)(obc->gyro.igy[2] + 1);
    g.sensta_g1 = obc->gyro.sensta[0] == GRO_SENSTA_LOW ? 1u : 0u;
    g.sensta_g2 = obc->gyro.sensta[1] == GRO_SENSTA_LOW ? 1u : 0u;
    g.sensta_g3 = obc->gyro.sensta[2] == GRO_SENSTA_LOW ? 1u : 0u;
    g.fltron = obc->gyro.cfg.fltron ? 1u : 0u;
    g.gyro_wraps = sat_u16(obc->gyro.n_wraps);
    g.gyro_iru_invalid = sat_u16(obc->gyro.n_iru_invalid);
    g.gyro_implausible = sat_u16(obc->gyro.n_dng_implausible);
    tx_push(obc, GRO_ICD_OBC_TLM_GYRO_FRAME_ID, buf, gro_icd_obc_tlm_gyro_pack(buf, &g, sizeof(buf)));

    e1.err_unknown_id = sat_u16(obc->err.unknown_id);
    e1.err_bad_dlc = sat_u16(obc->err.bad_dlc);
    e1.err_step_repeat = sat_u16(obc->err.step_repeat);
    e1.err_step_skip = sat_u16(obc->err.step_skip);
    tx_push(obc, GRO_ICD_OBC_TLM_ERR1_FRAME_ID, buf, gro_icd_obc_tlm_err1_pack(buf, &e1, sizeof(buf)));

    e2.err_gyro = sat_u16(obc->gyro.n_bad_flags + obc->gyro.n_dng_implausible + obc->gyro.n_bad_output +
                          obc->gyro.n_rejected_loads + obc->err.iru_partial);
    e2.err_tach = sat_u16(obc->tach.n_bad_count + obc->tach.n_implausible + obc->tach.n_rejected_loads);
    e2.err_mag = sat_u16(obc->mag.n_bad_flags + obc->mag.n_dpm_bad + obc->mag.n_rejected_loads);
    e2.err_star = sat_u16(obc->staravg.n_bad_input + obc->staravg.u[0].n_bad_input +
                          obc->staravg.u[1].n_bad_input + obc->stardat.n_bad_input + obc->stardat.n_range);
    tx_push(obc, GRO_ICD_OBC_TLM_ERR2_FRAME_ID, buf, gro_icd_obc_tlm_err2_pack(buf, &e2, sizeof(buf)));

    cc.cnt_accepted = (uint16_t)(obc->cmd.accepted & 0xFFFFu);
    cc.cnt_rejected = (uint16_t)(obc->cmd.rejected_total & 0xFFFFu);
    cc.cnt_last_reject_opcode = obc->cmd.last_reject_opcode;
    cc.cnt_last_reject_status = obc->cmd.last_reject_status;
    cc.cnt_r8_aborted = (uint8_t)(obc->cmd.r8_aborted & 0xFFu);
    tx_push(obc, GRO_ICD_OBC_CMD_COUNT_FRAME_ID, buf, gro_icd_obc_cmd_count_pack(buf, &cc, sizeof(buf)));
}

/* One minor frame: Table 5-5 in row order (gro_sched.h), then telemetry. */
static void run_cycle(gro_obc_t *obc, uint32_t k)
{
    uint8_t mode;
    int los_unit = -1;
    unsigned i;
    obc->frame = k;
    obc->att_ran = 0u;

    /* the tick-k IRU sample set (64 ms in the seed; the bus carries one set per 128 ms tick) */
    if (obc->iru_have_a && obc->iru_have_b) {
        gro_gyro_sample(&obc->gyro, &obc->iru);
    } else if (obc->iru_have_a || obc->iru_have_b) {
        obc->err.iru_partial++;
    }
    obc->iru_have_a = 0u;
    obc->iru_have_b = 0u;

    apply_variables(obc);

    if (gro_sched_due(GRO_F_MODECON, obc->acadmd, k)) {
        modecon_minimal(obc);
    }
    mode = obc->acadmd;
    if (gro_sched_due(GRO_F_GYRODAT, mode, k)) {
        gro_gyrod(&obc->gyro);
    }
    if (gro_sched_due(GRO_F_FSSPROC, mode, k)) {
        gro_fss_step(&obc->fss, &obc->fss_in, obc->v.hn);
        tlm_sun(obc);
    }
    if (gro_sched_due(GRO_F_MAGPROC, mode, k)) {
        gro_magproc(&obc->mag, &obc->mag_in);
        obc->mag_in.tam_fresh[0] = 0u;
        obc->mag_in.tam_fresh[1] = 0u;
        obc->mag_in.dpm_fresh = 0u;
    }
    if (gro_sched_due(GRO_F_MOMCOMP, mode, k)) {
        gro_tacpro(&obc->tach, &obc->tach_in);
        obc->tach_in.fresh = 0u;
    }
    if (gro_sched_due(GRO_F_STARAVG, mode, k)) {
        gro_staravg_step(&obc->staravg, obc->fhst_in, k / 2u);
        for (i = 0; i < 2u; ++i) {
            /* CBT (to the Truth Model): a break-track pulse from STARAVG or the ground (C1BREAK) */
            const uint8_t ground = (obc->v.cbt[i] && !obc->cbt_ground_prev[i]) ? 1u : 0u;
            obc->cbt_ground_prev[i] = obc->v.cbt[i] ? 1u : 0u;
            if (obc->staravg.u[i].cbt || ground) {
                send_fhst_cmd(obc, i, 1u, 0, 0);
            }
        }
        tlm_star(obc);
    }
    if (gro_sched_due(GRO_F_KININT, mode, k)) {
        /* GYROCOMP runs at the KININT rate, before it (GRO-5.2.1.1.2-R1) */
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
        tlm_rate(obc);
        tlm_att(obc);
    }
    if (gro_sched_due(GRO_F_EPHEM, mode, k)) {
        if (obc->sclk_valid) {
            gro_ephem_step(&obc->ephem, obc->sclk_s);
        }
    }
    if (gro_sched_due(GRO_F_ORIENT, mode, k)) {
        if (obc->ephem.valid) {
            (void)gro_orient_step(&obc->orient, obc->epa, obc->qoa, obc->ephem.grop);
        }
    }
    if (gro_sched_due(GRO_F_OCCULT, mode, k)) {
        if (obc->orient.valid) {
            (void)gro_occult_step(&obc->occult, obc->orient.geoaz_rad, obc->orient.geoel_rad, obc->ephem.grop);
        }
        tlm_support(obc);
    }
    if (gro_sched_due(GRO_F_ATTEST, mode, k) && gro_attest_mode_runs((int32_t)mode)) {
        const uint32_t before = obc->stardat.n_computed;
        run_attest(obc); /* calls STARDAT for the FHSTs it tries */
        los_unit = (obc->stardat.n_computed != before) ? (int)obc->stardat.fhst : -1;
        tlm_attest(obc);
    }
    if (gro_sched_due(GRO_F_STARDAT, mode, k)) {
        if (!obc->att_ran) {
            los_unit = run_stardat(obc); /* ATTEST off or without an attitude: STARDAT alone */
        }
        tlm_los(obc, los_unit >= 0);
    }
    if (gro_sched_due(GRO_F_ATTERR, mode, k)) {
        double d[4];
        for (i = 0u; i < 4u; ++i) {
            d[i] = (double)obc->v.dcmd[i];
        }
        (void)gro_atterr_step(&obc->aerr, mode, d, NULL, obc->qoa, obc->epa);
        if ((k % 16u) == 12u) {
            tlm_atterr(obc);
        }
    }
    if (gro_sched_due(GRO_F_MAGCON, mode, k)) {
        tlm_field_wheel(obc); /* the MAGPROC / TACPRO results MAGCON and WHECON would use */
    }
    if ((k % 16u) == 8u) {
        tlm_housekeeping(obc);
    }
}

static void send_done(gro_obc_t *obc, uint32_t tick)
{
    uint8_t buf[8];
    struct gro_icd_done_obc_t d;
    d.done_tick = tick;
    d.done_rx_frames = obc->rx_frames_tick;
    d.done_tx_frames = sat_u8(obc->tx_count); /* DONE is the last frame of the tick */
    tx_push(obc, GRO_ICD_DONE_OBC_FRAME_ID, buf, gro_icd_done_obc_pack(buf, &d, sizeof(buf)));
    obc->rx_frames_tick = 0u;
}

static void rx_step(gro_obc_t *obc, const fsw_can_frame_t *frame)
{
    struct gro_icd_step_t s;
    (void)gro_icd_step_unpack(&s, frame->data, frame->dlc);
    if (obc->have_tick && s.step_tick <= obc->last_tick) {
        obc->err.step_repeat++; /* answered, not run again */
        send_done(obc, s.step_tick);
        return;
    }
    if (obc->have_tick && s.step_tick > obc->last_tick + 1u) {
        obc->err.step_skip += s.step_tick - obc->last_tick - 1u;
    }
    obc->have_tick = true;
    obc->last_tick = s.step_tick;
    run_cycle(obc, s.step_tick);
    send_done(obc, s.step_tick);
}

static void rx_ping(gro_obc_t *obc, const fsw_can_frame_t *frame)
{
    struct gro_icd_ping_t p;
    struct gro_icd_hello_obc_t h;
    uint8_t buf[8];
    (void)gro_icd_ping_unpack(&p, frame->data, frame->dlc);
    h.hello_session = p.ping_session;
    h.hello_icd_version = (uint16_t)GRO_OBC_ICD_VERSION;
    tx_push(obc, GRO_ICD_HELLO_OBC_FRAME_ID, buf, gro_icd_hello_obc_pack(buf, &h, sizeof(buf)));
}

/* Expected length of the frames the OBC consumes; 0 = not for the OBC (counted as unknown). */
static uint8_t rx_length(uint32_t id)
{
    switch (id) {
    case GRO_ICD_STEP_FRAME_ID: return GRO_ICD_STEP_LENGTH;
    case GRO_ICD_IRU_A_FRAME_ID: return GRO_ICD_IRU_A_LENGTH;
    case GRO_ICD_IRU_B_FRAME_ID: return GRO_ICD_IRU_B_LENGTH;
    case GRO_ICD_TACH_FRAME_ID: return GRO_ICD_TACH_LENGTH;
    case GRO_ICD_FSS_FRAME_ID: return GRO_ICD_FSS_LENGTH;
    case GRO_ICD_TAM1_FRAME_ID: return GRO_ICD_TAM1_LENGTH;
    case GRO_ICD_TAM2_FRAME_ID: return GRO_ICD_TAM2_LENGTH;
    case GRO_ICD_MTA_DPM_FRAME_ID: return GRO_ICD_MTA_DPM_LENGTH;
    case GRO_ICD_FHST1_FRAME_ID: return GRO_ICD_FHST1_LENGTH;
    case GRO_ICD_FHST2_FRAME_ID: return GRO_ICD_FHST2_LENGTH;
    case GRO_ICD_SCLK_FRAME_ID: return GRO_ICD_SCLK_LENGTH;
    /* on the bus and legal, but not used by the OBC yet (CSS: SAFECON/ACE; HGA, SA: ANTCON;
     * ACE frames: mode control) - accepted and ignored, not errors */
    case GRO_ICD_CSS_FRAME_ID: return GRO_ICD_CSS_LENGTH;
    case GRO_ICD_HGA_POS_FRAME_ID: return GRO_ICD_HGA_POS_LENGTH;
    case GRO_ICD_SA_POS_FRAME_ID: return GRO_ICD_SA_POS_LENGTH;
    case GRO_ICD_HW_STATUS_FRAME_ID: return GRO_ICD_HW_STATUS_LENGTH;
    case GRO_ICD_ACE_AUTH_FRAME_ID: return GRO_ICD_ACE_AUTH_LENGTH;
    case GRO_ICD_DONE_ACE_FRAME_ID: return GRO_ICD_DONE_ACE_LENGTH;
    case GRO_ICD_HELLO_ACE_FRAME_ID: return GRO_ICD_HELLO_ACE_LENGTH;
    default: return 0u;
    }
}

void gro_obc_rx(void *node, const fsw_can_frame_t *frame)
{
    gro_obc_t *obc = (gro_obc_t *)node;
    uint8_t len;
    if (obc == NULL || frame == NULL) {
        return;
    }
    if (frame->id == GRO_ICD_PING_FRAME_ID && frame->dlc == GRO_ICD_PING_LENGTH) {
        rx_ping(obc, frame); /* pre-run handshake: not simulation traffic */
        return;
    }
    obc->rx_frames_tick++;
    if (frame->id == GRO_ICD_GND_CMD_FRAME_ID) {
        rx_command(obc, frame); /* a bad length is rejected and acknowledged there */
        return;
    }
    len = rx_length(frame->id);
    if (len == 0u) {
        obc->err.unknown_id++;
        return;
    }
    if (frame->dlc != len) {
        obc->err.bad_dlc++;
        return;
    }
    switch (frame->id) {
    case GRO_ICD_STEP_FRAME_ID: rx_step(obc, frame); break;
    case GRO_ICD_IRU_A_FRAME_ID: rx_iru_a(obc, frame->data, frame->dlc); break;
    case GRO_ICD_IRU_B_FRAME_ID: rx_iru_b(obc, frame->data, frame->dlc); break;
    case GRO_ICD_TACH_FRAME_ID: rx_tach(obc, frame->data, frame->dlc); break;
    case GRO_ICD_FSS_FRAME_ID: rx_fss(obc, frame->data, frame->dlc); break;
    case GRO_ICD_TAM1_FRAME_ID: rx_tam(obc, 0u, frame->data, frame->dlc); break;
    case GRO_ICD_TAM2_FRAME_ID: rx_tam(obc, 1u, frame->data, frame->dlc); break;
    case GRO_ICD_MTA_DPM_FRAME_ID: rx_dpm(obc, frame->data, frame->dlc); break;
    case GRO_ICD_FHST1_FRAME_ID: rx_fhst(obc, 0u, frame->data, frame->dlc); break;
    case GRO_ICD_FHST2_FRAME_ID: rx_fhst(obc, 1u, frame->data, frame->dlc); break;
    case GRO_ICD_SCLK_FRAME_ID: rx_sclk(obc, frame->data, frame->dlc); break;
    default: break; /* legal but unused (rx_length) */
    }
}

int gro_obc_tx_pop(void *node, fsw_can_frame_t *out)
{
    gro_obc_t *obc = (gro_obc_t *)node;
    if (obc == NULL || out == NULL || obc->tx_count == 0u) {
        return 0;
    }
    *out = obc->txq[obc->tx_head];
    obc->tx_head = (obc->tx_head + 1u) % GRO_OBC_TXQ_LEN;
    obc->tx_count--;
    return 1;
}

const fsw_node_ops_t GRO_OBC_OPS = {"gro_obc", gro_obc_rx, gro_obc_tx_pop};
