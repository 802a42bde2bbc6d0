/*
 * gro_obc_tlm.c - the GRO OBC flight node: telemetry packing and the transmit queue (gro.dbc OBC_TLM_*,
 * OBC_FHSTn_CMD, DONE_OBC; D-059 rates, D-069 ATTEST frames).
 *
 * Each tlm function packs one frame (or one group of frames) from the node's state in the DBC's units;
 * the executive (gro_obc.c) calls it in the frame the schedule puts it in. Frames leave in the order they
 * were queued; a full queue drops the frame and counts it (OBC_TLM_EXEC TX_DROPPED).
 */
#include "gro_obc.h"

#include <math.h>
#include <string.h>

#include "fsw_counts.h"
#include "gro_icd.h"
#include "gro_obc_priv.h"
#include "gro_sched.h"
#include "gro_icd_scales.h"

/* Values go out through FSW_ENC_S/U (fsw_counts.h: the signal's gro.dbc scale and width, round half up, clamp
 * to the field, NaN -> 0); counters modulo FSW_FIELD_MAX; FSW_FIELD_BITS_ARE checks the widths that a
 * fsw_sat_u8/u16 saturation here assumes. */
FSW_FIELD_BITS_ARE(GRO_ICD_DONE_OBC_DONE_TX_FRAMES, 8);
FSW_FIELD_BITS_ARE(GRO_ICD_OBC_TLM_STAR1_STAR1_ISTCNT, 8);
FSW_FIELD_BITS_ARE(GRO_ICD_OBC_TLM_STAR2_STAR2_ISTCNT, 8);
FSW_FIELD_BITS_ARE(GRO_ICD_OBC_TLM_EXEC_EXEC_TX_DROPPED, 16);
FSW_FIELD_BITS_ARE(GRO_ICD_OBC_TLM_GYRO_GYRO_WRAPS, 16);
FSW_FIELD_BITS_ARE(GRO_ICD_OBC_TLM_GYRO_GYRO_IRU_INVALID, 16);
FSW_FIELD_BITS_ARE(GRO_ICD_OBC_TLM_GYRO_GYRO_IMPLAUSIBLE, 16);
FSW_FIELD_BITS_ARE(GRO_ICD_OBC_TLM_ERR1_ERR_UNKNOWN_ID, 16);
FSW_FIELD_BITS_ARE(GRO_ICD_OBC_TLM_ERR1_ERR_BAD_DLC, 16);
FSW_FIELD_BITS_ARE(GRO_ICD_OBC_TLM_ERR1_ERR_STEP_REPEAT, 16);
FSW_FIELD_BITS_ARE(GRO_ICD_OBC_TLM_ERR1_ERR_STEP_SKIP, 16);
FSW_FIELD_BITS_ARE(GRO_ICD_OBC_TLM_ERR2_ERR_GYRO, 16);
FSW_FIELD_BITS_ARE(GRO_ICD_OBC_TLM_ERR2_ERR_TACH, 16);
FSW_FIELD_BITS_ARE(GRO_ICD_OBC_TLM_ERR2_ERR_MAG, 16);
FSW_FIELD_BITS_ARE(GRO_ICD_OBC_TLM_ERR2_ERR_STAR, 16);

/* ---------------------------------------------------------------- transmit queue */

void gro_obc_tx_push(gro_obc_t *obc, uint32_t id, const uint8_t *data, int len)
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

/* ---------------------------------------------------------------- lockstep and device command frames */

void gro_obc_send_done(gro_obc_t *obc, uint32_t tick)
{
    uint8_t buf[8];
    struct gro_icd_done_obc_t d;
    d.done_tick = tick;
    d.done_rx_frames = obc->rx_frames_tick;
    d.done_tx_frames = fsw_sat_u8(obc->tx_count); /* DONE is the last frame of the tick */
    gro_obc_tx_push(obc, GRO_ICD_DONE_OBC_FRAME_ID, buf, gro_icd_done_obc_pack(buf, &d, sizeof(buf)));
    obc->rx_frames_tick = 0u;
}

