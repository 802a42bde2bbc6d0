/*
 * hessi_sas.h - HESSI solar aspect system (the imager's SAS, via the IDPU): E-SAS propagation and
 * fusion (seed Sec 4.4).
 *
 * Requirements: HESSI-4.4-R1..R5, HESSI-3.3-R5. Decisions: OCR-27, OCR-28, P-10.
 *
 * E-SAS propagation and fusion, seed Sec 4.4 (digest E-SAS), every 8 Hz cycle:
 *       pair i (1..8) valid unless X_i == -128 or Y_i == -128           (HESSI-4.4-R3)
 *       dT_i  = SAS_DELAY - (i - 1) h + (t_now - t_read), h = 0.125 s  (OCR-27, HESSI-4.4-R5)
 *       phi_i = omega_hat dT_i                                          [rad]
 *       S_x,i = (X_i cos phi_i + Y_i sin phi_i)/128 (pi/180)            (HESSI-4.4-R4, OCR-28)
 *       S_y,i = (Y_i cos phi_i - X_i sin phi_i)/128 (pi/180)
 *       S_z,i = sqrt(1 - S_x,i^2 - S_y,i^2)
 *       S_SAS = normalised mean of the valid S_i; SPI_SAS = any valid    (P-10)
 *     t_read is the SC_time of the cycle in which the packet was received; with nominal timing
 *     (packet delivered at SAS_time + 2.5 s) t_read = t_packet + SAS_DELAY, so dT_1 = t_now -
 *     SAS_time exactly. SAS_DELAY stays the propagation parameter the spec defines (the ground can
 *     tune it); t_packet (SAS_time, pair 1) is kept for telemetry (latency = t_read - t_packet).
 *     Stale: no new packet for more than cfg.stale_s (default HESSI_SAS_STALE_S: t_now - t_read > 5 s)
 *     -> SPI_SAS = 0.
 *     t_now earlier than t_read by more than h/2 (clock jump): SPI_SAS = 0 that cycle, counted.
 *
 * Module shape (issue 12): hessi_sas_cfg_t (the packet timing) with hessi_sas_cfg_default,
 * hessi_sas_cfg_check and hessi_sas_load; the caller-owned hessi_sas_state_t holds the
 * configuration in effect; hessi_sas_init / hessi_sas_reset; one hessi_sas_step per 8 Hz cycle,
 * and hessi_sas_packet, the packet input. Bad input (NaN, Inf, bad parameters) never produces a NaN
 * output; it is counted in the state. No statics, no heap, no I/O.
 */
#ifndef HESSI_SAS_H
#define HESSI_SAS_H

#include <stdint.h>

#include "hessi_params.h"
#include "hessi_sun_common.h"

