/**
 * hessi_acs.c - HESSI ACS flight node (seed 001 sec 4-7, DESIGN.md sec 3, 4, 7).
 *
 * Cycle order (digest P-19): on STEP(k)
 *   1. check the tick number (repeat / skip are counted),
 *   2. take the inputs latched since STEP(k-1) (a missing required frame is counted and the
 *      previous value held),
 *   3. sensor processing (sec 4.1),
 *   4. ground commands received since STEP(k-1), each acknowledged,
 *   5. autonomous mode transitions (Table 6-1; only Acq->Prec in this version),
 *   6. the control law of the (new) mode,
 *   7. queue TQR_CMD, telemetry and DONE(k).
 * Frames other than STEP are only decoded and latched when they arrive.
 */
#include "hessi_acs.h"

#include <math.h>
#include <string.h>

#include "hessi_icd.h"

/* Telemetry sequence counter slots. */
enum {
    SEQ_TLM_A = 0,
    SEQ_TLM_MAG,
    SEQ_TLM_SPIN,
    SEQ_TLM_DIPOLE,
    SEQ_TLM_STATUS,
    SEQ_TLM_ERR1,
    SEQ_TLM_ERR2,
    SEQ_TLM_PARAM,
    SEQ_TLM_CSS,
    SEQ_TLM_FSS,
    SEQ_TLM_SAS,
    SEQ_TLM_CTRL,
    SEQ_TLM_TAU
};

#define TQR_LSB_A (0.25 / 32767.0)       /* A per count, TQR_CMD IX/IY/IZ (hessi.dbc) */
#define MAG_LSB_V (5.0 / 32768.0)        /* V per count, MAG1-3 (hessi.dbc) */
#define SPIN_LSB (2.0 / 32767.0)         /* rad/s per count, SPIN_RATE_EST */
#define W_LSB (0.1 / 32767.0)            /* rad/s per count, WX/WY */
#define ANGLE_LSB 5e-5                   /* rad per count, TLM_CTRL GAMMA_F/BETA_PT, TLM_TAU THETA_BS */
#define TAU_LSB 1e-5                     /* N*m per count, TLM_TAU TAU_X/TAU_Y */
#define BF_LSB (1.0e-4 / 32767.0)        /* T per count, MAGX-Z */
#define DIPOLE_LSB (100.0 / 32767.0)     /* A.m2 per count, MX-MZ */
#define CSS_LSB_A 2.5e-8                 /* A per count, CSS1-8 (hessi.dbc) */
#define FSS_LSB_V (5.0 / 32768.0)        /* V per count, SINX..COSY (hessi.dbc) */
#define UNIT_LSB (1.0 / 32767.0)         /* per count, CSSX..FSSZ, SASZ */
#define SAS_XY_LSB 1.0e-6                /* per count, SASX/SASY */
#define HOUSEKEEPING_PERIOD_TICKS 8u     /* 1 Hz status and counters */

/* ---------------------------------------------------------------- helpers */

static uint16_t sat_u16(uint32_t v)
{
    return (v > 0xFFFFu) ? (uint16_t)0xFFFFu : (uint16_t)v;
}

static uint8_t sat_u8(uint32_t v)
{
    return (v > 0xFFu) ? (uint8_t)0xFFu : (uint8_t)v;
}

/** Round an engineering value to signed 16-bit counts with saturation. */
static int16_t to_i16(double value, double lsb)
{
    double c;
    if (!isfinite(value)) {
        return 0;
    }
    c = floor(value / lsb + 0.5);
    if (c > 32767.0) {
        c = 32767.0;
    }
    if (c < -32768.0) {
        c = -32768.0;
    }
    return (int16_t)c;
}

/* Non-negative value -> unsigned 16-bit counts of `lsb`, rounded, saturating (NaN and negative -> 0). */
static uint16_t to_u16(double value, double lsb)
{
    double c = value / lsb;
    if (!(c > 0.0)) {
        return 0u;
    }
    c = floor(c + 0.5);
    if (c > 65535.0) {
        c = 65535.0;
    }
    return (uint16_t)c;
}