void gro_obc_send_fhst_cmd(gro_obc_t *obc, unsigned unit, uint8_t brk, int16_t rfov_h, int16_t rfov_v)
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
    c.scthres = (uint8_t)((obc->v.scthres[unit] >= 0 && obc->v.scthres[unit] <= (int32_t)FSW_FIELD_MAX(GRO_ICD_OBC_FHST1_CMD_SCTHRES)) ? obc->v.scthres[unit] : 0);
    c.rfov_h = rfov_h;
    c.rfov_v = rfov_v;
    if (unit == 0u) {
        gro_obc_tx_push(obc, GRO_ICD_OBC_FHST1_CMD_FRAME_ID, buf, gro_icd_obc_fhst1_cmd_pack(buf, &c, sizeof(buf)));
    } else {
        struct gro_icd_obc_fhst2_cmd_t c2;
        memcpy(&c2, &c, sizeof(c2));
        gro_obc_tx_push(obc, GRO_ICD_OBC_FHST2_CMD_FRAME_ID, buf, gro_icd_obc_fhst2_cmd_pack(buf, &c2, sizeof(buf)));
    }
}

/* ---------------------------------------------------------------- telemetry */

static void tlm_rate(gro_obc_t *obc)
{
    uint8_t buf[8];
    struct gro_icd_obc_tlm_rate_t m;
    m.w_x = FSW_ENC_S(obc->gyro.w[0], GRO_ICD_OBC_TLM_RATE_W_X);
    m.w_y = FSW_ENC_S(obc->gyro.w[1], GRO_ICD_OBC_TLM_RATE_W_Y);
    m.w_z = FSW_ENC_S(obc->gyro.w[2], GRO_ICD_OBC_TLM_RATE_W_Z);
    m.w_valid = obc->gyro.rates_valid ? 1u : 0u;
    gro_obc_tx_push(obc, GRO_ICD_OBC_TLM_RATE_FRAME_ID, buf, gro_icd_obc_tlm_rate_pack(buf, &m, sizeof(buf)));
}

static void tlm_att(gro_obc_t *obc)
{
    uint8_t buf[8];
    struct gro_icd_obc_tlm_att_t m;
    m.epa1 = FSW_ENC_S(obc->epa[0], GRO_ICD_OBC_TLM_ATT_EPA1);
    m.epa2 = FSW_ENC_S(obc->epa[1], GRO_ICD_OBC_TLM_ATT_EPA2);
    m.epa3 = FSW_ENC_S(obc->epa[2], GRO_ICD_OBC_TLM_ATT_EPA3);
    m.epa_valid = obc->gyro.rates_valid ? 1u : 0u;
    gro_obc_tx_push(obc, GRO_ICD_OBC_TLM_ATT_FRAME_ID, buf, gro_icd_obc_tlm_att_pack(buf, &m, sizeof(buf)));
}

static void tlm_sun(gro_obc_t *obc)
{
    uint8_t buf[8];
    struct gro_icd_obc_tlm_sun_t m;
    m.fss_ta = FSW_ENC_S(obc->fss.ta, GRO_ICD_OBC_TLM_SUN_FSS_TA);
    m.fss_tb = FSW_ENC_S(obc->fss.tb, GRO_ICD_OBC_TLM_SUN_FSS_TB);
    m.fss_hn = obc->fss.hn ? 1u : 0u;
    m.fss_sunprs = obc->fss.sunprs ? 1u : 0u;
    m.fss_valid = obc->fss.valid ? 1u : 0u;
    m.fss_computed = (uint8_t)(obc->fss.n_computed & FSW_FIELD_MAX(GRO_ICD_OBC_TLM_SUN_FSS_COMPUTED));
    gro_obc_tx_push(obc, GRO_ICD_OBC_TLM_SUN_FRAME_ID, buf, gro_icd_obc_tlm_sun_pack(buf, &m, sizeof(buf)));
}

