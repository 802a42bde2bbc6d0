/*
 * hessi_acs.c - HESSI ACS flight node: power-on and the executive (seed 001 Sec 4-7, DESIGN.md Sec 3,
 * 4, 7). Receive, commands and telemetry are their own files (hessi_acs_priv.h).
 *
 * Cycle order (digest P-19): on STEP(k)
 *   1. check the tick number (repeat / skip are counted),
 *   2. take the inputs latched since STEP(k-1) (a missing required frame is counted and the
 *      previous value held),
 *   3. sensor processing (sec 4.1-4.4),
 *   4. ground commands received since STEP(k-1), each acknowledged,
 *   5. autonomous mode transitions (Table 6-1, hessi_ctrl),
 *   6. the control law of the (new) mode (hessi_law),
 *   7. queue TQR_CMD, telemetry and DONE(k).
 * Frames other than STEP are only decoded and latched when they arrive (hessi_acs_rx.c).
 */
#include "hessi_acs.h"

#include <string.h>

#include "fsw_counts.h"
#include "hessi_acs_priv.h"
#include "hessi_icd.h"
#include "hessi_icd_scales.h"

/* Counts -> engineering units with the scales hessi.dbc gives each signal (issue 12: the DBC is the
 * single source of scale factors; physical = raw * SCALE, every OFFSET here is 0). */
static const double MAG_SCALE_V[3] = { HESSI_ICD_MAG_MAG1_SCALE, HESSI_ICD_MAG_MAG2_SCALE,
                                       HESSI_ICD_MAG_MAG3_SCALE }; /* V per count, MAG1-3 */
static const double CSS_SCALE_A[8] = { HESSI_ICD_CSS_A_CSS1_SCALE, HESSI_ICD_CSS_A_CSS2_SCALE,
                                       HESSI_ICD_CSS_A_CSS3_SCALE, HESSI_ICD_CSS_A_CSS4_SCALE,
                                       HESSI_ICD_CSS_B_CSS5_SCALE, HESSI_ICD_CSS_B_CSS6_SCALE,
                                       HESSI_ICD_CSS_B_CSS7_SCALE, HESSI_ICD_CSS_B_CSS8_SCALE }; /* A per count */
static const double FSS_SCALE_V[4] = { HESSI_ICD_FSS_ANA_SINX_SCALE, HESSI_ICD_FSS_ANA_COSX_SCALE,
                                       HESSI_ICD_FSS_ANA_SINY_SCALE, HESSI_ICD_FSS_ANA_COSY_SCALE }; /* V per count */
static const double TQR_SCALE_A[3] = { HESSI_ICD_TQR_CMD_IX_SCALE, HESSI_ICD_TQR_CMD_IY_SCALE,
                                       HESSI_ICD_TQR_CMD_IZ_SCALE }; /* A per count, TQR_CMD IX/IY/IZ */
static const unsigned TQR_BITS[3] = { HESSI_ICD_TQR_CMD_IX_BITS, HESSI_ICD_TQR_CMD_IY_BITS,
                                      HESSI_ICD_TQR_CMD_IZ_BITS };

/* Power-on reset (seed Sec 5.1, Sec 7.1): Table 7-1 launch defaults, every sensor module at its
 * default configuration, mode = MODE_COMMAND. HESSI-5.1-R1, HESSI-7.1-R1, HESSI-7.2-R2 (T-09). */
void hessi_acs_init(hessi_acs_t *acs)
{
    memset(acs, 0, sizeof(*acs));
    hessi_params_init(&acs->params);
    acs->candidate = acs->params;
    hessi_mag_init(&acs->mag); /* default calibration (P-07) */
    hessi_css_init(&acs->css); /* P-05 boresights */
    hessi_fss_init(&acs->fss); /* seed Sec 4.3 reticle constants */
    hessi_sas_init(&acs->sas);
    /* HESSI-5.1-R1, HESSI-7.2-R2 (T-09): power-on mode is MODE_COMMAND (default 1 = Acquisition) */
    hessi_ctrl_init(&acs->ctrl, &acs->params);
}

