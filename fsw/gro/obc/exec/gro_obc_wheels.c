/*
 * gro_obc_wheels.c - the GRO OBC flight node: WHECON and MAGCON in the executive (seed Sec 5.2.4.4,
 * 5.2.4.5, Tables 5-5, 5-6; issue 14; D-101..D-105, D-143, D-144).
 *
 * Both laws run in their Table 5-5 rows (every 512 ms in modes 1..5; MAGCON not in NMM), after ATTERR,
 * MAGPROC and MOMCOMP (TACPRO) in the executive's row order. Inputs: ATTERR's E (commanded minus actual),
 * GYROCOMP's W, TACPRO's HW, MAGPROC's BE, the node variable FAILW and MODECON's Table 5-6 flags.
 *  - WHEINIT / MAGINIT (Table 5-6) reach gro_whecon_request_init / gro_magcon_request_init on the mode entry
 *    that raised them (the flag is then cleared in the MODECON state).
 *  - CMDWHE / CMDMAG: MODECON's Table 5-6 value is copied into the App. D variables (A011, A012) on every mode
 *    entry; the ground may change them afterwards (CMDMAG 0 stops the unloading) until the next entry.
 *  - Frames: OBC_RW (C.WCT_1..4 counts) and OBC_MTA (MTORQ_1..3 counts, torquer axes) in the cycle of the law
 *    when its CMDxxx is 1 and the OBC owns the actuators (gro_obc_commands_actuators: never in SRPM / SHM). A
 *    skipped step (bad input) sends zero counts: the simulator and the RWEA/TDE hold the last command, and a
 *    stale one would keep torquing. When CMDxxx drops to 0 outside a mode entry, one zero frame is sent.
 *  - Tables (D-102, D-143): the OBC keeps the NPM (hold) and the NMM (slew) WHECON tables; NPM entry loads
 *    the NPM table, NMM entry the NMM table (before the WHEINIT of the same entry). The other modes keep the
 *    one loaded. The control-law DBC patch (gro_obc_wheels_patch) changes an item of a stored table through
 *    the modules' validated checks; an invalid result is refused, nothing changed.
 */
#include <math.h>
#include <string.h>

#include "gro_icd.h"
#include "gro_obc.h"
#include "gro_obc_priv.h"

void gro_obc_wheels_init(gro_obc_t *obc)
{
    gro_whecon_init(&obc->whe);
    gro_magcon_init(&obc->magc);
    gro_whecon_cfg_default(&obc->whe_tab[GRO_OBC_WHE_TAB_NPM]);
    gro_whecon_cfg_nmm(&obc->whe_tab[GRO_OBC_WHE_TAB_NMM]);
    obc->whe_tab_active = GRO_OBC_WHE_TAB_NPM; /* gro_whecon_init loaded the default = NPM table */
}

/* FAILW for the laws: the node variable, > 4 or < 0 handed over as 5 so that the module counts it and keeps
 * the last accepted one (gro_whecon.h, gro_magcon.h). */
static uint8_t failw_in(const gro_obc_t *obc)
{
    return (obc->v.failw >= 0 && obc->v.failw <= 4) ? (uint8_t)obc->v.failw : (uint8_t)5u;
}

void gro_obc_wheels_mode_entry(gro_obc_t *obc)
{
    gro_modecon_flags_t *f = &obc->mc.f;
    const uint8_t m = obc->mc.out.entered;
    if (m == GRO_MODE_NPM || m == GRO_MODE_NMM) {
        const unsigned t = (m == GRO_MODE_NMM) ? GRO_OBC_WHE_TAB_NMM : GRO_OBC_WHE_TAB_NPM;
        if (gro_whecon_load(&obc->whe, &obc->whe_tab[t]) == GRO_WHECON_OK) {
            obc->whe_tab_active = (uint8_t)t;
        }
    }
    obc->v.cmdwhe = f->cmdwhe ? true : false; /* Table 5-6 CMDWHE, CMDMAG (A011, A012) */
    obc->v.cmdmag = f->cmdmag ? true : false;
    obc->applied.cmdwhe = obc->v.cmdwhe;
    obc->applied.cmdmag = obc->v.cmdmag;
    obc->rw_sending = 0u;  /* the entry's own Table 5-8 C.RWTZ / C.MGTZ (or the hand-over) stops them */
    obc->mta_sending = 0u;
    if (f->wheinit) {
        gro_whecon_request_init(&obc->whe); /* WHEINIT */
        f->wheinit = 0u;
    }
    if (f->maginit) {
        gro_magcon_request_init(&obc->magc); /* MAGINIT */
        f->maginit = 0u;
    }
}

