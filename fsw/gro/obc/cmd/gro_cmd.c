/*
 * gro_cmd.c - GRO OBC ground-command decoding (seed App. D; digest F sec 1.4, 5, 5.1).
 * Requirements: GRO-D-R1 (every App. D command), GRO-D-R2 (defaults), GRO-D-R3 (types),
 * GRO-D-R4 (mode -> acadmdg, via the table), GRO-D-R5 (ranges), GRO-D-R6 (atomic multi-variable),
 * GRO-D-R7 (acknowledge every frame). Frame layout in gro_cmd.h and fsw/icd/gro.dbc GND_CMD.
 */
#include "gro_cmd.h"

#include <math.h>
#include <string.h>

#include "gro_icd.h"

static float bits_to_f32(uint32_t b)
{
    float f;
    memcpy(&f, &b, sizeof f);
    return f;
}

static uint32_t f32_to_bits(float f)
{
    uint32_t b;
    memcpy(&b, &f, sizeof b);
    return b;
}

static int32_t bits_to_i32(uint32_t b)
{
    int32_t i;
    memcpy(&i, &b, sizeof i);
    return i;
}

static uint32_t i32_to_bits(int32_t i)
{
    uint32_t b;
    memcpy(&b, &i, sizeof b);
    return b;
}

static size_t ctype_size(uint8_t ct)
{
    size_t n = 0u;
    switch ((gro_cmd_ctype_t)ct) {
    case GRO_CT_U8:
    case GRO_CT_I8:
    case GRO_CT_BOOL:
        n = 1u;
        break;
    case GRO_CT_I32:
    case GRO_CT_F32:
        n = 4u;
        break;
    case GRO_CT_F64:
        n = 8u;
        break;
    default:
        n = 0u;
        break;
    }
    return n;
}

/* True if a write of type ct at offset off stays inside gro_cmd_vars_t (guards a corrupted table). */
static int write_ok(uint16_t off, uint8_t ct)
{
    const size_t n = ctype_size(ct);
    return (n > 0u) && (((size_t)off + n) <= sizeof(gro_cmd_vars_t));
}

/* Stores a validated value (exact in the target type) into the element at `off`. */
static void store(gro_cmd_vars_t *v, uint16_t off, uint8_t ct, double x)
{
    uint8_t *base = (uint8_t *)v;
    switch ((gro_cmd_ctype_t)ct) {
    case GRO_CT_U8: {
        const uint8_t u = (uint8_t)x;
        memcpy(base + off, &u, sizeof u);
        break;
    }
    case GRO_CT_I8: {
        const int8_t s = (int8_t)x;
        memcpy(base + off, &s, sizeof s);
        break;
    }
    case GRO_CT_BOOL: {
        const bool b = (x > 0.5) ? true : false;
        memcpy(base + off, &b, sizeof b);
        break;
    }
    case GRO_CT_I32: {
        const int32_t i = (int32_t)x;
        memcpy(base + off, &i, sizeof i);
        break;
    }
    case GRO_CT_F32: {
        const float f = (float)x;
        memcpy(base + off, &f, sizeof f);
        break;
    }
    case GRO_CT_F64:
        memcpy(base + off, &x, sizeof x);
        break;
    default:
        break;
    }
}

/* Current value of the element at `off` as 32 ack bits: integers as int32, floats as float32. */
static uint32_t readback_bits(const gro_cmd_vars_t *v, uint16_t off, uint8_t ct)
{
    const uint8_t *base = (const uint8_t *)v;
    uint32_t bits = 0u;
    switch ((gro_cmd_ctype_t)ct) {
    case GRO_CT_U8: {
        uint8_t u;
        memcpy(&u, base + off, sizeof u);
        bits = (uint32_t)u;
        break;
    }
    case GRO_CT_I8: {
        int8_t s;
        memcpy(&s, base + off, sizeof s);
        bits = i32_to_bits((int32_t)s);
        break;
    }
    case GRO_CT_BOOL: {
        bool b;
        memcpy(&b, base + off, sizeof b);
        bits = b ? 1u : 0u;
        break;
    }
    case GRO_CT_I32: {
        int32_t i;
        memcpy(&i, base + off, sizeof i);
        bits = i32_to_bits(i);
        break;
    }
    case GRO_CT_F32: {
        float f;
        memcpy(&f, base + off, sizeof f);
        bits = f32_to_bits(f);
        break;
    }
    case GRO_CT_F64: {
        double d;
        memcpy(&d, base + off, sizeof d);
        bits = f32_to_bits((float)d);
        break;
    }
    default:
        bits = 0u;
        break;
    }
    return bits;
}

static int in_allowed(const gro_cmd_desc_t *d, double x)
{
    uint8_t i;
    int found = 0;
    if (d->allowed == NULL) {
        return 0;
    }
    for (i = 0u; i < d->n_allowed; i++) {
        if (!(x < d->allowed[i]) && !(x > d->allowed[i])) {
            found = 1;
        }
    }
    return found;
}