static void tlm_field(gro_obc_t *obc)
{
    uint8_t buf[8];
    struct gro_icd_obc_tlm_field_t f;
    f.be_x = FSW_ENC_S(obc->mag.be[0], GRO_ICD_OBC_TLM_FIELD_BE_X);
    f.be_y = FSW_ENC_S(obc->mag.be[1], GRO_ICD_OBC_TLM_FIELD_BE_Y);
    f.be_z = FSW_ENC_S(obc->mag.be[2], GRO_ICD_OBC_TLM_FIELD_BE_Z);
    f.be_valid = obc->mag.be_valid ? 1u : 0u;
    f.be_selmag = (uint8_t)(obc->mag.cfg.selmag & FSW_FIELD_MAX(GRO_ICD_OBC_TLM_FIELD_BE_SELMAG));
    f.be_magfig = (uint8_t)(obc->mag.cfg.magfig & FSW_FIELD_MAX(GRO_ICD_OBC_TLM_FIELD_BE_MAGFIG));
    gro_obc_tx_push(obc, GRO_ICD_OBC_TLM_FIELD_FRAME_ID, buf, gro_icd_obc_tlm_field_pack(buf, &f, sizeof(buf)));
}

static void tlm_wheel(gro_obc_t *obc)
{
    uint8_t buf[8];
    struct gro_icd_obc_tlm_wheel_t w;
    w.hw1 = (int16_t)FSW_ENC_S(obc->tach.hw_nms[0], GRO_ICD_OBC_TLM_WHEEL_HW1);
    w.hw2 = (int16_t)FSW_ENC_S(obc->tach.hw_nms[1], GRO_ICD_OBC_TLM_WHEEL_HW2);
    w.hw3 = (int16_t)FSW_ENC_S(obc->tach.hw_nms[2], GRO_ICD_OBC_TLM_WHEEL_HW3);
    w.hw4 = (int16_t)FSW_ENC_S(obc->tach.hw_nms[3], GRO_ICD_OBC_TLM_WHEEL_HW4);
    gro_obc_tx_push(obc, GRO_ICD_OBC_TLM_WHEEL_FRAME_ID, buf, gro_icd_obc_tlm_wheel_pack(buf, &w, sizeof(buf)));
}

static void tlm_star(gro_obc_t *obc)
{
    uint8_t buf[8];
    unsigned i;
    for (i = 0; i < 2u; ++i) {
        const gro_staravg_unit_t *u = &obc->staravg.u[i];
        struct gro_icd_obc_tlm_star1_t m;
        m.star1_fhha = (int16_t)FSW_ENC_S(u->fhha, GRO_ICD_OBC_TLM_STAR1_STAR1_FHHA);
        m.star1_fhva = (int16_t)FSW_ENC_S(u->fhva, GRO_ICD_OBC_TLM_STAR1_STAR1_FHVA);
        m.star1_fhm = u->fhm;
        m.star1_ivasd = u->ivasd ? 1u : 0u;
        m.star1_cbt = u->cbt ? 1u : 0u;
        m.star1_tfscan = u->tfscan ? 1u : 0u;
        m.star1_ocstat = obc->occult.ocstat[i] ? 1u : 0u;
        m.star1_istcnt = fsw_sat_u8(u->istcnt);
        if (i == 0u) {
            gro_obc_tx_push(obc, GRO_ICD_OBC_TLM_STAR1_FRAME_ID, buf, gro_icd_obc_tlm_star1_pack(buf, &m, sizeof(buf)));
        } else {
            struct gro_icd_obc_tlm_star2_t m2;
            memcpy(&m2, &m, sizeof(m2)); /* identical layout (gro.dbc) */
            gro_obc_tx_push(obc, GRO_ICD_OBC_TLM_STAR2_FRAME_ID, buf, gro_icd_obc_tlm_star2_pack(buf, &m2, sizeof(buf)));
        }
    }
}

