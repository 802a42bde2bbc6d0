/*
 * gro_obc_priv.h - what the four files of the GRO OBC node share (not part of the public API, which is
 * gro_obc.h). The node is split by role, cFS sample_app style (seed Sec 5.1; D-059):
 *
 *   gro_obc.c       the executive: init, the minor frame in Table 5-5 order, the ATTEST wiring, MODECON
 *                   and its bus commands
 *   gro_obc_rx.c    bus receive: frames into the input structs, lengths, STEP, PING
 *   gro_obc_cmds.c  App. D command variables pushed into the functions, the DBC patch, CMD_ACK
 *   gro_obc_thrust.c the thruster laws THRUSTR and LLTCON in the executive, OBC_ACT (issue 14)
 *   gro_obc_tlm.c   telemetry packing (every OBC_TLM_* frame), OBC_FHSTn_CMD, DONE_OBC, the transmit queue
 */
#ifndef GRO_OBC_PRIV_H
#define GRO_OBC_PRIV_H

#include <stdint.h>

#include "gro_obc.h"
#include "gro_sched.h"

/* ---------------------------------------------------------------- executive (gro_obc.c) */

/* One minor frame k: Table 5-5 rows due in frame k in row order, each followed by its telemetry
 * (seed Sec 5.1, Table 5-5 note 4; D-059, D-069). Called by the STEP handler before DONE_OBC(k). */
void gro_obc_cycle(gro_obc_t *obc, uint32_t k);

/* ACSINT [ms] as MODECON set it on the last mode entry (512 before the first; GRO-5.2.4.6-R32). */
uint32_t gro_obc_acsint_ms(const gro_obc_t *obc);

/* OBC_HW_CMD: discrete `group` (gro.dbc VAL_ 72), the units in `mask` set to the bits of `value`. */
void gro_obc_send_hw_cmd(gro_obc_t *obc, uint8_t group, uint8_t mask, uint8_t value);

/* The actuator frames, one packer each for every sender (MODECON's Table 5-8 commands and the laws):
 * OBC_ACT with a new ACT_SEQ, the valves, on-time [ms] and AXIS_CODE given (0, 0, 0: the PE levels alone) and
 * the PE levels as MODECON's commands left them; OBC_RW with the four wheel counts (NULL: zero, C.RWTZ);
 * OBC_MTA with a new MTA_SEQ and the three torquer counts (NULL: ZERO_CMD = 1, C.MGTZ). */
void gro_obc_send_act(gro_obc_t *obc, uint8_t valve_mask, uint16_t on_time_ms, uint8_t axis_code);
void gro_obc_send_rw(gro_obc_t *obc, const int32_t cnt[4]);
void gro_obc_send_mta(gro_obc_t *obc, const int32_t cnt[3]);

/* ---------------------------------------------------------------- wheels (gro_obc_wheels.c) */

/* Power-on: WHECON and MAGCON with their default tables, the stored NPM / NMM WHECON tables. */
void gro_obc_wheels_init(gro_obc_t *obc);

/* A MODECON mode entry (mc.out.entered != 0): the WHECON table of NPM / NMM, CMDWHE / CMDMAG from Table 5-6,
 * WHEINIT / MAGINIT to the laws (flags cleared). Called after the entry's other flags. */
void gro_obc_wheels_mode_entry(gro_obc_t *obc);

/* The Table 5-5 rows WHECON and MAGCON: one law cycle and, when CMDxxx = 1 and the OBC owns the actuators,
 * the OBC_RW / OBC_MTA frame. */
void gro_obc_run_whecon(gro_obc_t *obc);
void gro_obc_run_magcon(gro_obc_t *obc);

/* The control-law DBC patch (D-146, gro_obc.h GRO_OBC_PATCH_WHE_* / _MAG_*): owns() 1 for an item id of WHECON /
 * MAGCON; patch() sets item id to x in a copy of its table and loads it only if the whole table validates
 * (gro_whecon_cfg_check / gro_magcon_load). Returns 0 (applied), -1 (refused, counted, nothing changed) or -2 (not an
 * item); *in_effect = the item's value now in effect. */
