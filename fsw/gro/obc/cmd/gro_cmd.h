/*
 * gro_cmd.h - GRO OBC ground-command decoding (seed App. D; digest F sec 1.4, 5, 5.1, 6.4).
 *
 * One GND_CMD frame (gro.dbc, 8 bytes, little-endian):
 *   bytes 0-1 CMD_OPCODE  gro_cmd_opcode_t (App. D row Dnnn = nnn, addition Annn = 200 + nnn)
 *   byte  2   CMD_SEQ     ground sequence number, echoed in the acknowledgement
 *   byte  3   CMD_TYPE    gro_cmd_wire_t; must equal the dictionary type (GRO-D-R3)
 *   bytes 4-7 CMD_VALUE   Byte: 0..255; L*1: 0/1; I*4: int32; R*4: IEEE-754 float32 bits;
 *                         R*8: upper (CMD_TYPE 5) / lower (CMD_TYPE 6) 32 bits of the IEEE-754 double.
 *                         Fixed-value commands carry CMD_VALUE = 0.
 * R*8 (TTURN): two frames, CMD_TYPE 5 then CMD_TYPE 6 with CMD_SEQ + 1 (mod 256) and the same opcode.
 * The first half is staged (status PENDING, nothing changes); any other frame in between aborts it.
 *
 * Every frame is validated (length, opcode, type, reserved bits, NaN/Inf, range/allowed set) before
 * anything is written; an accepted command writes all its variables in the same call (GRO-D-R6), a
 * rejected one writes nothing. Every frame produces an acknowledgement record (GRO-D-R7) and is
 * counted, per rejection reason. Mode commands write the ground request acadmdg (GRO-D-R4); MODECON
 * decides the outcome.
 * Requirements: GRO-D-R1..R7.
 */
#ifndef GRO_CMD_H
#define GRO_CMD_H

#include <stddef.h>
#include <stdint.h>

#include "gro_cmd_table.h"
#include "gro_icd.h"

#ifdef __cplusplus
extern "C" {
#endif

#define GRO_CMD_FRAME_LEN GRO_ICD_GND_CMD_LENGTH /* 8 bytes */

/* Acknowledgement status = OBC_CMD_ACK.ACK_STATUS (codes shared with HESSI CMD_ACK where they overlap). */
typedef enum {
    GRO_CMD_ST_ACCEPTED = 0,
    GRO_CMD_ST_UNKNOWN_OPCODE = 1,
    GRO_CMD_ST_OUT_OF_RANGE = 2,   /* outside [min, max], L*1 not 0/1, Byte > 255 (GRO-D-R5) */
    GRO_CMD_ST_NOT_FINITE = 4,     /* R*4 / R*8 NaN or Inf */
    GRO_CMD_ST_WRONG_TYPE = 5,     /* CMD_TYPE differs from the dictionary type (GRO-D-R3) */
    GRO_CMD_ST_BAD_LENGTH = 6,     /* frame length != 8 or no frame */
    GRO_CMD_ST_NOT_ALLOWED = 7,    /* not in the allowed set (SAnPER); a mode command MODECON refuses (GRO-D-R4) */
    GRO_CMD_ST_SEQUENCE = 8,       /* R*8 second half without a matching first half */
    GRO_CMD_ST_PENDING = 9,        /* R*8 first half staged (not a rejection) */
    GRO_CMD_ST_RESERVED = 10,      /* fixed-value command with CMD_VALUE != 0 */
    GRO_CMD_ST_COUNT = 11
} gro_cmd_status_t;

/* Acknowledgement record for telemetry (OBC_CMD_ACK). value_bits = the primary variable's value now in
 * effect, in the command's wire encoding (R*8: float32 bits of the double). */
typedef struct {
    uint16_t opcode;
    uint8_t seq;
    uint8_t status;
    uint32_t value_bits;
} gro_cmd_ack_t;

/* Command processor state (counters, last ack, staged R*8 half). */
typedef struct {
    uint32_t frames;                        /* every call with a valid state pointer */
    uint32_t accepted;
    uint32_t rejected_total;
    uint32_t rejected[GRO_CMD_ST_COUNT];    /* per reason; [ACCEPTED] and [PENDING] stay 0 */
    uint32_t r8_staged;                     /* first halves received */
    uint32_t r8_aborted;                    /* staged halves dropped by another frame */
    uint16_t last_reject_opcode;
    uint8_t last_reject_status;
    gro_cmd_ack_t ack;                      /* last acknowledgement */
    uint32_t ack_count;                     /* bumps with every new ack (telemetry sends one per bump) */
    uint8_t r8_pending;
    uint8_t r8_seq;
    uint16_t r8_opcode;
    uint32_t r8_hi;
} gro_cmd_t;

/* Boot values (GRO-D-R2): v := GRO_CMD_DEFAULTS. NULL is ignored. */
void gro_cmd_vars_init(gro_cmd_vars_t *v);

/* Clears counters, ack and the staged R*8 half. NULL is ignored. */
void gro_cmd_init(gro_cmd_t *c);

/* Decodes and applies one GND_CMD frame; returns the acknowledgement status (also in c->ack).
 * c or v NULL: returns GRO_CMD_ST_BAD_LENGTH and touches nothing. GRO-D-R1..R7. */
gro_cmd_status_t gro_cmd_apply(gro_cmd_t *c, gro_cmd_vars_t *v, const uint8_t *frame, size_t len);

/* The consumer refused the command just accepted (GRO-D-R4: MODECON's validity test decides a mode
 * command): the last ack becomes a rejection with status st (not ACCEPTED or PENDING) and value_bits (the
 * value the caller has restored), counted as rejected instead of accepted. Returns 0, or -1 (nothing
 * changed) when the last ack was not an acceptance or st is not a rejection. */
int gro_cmd_refuse_last(gro_cmd_t *c, gro_cmd_status_t st, uint32_t value_bits);

/* Descriptor of an opcode, NULL when unknown. */
const gro_cmd_desc_t *gro_cmd_desc(uint16_t opcode);

#ifdef __cplusplus
}
#endif

#endif /* GRO_CMD_H */
