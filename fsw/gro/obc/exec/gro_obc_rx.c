/*
 * gro_obc_rx.c - the GRO OBC flight node: bus receive (seed Sec 5.1; D-059, DESIGN.md sec 4, 7).
 *
 * Every frame for the OBC is length-checked against gro.dbc and unpacked into the node's input structs
 * (the tick-k sensor samples the next STEP uses). STEP(k) runs the minor frame and answers DONE_OBC(k);
 * PING is answered by HELLO_OBC; GND_CMD goes to the command decoder (gro_obc_cmds.c). Unknown ids and
 * wrong lengths are counted (OBC_TLM_ERR1) and ignored.
 */
#include "gro_obc.h"

#include <math.h>
#include <string.h>

#include "gro_icd.h"
#include "gro_icd_scales.h"
#include "gro_obc_priv.h"
#include "gro_obc_version.h"

/* A 0/1 flag of a sensor frame (gro.dbc): another value is counted (err.bad_flags, OBC_TLM_ERR1) and read
 * as 0 (DESIGN.md sec 7: bad input is normal input). */
static uint8_t flag01(gro_obc_t *obc, uint8_t v)
{
    if (v > 1u) {
        obc->err.bad_flags++;
        return 0u;
    }
    return v;
}

/* ---------------------------------------------------------------- receive */

static void rx_iru_a(gro_obc_t *obc, const uint8_t *d, uint8_t n)
{
    struct gro_icd_iru_a_t m;
    (void)gro_icd_iru_a_unpack(&m, d, n);
    /* channel map (gro.dbc IRU_A): ch1 XA, ch2 XB, ch3 YA, ch4 YB */
    obc->iru.ng[0][0] = m.iru_ch1;
    obc->iru.ng[0][1] = m.iru_ch2;
    obc->iru.ng[1][0] = m.iru_ch3;
    obc->iru.ng[1][1] = m.iru_ch4;
    obc->iru_have_a = 1u;
}

static void rx_iru_b(gro_obc_t *obc, const uint8_t *d, uint8_t n)
{
    struct gro_icd_iru_b_t m;
    (void)gro_icd_iru_b_unpack(&m, d, n);
    obc->iru.ng[2][0] = m.iru_ch5; /* ZA */
    obc->iru.ng[2][1] = m.iru_ch6; /* ZB */
    obc->iru.low_range[0] = flag01(obc, m.iru_low_g1) ? GRO_SENSTA_LOW : GRO_SENSTA_HIGH;
    obc->iru.low_range[1] = flag01(obc, m.iru_low_g2) ? GRO_SENSTA_LOW : GRO_SENSTA_HIGH;
    obc->iru.low_range[2] = flag01(obc, m.iru_low_g3) ? GRO_SENSTA_LOW : GRO_SENSTA_HIGH;
    obc->iru.power[0] = flag01(obc, m.iru_pwr_g1);
    obc->iru.power[1] = flag01(obc, m.iru_pwr_g2);
    obc->iru.power[2] = flag01(obc, m.iru_pwr_g3);
    obc->iru.valid = flag01(obc, m.iru_valid);
    obc->iru_have_b = 1u;
}

static void rx_tach(gro_obc_t *obc, const uint8_t *d, uint8_t n)
{
    struct gro_icd_tach_t m;
    (void)gro_icd_tach_unpack(&m, d, n);
    obc->tach_in.count[0] = m.tach1_count;
    obc->tach_in.count[1] = m.tach2_count;
    obc->tach_in.count[2] = m.tach3_count;
    obc->tach_in.count[3] = m.tach4_count;
    obc->tach_in.rw_on[0] = flag01(obc, m.tach1_rwon);
    obc->tach_in.rw_on[1] = flag01(obc, m.tach2_rwon);
    obc->tach_in.rw_on[2] = flag01(obc, m.tach3_rwon);
    obc->tach_in.rw_on[3] = flag01(obc, m.tach4_rwon);
    obc->tach_in.fresh = 1u;
}

static void rx_fss(gro_obc_t *obc, const uint8_t *d, uint8_t n)
{
    struct gro_icd_fss_t m;
    (void)gro_icd_fss_unpack(&m, d, n);
    obc->fss_in.alpha[0] = m.fss_h1_alpha;
    obc->fss_in.beta[0] = m.fss_h1_beta;
    obc->fss_in.prs[0] = flag01(obc, m.fss_h1_prs);
    obc->fss_in.alpha[1] = m.fss_h2_alpha;
    obc->fss_in.beta[1] = m.fss_h2_beta;
    obc->fss_in.prs[1] = flag01(obc, m.fss_h2_prs);
}