/* Seed Sec 4.2-4.4 on this cycle's counts, then the sense picture for the mode laws (P-19 step 3).
 * HESSI-4.2-R1..R8, HESSI-4.3-R1..R8, HESSI-4.4-R1..R6. */
static void sun_processing(hessi_acs_t *acs, double t_c)
{
    double css_a[8];
    double fss_v[4];
    hessi_sense_t *s = &acs->sense;
    uint32_t i;

    /* HESSI-4.2-R1..R8: CSS counts -> A (hessi.dbc CSS1-8, 25 nA per count) -> Sun vector */
    for (i = 0u; i < 8u; ++i) {
        css_a[i] = (double)acs->in.css_counts[i] * CSS_SCALE_A[i];
    }
    hessi_css_step(&acs->css, &acs->params, css_a);

    /* HESSI-4.3-R1..R8: FSS Gray codes and sin/cos volts -> aspect angles -> Sun vector */
    for (i = 0u; i < 4u; ++i) {
        fss_v[i] = (double)acs->in.fss_ana_counts[i] * FSS_SCALE_V[i];
    }
    hessi_fss_step(&acs->fss, &acs->params, acs->in.coarse_gray[0], acs->in.coarse_gray[1], fss_v);

    /* HESSI-4.4-R1..R6: a packet completed since the last cycle, read now; propagate every cycle */
    if (acs->in.sas_packet_pending) {
        hessi_sas_packet(&acs->sas, acs->in.sas_x, acs->in.sas_y,
                         (double)acs->in.sas_time_ticks * HESSI_ICD_SAS_T_SAS_TIME_SCALE, t_c);
        acs->in.sas_packet_pending = false;
    }
    hessi_sas_step(&acs->sas, &acs->params, acs->mag.omega_hat, t_c);

    s->t_c = t_c;
    for (i = 0u; i < 3u; ++i) {
        s->b[i] = acs->mag.b[i];
        s->bf[i] = acs->mag.bf[i];
        s->s_css[i] = acs->css.s[i];
        s->s_fss[i] = acs->fss.s[i];
        s->s_sas[i] = acs->sas.s[i];
    }
    s->omega_hat = acs->mag.omega_hat;
    s->omega_valid = acs->mag.omega_valid;
    s->spi_css = acs->css.spi;
    s->spi_fss = (acs->in.fss_spi != 0u && acs->fss.valid != 0u) ? 1u : 0u; /* HESSI-4.3-R8 */
    s->spi_sas = acs->sas.spi;
}

/* One 8 Hz cycle (P-19 steps 2-7, see the file comment). Seed Sec 4-7; HESSI-7.2-R3, HESSI-4.1.1-R1..R4,
 * HESSI-4.1.2-R1..R6, HESSI-7.2-R4; P-13 (the rod currents flowing at the next MAG sample). */
