/*
 * gro_atterr.h - GRO OBC attitude error computation ATTERR (seed 000 Sec 5.2.3.3, lines 3666-3747;
 * digest D sec 0, 2.1, 2.3, 2.5 items 9, 10). Requirements: GRO-5.2.3.3-R1 .. R9,
 * GRO-5.2.3.1.1-R2.
 *
 * Conventions (digest D sec 0, gro_appc.h): q[0..2] vector, q[3] scalar; EULERC(q) maps reference
 * components to body components; a (x) b = gro_quat_mul (EULERC(a (x) b) = EULERC(a) EULERC(b)).
 *   D, DTCP  : ECI -> commanded observatory axes (D: DBC, modes 1..5; DTCP: THRUSTR, modes 6, 7)
 *   QOA      : ACAD -> observatory axes (DBC; the same quaternion ORIENT uses: EPO = QOA (x) EPA)
 *   EPA      : ECI -> ACAD body, estimated (KININT)
 *
 * One step (gro_atterr_step):
 *   E-0 CMDTMP = D (ACADM 1..5) or DTCP (ACADM 6, 7)                               (R3)
 *   E-1 TARATT = M_QOA CMDTMP as printed = -(conj(QOA) (x) CMDTMP)                 (R4)
 *       => EULERC(TARATT) = EULERC(QOA)^T EULERC(CMDTMP): ECI -> commanded ACAD body. This is the
 *       "offset pointing": the observatory frame, offset from the ACAD body by QOA, is put on the
 *       command; the ACAD body target is the command rotated back by QOA.
 *       TARATT4 < 0 -> TARATT = -TARATT                                            (R5)
 *   E-2 C = M_TAR (EPA1, EPA2, EPA3, -EPA4) as printed = TARATT (x) (-conj EPA)    (R6)
 *       => EULERC(C) = EULERC(TARATT) EULERC(EPA)^T: current body -> target body.
 *       C4 < 0 -> C = -C                                                            (R7)
 *   E-3 E = 2 (C1, C2, C3): commanded minus actual about the ACAD body axes, rad    (R8)
 *       (= 2 sin(phi/2) * axis: exact for small errors, at most 2 for a 180 deg error).
 * Decision (digest D sec 2.3, sec 2.5 item 10): the printed E-1 matrix, questioned by the source,
 * is correct up to the overall quaternion sign, which R5 removes; both matrices are used as printed.
 * ACADM 8, 9 (App. D THRCOM, ORBCON) and any other value are rejected (digest D sec 4 item 7).
 *
 * Rate (R1, R2): every 512 ms in modes 1..5, 256 ms in modes 6, 7, after KININT (and ATTEST), before
 * WHECON / HLTCON / LLTCON and ANTCON (gro_sched.c, Table 5-5).
 *
 * Bad input: ACADM outside 1..7, or the selected command, QOA or EPA non-finite, zero, or
 * | |q| - 1 | > qnorm_tol: outputs held (E, TARATT, C from the last good step; valid unchanged),
 * counted. Inputs within the tolerance are normalised before use. All state in gro_atterr_state_t.
 *
 * Module shape (issue 12): gro_atterr_cfg_t (const GRO_ATTERR_CFG_DEFAULT, gro_atterr_cfg_default,
 * gro_atterr_cfg_check, validated gro_atterr_load), caller-owned gro_atterr_state_t, gro_atterr_init,
 * one gro_atterr_step per cycle. D, DTCP, QOA are the node's command variables (App. D DBCs loaded by
 * ground) and are passed to the step, not held in the cfg.
 */
#ifndef GRO_ATTERR_H
#define GRO_ATTERR_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define GRO_ATTERR_OK 0
#define GRO_ATTERR_EINVAL (-1)
#define GRO_ATTERR_QNORM_TOL_LIMIT 0.1

typedef struct {
    double qnorm_tol; /* accepted | |q| - 1 | of D, DTCP, QOA, EPA (default 0.01, as ORIENT) [-] */
} gro_atterr_cfg_t;

extern const gro_atterr_cfg_t GRO_ATTERR_CFG_DEFAULT;

/* Copy GRO_ATTERR_CFG_DEFAULT into *cfg (NULL ignored). */
void gro_atterr_cfg_default(gro_atterr_cfg_t *cfg);

typedef struct {
    gro_atterr_cfg_t cfg;
    double cmdtmp[4];     /* CMDTMP used by the last good step (normalised)               */
    double taratt[4];     /* TARATT: ECI -> commanded ACAD body, q4 >= 0 (-> ANTCON, R9)   */
    double c[4];          /* error quaternion, current -> target body, c4 >= 0             */
    double e[3];          /* E_X, E_Y, E_Z commanded minus actual [rad] (-> control, R9)   */
    uint8_t cmd_src;      /* 0 = D, 1 = DTCP at the last good step                         */
    uint8_t valid;        /* 1 after the first good step                                   */
    uint32_t n_step;
    uint32_t n_bad_mode;       /* ACADM not 1..7                                          */
    uint32_t n_bad_cmd;        /* selected command quaternion rejected                    */
    uint32_t n_bad_qoa;        /* QOA rejected                                            */
    uint32_t n_bad_epa;        /* EPA rejected                                            */
    uint32_t n_rejected_loads; /* config loads rejected                                   */
} gro_atterr_state_t;

/* 0 < qnorm_tol <= 0.1, finite (a NaN fails). Returns GRO_ATTERR_OK / GRO_ATTERR_EINVAL (also for NULL). */
int gro_atterr_cfg_check(const gro_atterr_cfg_t *cfg);

/* Default config; TARATT = C = (0, 0, 0, 1), E = 0, valid = 0, counters 0. */
void gro_atterr_init(gro_atterr_state_t *s);

/* Whole-table load, rejected entirely (counted) on error. */
int gro_atterr_load(gro_atterr_state_t *s, const gro_atterr_cfg_t *cfg);

/* One ATTERR cycle. d = D (DBC), dtcp = DTCP (THRUSTR; may be NULL while THRUSTR does not exist,
 * then modes 6, 7 are rejected as a bad command), qoa = QOA (DBC), epa = EPA (KININT).
 * Returns GRO_ATTERR_OK or GRO_ATTERR_EINVAL (outputs held, counted). */
int gro_atterr_step(gro_atterr_state_t *s, uint8_t acadm, const double d[4], const double dtcp[4],
                    const double qoa[4], const double epa[4]);

#ifdef __cplusplus
}
#endif

#endif /* GRO_ATTERR_H */
