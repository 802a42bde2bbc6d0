/**
 * hessi_acs.h - the HESSI ACS flight node: CAN I/O, the 8 Hz cycle, mode logic, telemetry.
 *
 * HESSI ACS FSW Spec (seed 001) sec 4-7; DESIGN.md sec 3-4 and 7.
 * One struct holds the whole node state; a test may create as many nodes as it likes.
 * The node learns time only from the bus (SC_TIME frame and STEP tick number).
 *
 * The node does the I/O (decode, range checks, counters, telemetry) and the ground commands;
 * sensor processing is hessi_mag (sec 4.1), hessi_css, hessi_fss and hessi_sas (sec 4.2-4.4), mode
 * control hessi_ctrl (sec 5, 6.6, Table 6-1) and the five mode laws hessi_law (sec 6.1-6.5). Every
 * Table 7-1 parameter is a validated ground command (single or whole table); ground_mode and
 * sun_sensor_toggle are commands too.
 */
#ifndef HESSI_ACS_H
#define HESSI_ACS_H

#include <stdbool.h>
#include <stdint.h>

#include "fsw_can.h"
#include "hessi_acq.h"
#include "hessi_css.h"
#include "hessi_ctrl.h"
#include "hessi_fss.h"
#include "hessi_mag.h"
#include "hessi_params.h"
#include "hessi_sas.h"
#include "hessi_sense.h"

