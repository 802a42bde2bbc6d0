/*
 * hessi_ctrl.c - HESSI ACS mode control: the Table 6-1 transitions, the ground commands ground_mode and
 * MODE_COMMAND, mode entry, and the 8 Hz wiring of the mode laws (seed Sec 5, Sec 6.6, Tables 6-1,
 * 7-2, 7-4; digest H E-TRANS). The laws themselves are hessi_law.c (seed Sec 6.1-6.5).
 *
 * Requirements: HESSI-5-R1..R8, HESSI-5.1-R1..R2, HESSI-5.2-R1, HESSI-5.3-R1, HESSI-5.4-R1,
 * HESSI-5.5-R1, HESSI-6.5-R1, HESSI-6.6-R1..R10, HESSI-7.2-R2, HESSI-7.3-R1, HESSI-4.4-R6.
 *
 * Decisions implemented here (for the decision log):
 *  - P-06 / P-12: the final per-rod clip of I = SF_TQR*M to +-TQR_I_MAX; Idle exactly 0.
 *  - P-17 input plausibility (|B_f| <= 1e-3 T, |S| <= 1.001, |Omega_hat| <= 10 rad/s).
 *  - E-TRANS: beta = acos(S_z) of the active fine sensor (FSS, or SAS when sun_sensor_toggle = 1);
 *    in Normal the filtered gamma_f of this cycle (OCR-23); S_CSS only for the Prec 5-deg test under
 *    the coarse law; a beta condition (either sense, e.g. "NOT beta < 0.2 deg") is false while its
 *    sensor's SPI = 0; a rate condition (either sense) is false while omega_valid = 0.
 *  - Without a valid Omega_hat the laws use Omega_hat = 0 and the (Mx, My) spin laws are off.
 */
#include "hessi_ctrl.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

/* ------------------------------------------------------------------ small helpers */

/* Zero a 3-vector if present. Seed Sec 6.5 (M = 0, I_M = 0); HESSI-6.5-R1. Units: caller's. */
static void ctrl_zero3(double v[3])
{
    int i;

    if (v != NULL) {
        for (i = 0; i < 3; i++) {
            v[i] = 0.0;
        }
    }
}

/* 1 if all n components are finite and |v_i| <= vmax. Seed Sec 4 outputs as used in Sec 6 (input
 * plausibility, DESIGN.md Sec 7 "bad input is normal input"); HESSI-7.2-R3 ranges; P-17. Units: caller's. */
static uint8_t ctrl_vec_ok(const double *v, int n, double vmax)
{
    int i;
    uint8_t ok = 1u;

    for (i = 0; i < n; i++) {
        if (!isfinite(v[i]) || (fabs(v[i]) > vmax)) {
            ok = 0u;
        }
    }
    return ok;
}

/* ------------------------------------------------------------------ mode entry */

/* Mode entry (any cause): P-19 step 5 - the new mode's timers and filters reset (P-16),
 * point_check = POINT_CHECK, spin_check = SPIN_CHECK; leaving Idle clears to_idle_flag.
 * Returns 1 if the mode changed. Seed Sec 6.6; HESSI-6.6-R8, HESSI-7.3-R1, HESSI-6.4.1-R3, HESSI-6.4.2-R1. */
static uint8_t ctrl_enter_mode(hessi_ctrl_state_t *c, const hessi_params_t *p, uint8_t mode)
{
    if (mode == c->mode) {
        return 0u;
    }
    if (c->mode == HESSI_CTRL_MODE_IDLE) {
        c->to_idle_flag = 0u; /* any exit from Idle (E-TRANS) */
    }
    c->mode = mode;
    c->t_in_mode = 0.0;
    c->acq2norm_timer = 0.0;
    c->beta_below_timer = 0.0;
    c->beta_above_timer = 0.0;
    hessi_law_reset(&c->law, p); /* filters (P-16), point_check, spin_check */
    c->n_transitions++;
    return 1u;
}

/* 1 if `to` is reachable from `from` by ground command in Table 6-1: any mode -> Idle ("Ground
 * Command" in the Idle column), Idle -> any mode (the Idle row), or `to` = `from` (no mode change).
 * Every other cell is "None" or an autonomous condition only; in particular Spin is entered by ground
 * only from Idle (sec 5.3). Shared by GROUND_MODE and MODE_COMMAND so that both obey the same table.
 * Seed Sec 5.2-5.5, 6.6 (Table 6-1); HESSI-5.3-R1, HESSI-5.5-R1, HESSI-6.6-R8; P-20. */
