/*
 * gro_obc_thrust.c - the GRO OBC flight node: the thruster laws in the executive (seed Sec 5.2.4.2, 5.2.4.3,
 * Table 5-5; issue 14; D-150..D-153).
 *
 * THRUSTR (DTCP, WC) and LLTCON (the ACT command) every 256 ms in TMM and VCM at their Table 5-5 rows:
 * THRUSTR before ATTERR (which uses DTCP in modes 6 and 7), LLTCON after GYROCOMP (KININT's row) and ATTERR.
 * Each LLTCON cycle that issues a command puts one OBC_ACT on the bus in the same cycle (GRO-5.2.4.2-R14) with
 * a new ACT_SEQ (the PE restarts the pulse on a new seq), the command's valve mask, on-time and axis code and the
 * PE levels MODECON's Table 5-8 commands set (LLT_EN, ROLL_DIS, PITCH_DIS, B side). Nothing goes out while the
 * OBC does not own the actuators (SRPM, SHM: gro_obc_commands_actuators) or outside modes 6 and 7 (Table 5-5).
 * The gyro prefilter is bypassed in TMM and VCM (seed Sec 5.2.3, "During thruster maneuver mode ... The gyro data
 * prefilter is disabled", the same for VCM; D-153): its 0.1 Hz two-stage low pass delays the rate by ~3 s, which
 * the 256-ms thruster loops cannot tolerate. HLTCON (OBC_OAT) is not wired yet (D-154).
 */
#include <math.h>
#include <string.h>

#include "gro_icd.h"
#include "gro_obc.h"
#include "gro_obc_priv.h"

void gro_obc_thrust_init(gro_obc_t *obc)
{
    gro_thrustr_init(&obc->thr);
    gro_lltcon_init(&obc->llt);
}

/* App. D THRUSTR / LLTCON command variables that changed since the last frame (D-150, D-151). Every push goes
 * through the module's validated setter, which refuses and counts a bad value (state unchanged). */
void gro_obc_thrust_apply_variables(gro_obc_t *obc)
{
    const gro_cmd_vars_t *v = &obc->v;
    const gro_cmd_vars_t *a = &obc->applied;
    unsigned i;
    if (memcmp(v->dinit, a->dinit, sizeof(v->dinit)) != 0) {
        /* Q1..Q4 = DINIT, applied as one set in the frame the last of them arrived (D-150); a set that is
         * not a unit quaternion is refused and counted in thr.n_rejected_dinit */
        double q[4];
        for (i = 0u; i < 4u; ++i) {
            q[i] = (double)v->dinit[i];
        }
        (void)gro_thrustr_set_dinit(&obc->thr, q);
    }
    if (memcmp(v->wci, a->wci, sizeof(v->wci)) != 0) {
        double w[3];
        for (i = 0u; i < 3u; ++i) {
            w[i] = (double)v->wci[i];
        }
        (void)gro_thrustr_set_wci(&obc->thr, w);
    }
    if (memcmp(&v->tturn, &a->tturn, sizeof(v->tturn)) != 0) {
        (void)gro_thrustr_set_tturn(&obc->thr, v->tturn);
    }
    if (v->tcpinit != a->tcpinit) {
        (void)gro_thrustr_set_tcpinit(&obc->thr, v->tcpinit ? 1u : 0u);
    }
    for (i = 0u; i < 3u; ++i) {
        if (v->csl[i] != a->csl[i]) {
            (void)gro_lltcon_set_csl(&obc->llt, (int)i, v->csl[i]);
        }
    }
}

/* THRUSTR's flight time TF: seconds of the day of the spacecraft clock, the time base of the App. D TTURN
 * ("s since 0 UT"; D-151). NaN without a valid SCLK: THRUSTR holds its outputs and counts it. */
static double thrust_tf(const gro_obc_t *obc)
{
    if (!obc->sclk_valid || !isfinite(obc->sclk_s)) {
        return (double)NAN;
    }
    return fmod(obc->sclk_s, 86400.0);
}

void gro_obc_run_thrustr(gro_obc_t *obc)
{
    (void)gro_thrustr_step(&obc->thr, thrust_tf(obc));
}

uint8_t gro_obc_prefilter_wanted(const gro_obc_t *obc)
{
    const int thruster_mode = (obc->acadmd == GRO_MODE_TMM || obc->acadmd == GRO_MODE_VCM) ? 1 : 0;
    return (obc->v.fltron && !thruster_mode) ? 1u : 0u;
}

void gro_obc_thrust_mode_entry(gro_obc_t *obc)
{
    (void)gro_gyro_set_prefilter(&obc->gyro, gro_obc_prefilter_wanted(obc));
}

const double *gro_obc_thrust_dtcp(const gro_obc_t *obc)
{
    return obc->thr.valid ? obc->thr.dtcp : NULL;
}

/* OBC_ACT for the command LLTCON issued this cycle (digest I 0x040; D-113): the pair's valves, the on-time,
 * AXIS_CODE = the command (gro_obc_send_act adds a new ACT_SEQ and the PE levels). */
static void send_llt_act(gro_obc_t *obc)
{
    gro_obc_send_act(obc, obc->llt.out.valve_mask, obc->llt.out.on_time_ms, obc->llt.out.cmd);
    obc->n_llt_act_sent++;
}

/* LLTCON (GRO-5.2.4.2-R1..R15) with MODECON's Table 5-6 LLTINIT, LLF and j. The parameter values are LLTCON's
 * own D-114 defaults: MODECON's LCA..LHY table holds placeholders (all 0, D-123) that LLTCON's load would refuse
 * (LCC > 0, unity DC gain), so they are not forwarded (D-152). */
void gro_obc_run_lltcon(gro_obc_t *obc, uint8_t mode)
{
    gro_modecon_flags_t *f = &obc->mc.f;
    gro_lltcon_input_t in;
    unsigned i;
    if (f->lltinit) {
        gro_lltcon_request_init(&obc->llt); /* LLTINIT (Table 5-6, TMM and VCM entry) */
        f->lltinit = 0u;
    }
    memset(&in, 0, sizeof(in));
    for (i = 0u; i < GRO_LLT_AXES; ++i) {
        in.e[i] = obc->aerr.valid ? obc->aerr.e[i] : (double)NAN;
        in.w[i] = (obc->gyro.rates_valid && !obc->gyro.axis_bad[i]) ? obc->gyro.w[i] : (double)NAN;
        in.wc[i] = obc->thr.valid ? obc->thr.wc[i] : (double)NAN;
        in.llf[i] = f->llf[i];
    }
    in.set = (f->llt_j != 0u) ? f->llt_j : (uint8_t)((mode == GRO_MODE_VCM) ? 2u : 1u);
    in.inhibit = 0u;
    in.b_side = obc->pe_b_side;
    (void)gro_lltcon_step(&obc->llt, &in);
    if (obc->llt.out.cmd != (uint8_t)GRO_LLT_CMD_NONE && gro_obc_commands_actuators(obc) &&
        (mode == GRO_MODE_TMM || mode == GRO_MODE_VCM)) {
        send_llt_act(obc);
    }
}
