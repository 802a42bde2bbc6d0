/*
 * hessi_acs_tlm.c - HESSI ACS node, transmit: the output queue, TQR_CMD, the telemetry frames of seed
 * Table 7-3 and digest H Sec 6 (each with its sequence counter), DONE(k). Seed 001 Sec 7.3;
 * HESSI-7.3-R1, HESSI-7.3-R2, HESSI-7.2-R4; DESIGN.md Sec 3, 4.
 */
#include "hessi_acs.h"

#include <math.h>
#include <string.h>

#include "fsw_counts.h"
#include "hessi_acs_priv.h"
#include "hessi_icd.h"
#include "hessi_icd_scales.h"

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

/* Engineering value -> counts of signal SIG (HESSI_ICD_<MSG>_<SIG>) with the scale and bit width hessi.dbc
 * gives it (issue 12: the DBC is the single source of scale factors; every OFFSET here is 0).
 * ENC_S16: fsw_counts_s, floor(value/scale + 0.5) clamped to the signed 16-bit field, NaN and infinities
 * -> 0 (what the former hessi_acs_to_i16 did). ENC_U16: to_u16 below (kept rather than fsw_counts_u,
 * which maps +inf to 0 where to_u16 gives 65535). */
#define ENC_S16(value, sig) ((int16_t)FSW_ENC_S((value), sig))
#define ENC_U16(value, sig) to_u16((value), sig##_SCALE)
/* ENC_UF: a non-negative value into an unsigned field narrower than 16 bits, clamped first to the physical
 * range the DBC states for the signal (sig##_MIN..sig##_MAX), then rounded to the DBC's scale and width by
 * fsw_counts_u (NaN -> 0). */
#define ENC_UF(value, sig) fsw_counts_u(fsw_clamp((value), sig##_MIN, sig##_MAX), sig##_SCALE, sig##_BITS)
/* The widths these encoders assume, checked at compile time against hessi.dbc (fsw_counts.h). */
FSW_FIELD_BITS_ARE(HESSI_ICD_TQR_CMD_IX, 16);
FSW_FIELD_BITS_ARE(HESSI_ICD_TQR_CMD_IY, 16);
FSW_FIELD_BITS_ARE(HESSI_ICD_TQR_CMD_IZ, 16);
FSW_FIELD_BITS_ARE(HESSI_ICD_TLM_A_SPIN_RATE_EST, 16);
FSW_FIELD_BITS_ARE(HESSI_ICD_TLM_A_WX, 16);
FSW_FIELD_BITS_ARE(HESSI_ICD_TLM_A_WY, 16);
FSW_FIELD_BITS_ARE(HESSI_ICD_TLM_MAG_MAGX, 16);
FSW_FIELD_BITS_ARE(HESSI_ICD_TLM_MAG_MAGY, 16);
FSW_FIELD_BITS_ARE(HESSI_ICD_TLM_MAG_MAGZ, 16);
FSW_FIELD_BITS_ARE(HESSI_ICD_TLM_CSS_CSSX, 16);
FSW_FIELD_BITS_ARE(HESSI_ICD_TLM_CSS_CSSY, 16);
FSW_FIELD_BITS_ARE(HESSI_ICD_TLM_CSS_CSSZ, 16);
FSW_FIELD_BITS_ARE(HESSI_ICD_TLM_FSS_FSSX, 16);
FSW_FIELD_BITS_ARE(HESSI_ICD_TLM_FSS_FSSY, 16);
FSW_FIELD_BITS_ARE(HESSI_ICD_TLM_FSS_FSSZ, 16);
FSW_FIELD_BITS_ARE(HESSI_ICD_TLM_SAS_SASX, 16);
FSW_FIELD_BITS_ARE(HESSI_ICD_TLM_SAS_SASY, 16);
FSW_FIELD_BITS_ARE(HESSI_ICD_TLM_SAS_SASZ, 16);
FSW_FIELD_BITS_ARE(HESSI_ICD_TLM_TAU_TAU_X, 16);
FSW_FIELD_BITS_ARE(HESSI_ICD_TLM_TAU_TAU_Y, 16);
FSW_FIELD_BITS_ARE(HESSI_ICD_TLM_SPIN_OMEGA_X_EST, 16);
FSW_FIELD_BITS_ARE(HESSI_ICD_TLM_SPIN_OMEGA_Y_EST, 16);
FSW_FIELD_BITS_ARE(HESSI_ICD_TLM_DIPOLE_MX, 16);
FSW_FIELD_BITS_ARE(HESSI_ICD_TLM_DIPOLE_MY, 16);
FSW_FIELD_BITS_ARE(HESSI_ICD_TLM_DIPOLE_MZ, 16);
FSW_FIELD_BITS_ARE(HESSI_ICD_TLM_CTRL_GAMMA_F, 16);
FSW_FIELD_BITS_ARE(HESSI_ICD_TLM_CTRL_BETA_PT, 16);
FSW_FIELD_BITS_ARE(HESSI_ICD_TLM_CTRL_T_IN_MODE, 16);
FSW_FIELD_BITS_ARE(HESSI_ICD_TLM_TAU_THETA_BS, 16);
FSW_FIELD_BITS_ARE(HESSI_ICD_TLM_TAU_DEWEIGHT, 8);
FSW_FIELD_BITS_ARE(HESSI_ICD_TLM_STATUS_ST_ACQ2_NORM_TIMER, 8);

