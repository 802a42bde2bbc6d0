/**
 * main_gro_obc.c - process entry of the GRO OBC flight node on SocketCAN (DESIGN.md sec 5).
 * Usage: gro_obc_fsw --bus socketcan:<if>
 */
#include "fsw_socketcan.h"
#include "gro_obc.h"
#include "gro_icd.h"

static gro_obc_t g_node; /* the node's one state struct */

int main(int argc, char **argv)
{
    const char *ifname;
    fsw_cycle_stats_t stats;
    const int st = fsw_node_args(argc, argv, "gro_obc_fsw", "the GRO onboard-computer (OBC) flight node", &ifname);
    if (st >= 0) {
        return st;
    }
    gro_obc_init(&g_node);
    return fsw_node_run(ifname, &GRO_OBC_OPS, &g_node, GRO_ICD_STEP_FRAME_ID, GRO_ICD_DONE_OBC_FRAME_ID, (uint8_t)GRO_STEP_FLAG_STOP, &stats);
}
