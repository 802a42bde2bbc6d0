/*
 * hessi_acs_cmds.c - HESSI ACS node, ground commands: Table 7-1 parameters one at a time or as a whole
 * staged table (commit / abort), ground_mode and sun_sensor_toggle (Table 7-2), each answered by
 * CMD_ACK. Seed 001 Sec 7.1, 7.2; HESSI-7.1-R1, HESSI-7.1-R2, HESSI-7.2-R2, HESSI-6.6-R8, HESSI-6.6-R10;
 * DESIGN.md Sec 3 (every command range-checked and acknowledged), Sec 7.
 */
#include "hessi_acs.h"

#include <math.h>

#include "hessi_acs_priv.h"
#include "hessi_icd.h"

/* CMD_ACK for one command: status and the value now in effect; counts accepted / rejected.
 * Seed Sec 7.1; HESSI-7.1-R2; DESIGN.md Sec 3 (every command acknowledged). */
static void send_ack(hessi_acs_t *acs, uint16_t id, uint8_t seq, hessi_ack_status_t st, double value)
{
    struct hessi_icd_cmd_ack_t a;
    uint8_t buf[8];
    a.ack_param_id = id;
    a.ack_seq = seq;
    a.ack_status = (uint8_t)st;
    a.ack_value = (float)value;
    if (st == HESSI_ACK_ACCEPTED || st == HESSI_ACK_STAGED) {
        acs->err.cmd_accepted++;
    } else {
        acs->err.cmd_rejected++;
    }
    hessi_acs_tx_push(acs, HESSI_ICD_CMD_ACK_FRAME_ID, buf, hessi_icd_cmd_ack_pack(buf, &a, sizeof(buf)));
}

/* hessi_params status -> CMD_ACK status (hessi.dbc VAL_ ACK_STATUS). Seed Sec 7.1; HESSI-7.1-R2. */
static hessi_ack_status_t from_param_status(hessi_param_status_t s)
{
    switch (s) {
    case HESSI_PARAM_OK: return HESSI_ACK_ACCEPTED;
    case HESSI_PARAM_UNKNOWN_ID: return HESSI_ACK_UNKNOWN_ID;
    case HESSI_PARAM_OUT_OF_RANGE: return HESSI_ACK_OUT_OF_RANGE;
    case HESSI_PARAM_NOT_INTEGER: return HESSI_ACK_NOT_INTEGER;
    case HESSI_PARAM_NOT_FINITE: return HESSI_ACK_NOT_FINITE;
    case HESSI_PARAM_INCONSISTENT: return HESSI_ACK_INCONSISTENT;
    default: return HESSI_ACK_INCONSISTENT;
    }
}

/* Value of command id now in effect (for the acknowledgement and TLM_PARAM): a Table 7-1 parameter,
 * ground_mode, sun_sensor_toggle or the staged count. Seed Sec 7.1, 7.2; HESSI-7.1-R1, HESSI-7.3-R2. */
double hessi_acs_cmd_value(const hessi_acs_t *acs, uint16_t id)
{
    if (id >= 1u && id < (uint16_t)HESSI_PARAM_COUNT) {
        return acs->params.v[id];
    }
    if (id == HESSI_CMD_GROUND_MODE) {
        return (double)acs->ctrl.ground_mode;
    }
    if (id == HESSI_CMD_SUN_SENSOR_TOGGLE) {
        return (double)acs->sun_sensor_toggle;
    }
    if (id == HESSI_CMD_TABLE_COMMIT || id == HESSI_CMD_TABLE_ABORT) {
        return (double)acs->staged_count;
    }
    return 0.0;
}

/* Validate an integer-valued command argument in [lo, hi]. Seed Table 7-2; HESSI-7.2-R2. */
static hessi_ack_status_t check_int(double v, double lo, double hi)
{
    if (!isfinite(v)) {
        return HESSI_ACK_NOT_FINITE;
    }
    if (v < lo || v > hi) {
        return HESSI_ACK_OUT_OF_RANGE;
    }
    if (floor(v) < v || floor(v) > v) {
        return HESSI_ACK_NOT_INTEGER;
    }
    return HESSI_ACK_ACCEPTED;
}

/* MODE_COMMAND (Table 7-1 row 1) uplinked alone: range and integrality as every parameter, then the
 * Table 6-1 ground paths exactly as GROUND_MODE (any mode -> Idle, Idle -> any mode, the current mode;
 * sec 5.3: Spin only from Idle) and not while a ground hold is active; a command off those paths is
 * answered NOT_ALLOWED and changes neither the parameter nor the mode (D-091). An accepted one sets the
 * mode once with the mode-entry actions (HESSI-7.2-R2). Seed Sec 5.3, 6.6, 7.1, 7.2; HESSI-5.3-R1,
 * HESSI-6.6-R8, HESSI-7.2-R2. */
static void mode_command(hessi_acs_t *acs, const hessi_cmd_t *c, double v)
{
    hessi_params_t cand = acs->params;
    hessi_ack_status_t st = from_param_status(hessi_params_set(&cand, c->id, v));

    if (st == HESSI_ACK_ACCEPTED) {
        if (hessi_ctrl_mode_command(&acs->ctrl, &cand, (uint8_t)cand.v[HESSI_P_MODE_COMMAND]) != HESSI_CTRL_ACCEPTED) {
            st = HESSI_ACK_NOT_ALLOWED;
        } else {
            acs->params.v[HESSI_P_MODE_COMMAND] = cand.v[HESSI_P_MODE_COMMAND];
        }
    }
    send_ack(acs, c->id, c->seq, st, hessi_acs_cmd_value(acs, c->id));
}