/* Non-negative value -> unsigned 16-bit counts of `lsb`, rounded, saturating (NaN and negative -> 0,
 * +inf -> 65535). Seed Table 7-3 (telemetry), DESIGN.md Sec 3. */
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

/* Queue one frame for transmission; a full queue drops the frame and counts it (tx_dropped).
 * DESIGN.md Sec 4 (frames of a tick, then DONE), Sec 7 (never stop answering). */
void hessi_acs_tx_push(hessi_acs_t *acs, uint32_t id, const uint8_t *data, int len)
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

/* Next value of a telemetry frame's sequence counter (wraps at 256). DESIGN.md Sec 3 (lost frames visible). */
static uint8_t next_seq(hessi_acs_t *acs, int slot)
{
    uint8_t s = acs->seq[slot];
    acs->seq[slot] = (uint8_t)(s + 1u);
    return s;
}

/* TQR_CMD: the rod currents of this cycle [counts of the DBC LSB], the mode, the tick echo. Seed Table 7-3
 * (Ix, Iy, Iz); HESSI-7.2-R4, HESSI-7.3-R1. */
static void tqr_cmd(hessi_acs_t *acs, uint32_t tick)
{
    uint8_t buf[8];
    struct hessi_icd_tqr_cmd_t m;
    m.ix = ENC_S16(acs->i_cmd[0], HESSI_ICD_TQR_CMD_IX);
    m.iy = ENC_S16(acs->i_cmd[1], HESSI_ICD_TQR_CMD_IY);
    m.iz = ENC_S16(acs->i_cmd[2], HESSI_ICD_TQR_CMD_IZ);
    m.tqr_mode = acs->ctrl.mode;
    m.tqr_tick_echo = (uint8_t)(tick & 0xFFu);
    hessi_acs_tx_push(acs, HESSI_ICD_TQR_CMD_FRAME_ID, buf, hessi_icd_tqr_cmd_pack(buf, &m, sizeof(buf)));
}

/* TLM_A: spin-rate estimate, transverse-rate estimate wx, wy (the filtered one the laws use, OCR-29), mode,
 * to_idle_flag. Seed Table 7-3, Table 7-4; HESSI-7.3-R1. */