#ifdef __cplusplus
extern "C" {
#endif

#define HESSI_SAS_PAIRS 8            /* pairs per SAS packet (HESSI-4.4-R1)                    [-] */
#define HESSI_SAS_H_S 0.125          /* spacing of the pairs, IDPU 8 Hz (HESSI-4.4-R1)         [s] */
#define HESSI_SAS_STALE_S 5.0        /* no new packet for longer -> stale, SPI_SAS = 0         [s] */
#define HESSI_SAS_NONE (-128)        /* count value meaning "no solution" (HESSI-4.4-R3)       [-] */

/* SAS configuration: packet timing (seed Sec 4.4). Build-time, not uplinked; SAS_DELAY is Table 7-1. */
typedef struct {
    double h_s;     /* spacing of the pairs in a packet, IDPU 8 Hz: HESSI_SAS_H_S [s] */
    double stale_s; /* no new packet for longer -> stale, SPI_SAS = 0: HESSI_SAS_STALE_S [s] */
} hessi_sas_cfg_t;

/* E-SAS state and outputs (seed Sec 4.4) - one per node. */
typedef struct {
    hessi_sas_cfg_t cfg;  /* timing in effect (changed only by hessi_sas_load) */
    uint32_t n_rejected_loads; /* loads rejected whole by hessi_sas_cfg_check [-] */
    int8_t x[8], y[8];    /* last packet's counts, pair 1..8 [counts, 1/128 deg] */
    double t_packet;      /* SAS_time of the last packet (pair 1) [s] */
    uint8_t have;         /* 1 once a packet was accepted [-] */
    double s[3];          /* fused S_SAS, propagated to t_now, body frame (P-10) [-]; 0 until valid, held otherwise */
    uint8_t spi;          /* SPI_SAS: any valid pair, packet not stale, good inputs [-] */
    uint8_t n_valid;      /* valid pairs fused this cycle, 0..8 [-] */
    uint8_t spi_i[8];     /* SPI_SAS_i per pair this cycle [-] */
    double t_read;        /* SC_time at which the last packet was received [s] */
    double latency;       /* t_read - t_packet of the last packet (nominal 2.5 s) [s] */
    double age;           /* dT_1 = SAS_DELAY + (t_now - t_read), age of pair 1 this cycle [s] */
    uint8_t stale;        /* 1 if t_now - t_read > cfg.stale_s [-] */
    uint32_t n_packets;   /* telemetry: packets accepted [-] */
    uint32_t n_stale;     /* telemetry: packets that went stale (counted once per packet) [-] */
    uint32_t n_bad_input; /* telemetry: rejected packets / cycles with non-finite time, rate or SAS_DELAY [-] */
    uint32_t n_bad_time;  /* telemetry: cycles with t_now earlier than t_read by more than h/2 (SPI = 0) [-] */
    uint32_t n_cycles;    /* telemetry: processed cycles [-] */
} hessi_sas_state_t;

/* The packet timing of seed Sec 4.4: h_s = HESSI_SAS_H_S, stale_s = HESSI_SAS_STALE_S. Seed Sec 4.4;
 * HESSI-4.4-R1, HESSI-4.4-R5. */
void hessi_sas_cfg_default(hessi_sas_cfg_t *cfg);

/* Validate: h_s and stale_s finite and > 0. Returns HESSI_SUN_OK or HESSI_SUN_EINVAL (also for NULL).
 * Seed Sec 4.4. */
int hessi_sas_cfg_check(const hessi_sas_cfg_t *cfg);

/* Whole-table load: validated, then copied into st->cfg; on any error nothing changes and
 * n_rejected_loads is counted. Seed Sec 4.4; DESIGN.md Sec 7. */
int hessi_sas_load(hessi_sas_state_t *st, const hessi_sas_cfg_t *cfg);

/* Power-on: default timing, n_rejected_loads = 0, then hessi_sas_reset. Seed Sec 4.4, 5.1. */
void hessi_sas_init(hessi_sas_state_t *st);

/* Reset: no packet, S_SAS = 0, SPI = 0, counters 0; timing and n_rejected_loads kept. Seed Sec 4.4,
 * 5.1; HESSI-4.4-R3. */
void hessi_sas_reset(hessi_sas_state_t *st);

/* Store one SAS packet: x, y = SASx1..8, SASy1..8 [counts], t_packet = SAS_time of pair 1 [s],
 * t_read = SC_time of the cycle in which the packet was received [s]. A non-finite time rejects
 * the packet (counted in n_bad_input; the previous packet stays in use).
 * Seed Sec 4.4; HESSI-4.4-R1, HESSI-4.4-R2, HESSI-4.4-R5; OCR-27, P-10. */
void hessi_sas_packet(hessi_sas_state_t *st, const int8_t x[8], const int8_t y[8], double t_packet,
                      double t_read);

/* One 8 Hz E-SAS cycle (timing st->cfg): propagate each valid pair of the stored packet to t_now through
 * omega_hat dT_i about Z_B, fuse (normalised mean), SPI_SAS = any valid. omega_hat [rad/s],
 * t_now = SC_time of this cycle [s], SAS_DELAY [s] from p. Non-finite omega_hat / t_now /
 * SAS_DELAY: SPI_SAS = 0, S held, counted. Seed Sec 4.4; HESSI-4.4-R1..R5, HESSI-3.2-R5,
 * HESSI-3.3-R5; OCR-27, OCR-28, P-10. */
void hessi_sas_step(hessi_sas_state_t *st, const hessi_params_t *p, double omega_hat, double t_now);

#ifdef __cplusplus
}
#endif

#endif /* HESSI_SAS_H */
