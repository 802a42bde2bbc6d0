/*
 * hessi_acq.c - HESSI Acquisition mode modified B-dot law (seed Sec 6.1, digest E-ACQ).
 * Requirements: HESSI-6.1-R1, HESSI-6.1-R2, HESSI-6.1-R3, HESSI-5.1-R1.
 * Decisions: OCR-02 (unity DC gain low-pass), OCR-25/P-12 (vector limit), P-06 (sf_TQR and the
 * +-TQR_I_MAX per-rod clip), P-16 (initialisation at mode entry).
 */
#include "hessi_acq.h"

#include <math.h>
#include <stddef.h>

/* Zero a 3-vector output if present (Idle-like safe output). Seed Sec 6.1; HESSI-6.1-R3. Units as the caller. */
static void hessi_acq_zero3(double v[3])
{
    int i;

    if (v != NULL) {
        for (i = 0; i < 3; i++) {
            v[i] = 0.0;
        }
    }
}

/* Seed Sec 5.1 (power-on), Sec 6.1; HESSI-5.1-R1, HESSI-6.1-R2; P-16. */
void hessi_acq_init(hessi_acq_state_t *s)
{
    hessi_acq_reset(s);
}

/* Seed Sec 6.1, Sec 6.6 (mode entry); HESSI-6.1-R2, HESSI-5.1-R1; P-16. */
void hessi_acq_reset(hessi_acq_state_t *s)
{
    if (s == NULL) {
        return;
    }
    hessi_d3_reset(&s->deriv);
    hessi_lp3_reset(&s->lp);
    hessi_acq_zero3(s->bdot_raw);
    hessi_acq_zero3(s->bdot_f);
    hessi_acq_zero3(s->m_unsat);
    hessi_acq_zero3(s->m_cmd);
    hessi_acq_zero3(s->i_cmd);
    s->saturated = 0u;
    s->clipped = 0u;
    s->n_cycles = 0u;
    s->n_sat = 0u;
    s->n_clip = 0u;
    s->n_bad_input = 0u;
}

/* Seed Sec 6.1; HESSI-6.1-R1 (drive Bdot_z -> 0, Bdot_x -> Omega_A*B_y, Bdot_y -> -Omega_A*B_x),
 * HESSI-6.1-R2 (Bdot_f = LP_{a_f_low} o BDF2 of B_f, unity DC gain OCR-02),
 * HESSI-6.1-R3 (M = -k_A*(...), |M| <= M_high, I_M = sf_TQR*M).
 * Units: bf [T], h [s], k_A [A*m^2*s/T], Omega_A [rad/s], M [A*m^2], I [A]. */
void hessi_acq_step(hessi_acq_state_t *s, const hessi_params_t *p, const double bf[3], double h,
                    double m_out[3], double i_out[3])
{
    double k_a;
    double om_a;
    double m_high;
    double sf;
    double i_max;
    double e[3]; /* law error vector [T/s] */
    double nm;   /* |M| before the limit [A*m^2] */
    int i;
    int ok = 1;

    if ((s == NULL) || (p == NULL) || (bf == NULL)) {
        hessi_acq_zero3(m_out);
        hessi_acq_zero3(i_out);
        return;
    }
    for (i = 0; i < 3; i++) {
        if (!isfinite(bf[i])) {
            ok = 0;
        }
    }
    if (!isfinite(h) || !(h > 0.0)) {
        ok = 0;
    }
    if (ok == 0) {
        s->n_bad_input++;
        hessi_acq_zero3(s->m_unsat);
        hessi_acq_zero3(s->m_cmd);
        hessi_acq_zero3(s->i_cmd);
        s->saturated = 0u;
        s->clipped = 0u;
        hessi_acq_zero3(m_out);
        hessi_acq_zero3(i_out);
        return;
    }
    s->n_cycles++;

    k_a = p->v[HESSI_P_ACQ_GAIN];
    om_a = p->v[HESSI_P_ACQ_SPIN_COM];
    m_high = p->v[HESSI_P_TQR_SAT_HIGH];
    sf = p->v[HESSI_P_SF_TQR];
    i_max = p->v[HESSI_P_TQR_I_MAX];

    /* HESSI-6.1-R2: BDF2 then the unity-DC-gain low-pass (P-16 start: derivative 0) */
    hessi_d3_step(&s->deriv, h, bf, s->bdot_raw);
    hessi_lp3_step(&s->lp, p->v[HESSI_P_A_F_LOW], h, s->bdot_raw, s->bdot_f);

    /* HESSI-6.1-R1/R3: modified B-dot */
    e[0] = s->bdot_f[0] - om_a * bf[1];
    e[1] = s->bdot_f[1] + om_a * bf[0];
    e[2] = s->bdot_f[2];
    for (i = 0; i < 3; i++) {
        s->m_unsat[i] = -k_a * e[i];
    }
    nm = sqrt(s->m_unsat[0] * s->m_unsat[0] + s->m_unsat[1] * s->m_unsat[1] +
              s->m_unsat[2] * s->m_unsat[2]);

    /* P-12 / OCR-25: direction-preserving vector limit |M| <= M_high */
    s->saturated = 0u;
    if (!isfinite(nm)) {
        hessi_acq_zero3(s->m_cmd); /* cannot happen for finite B_f and ranged params; fail safe */
        s->saturated = 1u;
    } else if (nm > m_high) {
        double scale = m_high / nm; /* nm > m_high >= 0, so nm > 0 */
        for (i = 0; i < 3; i++) {
            s->m_cmd[i] = s->m_unsat[i] * scale;
        }
        s->saturated = 1u;
    } else {
        for (i = 0; i < 3; i++) {
            s->m_cmd[i] = s->m_unsat[i];
        }
    }
    if (s->saturated != 0u) {
        s->n_sat++;
    }

    /* P-06: I_M = sf_TQR * M, then the per-rod +-TQR_I_MAX clip (Table 7-3 +-0.25 A) */
    s->clipped = 0u;
    for (i = 0; i < 3; i++) {
        double cur = sf * s->m_cmd[i]; /* [A] */
        if (cur > i_max) {
            cur = i_max;
            s->clipped = 1u;
        } else if (cur < -i_max) {
            cur = -i_max;
            s->clipped = 1u;
        } else {
            /* inside the limit */
        }
        s->i_cmd[i] = cur;
    }
    if (s->clipped != 0u) {
        s->n_clip++;
    }

    for (i = 0; i < 3; i++) {
        if (m_out != NULL) {
            m_out[i] = s->m_cmd[i];
        }
        if (i_out != NULL) {
            i_out[i] = s->i_cmd[i];
        }
    }
}
