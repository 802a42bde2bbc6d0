/**
 * node_main.c - the flight node process main loop on SocketCAN (DESIGN.md sec 4-5).
 * Receive a frame, hand it to the node, put everything the node queued on the bus.
 * Cycle time (STEP received -> DONE sent) is measured here, with the OS clock, because the
 * flight code itself has no clock.
 */
#include "fsw_socketcan.h"

#include <stdio.h>
#include <string.h>
#include <time.h>

static double now_us(void)
{
    struct timespec ts;
    (void)clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e6 + (double)ts.tv_nsec / 1e3;
}

int fsw_node_run(const char *ifname, const fsw_node_ops_t *ops, void *node,
                 uint32_t step_id, uint32_t done_id, uint8_t stop_flag_mask,
                 fsw_cycle_stats_t *stats)
{
    fsw_can_frame_t in;
    fsw_can_frame_t out;
    double sum_us = 0.0;
    int fd = fsw_socketcan_open(ifname);
    int rc = 0;
    int stop = 0;

    stats->steps = 0u;
    stats->mean_us = 0.0;
    stats->worst_us = 0.0;
    if (fd < 0) {
        perror("fsw_node_run: cannot open CAN interface");
        return 1;
    }
    fprintf(stderr, "%s: running on socketcan:%s\n", ops->name, ifname);
    while (stop == 0) {
        double t0;
        int r = fsw_socketcan_recv(fd, &in, -1);
        if (r < 0) {
            perror("fsw_node_run: recv");
            rc = 1;
            break;
        }
        if (r == 0) {
            continue;
        }
        t0 = now_us();
        ops->rx(node, &in);
        while (ops->tx_pop(node, &out) == 1) {
            if (fsw_socketcan_send(fd, &out) != 0) {
                perror("fsw_node_run: send");
                rc = 1;
                stop = 1;
                break;
            }
            if (out.id == done_id && in.id == step_id) {
                double dt = now_us() - t0;
                stats->steps++;
                sum_us += dt;
                if (dt > stats->worst_us) {
                    stats->worst_us = dt;
                }
            }
        }
        if (in.id == step_id && in.dlc >= 5u && (in.data[4] & stop_flag_mask) != 0u) {
            stop = 1;
        }
    }
    if (stats->steps > 0u) {
        stats->mean_us = sum_us / (double)stats->steps;
    }
    fprintf(stderr, "%s: %llu steps, cycle mean %.1f us, worst %.1f us (STEP rx to DONE tx)\n",
            ops->name, (unsigned long long)stats->steps, stats->mean_us, stats->worst_us);
    fsw_socketcan_close(fd);
    return rc;
}

static void node_usage(FILE *f, const char *prog, const char *what)
{
    fprintf(f,
            "usage: %s --bus socketcan:<interface>\n"
            "Runs %s on a SocketCAN interface in lockstep with the\n"
            "simulator: it answers PING with HELLO, and each STEP(k) with its tick-k outputs\n"
            "and DONE(k). It exits after a STEP carrying the STOP flag.\n",
            prog, what);
}

int fsw_node_args(int argc, char **argv, const char *prog, const char *what, const char **ifname)
{
    int i;
    *ifname = NULL;
    for (i = 1; i < argc; ++i) {
        if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
            node_usage(stdout, prog, what);
            return 0;
        }
        if (strcmp(argv[i], "--bus") == 0 && i + 1 < argc) {
            const char *b = argv[++i];
            if (strncmp(b, "socketcan:", 10) != 0 || b[10] == '\0') {
                fprintf(stderr, "%s: --bus must be socketcan:<interface>, got '%s'\n", prog, b);
                return 2;
            }
            *ifname = b + 10;
        } else {
            fprintf(stderr, "%s: unknown argument '%s'\n", prog, argv[i]);
            node_usage(stderr, prog, what);
            return 2;
        }
    }
    if (*ifname == NULL) {
        node_usage(stderr, prog, what);
        return 2;
    }
    return -1;
}
