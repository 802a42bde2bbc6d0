/* gro_obc_version.c - ICD version the GRO OBC node was built against (HELLO_OBC.HELLO_ICD_VERSION). */
#include "gro_obc_version.h"

const unsigned short gro_obc_icd_version = GRO_OBC_ICD_VERSION;