static void run_cycle(hessi_acs_t *acs, uint32_t tick)
{
    double volts[3];
    double t_c;
    uint32_t i;

    /* 2. inputs: SC_TIME and MAG are required every tick (HESSI-7.2-R3) */
    if (!acs->in.sc_time_fresh) {
        acs->err.sensor_missing++;
        if (acs->in.sc_time_ever) {
            acs->in.sc_time_ticks++; /* hold the clock running: one 1/8-s tick per cycle */
        }
    }
    /* MAG, CSS and FSS frames are also required every tick; previous counts held when missing */
    if (!acs->in.mag_fresh) {
        acs->err.sensor_missing++;
    }
    if (!acs->in.css_a_fresh) {
        acs->err.sensor_missing++;
    }
    if (!acs->in.css_b_fresh) {
        acs->err.sensor_missing++;
    }
    if (!acs->in.fss_ana_fresh) {
        acs->err.sensor_missing++;
    }
    if (!acs->in.fss_dig_fresh) {
        acs->err.sensor_missing++;
    }
    acs->in.sc_time_fresh = false;
    acs->in.mag_fresh = false;
    acs->in.css_a_fresh = false;
    acs->in.css_b_fresh = false;
    acs->in.fss_ana_fresh = false;
    acs->in.fss_dig_fresh = false;
    t_c = (double)acs->in.sc_time_ticks * HESSI_ICD_SC_TIME_SC_TIME_SCALE;

    /* 3. sensor processing, sec 4.1 (HESSI-4.1.1-R1..R4, HESSI-4.1.2-R1..R6) */
    for (i = 0u; i < 3u; ++i) {
        volts[i] = (double)acs->in.mag_counts[i] * MAG_SCALE_V[i];
    }
    if (acs->in.mag_ever) {
        hessi_mag_step(&acs->mag, &acs->params, volts, acs->i_prev, t_c, HESSI_TICK_S);
    }
    sun_processing(acs, t_c);
    /* sec 7.3: the MAG temperature and FSS state-of-health voltages, telemetered only (HESSI-4.1.1-R6) */
    acs->mag_temp_v = (double)acs->in.mag_temp_counts * HESSI_ICD_MAG_MAG_TEMP_SCALE;
    acs->fss_soh_v = (double)acs->in.fss_soh_counts * HESSI_ICD_FSS_DIG_FSS_SOH_SCALE;

    /* 4. ground commands, in arrival order */
    for (i = 0u; i < acs->cmdq_n; ++i) {
        hessi_acs_cmd_handle(acs, &acs->cmdq[i]);
    }
    acs->cmdq_n = 0u;

    /* 5. mode transitions, 6. the law of the (new) mode (sec 5-6, Table 6-1) */
    for (i = 0u; i < 3u; ++i) {
        acs->m_cmd[i] = 0.0;
        acs->i_cmd[i] = 0.0;
    }
    if (acs->in.mag_ever) {
        hessi_ctrl_step(&acs->ctrl, &acs->params, &acs->sense, acs->sun_sensor_toggle, HESSI_TICK_S,
                        acs->m_cmd, acs->i_cmd);
    }
    for (i = 0u; i < 3u; ++i) {
        /* commanded now, flowing during the next MAG sample (P-13): the current that the TQR_CMD counts carry */
        acs->i_prev[i] = (double)fsw_counts_s(acs->i_cmd[i], TQR_SCALE_A[i], TQR_BITS[i]) * TQR_SCALE_A[i];
    }

    /* 7. outputs */
    hessi_acs_tlm_send(acs, tick);
}

/* STEP(k), P-19 step 1: a repeated or stale tick is counted and answered with DONE but not run again;
 * skipped ticks are counted. DESIGN.md Sec 4 (lockstep), Sec 7. */
void hessi_acs_exec_step(hessi_acs_t *acs, const fsw_can_frame_t *frame)
{
    struct hessi_icd_step_t s;
    (void)hessi_icd_step_unpack(&s, frame->data, frame->dlc);
    if (acs->have_tick && s.step_tick <= acs->last_tick) {
        /* repeated (or stale) STEP: count it, do not run the cycle again, but answer so the
         * simulator is never left waiting */
        acs->err.step_repeat++;
        hessi_acs_tlm_done(acs, s.step_tick);
        return;
    }
    if (acs->have_tick && s.step_tick > acs->last_tick + 1u) {
        acs->err.step_skip += s.step_tick - acs->last_tick - 1u;
    }
    acs->have_tick = true;
    acs->last_tick = s.step_tick;
    run_cycle(acs, s.step_tick);
    hessi_acs_tlm_done(acs, s.step_tick);
}

const fsw_node_ops_t HESSI_ACS_OPS = {"hessi_acs", hessi_acs_rx, hessi_acs_tx_pop};
