/**
 * main_hessi.c - process entry of the HESSI ACS flight node on SocketCAN (DESIGN.md sec 5).
 * Usage: hessi_fsw --bus socketcan:<if>
 */
#include "fsw_socketcan.h"
#include "hessi_acs.h"
#include "hessi_icd.h"

static hessi_acs_t g_node; /* the node's one state struct */

int main(int argc, char **argv)
{
    const char *ifname;
    fsw_cycle_stats_t stats;
    const int st = fsw_node_args(argc, argv, "hessi_fsw", "the HESSI ACS flight node", &ifname);
    if (st >= 0) {
        return st;
    }
    hessi_acs_init(&g_node);
    return fsw_node_run(ifname, &HESSI_ACS_OPS, &g_node, HESSI_ICD_STEP_FRAME_ID, HESSI_ICD_DONE_ACS_FRAME_ID, (uint8_t)HESSI_STEP_FLAG_STOP, &stats);
}