static uint8_t ctrl_ground_path_ok(uint8_t from, uint8_t to)
{
    return ((to == from) || (to == HESSI_CTRL_MODE_IDLE) || (from == HESSI_CTRL_MODE_IDLE)) ? 1u : 0u;
}

/* ------------------------------------------------------------------ public API */

/* Seed Sec 5.1 (wake-up mode), Sec 7.1 (MODE_COMMAND, POINT_CHECK, SPIN_CHECK defaults), Sec 7.2;
 * HESSI-5.1-R1, HESSI-7.2-R2; T-09. */
void hessi_ctrl_init(hessi_ctrl_state_t *c, const hessi_params_t *p)
{
    double mc;

    if (c == NULL) {
        return;
    }
    (void)memset(c, 0, sizeof(*c));
    c->mode = HESSI_CTRL_MODE_ACQ;
    if (p != NULL) {
        mc = p->v[HESSI_P_MODE_COMMAND];
        if ((mc >= 1.0) && (mc <= 5.0)) {
            c->mode = (uint8_t)mc; /* integral 1..5 by the parameter table validation */
        }
    }
    c->to_idle_flag = 0u;
    c->ground_mode = 0u;
    hessi_law_init(&c->law, p); /* point_check = POINT_CHECK, spin_check = SPIN_CHECK, filters reset */
}

/* Seed Sec 5.5, Sec 6.6 (Table 6-1 ground paths), Sec 7.2 (ground_mode holds the mode);
 * HESSI-5.5-R1, HESSI-6.6-R4, -R5, -R7, -R8, HESSI-7.2-R2, HESSI-7.3-R1; P-20. */
int hessi_ctrl_ground_mode(hessi_ctrl_state_t *c, const hessi_params_t *p, uint8_t ground_mode)
{
    if ((c == NULL) || (p == NULL)) {
        return HESSI_CTRL_NOT_ALLOWED;
    }
    if (ground_mode == 0u) {
        c->ground_mode = 0u; /* release: autonomous logic resumes, mode unchanged */
        return HESSI_CTRL_ACCEPTED;
    }
    if (ground_mode > HESSI_CTRL_MODE_IDLE) {
        c->n_ground_rejected++; /* range-checked by the node; defensive */
        return HESSI_CTRL_NOT_ALLOWED;
    }
    if (ground_mode == c->mode) {
        c->ground_mode = ground_mode; /* hold the current mode; no re-entry, flag kept */
        return HESSI_CTRL_ACCEPTED;
    }
    if (ctrl_ground_path_ok(c->mode, ground_mode) != 0u) {
        (void)ctrl_enter_mode(c, p, ground_mode);
        if (ground_mode == HESSI_CTRL_MODE_IDLE) {
            c->to_idle_flag = 0u; /* ground-commanded Idle entry (Table 7-4) */
        }
        c->ground_mode = ground_mode;
        return HESSI_CTRL_ACCEPTED;
    }
    c->n_ground_rejected++; /* not a Table 6-1 ground path (P-20) */
    return HESSI_CTRL_NOT_ALLOWED;
}

/* Seed Sec 7.1 (MODE_COMMAND*), Sec 7.2 ("mode_command simply initializes the mode"), Sec 5.3, 6.6
 * (Table 6-1 ground paths, as for ground_mode; D-091); HESSI-7.2-R2, HESSI-5.3-R1, HESSI-6.6-R8,
 * HESSI-7.3-R1. */
int hessi_ctrl_mode_command_allowed(const hessi_ctrl_state_t *c, uint8_t mode)
{
    if (c == NULL) {
        return HESSI_CTRL_NOT_ALLOWED;
    }
    if ((mode < HESSI_CTRL_MODE_ACQ) || (mode > HESSI_CTRL_MODE_IDLE) || (c->ground_mode != 0u)) {
        return HESSI_CTRL_NOT_ALLOWED; /* not a mode, or ground_mode holds the mode (sec 7.2) */
    }
    return (ctrl_ground_path_ok(c->mode, mode) != 0u) ? HESSI_CTRL_ACCEPTED : HESSI_CTRL_NOT_ALLOWED;
}

/* Seed Sec 7.1 (MODE_COMMAND*), Sec 7.2, Sec 5.3, 6.6 (Table 6-1); HESSI-7.2-R2, HESSI-5.3-R1,
 * HESSI-6.6-R8, HESSI-7.3-R1; D-091. */