static void tlm_a(hessi_acs_t *acs, uint32_t tick)
{
    uint8_t buf[8];
    struct hessi_icd_tlm_a_t m;
    (void)tick;
    m.spin_rate_est = ENC_S16(acs->mag.omega_hat, HESSI_ICD_TLM_A_SPIN_RATE_EST);
    m.wx = ENC_S16(acs->ctrl.law.w_f[0], HESSI_ICD_TLM_A_WX); /* OCR-29: the filtered estimate the laws use */
    m.wy = ENC_S16(acs->ctrl.law.w_f[1], HESSI_ICD_TLM_A_WY);
    m.mode = acs->ctrl.mode;
    m.to_idle_flag = acs->ctrl.to_idle_flag;
    m.tlm_a_seq = next_seq(acs, SEQ_TLM_A);
    hessi_acs_tx_push(acs, HESSI_ICD_TLM_A_FRAME_ID, buf, hessi_icd_tlm_a_pack(buf, &m, sizeof(buf)));
}

/* TLM_MAG: filtered field B_f, and the MAG temperature as processed (seed sec 7.3, 0-5 V, in the frame's
 * spare byte at the DBC's 0.02 V per count, clamped to the DBC's 0-5 V). Seed Table 7-3 (MAGx/y/z);
 * HESSI-7.3-R1, HESSI-4.1.1-R6; D-092. */
static void tlm_mag(hessi_acs_t *acs, uint32_t tick)
{
    uint8_t buf[8];
    struct hessi_icd_tlm_mag_t m;
    (void)tick;
    m.magx = ENC_S16(acs->mag.bf[0], HESSI_ICD_TLM_MAG_MAGX);
    m.magy = ENC_S16(acs->mag.bf[1], HESSI_ICD_TLM_MAG_MAGY);
    m.magz = ENC_S16(acs->mag.bf[2], HESSI_ICD_TLM_MAG_MAGZ);
    m.mag_temp_tlm = (uint8_t)ENC_UF(acs->mag_temp_v, HESSI_ICD_TLM_MAG_MAG_TEMP_TLM);
    m.tlm_mag_seq = next_seq(acs, SEQ_TLM_MAG);
    hessi_acs_tx_push(acs, HESSI_ICD_TLM_MAG_FRAME_ID, buf, hessi_icd_tlm_mag_pack(buf, &m, sizeof(buf)));
}

/* TLM_CSS: S_CSS, lit-sensor count, SPI_CSS. Seed Table 7-3 (CSS outputs, sec 4.2); HESSI-7.3-R1. */
static void tlm_css(hessi_acs_t *acs, uint32_t tick)
{
    uint8_t buf[8];
    struct hessi_icd_tlm_css_t m;
    (void)tick;
    m.cssx = ENC_S16(acs->sense.s_css[0], HESSI_ICD_TLM_CSS_CSSX);
    m.cssy = ENC_S16(acs->sense.s_css[1], HESSI_ICD_TLM_CSS_CSSY);
    m.cssz = ENC_S16(acs->sense.s_css[2], HESSI_ICD_TLM_CSS_CSSZ);
    m.css_k = acs->css.k;
    m.css_spi = acs->sense.spi_css;
    m.tlm_css_seq = next_seq(acs, SEQ_TLM_CSS);
    hessi_acs_tx_push(acs, HESSI_ICD_TLM_CSS_FRAME_ID, buf, hessi_icd_tlm_css_pack(buf, &m, sizeof(buf)));
}

/* TLM_FSS: S_FSS and SPI_FSS, and the FSS state of health as processed (seed sec 7.3 FSS_SOH, 0-5 V, in
 * the frame's 7 spare bits at the DBC's 0.04 V per count, clamped to 0-5 V). Seed Table 7-3 (sec 4.3
 * outputs); HESSI-7.3-R1; D-092. */
