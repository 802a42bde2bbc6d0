/*
 * gro_obc_cmds.c - the GRO OBC flight node: ground commands (seed App. D; D-059, D-069, D-070).
 *
 * GND_CMD frames are decoded by gro_cmd (App. D dictionary) and acknowledged at once (OBC_CMD_ACK,
 * GRO-D-R7). Once per minor frame the command variables that changed are pushed into the functions
 * through their validated loads and setters (apply_variables), the ATTEST DBCs as one validated set,
 * and the generic DBC patch (DBCSEL/DBCPATCH) of the ATTEST items that have no command of their own.
 */
#include "gro_obc.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

#include "gro_icd.h"
#include "gro_obc_priv.h"

/* OBC_CMD_ACK for the command gro_cmd just decided (GRO-D-R7: status and the value now in effect). */
static void send_ack(gro_obc_t *obc)
{
    uint8_t buf[8];
    struct gro_icd_obc_cmd_ack_t a;
    a.ack_opcode = obc->cmd.ack.opcode;
    a.ack_seq = obc->cmd.ack.seq;
    a.ack_status = obc->cmd.ack.status;
    a.ack_value = obc->cmd.ack.value_bits;
    gro_obc_tx_push(obc, GRO_ICD_OBC_CMD_ACK_FRAME_ID, buf, gro_icd_obc_cmd_ack_pack(buf, &a, sizeof(buf)));
    obc->cmd_ack_sent = obc->cmd.ack_count;
}

/* GRO-D-R4: an accepted mode command (STAND .. VELCON, MODE: the variable ACADMDG) is a ground request
 * to MODECON, checked against Table 5-7 now (MODECON's state changes only in its own cycle, so the answer
 * holds until then). A refused request leaves the pending one (or 0) in ACADMDG and is acknowledged
 * NOT_ALLOWED; MODECON counts it with its reason (OBC_TLM_MODE). */
static void mode_request(gro_obc_t *obc, int32_t before)
{
    const gro_cmd_desc_t *d = gro_cmd_desc(obc->cmd.ack.opcode);
    if (d == NULL || d->offset != (uint16_t)offsetof(gro_cmd_vars_t, acadmdg) ||
        obc->cmd.ack.status != (uint8_t)GRO_CMD_ST_ACCEPTED) {
        return;
    }
    if (gro_modecon_request(&obc->mc, GRO_MC_SRC_G, obc->v.acadmdg) != GRO_MC_RSN_OK) {
        obc->v.acadmdg = before;
        (void)gro_cmd_refuse_last(&obc->cmd, GRO_CMD_ST_NOT_ALLOWED, (uint32_t)before);
    }
}

/* GYnHI / GYnLO (App. D D039..D044, SENSTA(n)): an accepted one goes to the IRU as OBC_HW_CMD group 1
 * (IRU range, bit 1 = low) for gyro n, whatever the range was: the ground must be able to command the low
 * rate after MODECON's C.GHR (Table 5-8 note, GRO-5.2.4.6-R34). App. D's SENSTA 1 = high (digest F 5.1
 * polarity conflict; the bus bit follows Sec 5.2.1.1: 1 = low). */
static void gyro_range(gro_obc_t *obc)
{
    const gro_cmd_desc_t *d = gro_cmd_desc(obc->cmd.ack.opcode);
    unsigned k;
    if (d == NULL || obc->cmd.ack.status != (uint8_t)GRO_CMD_ST_ACCEPTED) {
        return;
    }
    for (k = 0u; k < 3u; ++k) {
        if (d->offset == (uint16_t)(offsetof(gro_cmd_vars_t, sensta) + k * sizeof(int32_t))) {
            gro_obc_send_hw_cmd(obc, 1u, (uint8_t)(1u << k), (uint8_t)((obc->v.sensta[k] == 1) ? 0u : (1u << k)));
        }
    }
}

/* DBCPATCH of a control-law item (D-146): applied now through the owning table's validated load, so that an
 * invalid value is refused in this command's acknowledgement (OUT_OF_RANGE, the value in effect) and counted. */
static void control_patch(gro_obc_t *obc)
{
    const gro_cmd_desc_t *d = gro_cmd_desc(obc->cmd.ack.opcode);
    gro_cmd_vars_t *v = &obc->v;
    double in_effect = 0.0;
    float f;
    uint32_t bits;
    if (d == NULL || d->offset != (uint16_t)offsetof(gro_cmd_vars_t, dbc_patch_value) ||
        obc->cmd.ack.status != (uint8_t)GRO_CMD_ST_ACCEPTED || !gro_obc_wheels_patch_owns(v->dbc_patch_id)) {
        return;
    }
    v->dbc_patch_pend = false; /* handled here, not by apply_dbc_patch */
    if (gro_obc_wheels_patch(obc, v->dbc_patch_id, (double)v->dbc_patch_value, &in_effect) == -1) {
        f = (float)in_effect;
        v->dbc_patch_value = f;
        memcpy(&bits, &f, sizeof(bits));
        (void)gro_cmd_refuse_last(&obc->cmd, GRO_CMD_ST_OUT_OF_RANGE, bits);
    }
    obc->applied.dbc_patch_value = v->dbc_patch_value;
    obc->applied.dbc_patch_pend = false;
}

/* GRO-D-R7: every GND_CMD frame, whatever its length, is decoded and acknowledged. */
void gro_obc_command(gro_obc_t *obc, const fsw_can_frame_t *frame)
{
    const int32_t acadmdg = obc->v.acadmdg;
    (void)gro_cmd_apply(&obc->cmd, &obc->v, frame->data, frame->dlc);
    if (obc->cmd.ack_count != obc->cmd_ack_sent) {
        mode_request(obc, acadmdg);
        gyro_range(obc);
        control_patch(obc);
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
    } else if (id >= GRO_OBC_PATCH_NFOVO && id < GRO_OBC_PATCH_NFOVO + 2) {
        ok = patch_int(x, 1.0, (double)GRO_ATTMEAS_NFOV, &n);
        cm.nfovo[id - GRO_OBC_PATCH_NFOVO] = (uint8_t)n;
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
void gro_obc_apply_variables(gro_obc_t *obc)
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
    gro_obc_thrust_apply_variables(obc); /* Q1..Q4 as THRUSTR's DINIT, WCX..Z, TTURN, TCPON/OFF, CSLX..Z */
    if (memcmp(v->dinit, a->dinit, sizeof(v->dinit)) != 0) { /* a Q1..Q4 command arrived */
        /* Q1..Q4 also load the attitude estimate, the ground's only attitude uplink until the estimate has
         * a load command of its own (D-150); a non-unit set is refused and counted by KININT */
        (void)gro_kinint_set_attitude_f(&obc->kin, v->dinit);
        memcpy(obc->epa, obc->kin.epa, sizeof(obc->epa));
    }
    if (v->fltron != a->fltron) {
        (void)gro_gyro_set_prefilter(&obc->gyro, gro_obc_prefilter_wanted(obc)); /* bypassed in TMM/VCM (D-153) */
    }
    if (v->selmag != a->selmag || v->magfig != a->magfig) {
        (void)gro_magproc_select(&obc->mag, (uint8_t)v->selmag, (uint8_t)v->magfig);
    }
    if (v->b0 != a->b0 || v->m0 != a->m0) {
        gro_magproc_cfg_t c = obc->mag.cfg;
        c.b0 = v->b0;
        c.m0 = v->m0;
        (void)gro_magproc_load(&obc->mag, &c);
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
