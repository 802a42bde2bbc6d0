#ifndef GRO_OBC_VERSION_H
#define GRO_OBC_VERSION_H
/* gro.dbc layout version the OBC implements; bumped with every frame change. */
#define GRO_OBC_ICD_VERSION 1u
extern const unsigned short gro_obc_icd_version;
#endif