static void rx_tam(gro_obc_t *obc, unsigned unit, const uint8_t *d, uint8_t n)
{
    if (unit == 0u) {
        struct gro_icd_tam1_t m;
        (void)gro_icd_tam1_unpack(&m, d, n);
        obc->mag_in.tam[0][0] = m.tam1_x;
        obc->mag_in.tam[0][1] = m.tam1_y;
        obc->mag_in.tam[0][2] = m.tam1_z;
        obc->mag_in.tam_on[0] = m.tam1_on;
        obc->mag_in.tam_sat[0][0] = m.tam1_sat_x;
        obc->mag_in.tam_sat[0][1] = m.tam1_sat_y;
        obc->mag_in.tam_sat[0][2] = m.tam1_sat_z;
    } else {
        struct gro_icd_tam2_t m;
        (void)gro_icd_tam2_unpack(&m, d, n);
        obc->mag_in.tam[1][0] = m.tam2_x;
        obc->mag_in.tam[1][1] = m.tam2_y;
        obc->mag_in.tam[1][2] = m.tam2_z;
        obc->mag_in.tam_on[1] = m.tam2_on;
        obc->mag_in.tam_sat[1][0] = m.tam2_sat_x;
        obc->mag_in.tam_sat[1][1] = m.tam2_sat_y;
        obc->mag_in.tam_sat[1][2] = m.tam2_sat_z;
    }
    obc->mag_in.tam_fresh[unit] = 1u; /* flags are range-checked by MAGPROC itself */
}

static void rx_dpm(gro_obc_t *obc, const uint8_t *d, uint8_t n)
{
    struct gro_icd_mta_dpm_t m;
    (void)gro_icd_mta_dpm_unpack(&m, d, n);
    obc->mag_in.dpm[0] = m.dpm_x;
    obc->mag_in.dpm[1] = m.dpm_y;
    obc->mag_in.dpm[2] = m.dpm_z;
    obc->mag_in.dpm_side = m.dpm_tde_side;
    obc->mag_in.dpm_fresh = 1u;
}

static void rx_fhst(gro_obc_t *obc, unsigned unit, const uint8_t *d, uint8_t n)
{
    gro_staravg_input_t *in = &obc->fhst_in[unit];
    if (unit == 0u) {
        struct gro_icd_fhst1_t m;
        (void)gro_icd_fhst1_unpack(&m, d, n);
        in->h = m.fhst1_h;
        in->v = m.fhst1_v;
        in->mag = m.fhst1_mag;
        in->temp = m.fhst1_temp;
        in->star = flag01(obc, m.fhst1_star);
    } else {
        struct gro_icd_fhst2_t m;
        (void)gro_icd_fhst2_unpack(&m, d, n);
        in->h = m.fhst2_h;
        in->v = m.fhst2_v;
        in->mag = m.fhst2_mag;
        in->temp = m.fhst2_temp;
        in->star = flag01(obc, m.fhst2_star);
    }
}

static void rx_sclk(gro_obc_t *obc, const uint8_t *d, uint8_t n)
{
    struct gro_icd_sclk_t m;
    (void)gro_icd_sclk_unpack(&m, d, n);
    if (flag01(obc, m.sclk_valid) == 0u) {
        obc->err.sclk_invalid++;
        obc->sclk_valid = 0u;
        return;
    }
    /* SCLK_FRAC is a binary fraction of the second: 2^-BITS s per count. gro.dbc prints that scale rounded
     * (1.525878906e-05 for 2^-16 = 1.52587890625e-05), so the exact power of two is taken from the bit width. */
    obc->sclk_s = (double)m.sclk_s + ldexp((double)m.sclk_frac, -(int)GRO_ICD_SCLK_SCLK_FRAC_BITS);
    obc->sclk_valid = 1u;
}

static void rx_step(gro_obc_t *obc, const fsw_can_frame_t *frame)
{
    struct gro_icd_step_t s;
    (void)gro_icd_step_unpack(&s, frame->data, frame->dlc);
    if (obc->have_tick && s.step_tick <= obc->last_tick) {
        obc->err.step_repeat++; /* answered, not run again */
        gro_obc_send_done(obc, s.step_tick);
        return;
    }
    if (obc->have_tick && s.step_tick > obc->last_tick + 1u) {
        obc->err.step_skip += s.step_tick - obc->last_tick - 1u;
    }
    obc->have_tick = true;
    obc->last_tick = s.step_tick;
    gro_obc_cycle(obc, s.step_tick);
    gro_obc_send_done(obc, s.step_tick);
}

static void rx_ping(gro_obc_t *obc, const fsw_can_frame_t *frame)
{
    struct gro_icd_ping_t p;
    struct gro_icd_hello_obc_t h;
    uint8_t buf[8];
    (void)gro_icd_ping_unpack(&p, frame->data, frame->dlc);
    h.hello_session = p.ping_session;
    h.hello_icd_version = (uint16_t)GRO_OBC_ICD_VERSION;
    gro_obc_tx_push(obc, GRO_ICD_HELLO_OBC_FRAME_ID, buf, gro_icd_hello_obc_pack(buf, &h, sizeof(buf)));
}