#ifdef __cplusplus
extern "C" {
#endif

#define HESSI_TICK_S 0.125          /* s, 8 Hz PACI cycle (sec 4.1.1) */
#define HESSI_ICD_VERSION 0x0100u   /* hessi.dbc VERSION "HESSI-ICD 1.0" */
#define HESSI_TXQ_LEN 64u           /* frames; one tick queues at most ~16 */
#define HESSI_CMDQ_LEN 16u          /* ground commands buffered between two STEPs */
#define HESSI_STEP_FLAG_STOP 0x01u  /* STEP_FLAGS bit 0: last tick, node process may exit */

typedef enum {
    HESSI_MODE_NONE = 0,
    HESSI_MODE_ACQUISITION = 1,
    HESSI_MODE_PRECESSION = 2,
    HESSI_MODE_SPIN = 3,
    HESSI_MODE_NORMAL = 4,
    HESSI_MODE_IDLE = 5
} hessi_mode_t; /* P-01 mode numbers */

/** CMD_ACK status codes (hessi.dbc VAL_ ACK_STATUS). */
typedef enum {
    HESSI_ACK_ACCEPTED = 0,
    HESSI_ACK_UNKNOWN_ID = 1,
    HESSI_ACK_OUT_OF_RANGE = 2,
    HESSI_ACK_NOT_INTEGER = 3,
    HESSI_ACK_NOT_FINITE = 4,
    HESSI_ACK_INCONSISTENT = 5,
    HESSI_ACK_BAD_LENGTH = 6,
    HESSI_ACK_NOT_ALLOWED = 7,
    HESSI_ACK_COUNT_MISMATCH = 8,
    HESSI_ACK_STAGED = 9
} hessi_ack_status_t;

/** Command ids beyond the parameter table (PARAM_SET multiplexer values). */
#define HESSI_CMD_GROUND_MODE 100u
#define HESSI_CMD_SUN_SENSOR_TOGGLE 101u
#define HESSI_CMD_TABLE_COMMIT 200u
#define HESSI_CMD_TABLE_ABORT 201u

/** Bad-input and command counters, all in telemetry (TLM_ERR1/TLM_ERR2). */
typedef struct {
    uint32_t unknown_id;     /* frames whose ID is not in hessi.dbc */
    uint32_t bad_dlc;        /* known ID with a length other than the DBC's */
    uint32_t out_of_range;   /* decoded raw value outside its DBC range; frame not used */
    uint32_t step_repeat;    /* STEP(k) with k <= last handled tick */
    uint32_t step_skip;      /* ticks missing between two STEPs */
    uint32_t sensor_missing; /* required sensor frame absent for a tick (previous value held) */
    uint32_t sas_incomplete; /* SAS_T without both SAS_X and SAS_Y since the previous SAS_T */
    uint32_t rx_overflow;    /* ground commands dropped: command queue full */
    uint32_t cmd_accepted;
    uint32_t cmd_rejected;
} hessi_counters_t;

typedef struct {
    uint16_t id;
    uint8_t seq;
    uint8_t flags;
    float value;
    uint8_t dlc_ok;
} hessi_cmd_t;

/** Latched raw inputs (Table 7-2), as last received. */
typedef struct {
    uint32_t sc_time_ticks;
    int16_t mag_counts[3];
    uint16_t mag_temp_counts;
    uint16_t css_counts[8];
    int16_t fss_ana_counts[4]; /* sinx, cosx, siny, cosy */
    uint8_t coarse_gray[2];
    uint8_t fss_spi;
    uint16_t fss_soh_counts; /* FSS state of health (sec 7.3), raw */
    int8_t sas_x[8];
    int8_t sas_y[8];
    uint32_t sas_time_ticks;
    uint8_t sas_pkt_ctr;
    bool sas_x_fresh;   /* SAS_X received since the last SAS_T */
    bool sas_y_fresh;
    bool sas_packet_pending; /* SAS_T completed a packet: handed to sec 4.4 at the next cycle */
    bool sc_time_fresh; /* received since the last STEP */
    bool mag_fresh;
    bool css_a_fresh;
    bool css_b_fresh;
    bool fss_ana_fresh;
    bool fss_dig_fresh;
    bool sc_time_ever;
    bool mag_ever;
} hessi_inputs_t;

typedef struct {
    /* parameters: RAM copy in effect and the whole-table candidate being staged */
    hessi_params_t params;
    hessi_params_t candidate;
    uint8_t staged_count;
    bool staging;

    hessi_mag_state_t mag;
    hessi_css_state_t css;
    hessi_fss_state_t fss;
    hessi_sas_state_t sas;
    hessi_sense_t sense; /* this cycle's processed sensor picture (sec 4 -> sec 5-6) */
    hessi_inputs_t in;

    /* mode control and laws (sec 5-6): mode, to_idle_flag, ground_mode, timers, commands */
    hessi_ctrl_state_t ctrl;
    uint8_t sun_sensor_toggle; /* Table 7-2: 0 = FSS, 1 = SAS */

    /* sec 7.3 telemetry additions, as processed this cycle (counts x DBC scale; no further processing is
     * specified, HESSI-4.1.1-R6): MAG temperature and FSS state-of-health voltages [V] */
    double mag_temp_v;
    double fss_soh_v;

    /* actuator commands */
    double m_cmd[3];  /* A.m2, commanded dipole this cycle */
    double i_cmd[3];  /* A, commanded currents this cycle */
    double i_prev[3]; /* A, currents flowing during this cycle's MAG sample (P-13) */

    /* lockstep */
    uint32_t last_tick;
    bool have_tick;
    uint32_t rx_frames_tick; /* frames received since the last STEP */

    hessi_counters_t err;
    hessi_cmd_t cmdq[HESSI_CMDQ_LEN];
    uint32_t cmdq_n;

    uint8_t seq[16];       /* telemetry sequence counters, one per telemetry frame */
    uint16_t param_cursor; /* next TLM_PARAM entry */

    fsw_can_frame_t txq[HESSI_TXQ_LEN];
    uint32_t tx_head;
    uint32_t tx_count;
    uint32_t tx_dropped; /* frames that did not fit in txq (never expected) */
} hessi_acs_t;

/** Power-on reset: parameters to defaults, mode = MODE_COMMAND (sec 5.1, T-09). */
void hessi_acs_init(hessi_acs_t *acs);
/** Hand one received frame to the node (fsw_node_ops_t.rx). */
void hessi_acs_rx(void *node, const fsw_can_frame_t *frame);
/** Pop the next frame to transmit (fsw_node_ops_t.tx_pop). */
int hessi_acs_tx_pop(void *node, fsw_can_frame_t *out);

extern const fsw_node_ops_t HESSI_ACS_OPS;

#ifdef __cplusplus
}
#endif
#endif /* HESSI_ACS_H */