/* fresh = 1 when STARDAT ran on a valid average in this cycle: the line of sight is then this cycle's */
static void tlm_los(gro_obc_t *obc, int fresh)
{
    uint8_t buf[8];
    struct gro_icd_obc_tlm_los_t m;
    m.los_xsc = FSW_ENC_S(obc->stardat.xsc, GRO_ICD_OBC_TLM_LOS_LOS_XSC);
    m.los_ysc = FSW_ENC_S(obc->stardat.ysc, GRO_ICD_OBC_TLM_LOS_LOS_YSC);
    m.los_fhst = obc->stardat.fhst ? 1u : 0u;
    m.los_valid = (fresh && obc->stardat.valid) ? 1u : 0u;
    m.los_is = (int16_t)FSW_ENC_S(obc->stardat.is, GRO_ICD_OBC_TLM_LOS_LOS_IS);
    gro_obc_tx_push(obc, GRO_ICD_OBC_TLM_LOS_FRAME_ID, buf, gro_icd_obc_tlm_los_pack(buf, &m, sizeof(buf)));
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
    p.grop_x = FSW_ENC_S(obc->ephem.grop[0] * km, GRO_ICD_OBC_TLM_POS_GROP_X);
    p.grop_y = FSW_ENC_S(obc->ephem.grop[1] * km, GRO_ICD_OBC_TLM_POS_GROP_Y);
    p.grop_z = FSW_ENC_S(obc->ephem.grop[2] * km, GRO_ICD_OBC_TLM_POS_GROP_Z);
    p.grop_valid = obc->ephem.valid ? 1u : 0u;
    gro_obc_tx_push(obc, GRO_ICD_OBC_TLM_POS_FRAME_ID, buf, gro_icd_obc_tlm_pos_pack(buf, &p, sizeof(buf)));
    e.tdrep_x = FSW_ENC_S(obc->ephem.tdrep[0] * km, GRO_ICD_OBC_TLM_TDRE_TDREP_X);
    e.tdrep_y = FSW_ENC_S(obc->ephem.tdrep[1] * km, GRO_ICD_OBC_TLM_TDRE_TDREP_Y);
    e.tdrep_z = FSW_ENC_S(obc->ephem.tdrep[2] * km, GRO_ICD_OBC_TLM_TDRE_TDREP_Z);
    gro_obc_tx_push(obc, GRO_ICD_OBC_TLM_TDRE_FRAME_ID, buf, gro_icd_obc_tlm_tdre_pack(buf, &e, sizeof(buf)));
    w.tdrwp_x = FSW_ENC_S(obc->ephem.tdrwp[0] * km, GRO_ICD_OBC_TLM_TDRW_TDRWP_X);
    w.tdrwp_y = FSW_ENC_S(obc->ephem.tdrwp[1] * km, GRO_ICD_OBC_TLM_TDRW_TDRWP_Y);
    w.tdrwp_z = FSW_ENC_S(obc->ephem.tdrwp[2] * km, GRO_ICD_OBC_TLM_TDRW_TDRWP_Z);
    gro_obc_tx_push(obc, GRO_ICD_OBC_TLM_TDRW_FRAME_ID, buf, gro_icd_obc_tlm_tdrw_pack(buf, &w, sizeof(buf)));
    o.geoaz = obc->orient.geoaz_cnt; /* GRO-5.2.2.2-R6: LSB 1e-4 rad */
    o.geoel = obc->orient.geoel_cnt;
    o.ra_z = (uint16_t)FSW_ENC_U(obc->orient.ra_z_rad, GRO_ICD_OBC_TLM_ORIENT_RA_Z);
    o.dec_z = (int16_t)FSW_ENC_S(obc->orient.dec_z_rad, GRO_ICD_OBC_TLM_ORIENT_DEC_Z);
    gro_obc_tx_push(obc, GRO_ICD_OBC_TLM_ORIENT_FRAME_ID, buf, gro_icd_obc_tlm_orient_pack(buf, &o, sizeof(buf)));
    c.ra_x = (uint16_t)FSW_ENC_U(obc->orient.ra_x_rad, GRO_ICD_OBC_TLM_OCCULT_RA_X);
    c.dec_x = (int16_t)FSW_ENC_S(obc->orient.dec_x_rad, GRO_ICD_OBC_TLM_OCCULT_DEC_X);
    c.eang = (uint16_t)FSW_ENC_U(obc->occult.eang_rad, GRO_ICD_OBC_TLM_OCCULT_EANG);
    c.ocstat1 = obc->occult.ocstat[0] ? 1u : 0u;
    c.ocstat2 = obc->occult.ocstat[1] ? 1u : 0u;
    c.orient_valid = obc->orient.valid ? 1u : 0u;
    gro_obc_tx_push(obc, GRO_ICD_OBC_TLM_OCCULT_FRAME_ID, buf, gro_icd_obc_tlm_occult_pack(buf, &c, sizeof(buf)));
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

    e.ae_cycles = (uint16_t)(at->n_cycles & FSW_FIELD_MAX(GRO_ICD_OBC_TLM_AEST_AE_CYCLES));
    e.ae_updates = (uint16_t)(at->n_updates & FSW_FIELD_MAX(GRO_ICD_OBC_TLM_AEST_AE_UPDATES));
    e.ae_sensor = (uint8_t)((used && mo->sensor < GRO_ATTMEAS_NONE) ? mo->sensor : GRO_ATTMEAS_NONE);
    e.ae_vsd = used ? 1u : 0u;
    e.ae_update = (used && at->update) ? 1u : 0u;
    e.ae_init = obc->att_init ? 1u : 0u;
    e.ae_tries = (uint8_t)(ran ? (mo->tries & FSW_FIELD_MAX(GRO_ICD_OBC_TLM_AEST_AE_TRIES)) : 0u);
    e.ae_aeoff = at->cfg.aeoff ? 1u : 0u;
    e.ae_reason1 = (uint8_t)(ran ? (mo->reason[0] & FSW_FIELD_MAX(GRO_ICD_OBC_TLM_AEST_AE_REASON1)) : 0u);
    e.ae_reason2 = (uint8_t)(ran ? (mo->reason[1] & FSW_FIELD_MAX(GRO_ICD_OBC_TLM_AEST_AE_REASON2)) : 0u);
    e.ae_hr = (uint16_t)((used && mo->sensor < GRO_ATTMEAS_FSS && mo->hr <= FSW_FIELD_MAX(GRO_ICD_OBC_TLM_AEST_AE_HR)) ? mo->hr : 0u);
    e.ae_fhst_next = obc->attm.fhst ? 1u : 0u;
    e.ae_run = (uint8_t)(ran ? 1u : 0u);
    gro_obc_tx_push(obc, GRO_ICD_OBC_TLM_AEST_FRAME_ID, buf, gro_icd_obc_tlm_aest_pack(buf, &e, sizeof(buf)));

    a.ae_sig_ax = (uint16_t)FSW_ENC_U(sqrt_pos(at->pm11[0]) * as, GRO_ICD_OBC_TLM_ASIG_AE_SIG_AX);
    a.ae_sig_ay = (uint16_t)FSW_ENC_U(sqrt_pos(at->pm11[4]) * as, GRO_ICD_OBC_TLM_ASIG_AE_SIG_AY);
    a.ae_sig_az = (uint16_t)FSW_ENC_U(sqrt_pos(at->pm11[8]) * as, GRO_ICD_OBC_TLM_ASIG_AE_SIG_AZ);
    a.ae_n_idfail = (uint8_t)((obc->attm.n_id_fail + obc->attm.n_id_ambig) & FSW_FIELD_MAX(GRO_ICD_OBC_TLM_ASIG_AE_N_IDFAIL));
    a.ae_n_nosensor = (uint8_t)(at->n_nomeas & FSW_FIELD_MAX(GRO_ICD_OBC_TLM_ASIG_AE_N_NOSENSOR));
    gro_obc_tx_push(obc, GRO_ICD_OBC_TLM_ASIG_FRAME_ID, buf, gro_icd_obc_tlm_asig_pack(buf, &a, sizeof(buf)));

    b.ae_sig_bx = (uint16_t)FSW_ENC_U(sqrt_pos(at->pm22[0]) * as, GRO_ICD_OBC_TLM_BSIG_AE_SIG_BX);
    b.ae_sig_by = (uint16_t)FSW_ENC_U(sqrt_pos(at->pm22[4]) * as, GRO_ICD_OBC_TLM_BSIG_AE_SIG_BY);
    b.ae_sig_bz = (uint16_t)FSW_ENC_U(sqrt_pos(at->pm22[8]) * as, GRO_ICD_OBC_TLM_BSIG_AE_SIG_BZ);
    b.ae_vs1 = (uint16_t)FSW_ENC_U(ran ? mo->vs1 * as : 0.0, GRO_ICD_OBC_TLM_BSIG_AE_VS1);
    gro_obc_tx_push(obc, GRO_ICD_OBC_TLM_BSIG_FRAME_ID, buf, gro_icd_obc_tlm_bsig_pack(buf, &b, sizeof(buf)));

    t.thetb_x = FSW_ENC_S(obc->kin.thetb[0], GRO_ICD_OBC_TLM_THETB_THETB_X);
    t.thetb_y = FSW_ENC_S(obc->kin.thetb[1], GRO_ICD_OBC_TLM_THETB_THETB_Y);
    t.thetb_z = FSW_ENC_S(obc->kin.thetb[2], GRO_ICD_OBC_TLM_THETB_THETB_Z);
    t.thetb_updated = obc->thetb_updated ? 1u : 0u;
    obc->thetb_updated = 0u;
    gro_obc_tx_push(obc, GRO_ICD_OBC_TLM_THETB_FRAME_ID, buf, gro_icd_obc_tlm_thetb_pack(buf, &t, sizeof(buf)));

    r.ae_z1 = (int16_t)FSW_ENC_S(used ? mo->z[0] * as : 0.0, GRO_ICD_OBC_TLM_ARES_AE_Z1);
    r.ae_z2 = (int16_t)FSW_ENC_S(used ? mo->z[1] * as : 0.0, GRO_ICD_OBC_TLM_ARES_AE_Z2);
    r.ae_sig_r = (uint16_t)FSW_ENC_U(used ? sqrt_pos(mo->r[0]) * as : 0.0, GRO_ICD_OBC_TLM_ARES_AE_SIG_R);
    r.ae_n_badmeas = (uint8_t)((at->n_bad_meas + at->n_not_pd) & FSW_FIELD_MAX(GRO_ICD_OBC_TLM_ARES_AE_N_BADMEAS));
    r.ae_n_loadrej = (uint8_t)(obc->err.att_load_rejected & FSW_FIELD_MAX(GRO_ICD_OBC_TLM_ARES_AE_N_LOADREJ));
    gro_obc_tx_push(obc, GRO_ICD_OBC_TLM_ARES_FRAME_ID, buf, gro_icd_obc_tlm_ares_pack(buf, &r, sizeof(buf)));
}