int hessi_ctrl_mode_command(hessi_ctrl_state_t *c, const hessi_params_t *p, uint8_t mode)
{
    if ((c == NULL) || (p == NULL)) {
        return HESSI_CTRL_NOT_ALLOWED;
    }
    if (hessi_ctrl_mode_command_allowed(c, mode) != HESSI_CTRL_ACCEPTED) {
        c->n_mode_cmd_ignored++;
        return HESSI_CTRL_NOT_ALLOWED;
    }
    if (ctrl_enter_mode(c, p, mode) != 0u) {
        if (mode == HESSI_CTRL_MODE_IDLE) {
            c->to_idle_flag = 0u; /* commanded, not autonomous (Table 7-4) */
        }
    }
    return HESSI_CTRL_ACCEPTED;
}

/* ------------------------------------------------------------------ cycle */

/* Validate this cycle's sensor picture (seed Sec 4 -> Sec 6, Table 7-2) and pick the fine sensor
 * (sun_sensor_toggle: HESSI-4.4-R6, HESSI-6.4.1-R6, HESSI-7.2-R3). Counts bad inputs; P-17.
 * Units: B [T], Omega [rad/s], S [-]. */
static void ctrl_inputs(hessi_ctrl_state_t *c, const hessi_sense_t *s, uint8_t toggle, hessi_law_in_t *in)
{
    const double *sv;
    uint8_t spi;
    int i;

    in->b_ok = ctrl_vec_ok(s->bf, 3, HESSI_CTRL_B_MAX);
    if (in->b_ok == 0u) {
        c->n_bad_input++;
    }
    in->omega = 0.0;
    in->rate_ok = 0u;
    if (!isfinite(s->omega_hat) || (fabs(s->omega_hat) > HESSI_CTRL_OMEGA_MAX)) {
        c->n_bad_input++;
    } else if (s->omega_valid != 0u) {
        in->omega = s->omega_hat;
        in->rate_ok = 1u;
    } else {
        /* estimate not yet valid: rate conditions false, laws use Omega_hat = 0 */
    }
    if (toggle > 1u) {
        c->n_bad_input++; /* range-checked by the node; defensive: primary sensor */
    }
    if (toggle == 1u) {
        in->fine_id = HESSI_LAW_SRC_SAS;
        sv = s->s_sas;
        spi = s->spi_sas;
    } else {
        in->fine_id = HESSI_LAW_SRC_FSS;
        sv = s->s_fss;
        spi = s->spi_fss;
    }
    in->fine_spi = (spi != 0u) ? 1u : 0u;
    if ((in->fine_spi != 0u) && (ctrl_vec_ok(sv, 3, HESSI_CTRL_S_MAX) == 0u)) {
        c->n_bad_input++;
        in->fine_spi = 0u;
    }
    in->css_spi = (s->spi_css != 0u) ? 1u : 0u;
    if ((in->css_spi != 0u) && (ctrl_vec_ok(s->s_css, 3, HESSI_CTRL_S_MAX) == 0u)) {
        c->n_bad_input++;
        in->css_spi = 0u;
    }
    for (i = 0; i < 3; i++) {
        in->s_fine[i] = (in->fine_spi != 0u) ? sv[i] : 0.0;
        in->s_css[i] = (in->css_spi != 0u) ? s->s_css[i] : 0.0;
    }
    in->any_sun = ((s->spi_fss != 0u) || (s->spi_css != 0u) || (s->spi_sas != 0u)) ? 1u : 0u;
}

/* P-19 step 4: the autonomous Table 6-1 transitions of the current mode, with the E-TRANS
 * definitions and precedence. Returns the next mode (= current if none) and *flag (Table 7-4).
 * Seed Sec 6.6, Table 6-1, Table 7-4; HESSI-6.6-R1..R9, HESSI-7.3-R1; OCR-15, OCR-16, OCR-23,
 * OCR-24, OCR-37; P-15. Units: beta [rad], Omega [rad/s], t [s]. */