/* TABLE_COMMIT of a staged whole table: validated whole (hessi_params_load); a table that changes
 * MODE_COMMAND must also pass the MODE_COMMAND Table 6-1 check above, before anything is applied,
 * and then sets the mode as a single MODE_COMMAND does (D-091). Seed Sec 6.6, 7.1, 7.2; HESSI-7.1-R1,
 * HESSI-7.2-R2, HESSI-6.6-R8. */
static hessi_ack_status_t table_commit(hessi_acs_t *acs)
{
    hessi_ack_status_t st = from_param_status(hessi_params_check(&acs->candidate));
    const double mc_now = acs->params.v[HESSI_P_MODE_COMMAND];
    const double mc_new = acs->candidate.v[HESSI_P_MODE_COMMAND];
    const bool mc_changed = (mc_new < mc_now) || (mc_new > mc_now);

    if ((st == HESSI_ACK_ACCEPTED) && mc_changed &&
        (hessi_ctrl_mode_command_allowed(&acs->ctrl, (uint8_t)mc_new) != HESSI_CTRL_ACCEPTED)) {
        acs->ctrl.n_mode_cmd_ignored++;
        st = HESSI_ACK_NOT_ALLOWED;
    }
    if (st == HESSI_ACK_ACCEPTED) {
        st = from_param_status(hessi_params_load(&acs->params, &acs->candidate));
    }
    if ((st == HESSI_ACK_ACCEPTED) && mc_changed) {
        (void)hessi_ctrl_mode_command(&acs->ctrl, &acs->params, (uint8_t)mc_new); /* allowed: checked above */
    }
    return st;
}

/* HESSI-7.1-R1, HESSI-6.6-R10, HESSI-7.2-R2: uplink of one parameter, of a whole table (stage +
 * commit), of ground_mode and sun_sensor_toggle. A rejected command changes nothing. Seed Sec 7.1, 7.2. */
void hessi_acs_cmd_handle(hessi_acs_t *acs, const hessi_cmd_t *c)
{
    hessi_ack_status_t st;
    double v = (double)c->value;

    if (c->dlc_ok == 0u) {
        send_ack(acs, c->id, c->seq, HESSI_ACK_BAD_LENGTH, hessi_acs_cmd_value(acs, c->id));
        return;
    }
    if (c->id >= 1u && c->id < (uint16_t)HESSI_PARAM_COUNT) {
        if ((c->flags & 0x01u) != 0u) {
            /* stage into the whole-table candidate: validated only at commit */
            if (!acs->staging) {
                acs->candidate = acs->params;
                acs->staged_count = 0u;
                acs->staging = true;
            }
            if (!isfinite(v)) {
                st = HESSI_ACK_NOT_FINITE;
            } else {
                acs->candidate.v[c->id] = v;
                if (acs->staged_count < 255u) {
                    acs->staged_count++;
                }
                st = HESSI_ACK_STAGED;
            }
            send_ack(acs, c->id, c->seq, st, v);
            return;
        }
        if (c->id == (uint16_t)HESSI_P_MODE_COMMAND) {
            mode_command(acs, c, v);
            return;
        }
        st = from_param_status(hessi_params_set(&acs->params, c->id, v));
        send_ack(acs, c->id, c->seq, st, hessi_acs_cmd_value(acs, c->id));
        return;
    }
    switch (c->id) {
    case HESSI_CMD_GROUND_MODE:
        /* HESSI-7.2-R2, HESSI-6.6-R8, P-20: only the Table 6-1 ground paths are accepted */
        st = check_int(v, 0.0, 5.0);
        if (st == HESSI_ACK_ACCEPTED &&
            hessi_ctrl_ground_mode(&acs->ctrl, &acs->params, (uint8_t)v) != 0) {
            st = HESSI_ACK_NOT_ALLOWED;
        }
        break;
    case HESSI_CMD_SUN_SENSOR_TOGGLE:
        st = check_int(v, 0.0, 1.0);
        if (st == HESSI_ACK_ACCEPTED) {
            acs->sun_sensor_toggle = (uint8_t)v;
        }
        break;
    case HESSI_CMD_TABLE_COMMIT:
        st = check_int(v, 0.0, 255.0);
        if (st == HESSI_ACK_ACCEPTED) {
            if (!acs->staging || (uint8_t)v != acs->staged_count) {
                st = HESSI_ACK_COUNT_MISMATCH;
            } else {
                st = table_commit(acs);
            }
            acs->staging = false;
            acs->staged_count = 0u;
        }
        break;
    case HESSI_CMD_TABLE_ABORT:
        acs->staging = false;
        acs->staged_count = 0u;
        st = HESSI_ACK_ACCEPTED;
        break;
    default:
        st = HESSI_ACK_UNKNOWN_ID;
        break;
    }
    send_ack(acs, c->id, c->seq, st, hessi_acs_cmd_value(acs, c->id));
}