/* Range / allowed-set check of a decoded parametric value (GRO-D-R5). */
static gro_cmd_status_t check_value(const gro_cmd_desc_t *d, double x)
{
    gro_cmd_status_t st = GRO_CMD_ST_ACCEPTED;
    if (!isfinite(x)) {
        st = GRO_CMD_ST_NOT_FINITE;
    } else if (d->n_allowed > 0u) {
        st = in_allowed(d, x) ? GRO_CMD_ST_ACCEPTED : GRO_CMD_ST_NOT_ALLOWED;
    } else if (d->wire == (uint8_t)GRO_WT_R4) {
        /* an R*4 value is a float32: compare with the float32-rounded limits, so that the limit itself as
         * sent by the ground (e.g. SAMOVE 1.754f) is accepted whichever way it rounds */
        const double lo = (double)(float)d->min;
        const double hi = (double)(float)d->max;
        st = ((x < lo) || (x > hi)) ? GRO_CMD_ST_OUT_OF_RANGE : GRO_CMD_ST_ACCEPTED;
    } else if ((x < d->min) || (x > d->max)) {
        st = GRO_CMD_ST_OUT_OF_RANGE;
    } else {
        st = GRO_CMD_ST_ACCEPTED;
    }
    return st;
}

/* Decodes CMD_VALUE of a single-frame parametric command by its wire type (GRO-D-R3). */
static gro_cmd_status_t decode_single(const gro_cmd_desc_t *d, uint32_t raw, double *x)
{
    gro_cmd_status_t st = GRO_CMD_ST_ACCEPTED;
    switch ((gro_cmd_wire_t)d->wire) {
    case GRO_WT_BYTE:
        if (raw > 255u) {
            st = GRO_CMD_ST_OUT_OF_RANGE;
        } else {
            *x = (double)raw;
        }
        break;
    case GRO_WT_L1:
        if (raw > 1u) {
            st = GRO_CMD_ST_OUT_OF_RANGE;
        } else {
            *x = (double)raw;
        }
        break;
    case GRO_WT_I4:
        *x = (double)bits_to_i32(raw);
        break;
    case GRO_WT_R4:
        *x = (double)bits_to_f32(raw);
        break;
    case GRO_WT_R8:
    case GRO_WT_R8_LO:
    default:
        st = GRO_CMD_ST_WRONG_TYPE;
        break;
    }
    return st;
}

/* Validates every write of the command, then performs all of them (GRO-D-R6). */
static gro_cmd_status_t commit(gro_cmd_vars_t *v, const gro_cmd_desc_t *d, double x)
{
    uint8_t i;
    if ((d->n_side > GRO_CMD_MAX_SIDE) || !write_ok(d->offset, d->ctype)) {
        return GRO_CMD_ST_UNKNOWN_OPCODE;
    }
    for (i = 0u; i < d->n_side; i++) {
        if (!write_ok(d->side[i].offset, d->side[i].ctype)) {
            return GRO_CMD_ST_UNKNOWN_OPCODE;
        }
    }
    store(v, d->offset, d->ctype, x);
    for (i = 0u; i < d->n_side; i++) {
        store(v, d->side[i].offset, d->side[i].ctype, d->side[i].value);
    }
    return GRO_CMD_ST_ACCEPTED;
}

const gro_cmd_desc_t *gro_cmd_desc(uint16_t opcode)
{
    const gro_cmd_desc_t *d = NULL;
    if ((opcode > 0u) && (opcode < (uint16_t)GRO_CMD_TABLE_SIZE) && (GRO_CMD_DESC[opcode].mnemonic != NULL)) {
        d = &GRO_CMD_DESC[opcode];
    }
    return d;
}

void gro_cmd_vars_init(gro_cmd_vars_t *v)
{
    if (v != NULL) {
        memcpy(v, &GRO_CMD_DEFAULTS, sizeof *v);
    }
}

void gro_cmd_init(gro_cmd_t *c)
{
    if (c != NULL) {
        memset(c, 0, sizeof *c);
    }
}