static uint8_t ctrl_transitions(hessi_ctrl_state_t *c, const hessi_params_t *p, const hessi_law_in_t *in,
                                double h, uint8_t *flag)
{
    uint8_t next = c->mode;
    double d_om = fabs(p->v[HESSI_P_NORM_SPIN_COM] - in->omega); /* |Omega_S - Omega_hat| */
    uint8_t cond;
    uint8_t in_band;

    *flag = 0u;
    switch (c->mode) {
    case HESSI_CTRL_MODE_ACQ:
        /* Acq -> Normal: beta < POINT_ACQ2NORM AND Omega > RATE_ACQ2NORM, the whole condition held
         * continuously for TIME_ACQ2NORM (OCR-37); tested before Acq -> Prec */
        cond = ((in->fine_spi != 0u) && (c->beta_pt < p->v[HESSI_P_POINT_ACQ2NORM]) &&
                (in->rate_ok != 0u) && (in->omega > p->v[HESSI_P_RATE_ACQ2NORM])) ? 1u : 0u;
        if (cond != 0u) {
            c->acq2norm_timer += h;
        } else {
            c->acq2norm_timer = 0.0;
        }
        if ((cond != 0u) && (c->acq2norm_timer >= p->v[HESSI_P_TIME_ACQ2NORM])) {
            next = HESSI_CTRL_MODE_NORMAL;
        } else if (c->t_in_mode >= p->v[HESSI_P_TIME_ACQ2PREC]) {
            /* "time since LV release" = time since the first Acquisition cycle (OCR-24): the cycle
             * at t_entry + 9000 s (cycle 72000 counting the entry cycle as 0, T-01) */
            next = HESSI_CTRL_MODE_PREC;
        } else {
            /* stay */
        }
        break;
    case HESSI_CTRL_MODE_PREC:
        in_band = ((in->rate_ok != 0u) && (d_om < p->v[HESSI_P_DRATE_PREC2NORM])) ? 1u : 0u;
        /* D-140: the whole Prec->Normal condition held for TIME_BETA_PERSIST (0 = this cycle alone) */
        cond = ((in->fine_spi != 0u) && (c->beta_pt < p->v[HESSI_P_POINT_PREC2NORM]) && (in_band != 0u)) ? 1u : 0u;
        c->beta_below_timer = (cond != 0u) ? (c->beta_below_timer + h) : 0.0;
        if ((cond != 0u) && (c->beta_below_timer >= p->v[HESSI_P_TIME_BETA_PERSIST])) {
            next = HESSI_CTRL_MODE_NORMAL;
        } else if (cond != 0u) {
            /* waiting for the persistence: neither exit */
        } else if ((in->rate_ok != 0u) && (in_band == 0u)) {
            /* Prec -> Idle (flag 2): beta < POINT_PREC2IDLE (P-15) AND NOT in band; beta from the
             * fine sensor, or from S_CSS while the coarse law runs */
            uint8_t bv = 0u;
            double b5 = 0.0;
            if (in->fine_spi != 0u) {
                bv = 1u;
                b5 = c->beta_pt;
            } else if (in->css_spi != 0u) {
                bv = 1u;
                b5 = c->beta_css;
            } else {
                /* no Sun sensor: beta condition false */
            }
            if ((bv != 0u) && (b5 < p->v[HESSI_P_POINT_PREC2IDLE])) {
                next = HESSI_CTRL_MODE_IDLE;
                *flag = 2u;
            }
        } else {
            /* stay */
        }
        break;
    case HESSI_CTRL_MODE_NORMAL:
        /* flag 3 (pointing, on this cycle's gamma_f, only while SPI = 1) before flag 4 (rate) */
        if ((in->fine_spi != 0u) && (c->law.fine.stepped != 0u) &&
            (c->law.gamma_f > p->v[HESSI_P_POINT_NORM2IDLE])) {
            next = HESSI_CTRL_MODE_IDLE;
            *flag = 3u;
        } else if ((in->rate_ok != 0u) && (d_om >= p->v[HESSI_P_DRATE_NORM2IDLE])) {
            next = HESSI_CTRL_MODE_IDLE;
            *flag = 4u;
        } else {
            /* stay */
        }
        break;
    case HESSI_CTRL_MODE_SPIN:
        /* both exits need the rate in band AND a beta measurement (SPI = 1) */
        in_band = ((in->rate_ok != 0u) && (d_om < p->v[HESSI_P_DRATE_SPIN2NORM])) ? 1u : 0u;
        /* D-140: each exit's condition (rate in band, SPI = 1, beta on its side of the gate) held for
         * TIME_BETA_PERSIST; 0 = the spec, the first cycle in band decides */
        if ((in_band != 0u) && (in->fine_spi != 0u)) {
            if (c->beta_pt < p->v[HESSI_P_POINT_SPIN2NORM]) {
                c->beta_below_timer += h;
                c->beta_above_timer = 0.0;
                if (c->beta_below_timer >= p->v[HESSI_P_TIME_BETA_PERSIST]) {
                    next = HESSI_CTRL_MODE_NORMAL;
                }
            } else {
                c->beta_above_timer += h;
                c->beta_below_timer = 0.0;
                if (c->beta_above_timer >= p->v[HESSI_P_TIME_BETA_PERSIST]) {
                    next = HESSI_CTRL_MODE_IDLE;
                    *flag = 5u;
                }
            }
        } else {
            c->beta_below_timer = 0.0;
            c->beta_above_timer = 0.0;
        }
        break;
    case HESSI_CTRL_MODE_IDLE:
        /* exit by ground command only (HESSI-5.5-R1, HESSI-6.6-R8) */
        break;
    default:
        break;
    }
    return next;
}