/* Expected length of the frames the OBC consumes; 0 = not for the OBC (counted as unknown). */
static uint8_t rx_length(uint32_t id)
{
    switch (id) {
    case GRO_ICD_STEP_FRAME_ID: return GRO_ICD_STEP_LENGTH;
    case GRO_ICD_IRU_A_FRAME_ID: return GRO_ICD_IRU_A_LENGTH;
    case GRO_ICD_IRU_B_FRAME_ID: return GRO_ICD_IRU_B_LENGTH;
    case GRO_ICD_TACH_FRAME_ID: return GRO_ICD_TACH_LENGTH;
    case GRO_ICD_FSS_FRAME_ID: return GRO_ICD_FSS_LENGTH;
    case GRO_ICD_TAM1_FRAME_ID: return GRO_ICD_TAM1_LENGTH;
    case GRO_ICD_TAM2_FRAME_ID: return GRO_ICD_TAM2_LENGTH;
    case GRO_ICD_MTA_DPM_FRAME_ID: return GRO_ICD_MTA_DPM_LENGTH;
    case GRO_ICD_FHST1_FRAME_ID: return GRO_ICD_FHST1_LENGTH;
    case GRO_ICD_FHST2_FRAME_ID: return GRO_ICD_FHST2_LENGTH;
    case GRO_ICD_SCLK_FRAME_ID: return GRO_ICD_SCLK_LENGTH;
    /* on the bus and legal, but not used by the OBC yet (CSS: SAFECON/ACE; HGA, SA: ANTCON;
     * ACE frames: mode control) - accepted and ignored, not errors */
    case GRO_ICD_CSS_FRAME_ID: return GRO_ICD_CSS_LENGTH;
    case GRO_ICD_HGA_POS_FRAME_ID: return GRO_ICD_HGA_POS_LENGTH;
    case GRO_ICD_SA_POS_FRAME_ID: return GRO_ICD_SA_POS_LENGTH;
    case GRO_ICD_HW_STATUS_FRAME_ID: return GRO_ICD_HW_STATUS_LENGTH;
    case GRO_ICD_ACE_AUTH_FRAME_ID: return GRO_ICD_ACE_AUTH_LENGTH;
    case GRO_ICD_DONE_ACE_FRAME_ID: return GRO_ICD_DONE_ACE_LENGTH;
    case GRO_ICD_HELLO_ACE_FRAME_ID: return GRO_ICD_HELLO_ACE_LENGTH;
    default: return 0u;
    }
}

void gro_obc_rx(void *node, const fsw_can_frame_t *frame)
{
    gro_obc_t *obc = (gro_obc_t *)node;
    uint8_t len;
    if (obc == NULL || frame == NULL) {
        return;
    }
    if (frame->id == GRO_ICD_PING_FRAME_ID && frame->dlc == GRO_ICD_PING_LENGTH) {
        rx_ping(obc, frame); /* pre-run handshake: not simulation traffic */
        return;
    }
    obc->rx_frames_tick++;
    if (frame->id == GRO_ICD_GND_CMD_FRAME_ID) {
        gro_obc_command(obc, frame); /* a bad length is rejected and acknowledged there */
        return;
    }
    len = rx_length(frame->id);
    if (len == 0u) {
        obc->err.unknown_id++;
        return;
    }
    if (frame->dlc != len) {
        obc->err.bad_dlc++;
        return;
    }
    switch (frame->id) {
    case GRO_ICD_STEP_FRAME_ID: rx_step(obc, frame); break;
    case GRO_ICD_IRU_A_FRAME_ID: rx_iru_a(obc, frame->data, frame->dlc); break;
    case GRO_ICD_IRU_B_FRAME_ID: rx_iru_b(obc, frame->data, frame->dlc); break;
    case GRO_ICD_TACH_FRAME_ID: rx_tach(obc, frame->data, frame->dlc); break;
    case GRO_ICD_FSS_FRAME_ID: rx_fss(obc, frame->data, frame->dlc); break;
    case GRO_ICD_TAM1_FRAME_ID: rx_tam(obc, 0u, frame->data, frame->dlc); break;
    case GRO_ICD_TAM2_FRAME_ID: rx_tam(obc, 1u, frame->data, frame->dlc); break;
    case GRO_ICD_MTA_DPM_FRAME_ID: rx_dpm(obc, frame->data, frame->dlc); break;
    case GRO_ICD_FHST1_FRAME_ID: rx_fhst(obc, 0u, frame->data, frame->dlc); break;
    case GRO_ICD_FHST2_FRAME_ID: rx_fhst(obc, 1u, frame->data, frame->dlc); break;
    case GRO_ICD_SCLK_FRAME_ID: rx_sclk(obc, frame->data, frame->dlc); break;
    default: break; /* legal but unused (rx_length) */
    }
}