/* the laws' frames (counted apart from MODECON's C.RWTZ / C.MGTZ) */
static void send_rw(gro_obc_t *obc, const int32_t cnt[4])
{
    gro_obc_send_rw(obc, cnt);
    obc->n_rw_frames++;
}

static void send_mta(gro_obc_t *obc, const int32_t cnt[3])
{
    gro_obc_send_mta(obc, cnt); /* a zero law command is counts 0 with ZERO_CMD 0, not C.MGTZ */
    obc->n_mta_frames++;
}

/* WHECON (GRO-5.2.4.5): one cycle and its OBC_RW frame. An input its producer does not hold as valid is
 * handed over as NaN: the module skips the step and zeroes the counts. */
void gro_obc_run_whecon(gro_obc_t *obc)
{
    static const int32_t zero[4] = {0, 0, 0, 0};
    const double nan = (double)NAN;
    gro_whecon_input_t in;
    unsigned i;
    int send;
    for (i = 0u; i < 3u; ++i) {
        in.e[i] = obc->aerr.valid ? obc->aerr.e[i] : nan;
        in.w[i] = obc->gyro.rates_valid ? obc->gyro.w[i] : nan;
    }
    for (i = 0u; i < 4u; ++i) {
        in.hw[i] = obc->tach.hw[i];
    }
    in.failw = failw_in(obc);
    in.cmdwhe = obc->v.cmdwhe ? 1u : 0u;
    in.acsint_ms = (uint16_t)gro_obc_acsint_ms(obc);
    (void)gro_whecon_step(&obc->whe, &in);
    send = (in.cmdwhe != 0u && gro_obc_commands_actuators(obc)) ? 1 : 0;
    if (send) {
        send_rw(obc, obc->whe.cmd_valid ? obc->whe.cnt : zero);
    } else if (obc->rw_sending && gro_obc_commands_actuators(obc)) {
        send_rw(obc, zero); /* CMDWHE dropped: the wheels must not keep the last torque */
    }
    obc->rw_sending = (uint8_t)send;
}

/* MAGCON (GRO-5.2.4.4): one cycle and its OBC_MTA frame. */
void gro_obc_run_magcon(gro_obc_t *obc)
{
    static const int32_t zero[3] = {0, 0, 0};
    gro_magcon_input_t in;
    unsigned i;
    int send;
    for (i = 0u; i < 3u; ++i) {
        in.be[i] = obc->mag.be[i];
    }
    in.be_valid = obc->mag.be_valid ? 1u : 0u;
    for (i = 0u; i < 4u; ++i) {
        in.hw[i] = obc->tach.hw[i];
    }
    in.failw = failw_in(obc);
    in.cmdmag = obc->v.cmdmag ? 1u : 0u;
    (void)gro_magcon_step(&obc->magc, &in);
    send = (in.cmdmag != 0u && gro_obc_commands_actuators(obc)) ? 1 : 0;
    if (send) {
        send_mta(obc, obc->magc.cmd_valid ? obc->magc.cnt : zero);
    } else if (obc->mta_sending && gro_obc_commands_actuators(obc)) {
        send_mta(obc, zero); /* CMDMAG dropped (ground): stop the dipole */
    }
    obc->mta_sending = (uint8_t)send;
}

