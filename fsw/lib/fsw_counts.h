/*
 * fsw_counts.h - saturating integer helpers and the safe engineering-value -> counts encoder shared by
 * every flight node. Use them with the generated scales of fsw/icd/gen/<sc>_icd_scales.h, e.g.
 *     m.w_x = fsw_counts_s(w[0], GRO_ICD_OBC_TLM_RATE_W_X_SCALE, GRO_ICD_OBC_TLM_RATE_W_X_BITS);
 * so that no scale or bit width the DBC states is written again by hand.
 *
 * Header-only (static inline), C99, no state.
 */
#ifndef FSW_COUNTS_H
#define FSW_COUNTS_H

#include <math.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* v clamped to 0..255 / 0..65535 (counters into telemetry fields) */
static inline uint8_t fsw_sat_u8(uint32_t v)
{
    return (v > 255u) ? (uint8_t)255u : (uint8_t)v;
}

static inline uint16_t fsw_sat_u16(uint32_t v)
{
    return (v > 65535u) ? (uint16_t)65535u : (uint16_t)v;
}

/* c + 1, held at UINT32_MAX (event counters never wrap back to small values) */
static inline uint32_t fsw_inc_sat_u32(uint32_t c)
{
    return (c < UINT32_MAX) ? c + 1u : c;
}

/* x clamped to [lo, hi] (NaN passes through) */
static inline double fsw_clamp(double x, double lo, double hi)
{
    if (x < lo) {
        return lo;
    }
    if (x > hi) {
        return hi;
    }
    return x;
}

/* value / lsb rounded half up (floor(x + 0.5)) and clamped to a signed field of `bits` bits (1..32).
 * NaN, infinity or a non-positive lsb -> 0. */
static inline int32_t fsw_counts_s(double value, double lsb, unsigned bits)
{
    const double hi = ldexp(1.0, (int)bits - 1) - 1.0;
    const double lo = -ldexp(1.0, (int)bits - 1);
    double r;
    if (!isfinite(value) || !(lsb > 0.0)) {
        return 0;
    }
    r = floor(value / lsb + 0.5);
    if (r > hi) {
        r = hi;
    }
    if (r < lo) {
        r = lo;
    }
    return (int32_t)r;
}

/* value / lsb rounded half up and clamped to an unsigned field of `bits` bits (1..32).
 * NaN, infinity or a non-positive lsb -> 0. */
static inline uint32_t fsw_counts_u(double value, double lsb, unsigned bits)
{
    const double hi = ldexp(1.0, (int)bits) - 1.0;
    double r;
    if (!isfinite(value) || !(lsb > 0.0)) {
        return 0u;
    }
    r = floor(value / lsb + 0.5);
    if (r > hi) {
        r = hi;
    }
    if (r < 0.0) {
        r = 0.0;
    }
    return (uint32_t)r;
}

/* The same through a generated signal prefix SIG of <sc>_icd_scales.h (SIG##_SCALE, SIG##_BITS), e.g.
 * FSW_ENC_S(w[0], GRO_ICD_OBC_TLM_RATE_W_X): the DBC's scale and width, never written again by hand. */
#define FSW_ENC_S(value, sig) fsw_counts_s((value), sig##_SCALE, sig##_BITS)
#define FSW_ENC_U(value, sig) fsw_counts_u((value), sig##_SCALE, sig##_BITS)
/* Largest count of the unsigned integer field SIG (1..31 bits): counters go out modulo the field. */
#define FSW_FIELD_MAX(sig) ((1u << sig##_BITS) - 1u)
/* Compile-time check (a file-scope declaration) that the DBC gives SIG the width n that an encoder or a
 * fsw_sat_u8/u16 saturation assumes: a DBC change that breaks it fails the build. */
#define FSW_FIELD_BITS_ARE(sig, n) typedef char sig##_is_##n##_bits[(sig##_BITS == (n##u)) ? 1 : -1]

#ifdef __cplusplus
}
#endif

#endif /* FSW_COUNTS_H */
