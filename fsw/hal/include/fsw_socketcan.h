/**
 * fsw_socketcan.h - SocketCAN (AF_CAN, CAN_RAW) transport. The only OS-facing CAN code.
 * DESIGN.md sec 5 "socketcan:<if>". Used by flight node processes (fsw_node_run) and by the
 * harness's simulator side.
 */
#ifndef FSW_SOCKETCAN_H
#define FSW_SOCKETCAN_H

#include "fsw_can.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Open a raw CAN socket bound to interface ifname. Returns fd >= 0, or -1 (errno set). */
int fsw_socketcan_open(const char *ifname);
/** Send one frame; retries on ENOBUFS (full tx queue). Returns 0, or -1 on error. */
int fsw_socketcan_send(int fd, const fsw_can_frame_t *frame);
/**
 * Receive one frame, waiting at most timeout_ms (-1 = forever).
 * Returns 1 frame received, 0 timeout, -1 error.
 */
int fsw_socketcan_recv(int fd, fsw_can_frame_t *frame, int timeout_ms);
void fsw_socketcan_close(int fd);

/** Cycle-time statistics gathered by fsw_node_run (wall clock, HAL only). */
typedef struct {
    uint64_t steps;        /* STEP frames handled */
    double mean_us;        /* mean time from STEP received to DONE sent */
    double worst_us;       /* worst such time */
} fsw_cycle_stats_t;

/**
 * Run a flight node on a SocketCAN interface until a STEP with the STOP flag is handled or
 * the socket fails. step_id is the STEP frame identifier, done_id the node's DONE identifier
 * (used only to time the cycle). Prints cycle statistics to stderr at exit.
 * Returns 0 on a clean stop, 1 on a transport error.
 */
int fsw_node_run(const char *ifname, const fsw_node_ops_t *ops, void *node,
                 uint32_t step_id, uint32_t done_id, uint8_t stop_flag_mask,
                 fsw_cycle_stats_t *stats);

/**
 * The command line every flight node process takes: `<prog> --bus socketcan:<interface>` (or --help).
 * prog names the process and what runs in it (`what`, one line for the help text). On success *ifname
 * points into argv and the return is -1; otherwise the process should exit with the returned status
 * (0 after --help, 2 on a bad or missing argument, with a message on stderr).
 */
int fsw_node_args(int argc, char **argv, const char *prog, const char *what, const char **ifname);

#ifdef __cplusplus
}
#endif
#endif /* FSW_SOCKETCAN_H */