const double (*gro_obc_wheels_dw(const gro_obc_t *obc))[GRO_MC_WHEELS][GRO_MC_AXES]
{
    return (const double (*)[GRO_MC_WHEELS][GRO_MC_AXES])obc->whe.cfg.dw;
}

/* ---------------------------------------------------------------- control-law DBC patch (D-146) */

/* One item of a control-law table: the address of the double (or int32) in a copy of the table. */
static double *whe_item(gro_whecon_cfg_t *c, int32_t k)
{
    /* k = id - base: 0..2 WKP, 3..5 WKR, 6..8 WKI, 9..11 TL, 12..15 WTL */
    if (k >= 0 && k < 3) {
        return &c->wkp[k];
    }
    if (k >= 3 && k < 6) {
        return &c->wkr[k - 3];
    }
    if (k >= 6 && k < 9) {
        return &c->wki[k - 6];
    }
    if (k >= 9 && k < 12) {
        return &c->tl[k - 9];
    }
    if (k >= 12 && k < 16) {
        return &c->wtl[k - 12];
    }
    return NULL;
}

int gro_obc_wheels_patch_owns(int32_t id)
{
    return ((id >= GRO_OBC_PATCH_WHE_NPM && id < GRO_OBC_PATCH_WHE_NPM + GRO_OBC_PATCH_WHE_N) ||
            (id >= GRO_OBC_PATCH_WHE_NMM && id < GRO_OBC_PATCH_WHE_NMM + GRO_OBC_PATCH_WHE_N) ||
            (id >= GRO_OBC_PATCH_MAG_KM && id < GRO_OBC_PATCH_MAG_KM + 3) || id == GRO_OBC_PATCH_MAG_KMD)
               ? 1
               : 0;
}

int gro_obc_wheels_patch(gro_obc_t *obc, int32_t id, double x, double *in_effect)
{
    if (id == GRO_OBC_PATCH_MAG_KMD || (id >= GRO_OBC_PATCH_MAG_KM && id < GRO_OBC_PATCH_MAG_KM + 3)) {
        gro_magcon_cfg_t c = obc->magc.cfg;
        if (id == GRO_OBC_PATCH_MAG_KMD) {
            *in_effect = (double)c.kmd;
            if (!isfinite(x) || floor(x) < x || x < 1.0 || x > (double)GRO_MAGCON_KMD_REG) {
                obc->n_ctl_patch_rejected++;
                return -1; /* a count limit is an integer in the register's range */
            }
            c.kmd = (int32_t)x;
        } else {
            *in_effect = c.km[id - GRO_OBC_PATCH_MAG_KM];
            c.km[id - GRO_OBC_PATCH_MAG_KM] = x;
        }
        if (gro_magcon_load(&obc->magc, &c) != GRO_MAGCON_OK) {
            obc->n_ctl_patch_rejected++;
            return -1;
        }
        *in_effect = x;
        return 0;
    }
    {
        const unsigned t = (id >= GRO_OBC_PATCH_WHE_NMM) ? GRO_OBC_WHE_TAB_NMM : GRO_OBC_WHE_TAB_NPM;
        const int32_t base = (t == GRO_OBC_WHE_TAB_NMM) ? GRO_OBC_PATCH_WHE_NMM : GRO_OBC_PATCH_WHE_NPM;
        gro_whecon_cfg_t c = obc->whe_tab[t];
        double *p = whe_item(&c, id - base);
        if (p == NULL) {
            return -2;
        }
        *in_effect = *p;
        *p = x;
        if (gro_whecon_cfg_check(&c) != GRO_WHECON_OK) {
            obc->n_ctl_patch_rejected++;
            return -1;
        }
        if (obc->whe_tab_active == t && gro_whecon_load(&obc->whe, &c) != GRO_WHECON_OK) {
            obc->n_ctl_patch_rejected++; /* not reached: the same check */
            return -1;
        }
        obc->whe_tab[t] = c;
        *in_effect = x;
        return 0;
    }
}