int gro_obc_wheels_patch_owns(int32_t id);
int gro_obc_wheels_patch(gro_obc_t *obc, int32_t id, double x, double *in_effect);

/* WHECON's DW_0..4 for MODECON's TRWD hand-over (gro_modecon_input_t.dw). */
const double (*gro_obc_wheels_dw(const gro_obc_t *obc))[GRO_MC_WHEELS][GRO_MC_AXES];

/* ---------------------------------------------------------------- commands (gro_obc_cmds.c) */

/* GND_CMD: App. D decode and the acknowledgement OBC_CMD_ACK (GRO-D-R7). */
void gro_obc_command(gro_obc_t *obc, const fsw_can_frame_t *frame);

/* Push the command variables that changed since the last frame into the functions through their
 * validated loads (App. D; D-059, D-069, D-070). Once per minor frame, before the functions run. */
void gro_obc_apply_variables(gro_obc_t *obc);

/* ---------------------------------------------------------------- thruster laws (gro_obc_thrust.c) */

/* Power-on state of THRUSTR and LLTCON (their defaults; TCPINIT = 1, LLTINIT = 1). */
void gro_obc_thrust_init(gro_obc_t *obc);

/* Q1..Q4 (DINIT), WCX/Y/Z, TTURN, TCPON/TCPOFF, CSLX/Y/Z that changed since the last frame, through the
 * modules' validated setters (refused values counted there, state unchanged; D-150). */
void gro_obc_thrust_apply_variables(gro_obc_t *obc);

/* Table 5-5 rows THRUSTR and LLTCON (every 256 ms in modes 6 and 7): THRUSTR's step at TF = SCLK seconds of
 * the day (D-151); LLTCON's step with ATTERR's E, GYROCOMP's W, THRUSTR's WC and MODECON's flags, one OBC_ACT
 * per issued command while the OBC owns the actuators (D-152). */
void gro_obc_run_thrustr(gro_obc_t *obc);
void gro_obc_run_lltcon(gro_obc_t *obc, uint8_t mode);

/* The gyro prefilter flag in effect: the ground's FLTRON outside TMM and VCM, 0 (bypass) in them (seed Sec 5.2.3:
 * the prefilter is disabled in the thruster modes; D-153). mode_entry applies it on every MODECON entry. */
uint8_t gro_obc_prefilter_wanted(const gro_obc_t *obc);
void gro_obc_thrust_mode_entry(gro_obc_t *obc);

/* THRUSTR's DTCP for ATTERR in modes 6 and 7, NULL before its first step (ATTERR then refuses and counts). */
const double *gro_obc_thrust_dtcp(const gro_obc_t *obc);

/* ---------------------------------------------------------------- transmit (gro_obc_tlm.c) */

/* Queue one frame (DESIGN.md sec 4); a full queue drops it and counts tx_dropped. */
void gro_obc_tx_push(gro_obc_t *obc, uint32_t id, const uint8_t *data, int len);

/* DONE_OBC(tick), the last frame of a tick (DESIGN.md sec 4). */
void gro_obc_send_done(gro_obc_t *obc, uint32_t tick);

/* OBC_FHSTn_CMD for FHST `unit` (0/1): break track (CBT, seed Sec 5.2.1.3) with the offset-pointing
 * RFOV of GRO-5.2.3.4-R27 ((0, 0) = whole-field search). */
void gro_obc_send_fhst_cmd(gro_obc_t *obc, unsigned unit, uint8_t brk, int16_t rfov_h, int16_t rfov_v);

/* The telemetry schedule (gro_sched.h): checked once at init (rows that fail are never sent and are
 * counted in err.tlm_rows_bad); slot() queues, in table order, the rows of `slot` due in frame k in mode
 * `mode` (GRO_F_COUNT: the rows after the last Table 5-5 row). D-059, D-069. */
void gro_obc_tlm_init(gro_obc_t *obc);
void gro_obc_tlm_slot(gro_obc_t *obc, enum gro_func slot, uint8_t mode, uint32_t k);

#endif /* GRO_OBC_PRIV_H */