static void tlm_atterr(gro_obc_t *obc)
{
    uint8_t buf[8];
    struct gro_icd_obc_tlm_aerr_t m;
    m.aerr_x = FSW_ENC_S(obc->aerr.e[0], GRO_ICD_OBC_TLM_AERR_AERR_X);
    m.aerr_y = FSW_ENC_S(obc->aerr.e[1], GRO_ICD_OBC_TLM_AERR_AERR_Y);
    m.aerr_z = FSW_ENC_S(obc->aerr.e[2], GRO_ICD_OBC_TLM_AERR_AERR_Z);
    m.aerr_valid = obc->aerr.valid ? 1u : 0u;
    gro_obc_tx_push(obc, GRO_ICD_OBC_TLM_AERR_FRAME_ID, buf, gro_icd_obc_tlm_aerr_pack(buf, &m, sizeof(buf)));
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
    x.exec_acadmd = (uint8_t)(obc->acadmd & FSW_FIELD_MAX(GRO_ICD_OBC_TLM_EXEC_EXEC_ACADMD));
    x.exec_acadmdg = (uint8_t)((obc->v.acadmdg >= 0 && obc->v.acadmdg <= (int32_t)FSW_FIELD_MAX(GRO_ICD_OBC_TLM_EXEC_EXEC_ACADMDG))
                                     ? obc->v.acadmdg
                                     : (int32_t)FSW_FIELD_MAX(GRO_ICD_OBC_TLM_EXEC_EXEC_ACADMDG));
    x.exec_sclk_valid = obc->sclk_valid ? 1u : 0u;
    x.exec_ephem_valid = obc->ephem.valid ? 1u : 0u;
    x.exec_rates_valid = obc->gyro.rates_valid ? 1u : 0u;
    x.exec_be_valid = obc->mag.be_valid ? 1u : 0u;
    x.exec_mode_req_pending = (obc->v.acadmdg != 0 && obc->v.acadmdg != (int32_t)obc->acadmd) ? 1u : 0u;
    x.exec_tx_dropped = fsw_sat_u16(obc->tx_dropped);
    gro_obc_tx_push(obc, GRO_ICD_OBC_TLM_EXEC_FRAME_ID, buf, gro_icd_obc_tlm_exec_pack(buf, &x, sizeof(buf)));

    g.igy_x = (uint8_t)(obc->gyro.igy[0] + 1);
    g.igy_y = (uint8_t)(obc->gyro.igy[1] + 1);
    g.igy_z = (uint8_t)(obc->gyro.igy[2] + 1);
    g.sensta_g1 = obc->gyro.sensta[0] == GRO_SENSTA_LOW ? 1u : 0u;
    g.sensta_g2 = obc->gyro.sensta[1] == GRO_SENSTA_LOW ? 1u : 0u;
    g.sensta_g3 = obc->gyro.sensta[2] == GRO_SENSTA_LOW ? 1u : 0u;
    g.fltron = obc->gyro.cfg.fltron ? 1u : 0u;
    g.gyro_wraps = fsw_sat_u16(obc->gyro.n_wraps);
    g.gyro_iru_invalid = fsw_sat_u16(obc->gyro.n_iru_invalid);
    g.gyro_implausible = fsw_sat_u16(obc->gyro.n_dng_implausible);
    gro_obc_tx_push(obc, GRO_ICD_OBC_TLM_GYRO_FRAME_ID, buf, gro_icd_obc_tlm_gyro_pack(buf, &g, sizeof(buf)));

    e1.err_unknown_id = fsw_sat_u16(obc->err.unknown_id);
    e1.err_bad_dlc = fsw_sat_u16(obc->err.bad_dlc);
    e1.err_step_repeat = fsw_sat_u16(obc->err.step_repeat);
    e1.err_step_skip = fsw_sat_u16(obc->err.step_skip);
    gro_obc_tx_push(obc, GRO_ICD_OBC_TLM_ERR1_FRAME_ID, buf, gro_icd_obc_tlm_err1_pack(buf, &e1, sizeof(buf)));

    e2.err_gyro = fsw_sat_u16(obc->gyro.n_bad_flags + obc->gyro.n_dng_implausible + obc->gyro.n_bad_output +
                          obc->gyro.n_rejected_loads + obc->err.iru_partial);
    e2.err_tach = fsw_sat_u16(obc->tach.n_bad_count + obc->tach.n_implausible + obc->tach.n_rejected_loads);
    e2.err_mag = fsw_sat_u16(obc->mag.n_bad_flags + obc->mag.n_dpm_bad + obc->mag.n_rejected_loads);
    e2.err_star = fsw_sat_u16(obc->staravg.n_bad_input + obc->staravg.u[0].n_bad_input +
                          obc->staravg.u[1].n_bad_input + obc->stardat.n_bad_input + obc->stardat.n_range);
    gro_obc_tx_push(obc, GRO_ICD_OBC_TLM_ERR2_FRAME_ID, buf, gro_icd_obc_tlm_err2_pack(buf, &e2, sizeof(buf)));

    cc.cnt_accepted = (uint16_t)(obc->cmd.accepted & FSW_FIELD_MAX(GRO_ICD_OBC_CMD_COUNT_CNT_ACCEPTED));
    cc.cnt_rejected = (uint16_t)(obc->cmd.rejected_total & FSW_FIELD_MAX(GRO_ICD_OBC_CMD_COUNT_CNT_REJECTED));
    cc.cnt_last_reject_opcode = obc->cmd.last_reject_opcode;
    cc.cnt_last_reject_status = obc->cmd.last_reject_status;
    cc.cnt_r8_aborted = (uint8_t)(obc->cmd.r8_aborted & FSW_FIELD_MAX(GRO_ICD_OBC_CMD_COUNT_CNT_R8_ABORTED));
    gro_obc_tx_push(obc, GRO_ICD_OBC_CMD_COUNT_FRAME_ID, buf, gro_icd_obc_cmd_count_pack(buf, &cc, sizeof(buf)));
}