static void tx_push(hessi_acs_t *acs, uint32_t id, const uint8_t *data, int len)
{
    fsw_can_frame_t *f;
    if (len < 0 || len > (int)FSW_CAN_MAX_DLC) {
        return;
    }
    if (acs->tx_count >= HESSI_TXQ_LEN) {
        acs->tx_dropped++;
        return;
    }
    f = &acs->txq[(acs->tx_head + acs->tx_count) % HESSI_TXQ_LEN];
    f->id = id;
    f->dlc = (uint8_t)len;
    memset(f->data, 0, sizeof(f->data));
    memcpy(f->data, data, (size_t)len);
    acs->tx_count++;
}

static uint8_t next_seq(hessi_acs_t *acs, int slot)
{
    uint8_t s = acs->seq[slot];
    acs->seq[slot] = (uint8_t)(s + 1u);
    return s;
}

/* ---------------------------------------------------------------- init */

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

/* ---------------------------------------------------------------- receive */

static void rx_command(hessi_acs_t *acs, const fsw_can_frame_t *frame)
{
    struct hessi_icd_param_set_t m;
    hessi_cmd_t *c;
    if (acs->cmdq_n >= HESSI_CMDQ_LEN) {
        acs->err.rx_overflow++;
        return;
    }
    c = &acs->cmdq[acs->cmdq_n];
    memset(c, 0, sizeof(*c));
    if (frame->dlc != HESSI_ICD_PARAM_SET_LENGTH) {
        /* still acknowledged (rejected) when the header bytes are there */
        acs->err.bad_dlc++;
        if (frame->dlc < 3u) {
            return;
        }
        c->id = (uint16_t)((uint16_t)frame->data[0] | (uint16_t)((uint16_t)frame->data[1] << 8));
        c->seq = frame->data[2];
        c->dlc_ok = 0u;
        acs->cmdq_n++;
        return;
    }
    (void)hessi_icd_param_set_unpack(&m, frame->data, frame->dlc);
    c->id = m.param_id;
    c->seq = m.cmd_seq;
    c->flags = m.cmd_flags;
    c->value = m.param_value;
    c->dlc_ok = 1u;
    acs->cmdq_n++;
}

