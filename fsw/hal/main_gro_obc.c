/**
 * main_gro_obc.c - process entry of the GRO OBC flight node on SocketCAN (DESIGN.md sec 5).
 * Usage: gro_obc_fsw --bus socketcan:<if>
 */
#include <stdio.h>
#include <string.h>

#include "fsw_socketcan.h"
#include "gro_obc.h"
#include "gro_icd.h"

static gro_obc_t g_node; /* the node's one state struct */

static void usage(FILE *f)
{
    fprintf(f,
            "usage: gro_obc_fsw --bus socketcan:<interface>\n"
            "Runs the GRO onboard-computer (OBC) flight node on a SocketCAN interface in lockstep with the\n"
            "simulator: it answers PING with HELLO, and each STEP(k) with its tick-k outputs\n"
            "and DONE(k). It exits after a STEP carrying the STOP flag.\n");
}

int main(int argc, char **argv)
{
    const char *ifname = NULL;
    fsw_cycle_stats_t stats;
    int i;
    for (i = 1; i < argc; ++i) {
        if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
            usage(stdout);
            return 0;
        }
        if (strcmp(argv[i], "--bus") == 0 && i + 1 < argc) {
            const char *b = argv[++i];
            if (strncmp(b, "socketcan:", 10) != 0 || b[10] == '\0') {
                fprintf(stderr, "gro_obc_fsw: --bus must be socketcan:<interface>, got '%s'\n", b);
                return 2;
            }
            ifname = b + 10;
        } else {
            fprintf(stderr, "gro_obc_fsw: unknown argument '%s'\n", argv[i]);
            usage(stderr);
            return 2;
        }
    }
    if (ifname == NULL) {
        usage(stderr);
        return 2;
    }
    gro_obc_init(&g_node);
    return fsw_node_run(ifname, &GRO_OBC_OPS, &g_node, GRO_ICD_STEP_FRAME_ID,
                        GRO_ICD_DONE_OBC_FRAME_ID, (uint8_t)GRO_STEP_FLAG_STOP, &stats);
}