/* OBC_TLM_MODE: MODECON's state and its last refused request (GRO-5.2.4.6-R15). */
static void tlm_mode(gro_obc_t *obc)
{
    uint8_t buf[8];
    struct gro_icd_obc_tlm_mode_t m;
    const gro_modecon_state_t *mc = &obc->mc;
    const int32_t rq = mc->last.req;
    memset(&m, 0, sizeof(m));
    m.mode_acadmd = (uint8_t)(mc->acadmd & FSW_FIELD_MAX(GRO_ICD_OBC_TLM_MODE_MODE_ACADMD));
    m.mode_modex = (uint8_t)(mc->modex & FSW_FIELD_MAX(GRO_ICD_OBC_TLM_MODE_MODE_MODEX));
    m.mode_prevmode = (uint8_t)(mc->prevmode & FSW_FIELD_MAX(GRO_ICD_OBC_TLM_MODE_MODE_PREVMODE));
    m.mode_rej_src = (uint8_t)(mc->last.src & FSW_FIELD_MAX(GRO_ICD_OBC_TLM_MODE_MODE_REJ_SRC));
    m.mode_recreq = mc->recreq ? 1u : 0u;
    m.mode_rej_req = (int8_t)(rq < -128 ? -128 : (rq > 127 ? 127 : rq));
    m.mode_rej_from = (uint8_t)(mc->last.from & FSW_FIELD_MAX(GRO_ICD_OBC_TLM_MODE_MODE_REJ_FROM));
    m.mode_rej_reason = (uint8_t)(mc->last.reason & FSW_FIELD_MAX(GRO_ICD_OBC_TLM_MODE_MODE_REJ_REASON));
    m.mode_n_rejected = (uint16_t)(mc->n_rejected & FSW_FIELD_MAX(GRO_ICD_OBC_TLM_MODE_MODE_N_REJECTED));
    m.mode_n_cancelled = (uint8_t)(mc->n_cancelled & FSW_FIELD_MAX(GRO_ICD_OBC_TLM_MODE_MODE_N_CANCELLED));
    m.mode_synck = (uint8_t)(mc->synck < 0 ? 0 : (mc->synck > 15 ? 15 : mc->synck));
    m.mode_cmdwhe = mc->f.cmdwhe ? 1u : 0u;
    m.mode_cmdmag = mc->f.cmdmag ? 1u : 0u;
    m.mode_cmdant = mc->f.cmdant ? 1u : 0u;
    m.mode_cmdbkt = mc->f.cmdbkt ? 1u : 0u;
    gro_obc_tx_push(obc, GRO_ICD_OBC_TLM_MODE_FRAME_ID, buf, gro_icd_obc_tlm_mode_pack(buf, &m, sizeof(buf)));
}