static void rx_sensor(hessi_acs_t *acs, const fsw_can_frame_t *frame)
{
    hessi_inputs_t *in = &acs->in;
    switch (frame->id) {
    case HESSI_ICD_SC_TIME_FRAME_ID: {
        struct hessi_icd_sc_time_t m;
        (void)hessi_icd_sc_time_unpack(&m, frame->data, frame->dlc);
        if (!hessi_icd_sc_time_sc_time_is_in_range(m.sc_time)) {
            acs->err.out_of_range++;
            return;
        }
        in->sc_time_ticks = m.sc_time;
        in->sc_time_fresh = true;
        in->sc_time_ever = true;
        break;
    }
    case HESSI_ICD_MAG_FRAME_ID: {
        struct hessi_icd_mag_t m;
        (void)hessi_icd_mag_unpack(&m, frame->data, frame->dlc);
        /* int16 covers exactly +/-5 V: every raw value is in range; a rail value is a
         * saturated sensor and is used as such. */
        in->mag_counts[0] = m.mag1;
        in->mag_counts[1] = m.mag2;
        in->mag_counts[2] = m.mag3;
        in->mag_temp_counts = m.mag_temp;
        in->mag_fresh = true;
        in->mag_ever = true;
        break;
    }
    case HESSI_ICD_CSS_A_FRAME_ID: {
        struct hessi_icd_css_a_t m;
        (void)hessi_icd_css_a_unpack(&m, frame->data, frame->dlc);
        in->css_counts[0] = m.css1;
        in->css_counts[1] = m.css2;
        in->css_counts[2] = m.css3;
        in->css_counts[3] = m.css4;
        in->css_a_fresh = true;
        break;
    }
    case HESSI_ICD_CSS_B_FRAME_ID: {
        struct hessi_icd_css_b_t m;
        (void)hessi_icd_css_b_unpack(&m, frame->data, frame->dlc);
        in->css_counts[4] = m.css5;
        in->css_counts[5] = m.css6;
        in->css_counts[6] = m.css7;
        in->css_counts[7] = m.css8;
        in->css_b_fresh = true;
        break;
    }
    case HESSI_ICD_FSS_ANA_FRAME_ID: {
        struct hessi_icd_fss_ana_t m;
        (void)hessi_icd_fss_ana_unpack(&m, frame->data, frame->dlc);
        in->fss_ana_counts[0] = m.sinx;
        in->fss_ana_counts[1] = m.cosx;
        in->fss_ana_counts[2] = m.siny;
        in->fss_ana_counts[3] = m.cosy;
        in->fss_ana_fresh = true;
        break;
    }
    case HESSI_ICD_FSS_DIG_FRAME_ID: {
        struct hessi_icd_fss_dig_t m;
        (void)hessi_icd_fss_dig_unpack(&m, frame->data, frame->dlc);
        if (!hessi_icd_fss_dig_coarsex_is_in_range(m.coarsex) ||
            !hessi_icd_fss_dig_coarsey_is_in_range(m.coarsey) ||
            !hessi_icd_fss_dig_fss_spi_is_in_range(m.fss_spi)) {
            acs->err.out_of_range++;
            return;
        }
        in->coarse_gray[0] = m.coarsex;
        in->coarse_gray[1] = m.coarsey;
        in->fss_spi = m.fss_spi;
        in->fss_dig_fresh = true;
        break;
    }
    case HESSI_ICD_SAS_X_FRAME_ID: {
        struct hessi_icd_sas_x_t m;
        (void)hessi_icd_sas_x_unpack(&m, frame->data, frame->dlc);
        in->sas_x[0] = m.sasx1;
        in->sas_x[1] = m.sasx2;
        in->sas_x[2] = m.sasx3;
        in->sas_x[3] = m.sasx4;
        in->sas_x[4] = m.sasx5;
        in->sas_x[5] = m.sasx6;
        in->sas_x[6] = m.sasx7;
        in->sas_x[7] = m.sasx8;
        in->sas_x_fresh = true;
        break;
    }
    case HESSI_ICD_SAS_Y_FRAME_ID: {
        struct hessi_icd_sas_y_t m;
        (void)hessi_icd_sas_y_unpack(&m, frame->data, frame->dlc);
        in->sas_y[0] = m.sasy1;
        in->sas_y[1] = m.sasy2;
        in->sas_y[2] = m.sasy3;
        in->sas_y[3] = m.sasy4;
        in->sas_y[4] = m.sasy5;
        in->sas_y[5] = m.sasy6;
        in->sas_y[6] = m.sasy7;
        in->sas_y[7] = m.sasy8;
        in->sas_y_fresh = true;
        break;
    }
    case HESSI_ICD_SAS_T_FRAME_ID: {
        struct hessi_icd_sas_t_t m;
        (void)hessi_icd_sas_t_unpack(&m, frame->data, frame->dlc);
        if (!hessi_icd_sas_t_sas_time_is_in_range(m.sas_time)) {
            acs->err.out_of_range++;
            return;
        }
        in->sas_time_ticks = m.sas_time;
        in->sas_pkt_ctr = m.sas_pkt_ctr;
        /* SAS_T closes a packet: both halves must have arrived since the previous one */
        if (in->sas_x_fresh && in->sas_y_fresh) {
            in->sas_packet_pending = true;
        } else {
            acs->err.sas_incomplete++;
        }
        in->sas_x_fresh = false;
        in->sas_y_fresh = false;
        break;
    }
    default:
        break;
    }
}

