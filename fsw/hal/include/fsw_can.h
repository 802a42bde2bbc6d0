/**
 * fsw_can.h - the one CAN frame type shared by flight nodes, HAL transports and the harness.
 * DESIGN.md sec 3-5. Classic CAN, 11-bit identifiers, 0..8 data bytes. No OS dependency.
 */
#ifndef FSW_CAN_H
#define FSW_CAN_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define FSW_CAN_MAX_DLC 8u

typedef struct {
    uint32_t id;                    /* 11-bit standard identifier */
    uint8_t dlc;                    /* data length code, 0..8 */
    uint8_t data[FSW_CAN_MAX_DLC];  /* payload, little-endian signals per the DBC */
} fsw_can_frame_t;

/**
 * A flight node as seen by a transport: every received frame goes to rx(); after each rx()
 * the transport drains tx_pop() until it returns 0 and puts those frames on the bus in order.
 * The node answers STEP(k) by queueing its tick-k outputs followed by DONE(k).
 */
typedef struct {
    const char *name;
    void (*rx)(void *node, const fsw_can_frame_t *frame);
    int (*tx_pop)(void *node, fsw_can_frame_t *out); /* 1 = frame written to *out, 0 = queue empty */
} fsw_node_ops_t;

#ifdef __cplusplus
}
#endif
#endif /* FSW_CAN_H */