/* One 8 Hz cycle: P-19 steps 4 (transitions), 5 (mode-entry resets), 6 (law), then the current
 * scaling and clip. Seed Sec 6.1-6.6; requirements as listed in hessi_ctrl.h.
 * Units: h [s], m_out [A*m^2], i_out [A]. */
void hessi_ctrl_step(hessi_ctrl_state_t *c, const hessi_params_t *p, const hessi_sense_t *s,
                     uint8_t sun_sensor_toggle, double h, double m_out[3], double i_out[3])
{
    hessi_law_in_t in;
    double m[3] = {0.0, 0.0, 0.0};
    double sf;
    double i_max;
    uint8_t next;
    uint8_t flag = 0u;
    uint8_t clipped = 0u;
    int i;

    ctrl_zero3(m_out);
    ctrl_zero3(i_out);
    if ((c == NULL) || (p == NULL)) {
        return;
    }
    ctrl_zero3(c->m_cmd);
    ctrl_zero3(c->i_cmd);
    if ((s == NULL) || !isfinite(h) || !(h > 0.0)) {
        c->n_bad_input++;
        return;
    }
    if ((c->mode < HESSI_CTRL_MODE_ACQ) || (c->mode > HESSI_CTRL_MODE_IDLE)) {
        c->n_bad_input++; /* corrupted mode: safe hold */
        (void)ctrl_enter_mode(c, p, HESSI_CTRL_MODE_IDLE);
        c->to_idle_flag = 0u;
    }

    ctrl_inputs(c, s, sun_sensor_toggle, &in);

    /* pointing errors of this cycle (E-TRANS beta, OCR-17) */
    c->beta_valid = in.fine_spi;
    c->beta_pt = (in.fine_spi != 0u) ? hessi_law_point_err(in.s_fine[2]) : 0.0;
    c->beta_css = (in.css_spi != 0u) ? hessi_law_point_err(in.s_css[2]) : 0.0;

    /* fine chain not yet run; Normal tests this cycle's gamma_f, so its chain runs before the test */
    hessi_law_begin_cycle(&c->law, p, c->mode, &in, h);

    /* step 4: autonomous transitions, suppressed by a ground hold (P-20) */
    if (c->ground_mode == 0u) {
        next = ctrl_transitions(c, p, &in, h, &flag);
        /* step 5: mode entry */
        if (ctrl_enter_mode(c, p, next) != 0u) {
            c->n_autonomous++;
            if (next == HESSI_CTRL_MODE_IDLE) {
                c->to_idle_flag = flag; /* 2..5 */
            }
        }
    } else {
        c->acq2norm_timer = 0.0; /* persistence is observed under autonomous control only */
        c->beta_below_timer = 0.0;
        c->beta_above_timer = 0.0;
    }

    /* step 6: the law of the (new) mode (an idle fine chain is marked for re-initialisation, P-16) */
    hessi_law_step(&c->law, p, c->mode, s, &in, c->beta_pt, h, m);
    c->t_in_mode += h; /* 0 during a mode's first cycle, k*h in its k-th following cycle */

    /* outputs: finite, I = SF_TQR * M, per-rod clip +-TQR_I_MAX (P-06, Table 7-3) */
    for (i = 0; i < 3; i++) {
        if (!isfinite(m[i])) {
            ctrl_zero3(m);
            c->n_bad_input++;
            break;
        }
    }
    sf = p->v[HESSI_P_SF_TQR];
    i_max = p->v[HESSI_P_TQR_I_MAX];
    if (!(i_max >= 0.0) || !isfinite(i_max)) {
        i_max = 0.0;
    }
    for (i = 0; i < 3; i++) {
        double cur = 0.0; /* [A] */
        if (c->mode != HESSI_CTRL_MODE_IDLE) {
            cur = sf * m[i];
            if (!isfinite(cur)) {
                cur = 0.0;
            } else if (cur > i_max) {
                cur = i_max;
                clipped = 1u;
            } else if (cur < -i_max) {
                cur = -i_max;
                clipped = 1u;
            } else {
                /* inside */
            }
        } else {
            m[i] = 0.0; /* seed Sec 6.5: exactly zero */
        }
        c->m_cmd[i] = m[i];
        c->i_cmd[i] = cur;
        if (m_out != NULL) {
            m_out[i] = m[i];
        }
        if (i_out != NULL) {
            i_out[i] = cur;
        }
    }
    if (clipped != 0u) {
        c->n_clip++;
    }
}