/* Validation and application of a full frame; returns the status and the descriptor (for the ack). */
static gro_cmd_status_t process(gro_cmd_t *c, gro_cmd_vars_t *v, const uint8_t *frame, size_t len,
                                const gro_cmd_desc_t **dout)
{
    const gro_cmd_desc_t *d;
    struct gro_icd_gnd_cmd_t f;
    uint16_t opcode;
    uint8_t seq, type;
    uint32_t raw;
    double x = 0.0;
    gro_cmd_status_t st;
    int had_pending;

    had_pending = (c->r8_pending != 0u);
    *dout = NULL;
    if ((frame == NULL) || (len != GRO_CMD_FRAME_LEN)) {
        if (had_pending) {
            c->r8_pending = 0u;
            c->r8_aborted++;
        }
        return GRO_CMD_ST_BAD_LENGTH;
    }
    (void)gro_icd_gnd_cmd_unpack(&f, frame, len); /* the gro.dbc layout (length checked above) */
    opcode = f.cmd_opcode;
    seq = f.cmd_seq;
    type = f.cmd_type;
    raw = f.cmd_value;
    d = gro_cmd_desc(opcode);
    *dout = d;

    /* R*8 second half: must complete the staged first half (same opcode, seq + 1). */
    if ((d != NULL) && (d->wire == (uint8_t)GRO_WT_R8) && (type == (uint8_t)GRO_WT_R8_LO)) {
        uint64_t bits;
        double dv;
        if (!had_pending || (c->r8_opcode != opcode) || (seq != (uint8_t)(c->r8_seq + 1u))) {
            if (had_pending) {
                c->r8_aborted++;
            }
            c->r8_pending = 0u;
            return GRO_CMD_ST_SEQUENCE;
        }
        c->r8_pending = 0u;
        bits = ((uint64_t)c->r8_hi << 32) | (uint64_t)raw;
        memcpy(&dv, &bits, sizeof dv);
        st = check_value(d, dv);
        return (st == GRO_CMD_ST_ACCEPTED) ? commit(v, d, dv) : st;
    }
    /* any other frame drops a staged first half */
    if (had_pending) {
        c->r8_pending = 0u;
        c->r8_aborted++;
    }
    if (d == NULL) {
        return GRO_CMD_ST_UNKNOWN_OPCODE;
    }
    if (type != d->wire) {
        return GRO_CMD_ST_WRONG_TYPE;
    }
    if (d->is_param == 0u) {
        return (raw != 0u) ? GRO_CMD_ST_RESERVED : commit(v, d, d->fixed);
    }
    if (d->wire == (uint8_t)GRO_WT_R8) { /* = GRO_WT_R8_HI: stage the upper half */
        c->r8_pending = 1u;
        c->r8_seq = seq;
        c->r8_opcode = opcode;
        c->r8_hi = raw;
        c->r8_staged++;
        return GRO_CMD_ST_PENDING;
    }
    st = decode_single(d, raw, &x);
    if (st == GRO_CMD_ST_ACCEPTED) {
        st = check_value(d, x);
    }
    return (st == GRO_CMD_ST_ACCEPTED) ? commit(v, d, x) : st;
}

gro_cmd_status_t gro_cmd_apply(gro_cmd_t *c, gro_cmd_vars_t *v, const uint8_t *frame, size_t len)
{
    const gro_cmd_desc_t *d = NULL;
    gro_cmd_status_t st;
    gro_cmd_ack_t ack;

    if ((c == NULL) || (v == NULL)) {
        return GRO_CMD_ST_BAD_LENGTH;
    }
    c->frames++;
    st = process(c, v, frame, len, &d);

    ack.opcode = 0u;
    ack.seq = 0u;
    if ((frame != NULL) && (len >= 3u)) {
        ack.opcode = (uint16_t)((uint16_t)frame[0] | (uint16_t)((uint16_t)frame[1] << 8));
        ack.seq = frame[2];
    }
    ack.status = (uint8_t)st;
    ack.value_bits = ((d != NULL) && write_ok(d->offset, d->ctype)) ? readback_bits(v, d->offset, d->ctype) : 0u;
    c->ack = ack;
    c->ack_count++;

    if (st == GRO_CMD_ST_ACCEPTED) {
        c->accepted++;
    } else if (st != GRO_CMD_ST_PENDING) {
        c->rejected_total++;
        if ((uint32_t)st < (uint32_t)GRO_CMD_ST_COUNT) {
            c->rejected[st]++;
        }
        c->last_reject_opcode = ack.opcode;
        c->last_reject_status = (uint8_t)st;
    } else {
        /* staged R*8 half: neither accepted nor rejected yet */
    }
    return st;
}

/* The consumer of an accepted command refused it (GRO-D-R4: MODECON's validity test for a mode command):
 * the last acknowledgement becomes a rejection with status st and the value now in effect, which the
 * caller has restored; the counters move from accepted to rejected. */
int gro_cmd_refuse_last(gro_cmd_t *c, gro_cmd_status_t st, uint32_t value_bits)
{
    if ((c == NULL) || (c->ack.status != (uint8_t)GRO_CMD_ST_ACCEPTED) || (c->accepted == 0u) ||
        (st == GRO_CMD_ST_ACCEPTED) || (st == GRO_CMD_ST_PENDING) || ((uint32_t)st >= (uint32_t)GRO_CMD_ST_COUNT)) {
        return -1;
    }
    c->accepted--;
    c->rejected_total++;
    c->rejected[st]++;
    c->last_reject_opcode = c->ack.opcode;
    c->last_reject_status = (uint8_t)st;
    c->ack.status = (uint8_t)st;
    c->ack.value_bits = value_bits;
    return 0;
}