static void tlm_fss(hessi_acs_t *acs, uint32_t tick)
{
    uint8_t buf[8];
    struct hessi_icd_tlm_fss_t m;
    (void)tick;
    m.fssx = ENC_S16(acs->sense.s_fss[0], HESSI_ICD_TLM_FSS_FSSX);
    m.fssy = ENC_S16(acs->sense.s_fss[1], HESSI_ICD_TLM_FSS_FSSY);
    m.fssz = ENC_S16(acs->sense.s_fss[2], HESSI_ICD_TLM_FSS_FSSZ);
    m.fss_spi_tlm = acs->sense.spi_fss;
    m.fss_soh_tlm = (uint8_t)ENC_UF(acs->fss_soh_v, HESSI_ICD_TLM_FSS_FSS_SOH_TLM);
    m.tlm_fss_seq = next_seq(acs, SEQ_TLM_FSS);
    hessi_acs_tx_push(acs, HESSI_ICD_TLM_FSS_FRAME_ID, buf, hessi_icd_tlm_fss_pack(buf, &m, sizeof(buf)));
}

/* TLM_SAS: S_SAS, valid pairs, SPI_SAS. Seed Table 7-3 (sec 4.4 outputs); HESSI-7.3-R1. */
static void tlm_sas(hessi_acs_t *acs, uint32_t tick)
{
    uint8_t buf[8];
    struct hessi_icd_tlm_sas_t m;
    (void)tick;
    m.sasx = ENC_S16(acs->sense.s_sas[0], HESSI_ICD_TLM_SAS_SASX);
    m.sasy = ENC_S16(acs->sense.s_sas[1], HESSI_ICD_TLM_SAS_SASY);
    m.sasz = ENC_S16(acs->sense.s_sas[2], HESSI_ICD_TLM_SAS_SASZ);
    m.sas_n = acs->sas.n_valid;
    m.sas_spi = acs->sense.spi_sas;
    m.tlm_sas_seq = next_seq(acs, SEQ_TLM_SAS);
    hessi_acs_tx_push(acs, HESSI_ICD_TLM_SAS_FRAME_ID, buf, hessi_icd_tlm_sas_pack(buf, &m, sizeof(buf)));
}

/* TLM_CTRL: control internals every tick (digest H sec 6.3): gamma_f, beta, fine source, law flags,
 * hysteresis states, time in mode. HESSI-7.3-R2. */
static void tlm_ctrl(hessi_acs_t *acs, uint32_t tick)
{
    uint8_t buf[8];
    /* digest sec 6.3 control internals, every tick */
    struct hessi_icd_tlm_ctrl_t m;
    (void)tick;
    m.gamma_f = ENC_U16(acs->ctrl.law.gamma_f, HESSI_ICD_TLM_CTRL_GAMMA_F);
    m.beta_pt = ENC_U16(acs->ctrl.beta_pt, HESSI_ICD_TLM_CTRL_BETA_PT);
    m.fine_source = (uint8_t)(acs->ctrl.law.fine_source & 3u);
    m.point_on = acs->ctrl.law.point_on ? 1u : 0u;
    m.spin_on = acs->ctrl.law.spin_on ? 1u : 0u;
    m.beta_valid = acs->ctrl.beta_valid ? 1u : 0u;
    m.reboot_hold = acs->ctrl.law.reboot_hold ? 1u : 0u;
    m.ctrl_point_check = acs->ctrl.law.point_check ? 1u : 0u;
    m.ctrl_spin_check = acs->ctrl.law.spin_check ? 1u : 0u;
    m.t_in_mode = ENC_U16(acs->ctrl.t_in_mode - HESSI_TICK_S, HESSI_ICD_TLM_CTRL_T_IN_MODE); /* as of this cycle (ctrl has already advanced it) */
    m.tlm_ctrl_seq = next_seq(acs, SEQ_TLM_CTRL);
    hessi_acs_tx_push(acs, HESSI_ICD_TLM_CTRL_FRAME_ID, buf, hessi_icd_tlm_ctrl_pack(buf, &m, sizeof(buf)));
}

