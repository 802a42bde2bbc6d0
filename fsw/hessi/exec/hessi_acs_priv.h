/*
 * hessi_acs_priv.h - what the HESSI ACS node's role files share; not part of the public API (that is
 * hessi_acs.h). The node is split by role (issue 12, cFS sample_app style):
 *   exec/hessi_acs.c       power-on and the executive: STEP(k) -> the 8 Hz cycle in the P-19 order
 *   exec/hessi_acs_rx.c    receive: frames into the latched inputs (Table 7-2) and the command queue
 *   exec/hessi_acs_cmds.c   ground commands (Table 7-1 single and whole-table uplink, ground_mode,
 *                          sun_sensor_toggle) and their acknowledgements
 *   exec/hessi_acs_tlm.c   transmit: the output queue, TQR_CMD, the Table 7-3 telemetry, DONE(k)
 * Seed 001 Sec 4-7; DESIGN.md Sec 3, 4, 7.
 */
#ifndef HESSI_ACS_PRIV_H
#define HESSI_ACS_PRIV_H

#include <stdint.h>

#include "fsw_can.h"
#include "hessi_acs.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- executive (exec/hessi_acs.c) ---- */

/* STEP(k): tick check, the 8 Hz cycle, DONE(k). DESIGN.md Sec 4; P-19. */
void hessi_acs_exec_step(hessi_acs_t *acs, const fsw_can_frame_t *frame);

/* ---- commands (exec/hessi_acs_cmds.c) ---- */

/* One queued ground command, acknowledged. Seed Sec 7.1, 7.2; HESSI-7.1-R1, HESSI-7.2-R2. */
void hessi_acs_cmd_handle(hessi_acs_t *acs, const hessi_cmd_t *c);

/* Value of command id now in effect. Seed Sec 7.1, 7.2; HESSI-7.3-R2. */
double hessi_acs_cmd_value(const hessi_acs_t *acs, uint16_t id);

/* ---- transmit (exec/hessi_acs_tlm.c) ---- */

/* Queue one frame (dropped and counted when the queue is full). DESIGN.md Sec 4, 7. */
void hessi_acs_tx_push(hessi_acs_t *acs, uint32_t id, const uint8_t *data, int len);

/* One row of the output schedule: the frame `send` queues on the ticks with tick % period == offset. */
typedef struct {
    uint32_t period; /* [ticks of 1/8 s], >= 1 */
    uint32_t offset; /* [ticks], < period */
    void (*send)(hessi_acs_t *acs, uint32_t tick);
} hessi_tlm_row_t;

#define HESSI_TLM_ROWS 14u                 /* frames queued per STEP at most (before DONE) */
#define HESSI_HOUSEKEEPING_PERIOD_TICKS 8u /* 1 Hz status and counters [ticks] */

/* The output schedule, in queue order (exec/hessi_acs_tlm.c). Seed Table 7-3; DESIGN.md Sec 4. */
extern const hessi_tlm_row_t HESSI_TLM_SCHEDULE[HESSI_TLM_ROWS];

/* Number of bad schedule rows (period 0, offset >= period, no frame); 0 for the flight table. */
uint32_t hessi_acs_tlm_schedule_check(void);

/* TQR_CMD and this tick's telemetry: the due rows of HESSI_TLM_SCHEDULE (P-19 step 7). Seed Table 7-3;
 * HESSI-7.3-R1, HESSI-7.3-R2. */
void hessi_acs_tlm_send(hessi_acs_t *acs, uint32_t tick);

/* DONE(k), the last frame of a tick. DESIGN.md Sec 4. */
void hessi_acs_tlm_done(hessi_acs_t *acs, uint32_t tick);

#ifdef __cplusplus
}
#endif

#endif /* HESSI_ACS_PRIV_H */