/** Expected DLC of a frame this node consumes or tolerates; 0 = not in the ICD. */
static uint8_t icd_length(uint32_t id)
{
    switch (id) {
    case HESSI_ICD_STEP_FRAME_ID: return HESSI_ICD_STEP_LENGTH;
    case HESSI_ICD_PING_FRAME_ID: return HESSI_ICD_PING_LENGTH;
    case HESSI_ICD_SC_TIME_FRAME_ID: return HESSI_ICD_SC_TIME_LENGTH;
    case HESSI_ICD_MAG_FRAME_ID: return HESSI_ICD_MAG_LENGTH;
    case HESSI_ICD_CSS_A_FRAME_ID: return HESSI_ICD_CSS_A_LENGTH;
    case HESSI_ICD_CSS_B_FRAME_ID: return HESSI_ICD_CSS_B_LENGTH;
    case HESSI_ICD_FSS_ANA_FRAME_ID: return HESSI_ICD_FSS_ANA_LENGTH;
    case HESSI_ICD_FSS_DIG_FRAME_ID: return HESSI_ICD_FSS_DIG_LENGTH;
    case HESSI_ICD_SAS_X_FRAME_ID: return HESSI_ICD_SAS_X_LENGTH;
    case HESSI_ICD_SAS_Y_FRAME_ID: return HESSI_ICD_SAS_Y_LENGTH;
    case HESSI_ICD_SAS_T_FRAME_ID: return HESSI_ICD_SAS_T_LENGTH;
    case HESSI_ICD_PARAM_SET_FRAME_ID: return HESSI_ICD_PARAM_SET_LENGTH;
    /* frames this node sends itself or that only the ground/simulator consume */
    case HESSI_ICD_DONE_ACS_FRAME_ID: return HESSI_ICD_DONE_ACS_LENGTH;
    case HESSI_ICD_HELLO_ACS_FRAME_ID: return HESSI_ICD_HELLO_ACS_LENGTH;
    case HESSI_ICD_CMD_ACK_FRAME_ID: return HESSI_ICD_CMD_ACK_LENGTH;
    case HESSI_ICD_TQR_CMD_FRAME_ID: return HESSI_ICD_TQR_CMD_LENGTH;
    case HESSI_ICD_TLM_A_FRAME_ID: return HESSI_ICD_TLM_A_LENGTH;
    case HESSI_ICD_TLM_MAG_FRAME_ID: return HESSI_ICD_TLM_MAG_LENGTH;
    case HESSI_ICD_TLM_CSS_FRAME_ID: return HESSI_ICD_TLM_CSS_LENGTH;
    case HESSI_ICD_TLM_FSS_FRAME_ID: return HESSI_ICD_TLM_FSS_LENGTH;
    case HESSI_ICD_TLM_SAS_FRAME_ID: return HESSI_ICD_TLM_SAS_LENGTH;
    case HESSI_ICD_TLM_SPIN_FRAME_ID: return HESSI_ICD_TLM_SPIN_LENGTH;
    case HESSI_ICD_TLM_DIPOLE_FRAME_ID: return HESSI_ICD_TLM_DIPOLE_LENGTH;
    case HESSI_ICD_TLM_STATUS_FRAME_ID: return HESSI_ICD_TLM_STATUS_LENGTH;
    case HESSI_ICD_TLM_ERR1_FRAME_ID: return HESSI_ICD_TLM_ERR1_LENGTH;
    case HESSI_ICD_TLM_ERR2_FRAME_ID: return HESSI_ICD_TLM_ERR2_LENGTH;
    case HESSI_ICD_TLM_PARAM_FRAME_ID: return HESSI_ICD_TLM_PARAM_LENGTH;
    case HESSI_ICD_TLM_CTRL_FRAME_ID: return HESSI_ICD_TLM_CTRL_LENGTH;
    case HESSI_ICD_TLM_TAU_FRAME_ID: return HESSI_ICD_TLM_TAU_LENGTH;
    default: return 0u;
    }
}

/* ---------------------------------------------------------------- ground commands */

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
    tx_push(acs, HESSI_ICD_CMD_ACK_FRAME_ID, buf, hessi_icd_cmd_ack_pack(buf, &a, sizeof(buf)));
}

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

/** Value of command id now in effect, for the acknowledgement. */
static double current_value(const hessi_acs_t *acs, uint16_t id)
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

/** Validate an integer-valued command argument in [lo, hi]. */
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

/**
 * HESSI-7.1-R1, HESSI-6.6-R10, HESSI-7.2-R2: uplink of one parameter, of a whole table
 * (stage + commit), of ground_mode and sun_sensor_toggle. A rejected command changes nothing.
 */