/* TLM_TAU: fine-law internals at 1 Hz (digest H sec 6.3): tau, theta, deweight. HESSI-7.3-R2. */
static void tlm_tau(hessi_acs_t *acs, uint32_t tick)
{
    uint8_t buf[8];
    /* fine-law internals, 1 Hz, offset from the housekeeping tick to spread the load */
    struct hessi_icd_tlm_tau_t m;
    (void)tick;
    m.tau_x = ENC_S16(acs->ctrl.law.tau[0], HESSI_ICD_TLM_TAU_TAU_X);
    m.tau_y = ENC_S16(acs->ctrl.law.tau[1], HESSI_ICD_TLM_TAU_TAU_Y);
    m.theta_bs = ENC_U16(acs->ctrl.law.fine.theta, HESSI_ICD_TLM_TAU_THETA_BS);
    m.deweight = (uint8_t)ENC_U16(acs->ctrl.law.fine.deweight, HESSI_ICD_TLM_TAU_DEWEIGHT);
    m.tlm_tau_seq = next_seq(acs, SEQ_TLM_TAU);
    hessi_acs_tx_push(acs, HESSI_ICD_TLM_TAU_FRAME_ID, buf, hessi_icd_tlm_tau_pack(buf, &m, sizeof(buf)));
}

/* TLM_SPIN: per-axis spin estimates, crossings, validity, field gate (sec 4.1.2). HESSI-7.3-R2. */
static void tlm_spin(hessi_acs_t *acs, uint32_t tick)
{
    uint8_t buf[8];
    struct hessi_icd_tlm_spin_t m;
    (void)tick;
    m.omega_x_est = ENC_S16(acs->mag.axis[0].omega, HESSI_ICD_TLM_SPIN_OMEGA_X_EST);
    m.omega_y_est = ENC_S16(acs->mag.axis[1].omega, HESSI_ICD_TLM_SPIN_OMEGA_Y_EST);
    m.spin_crossings = (uint16_t)(acs->mag.crossings & 0xFFFFu);
    m.spin_valid = acs->mag.omega_valid ? 1u : 0u;
    m.spin_gated = acs->mag.gated ? 1u : 0u;
    m.tlm_spin_seq = next_seq(acs, SEQ_TLM_SPIN);
    hessi_acs_tx_push(acs, HESSI_ICD_TLM_SPIN_FRAME_ID, buf, hessi_icd_tlm_spin_pack(buf, &m, sizeof(buf)));
}

/* TLM_DIPOLE: commanded dipole M. Seed Table 7-3; HESSI-7.3-R1. */
static void tlm_dipole(hessi_acs_t *acs, uint32_t tick)
{
    uint8_t buf[8];
    struct hessi_icd_tlm_dipole_t m;
    (void)tick;
    m.mx = ENC_S16(acs->m_cmd[0], HESSI_ICD_TLM_DIPOLE_MX);
    m.my = ENC_S16(acs->m_cmd[1], HESSI_ICD_TLM_DIPOLE_MY);
    m.mz = ENC_S16(acs->m_cmd[2], HESSI_ICD_TLM_DIPOLE_MZ);
    m.tlm_dipole_seq = next_seq(acs, SEQ_TLM_DIPOLE);
    hessi_acs_tx_push(acs, HESSI_ICD_TLM_DIPOLE_FRAME_ID, buf, hessi_icd_tlm_dipole_pack(buf, &m, sizeof(buf)));
}

/* TLM_PARAM: one parameter per tick, cycling through Table 7-1 and the two Table 7-2 commands.
 * Seed Sec 7.1, 7.2; HESSI-7.3-R2. */
static void tlm_param(hessi_acs_t *acs, uint32_t tick)
{
    uint8_t buf[8];
    struct hessi_icd_tlm_param_t m;
    uint16_t id = acs->param_cursor;
    (void)tick;
    if (id < 1u || id >= (uint16_t)HESSI_PARAM_COUNT + 2u) {
        id = 1u;
    }
    m.tlm_param_id = (id < (uint16_t)HESSI_PARAM_COUNT) ? id
                     : (uint16_t)(HESSI_CMD_GROUND_MODE + (uint16_t)(id - (uint16_t)HESSI_PARAM_COUNT));
    m.tlm_param_value = (float)hessi_acs_cmd_value(acs, m.tlm_param_id);
    m.tlm_param_seq = next_seq(acs, SEQ_TLM_PARAM);
    acs->param_cursor = (uint16_t)(id + 1u);
    hessi_acs_tx_push(acs, HESSI_ICD_TLM_PARAM_FRAME_ID, buf, hessi_icd_tlm_param_pack(buf, &m, sizeof(buf)));
}

