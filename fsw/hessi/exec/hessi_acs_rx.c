/*
 * hessi_acs_rx.c - HESSI ACS node, receive: every frame from the bus into the latched inputs (seed
 * Table 7-2), the ground-command queue, or the executive (STEP). Seed 001 Sec 7.2; DESIGN.md Sec 3, 4, 7
 * (bad input is normal input: unknown ids, wrong lengths and out-of-range values are counted).
 */
#include "hessi_acs.h"

#include <string.h>

#include "hessi_acs_priv.h"
#include "hessi_icd.h"

/* PARAM_SET (seed Table 7-1 / 7-2 uplink) into the command queue, handled at the next STEP. A wrong
 * length is counted and still acknowledged (rejected) if the id and sequence bytes are there; a
 * full queue counts rx_overflow. HESSI-7.1-R1, HESSI-7.1-R2; DESIGN.md Sec 3, 7. */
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

/* Sensor and time frames (seed Table 7-2) into the latched inputs; range-checked fields that fail
 * are counted (out_of_range) and the frame is not used. SAS_T closes a SAS packet (seed Sec 4.4).
 * HESSI-7.2-R3, HESSI-4.4-R1, HESSI-4.4-R2; DESIGN.md Sec 7 (bad input is normal input). */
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
        in->fss_soh_counts = m.fss_soh; /* uint16 covers exactly 0..5 V: every raw value is in range */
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

/* Expected DLC of a frame this node consumes or tolerates; 0 = not in the ICD (hessi.dbc).
 * DESIGN.md Sec 3, 7 (unknown id and wrong length are counted). */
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
    case HESSI_ICD_IAD_CMD_FRAME_ID: return HESSI_ICD_IAD_CMD_LENGTH; /* ground -> IADs (sec 6.7), not ACS */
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

/* PING (pre-run handshake) -> HELLO_ACS with the ICD version; not simulation traffic. DESIGN.md Sec 4. */
static void rx_ping(hessi_acs_t *acs, const fsw_can_frame_t *frame)
{
    struct hessi_icd_ping_t p;
    struct hessi_icd_hello_acs_t h;
    uint8_t buf[8];
    (void)hessi_icd_ping_unpack(&p, frame->data, frame->dlc);
    h.hello_session = p.ping_session;
    h.hello_icd_version = (uint16_t)HESSI_ICD_VERSION;
    hessi_acs_tx_push(acs, HESSI_ICD_HELLO_ACS_FRAME_ID, buf, hessi_icd_hello_acs_pack(buf, &h, sizeof(buf)));
}

/* fsw_node_ops_t.rx: one received frame. PING is answered at once; every other frame is counted in
 * rx_frames_tick, an unknown id or a wrong length counted and dropped, STEP runs the cycle, the rest
 * is latched. DESIGN.md Sec 4, 7. */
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
        hessi_acs_exec_step(acs, frame);
        break;
    default:
        rx_sensor(acs, frame);
        break;
    }
}