static void handle_command(hessi_acs_t *acs, const hessi_cmd_t *c)
{
    hessi_ack_status_t st;
    double v = (double)c->value;

    if (c->dlc_ok == 0u) {
        send_ack(acs, c->id, c->seq, HESSI_ACK_BAD_LENGTH, current_value(acs, c->id));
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
        st = from_param_status(hessi_params_set(&acs->params, c->id, v));
        if (st == HESSI_ACK_ACCEPTED && c->id == (uint16_t)HESSI_P_MODE_COMMAND) {
            /* HESSI-7.2-R2: MODE_COMMAND initialises the mode (once) */
            hessi_ctrl_mode_command(&acs->ctrl, &acs->params, (uint8_t)acs->params.v[HESSI_P_MODE_COMMAND]);
        }
        send_ack(acs, c->id, c->seq, st, current_value(acs, c->id));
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
                st = from_param_status(hessi_params_load(&acs->params, &acs->candidate));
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
    send_ack(acs, c->id, c->seq, st, current_value(acs, c->id));
}

/* ---------------------------------------------------------------- cycle */

static void send_outputs(hessi_acs_t *acs, uint32_t tick)
{
    uint8_t buf[8];
    {
        struct hessi_icd_tqr_cmd_t m;
        m.ix = to_i16(acs->i_cmd[0], TQR_LSB_A);
        m.iy = to_i16(acs->i_cmd[1], TQR_LSB_A);
        m.iz = to_i16(acs->i_cmd[2], TQR_LSB_A);
        m.tqr_mode = acs->ctrl.mode;
        m.tqr_tick_echo = (uint8_t)(tick & 0xFFu);
        tx_push(acs, HESSI_ICD_TQR_CMD_FRAME_ID, buf, hessi_icd_tqr_cmd_pack(buf, &m, sizeof(buf)));
    }
    {
        struct hessi_icd_tlm_a_t m;
        m.spin_rate_est = to_i16(acs->mag.omega_hat, SPIN_LSB);
        m.wx = to_i16(acs->ctrl.law.w_f[0], W_LSB); /* OCR-29: the filtered estimate the laws use */
        m.wy = to_i16(acs->ctrl.law.w_f[1], W_LSB);
        m.mode = acs->ctrl.mode;
        m.to_idle_flag = acs->ctrl.to_idle_flag;
        m.tlm_a_seq = next_seq(acs, SEQ_TLM_A);
        tx_push(acs, HESSI_ICD_TLM_A_FRAME_ID, buf, hessi_icd_tlm_a_pack(buf, &m, sizeof(buf)));
    }
    {
        struct hessi_icd_tlm_mag_t m;
        m.magx = to_i16(acs->mag.bf[0], BF_LSB);
        m.magy = to_i16(acs->mag.bf[1], BF_LSB);
        m.magz = to_i16(acs->mag.bf[2], BF_LSB);
        m.tlm_mag_seq = next_seq(acs, SEQ_TLM_MAG);
        tx_push(acs, HESSI_ICD_TLM_MAG_FRAME_ID, buf, hessi_icd_tlm_mag_pack(buf, &m, sizeof(buf)));
    }
    {
        struct hessi_icd_tlm_css_t m;
        m.cssx = to_i16(acs->sense.s_css[0], UNIT_LSB);
        m.cssy = to_i16(acs->sense.s_css[1], UNIT_LSB);
        m.cssz = to_i16(acs->sense.s_css[2], UNIT_LSB);
        m.css_k = acs->css.k;
        m.css_spi = acs->sense.spi_css;
        m.tlm_css_seq = next_seq(acs, SEQ_TLM_CSS);
        tx_push(acs, HESSI_ICD_TLM_CSS_FRAME_ID, buf, hessi_icd_tlm_css_pack(buf, &m, sizeof(buf)));
    }
    {
        struct hessi_icd_tlm_fss_t m;
        m.fssx = to_i16(acs->sense.s_fss[0], UNIT_LSB);
        m.fssy = to_i16(acs->sense.s_fss[1], UNIT_LSB);
        m.fssz = to_i16(acs->sense.s_fss[2], UNIT_LSB);
        m.fss_spi_tlm = acs->sense.spi_fss;
        m.tlm_fss_seq = next_seq(acs, SEQ_TLM_FSS);
        tx_push(acs, HESSI_ICD_TLM_FSS_FRAME_ID, buf, hessi_icd_tlm_fss_pack(buf, &m, sizeof(buf)));
    }
    {
        struct hessi_icd_tlm_sas_t m;
        m.sasx = to_i16(acs->sense.s_sas[0], SAS_XY_LSB);
        m.sasy = to_i16(acs->sense.s_sas[1], SAS_XY_LSB);
        m.sasz = to_i16(acs->sense.s_sas[2], UNIT_LSB);
        m.sas_n = acs->sas.n_valid;
        m.sas_spi = acs->sense.spi_sas;
        m.tlm_sas_seq = next_seq(acs, SEQ_TLM_SAS);
        tx_push(acs, HESSI_ICD_TLM_SAS_FRAME_ID, buf, hessi_icd_tlm_sas_pack(buf, &m, sizeof(buf)));
    }
    {
        /* digest sec 6.3 control internals, every tick */
        struct hessi_icd_tlm_ctrl_t m;
        m.gamma_f = to_u16(acs->ctrl.law.gamma_f, ANGLE_LSB);
        m.beta_pt = to_u16(acs->ctrl.beta_pt, ANGLE_LSB);
        m.fine_source = (uint8_t)(acs->ctrl.law.fine_source & 3u);
        m.point_on = acs->ctrl.law.point_on ? 1u : 0u;
        m.spin_on = acs->ctrl.law.spin_on ? 1u : 0u;
        m.beta_valid = acs->ctrl.beta_valid ? 1u : 0u;
        m.reboot_hold = acs->ctrl.law.reboot_hold ? 1u : 0u;
        m.ctrl_point_check = acs->ctrl.law.point_check ? 1u : 0u;
        m.ctrl_spin_check = acs->ctrl.law.spin_check ? 1u : 0u;
        m.t_in_mode = to_u16(acs->ctrl.t_in_mode - HESSI_TICK_S, 1.0); /* as of this cycle (ctrl has already advanced it) */
        m.tlm_ctrl_seq = next_seq(acs, SEQ_TLM_CTRL);
        tx_push(acs, HESSI_ICD_TLM_CTRL_FRAME_ID, buf, hessi_icd_tlm_ctrl_pack(buf, &m, sizeof(buf)));
    }
    if ((tick % HOUSEKEEPING_PERIOD_TICKS) == 4u) {
        /* fine-law internals, 1 Hz, offset from the housekeeping tick to spread the load */
        struct hessi_icd_tlm_tau_t m;
        m.tau_x = to_i16(acs->ctrl.law.tau[0], TAU_LSB);
        m.tau_y = to_i16(acs->ctrl.law.tau[1], TAU_LSB);
        m.theta_bs = to_u16(acs->ctrl.law.fine.theta, ANGLE_LSB);
        m.deweight = (uint8_t)to_u16(acs->ctrl.law.fine.deweight, 1.0 / 255.0);
        m.tlm_tau_seq = next_seq(acs, SEQ_TLM_TAU);
        tx_push(acs, HESSI_ICD_TLM_TAU_FRAME_ID, buf, hessi_icd_tlm_tau_pack(buf, &m, sizeof(buf)));
    }
    {
        struct hessi_icd_tlm_spin_t m;
        m.omega_x_est = to_i16(acs->mag.axis[0].omega, SPIN_LSB);
        m.omega_y_est = to_i16(acs->mag.axis[1].omega, SPIN_LSB);
        m.spin_crossings = (uint16_t)(acs->mag.crossings & 0xFFFFu);
        m.spin_valid = acs->mag.omega_valid ? 1u : 0u;
        m.spin_gated = acs->mag.gated ? 1u : 0u;
        m.tlm_spin_seq = next_seq(acs, SEQ_TLM_SPIN);
        tx_push(acs, HESSI_ICD_TLM_SPIN_FRAME_ID, buf, hessi_icd_tlm_spin_pack(buf, &m, sizeof(buf)));
    }
    {
        struct hessi_icd_tlm_dipole_t m;
        m.mx = to_i16(acs->m_cmd[0], DIPOLE_LSB);
        m.my = to_i16(acs->m_cmd[1], DIPOLE_LSB);
        m.mz = to_i16(acs->m_cmd[2], DIPOLE_LSB);
        m.tlm_dipole_seq = next_seq(acs, SEQ_TLM_DIPOLE);
        tx_push(acs, HESSI_ICD_TLM_DIPOLE_FRAME_ID, buf, hessi_icd_tlm_dipole_pack(buf, &m, sizeof(buf)));
    }
    {
        struct hessi_icd_tlm_param_t m;
        uint16_t id = acs->param_cursor;
        if (id < 1u || id >= (uint16_t)HESSI_PARAM_COUNT + 2u) {
            id = 1u;
        }
        m.tlm_param_id = (id < (uint16_t)HESSI_PARAM_COUNT) ? id
                         : (uint16_t)(HESSI_CMD_GROUND_MODE + (uint16_t)(id - (uint16_t)HESSI_PARAM_COUNT));
        m.tlm_param_value = (float)current_value(acs, m.tlm_param_id);
        m.tlm_param_seq = next_seq(acs, SEQ_TLM_PARAM);
        acs->param_cursor = (uint16_t)(id + 1u);
        tx_push(acs, HESSI_ICD_TLM_PARAM_FRAME_ID, buf, hessi_icd_tlm_param_pack(buf, &m, sizeof(buf)));
    }
    if ((tick % HOUSEKEEPING_PERIOD_TICKS) == 0u) {
        struct hessi_icd_tlm_status_t s;
        struct hessi_icd_tlm_err1_t e1;
        struct hessi_icd_tlm_err2_t e2;
        double timer = acs->ctrl.acq2norm_timer / 4.0;
        memset(&s, 0, sizeof(s));
        s.fsw_tick = tick;
        s.st_css_spi = acs->sense.spi_css;
        s.st_sas_spi = acs->sense.spi_sas;
        s.st_fss_spi = acs->sense.spi_fss;
        s.st_point_check = acs->ctrl.law.point_check;
        s.st_spin_check = acs->ctrl.law.spin_check;
        s.st_omega_valid = acs->mag.omega_valid ? 1u : 0u;
        s.st_sun_sensor_toggle = acs->sun_sensor_toggle;
        s.st_ground_hold = (acs->ctrl.ground_mode != 0u) ? 1u : 0u;
        s.st_ground_mode = acs->ctrl.ground_mode;
        s.st_table_staged = (acs->staged_count > 15u) ? 15u : acs->staged_count;
        s.st_acq2_norm_timer = (timer > 255.0) ? 255u : (uint8_t)timer;
        s.tlm_status_seq = next_seq(acs, SEQ_TLM_STATUS);
        tx_push(acs, HESSI_ICD_TLM_STATUS_FRAME_ID, buf, hessi_icd_tlm_status_pack(buf, &s, sizeof(buf)));

        e1.err_unknown_id = sat_u16(acs->err.unknown_id);
        e1.err_bad_dlc = sat_u16(acs->err.bad_dlc);
        e1.err_out_of_range = sat_u16(acs->err.out_of_range);
        e1.err_step_repeat = sat_u8(acs->err.step_repeat);
        e1.tlm_err1_seq = next_seq(acs, SEQ_TLM_ERR1);
        tx_push(acs, HESSI_ICD_TLM_ERR1_FRAME_ID, buf, hessi_icd_tlm_err1_pack(buf, &e1, sizeof(buf)));

        e2.err_step_skip = sat_u16(acs->err.step_skip);
        e2.err_sensor_missing = sat_u16(acs->err.sensor_missing);
        e2.cmd_accepted = (uint8_t)(acs->err.cmd_accepted & 0xFFu);
        e2.cmd_rejected = (uint8_t)(acs->err.cmd_rejected & 0xFFu);
        e2.err_rx_overflow = sat_u8(acs->err.rx_overflow);
        e2.tlm_err2_seq = next_seq(acs, SEQ_TLM_ERR2);
        tx_push(acs, HESSI_ICD_TLM_ERR2_FRAME_ID, buf, hessi_icd_tlm_err2_pack(buf, &e2, sizeof(buf)));
    }
}

static void send_done(hessi_acs_t *acs, uint32_t tick)
{
    uint8_t buf[8];
    struct hessi_icd_done_acs_t d;
    d.done_tick = tick;
    d.done_rx_frames = sat_u16(acs->rx_frames_tick);
    /* DONE is the last frame of the tick: count what is queued before it */
    d.done_tx_frames = sat_u8(acs->tx_count);
    tx_push(acs, HESSI_ICD_DONE_ACS_FRAME_ID, buf, hessi_icd_done_acs_pack(buf, &d, sizeof(buf)));
    acs->rx_frames_tick = 0u;
}

/** Sec 4.2-4.4 on this cycle's counts, then the sense picture for the mode laws. */
static void sun_processing(hessi_acs_t *acs, double t_c)
{
    double css_a[8];
    double fss_v[4];
    hessi_sense_t *s = &acs->sense;
    uint32_t i;

    /* HESSI-4.2-R1..R8: CSS counts -> A (hessi.dbc LSB 25 nA) -> Sun vector */
    for (i = 0u; i < 8u; ++i) {
        css_a[i] = (double)acs->in.css_counts[i] * CSS_LSB_A;
    }
    hessi_css_step(&acs->css, &acs->params, css_a);

    /* HESSI-4.3-R1..R8: FSS Gray codes and sin/cos volts -> aspect angles -> Sun vector */
    for (i = 0u; i < 4u; ++i) {
        fss_v[i] = (double)acs->in.fss_ana_counts[i] * FSS_LSB_V;
    }
    hessi_fss_step(&acs->fss, &acs->params, acs->in.coarse_gray[0], acs->in.coarse_gray[1], fss_v);

    /* HESSI-4.4-R1..R6: a packet completed since the last cycle, read now; propagate every cycle */
    if (acs->in.sas_packet_pending) {
        hessi_sas_packet(&acs->sas, acs->in.sas_x, acs->in.sas_y,
                         (double)acs->in.sas_time_ticks * HESSI_TICK_S, t_c);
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
    t_c = (double)acs->in.sc_time_ticks * HESSI_TICK_S;

    /* 3. sensor processing, sec 4.1 (HESSI-4.1.1-R1..R4, HESSI-4.1.2-R1..R6) */
    for (i = 0u; i < 3u; ++i) {
        volts[i] = (double)acs->in.mag_counts[i] * MAG_LSB_V;
    }
    if (acs->in.mag_ever) {
        hessi_mag_step(&acs->mag, &acs->params, volts, acs->i_prev, t_c, HESSI_TICK_S);
    }
    sun_processing(acs, t_c);

    /* 4. ground commands, in arrival order */
    for (i = 0u; i < acs->cmdq_n; ++i) {
        handle_command(acs, &acs->cmdq[i]);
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
        /* commanded now, flowing during the next MAG sample (P-13) */
        acs->i_prev[i] = (double)to_i16(acs->i_cmd[i], TQR_LSB_A) * TQR_LSB_A;
    }

    /* 7. outputs */
    send_outputs(acs, tick);
}

static void rx_step(hessi_acs_t *acs, const fsw_can_frame_t *frame)
{
    struct hessi_icd_step_t s;
    (void)hessi_icd_step_unpack(&s, frame->data, frame->dlc);
    if (acs->have_tick && s.step_tick <= acs->last_tick) {
        /* repeated (or stale) STEP: count it, do not run the cycle again, but answer so the
         * simulator is never left waiting */
        acs->err.step_repeat++;
        send_done(acs, s.step_tick);
        return;
    }
    if (acs->have_tick && s.step_tick > acs->last_tick + 1u) {
        acs->err.step_skip += s.step_tick - acs->last_tick - 1u;
    }
    acs->have_tick = true;
    acs->last_tick = s.step_tick;
    run_cycle(acs, s.step_tick);
    send_done(acs, s.step_tick);
}

static void rx_ping(hessi_acs_t *acs, const fsw_can_frame_t *frame)
{
    struct hessi_icd_ping_t p;
    struct hessi_icd_hello_acs_t h;
    uint8_t buf[8];
    (void)hessi_icd_ping_unpack(&p, frame->data, frame->dlc);
    h.hello_session = p.ping_session;
    h.hello_icd_version = (uint16_t)HESSI_ICD_VERSION;
    tx_push(acs, HESSI_ICD_HELLO_ACS_FRAME_ID, buf, hessi_icd_hello_acs_pack(buf, &h, sizeof(buf)));
}

void hessi_acs_rx(void *node, const fsw_can_frame_t *frame)
{
    hessi_acs_t *acs = (hessi_acs_t *)node;
    uint8_t len;
    if (acs == NULL || frame == NULL) {
        return;
    }
    if (frame->id == HESSI_ICD_PING_FRAME_ID && frame->dlc == HESSI_ICD_PING_LENGTH) {
        rx_ping(acs, frame); /* pre-run handshake: not simulation traffic, not counted */
        return;
    }
    acs->rx_frames_tick++;
    len = icd_length(frame->id);
    if (len == 0u) {
        acs->err.unknown_id++;
        return;
    }
    if (frame->id == HESSI_ICD_PARAM_SET_FRAME_ID) {
        rx_command(acs, frame); /* a bad length is counted and acknowledged there */
        return;
    }
    if (frame->dlc != len) {
        acs->err.bad_dlc++;
        return;
    }
    switch (frame->id) {
    case HESSI_ICD_STEP_FRAME_ID:
        rx_step(acs, frame);
        break;
    default:
        rx_sensor(acs, frame);
        break;
    }
}

int hessi_acs_tx_pop(void *node, fsw_can_frame_t *out)
{
    hessi_acs_t *acs = (hessi_acs_t *)node;
    if (acs == NULL || out == NULL || acs->tx_count == 0u) {
        return 0;
    }
    *out = acs->txq[acs->tx_head];
    acs->tx_head = (acs->tx_head + 1u) % HESSI_TXQ_LEN;
    acs->tx_count--;
    return 1;
}

const fsw_node_ops_t HESSI_ACS_OPS = {"hessi_acs", hessi_acs_rx, hessi_acs_tx_pop};