/* TLM_STATUS at 1 Hz: tick, SPIs, hysteresis states, toggle, ground hold, staged count,
 * Acq->Normal timer. Seed Table 7-3; HESSI-7.3-R1, HESSI-7.3-R2. */
static void tlm_status(hessi_acs_t *acs, uint32_t tick)
{
    uint8_t buf[8];
    struct hessi_icd_tlm_status_t s;
    double timer = acs->ctrl.acq2norm_timer / HESSI_ICD_TLM_STATUS_ST_ACQ2_NORM_TIMER_SCALE; /* truncated */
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
    hessi_acs_tx_push(acs, HESSI_ICD_TLM_STATUS_FRAME_ID, buf, hessi_icd_tlm_status_pack(buf, &s, sizeof(buf)));
}

/* TLM_ERR1 at 1 Hz: bad-input counters (DESIGN.md Sec 7). HESSI-7.3-R2. */
static void tlm_err1(hessi_acs_t *acs, uint32_t tick)
{
    uint8_t buf[8];
    struct hessi_icd_tlm_err1_t e1;
    (void)tick;
    e1.err_unknown_id = fsw_sat_u16(acs->err.unknown_id);
    e1.err_bad_dlc = fsw_sat_u16(acs->err.bad_dlc);
    e1.err_out_of_range = fsw_sat_u16(acs->err.out_of_range);
    e1.err_step_repeat = fsw_sat_u8(acs->err.step_repeat);
    e1.tlm_err1_seq = next_seq(acs, SEQ_TLM_ERR1);
    hessi_acs_tx_push(acs, HESSI_ICD_TLM_ERR1_FRAME_ID, buf, hessi_icd_tlm_err1_pack(buf, &e1, sizeof(buf)));
}

/* TLM_ERR2 at 1 Hz: lockstep, sensor and command counters (DESIGN.md Sec 7). HESSI-7.3-R2. */
static void tlm_err2(hessi_acs_t *acs, uint32_t tick)
{
    uint8_t buf[8];
    struct hessi_icd_tlm_err2_t e2;
    (void)tick;
    e2.err_step_skip = fsw_sat_u16(acs->err.step_skip);
    e2.err_sensor_missing = fsw_sat_u16(acs->err.sensor_missing);
    e2.cmd_accepted = (uint8_t)(acs->err.cmd_accepted & 0xFFu);
    e2.cmd_rejected = (uint8_t)(acs->err.cmd_rejected & 0xFFu);
    e2.err_rx_overflow = fsw_sat_u8(acs->err.rx_overflow);
    e2.tlm_err2_seq = next_seq(acs, SEQ_TLM_ERR2);
    hessi_acs_tx_push(acs, HESSI_ICD_TLM_ERR2_FRAME_ID, buf, hessi_icd_tlm_err2_pack(buf, &e2, sizeof(buf)));
}

/* The output schedule (issue 12, F' RateGroupDriver style: a divisor and an offset per row): every
 * frame the node queues on STEP(k), in queue order - the order is part of the bus behaviour (bus.log)
 * - with the ticks it is sent on, tick % period == offset. 8 Hz = every tick; housekeeping at 1 Hz on
 * the whole second, the fine-law internals at 1 Hz half a second later to spread the load.
 * Seed Table 7-3; digest H Sec 6; DESIGN.md Sec 4. */