/* ---------------------------------------------------------------- the telemetry schedule (gro_sched.h) */

/* Row t packed and queued (D-059, D-069). */
static void tlm_row(gro_obc_t *obc, enum gro_tlm t)
{
    switch (t) {
    case GRO_TLM_SUN: tlm_sun(obc); break;
    case GRO_TLM_STAR: tlm_star(obc); break;
    case GRO_TLM_RATE: tlm_rate(obc); break;
    case GRO_TLM_ATT: tlm_att(obc); break;
    case GRO_TLM_SUPPORT: tlm_support(obc); break;
    case GRO_TLM_ATTEST: tlm_attest(obc); break;
    case GRO_TLM_LOS: tlm_los(obc, obc->los_fresh); break;
    case GRO_TLM_AERR: tlm_atterr(obc); break;
    case GRO_TLM_FIELD: tlm_field(obc); break;
    case GRO_TLM_WHEEL: tlm_wheel(obc); break;
    case GRO_TLM_HK: tlm_housekeeping(obc); break;
    case GRO_TLM_MODE: tlm_mode(obc); break;
    case GRO_TLM_COUNT:
    default: break;
    }
}

void gro_obc_tlm_init(gro_obc_t *obc)
{
    int ti;
    obc->tlm_rows_ok = 0u;
    for (ti = 0; ti < (int)GRO_TLM_COUNT; ++ti) {
        if (gro_tlm_row_check(gro_tlm_row((enum gro_tlm)ti)) == GRO_TLM_ROW_OK) {
            obc->tlm_rows_ok |= 1u << (unsigned)ti;
        } else {
            obc->err.tlm_rows_bad++;
        }
    }
}

void gro_obc_tlm_slot(gro_obc_t *obc, enum gro_func slot, uint8_t mode, uint32_t k)
{
    int ti;
    for (ti = 0; ti < (int)GRO_TLM_COUNT; ++ti) {
        const gro_tlm_row_t *r = gro_tlm_row((enum gro_tlm)ti);
        if ((obc->tlm_rows_ok & (1u << (unsigned)ti)) != 0u && r->slot == slot && gro_tlm_due(r, mode, k)) {
            tlm_row(obc, (enum gro_tlm)ti);
        }
    }
}