const hessi_tlm_row_t HESSI_TLM_SCHEDULE[HESSI_TLM_ROWS] = {
    /* period [ticks]                offset [ticks]  frame */
    { 1u,                            0u,  tqr_cmd },      /* TQR_CMD, 8 Hz (the actuator command first) */
    { 1u,                            0u,  tlm_a },        /* TLM_A, 8 Hz */
    { 1u,                            0u,  tlm_mag },      /* TLM_MAG, 8 Hz */
    { 1u,                            0u,  tlm_css },      /* TLM_CSS, 8 Hz */
    { 1u,                            0u,  tlm_fss },      /* TLM_FSS, 8 Hz */
    { 1u,                            0u,  tlm_sas },      /* TLM_SAS, 8 Hz */
    { 1u,                            0u,  tlm_ctrl },     /* TLM_CTRL, 8 Hz */
    { HESSI_HOUSEKEEPING_PERIOD_TICKS, 4u, tlm_tau },     /* TLM_TAU, 1 Hz, offset 0.5 s */
    { 1u,                            0u,  tlm_spin },     /* TLM_SPIN, 8 Hz */
    { 1u,                            0u,  tlm_dipole },   /* TLM_DIPOLE, 8 Hz */
    { 1u,                            0u,  tlm_param },    /* TLM_PARAM, 8 Hz (one parameter per tick) */
    { HESSI_HOUSEKEEPING_PERIOD_TICKS, 0u, tlm_status },  /* TLM_STATUS, 1 Hz */
    { HESSI_HOUSEKEEPING_PERIOD_TICKS, 0u, tlm_err1 },    /* TLM_ERR1, 1 Hz */
    { HESSI_HOUSEKEEPING_PERIOD_TICKS, 0u, tlm_err2 },    /* TLM_ERR2, 1 Hz */
};

/* Every row sends (period >= 1), at a phase of its period (offset < period), and has a frame.
 * Returns the number of bad rows (0 for the table above). DESIGN.md Sec 4; issue 12 (rates as a table). */
uint32_t hessi_acs_tlm_schedule_check(void)
{
    uint32_t bad = 0u;
    uint32_t r;

    for (r = 0u; r < HESSI_TLM_ROWS; ++r) {
        const hessi_tlm_row_t *row = &HESSI_TLM_SCHEDULE[r];
        if ((row->period == 0u) || (row->offset >= row->period) || (row->send == NULL)) {
            bad++;
        }
    }
    return bad;
}

/* P-19 step 7: the rows of HESSI_TLM_SCHEDULE due at this tick, in table order (a bad row is never
 * sent). Seed Table 7-3, digest H Sec 6; HESSI-7.3-R1, HESSI-7.3-R2, HESSI-7.2-R4; DESIGN.md Sec 3, 4. */
void hessi_acs_tlm_send(hessi_acs_t *acs, uint32_t tick)
{
    uint32_t r;

    for (r = 0u; r < HESSI_TLM_ROWS; ++r) {
        const hessi_tlm_row_t *row = &HESSI_TLM_SCHEDULE[r];
        if ((row->period != 0u) && (row->send != NULL) && ((tick % row->period) == row->offset)) {
            row->send(acs, tick);
        }
    }
}

/* DONE(k), the last frame of a tick: frames received since the last STEP and frames queued before it.
 * DESIGN.md Sec 4 (lockstep). */
void hessi_acs_tlm_done(hessi_acs_t *acs, uint32_t tick)
{
    uint8_t buf[8];
    struct hessi_icd_done_acs_t d;
    d.done_tick = tick;
    d.done_rx_frames = fsw_sat_u16(acs->rx_frames_tick);
    /* DONE is the last frame of the tick: count what is queued before it */
    d.done_tx_frames = fsw_sat_u8(acs->tx_count);
    hessi_acs_tx_push(acs, HESSI_ICD_DONE_ACS_FRAME_ID, buf, hessi_icd_done_acs_pack(buf, &d, sizeof(buf)));
    acs->rx_frames_tick = 0u;
}

/* fsw_node_ops_t.tx_pop: the oldest queued frame; 0 if none. DESIGN.md Sec 4. */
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
