/**
 * hessi_sense.h - the processed sensor picture one 8 Hz cycle hands to mode control and the laws.
 * HESSI ACS FSW spec sec 4 (outputs of sec 4.1-4.4) -> sec 5-6 (inputs of the mode laws).
 * Filled by the node from hessi_mag (sec 4.1), hessi_css (sec 4.2), hessi_fss (sec 4.3) and hessi_sas
 * (sec 4.4).
 */
#ifndef HESSI_SENSE_H
#define HESSI_SENSE_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    double t_c;          /* s, SC_time of this cycle's samples */
    double b[3];         /* T, calibrated field B (sec 4.1.1), body frame */
    double bf[3];        /* T, filtered field B_f (sec 4.1.1) */
    double omega_hat;    /* rad/s, spin-rate estimate (sec 4.1.2); 0 until valid */
    uint8_t omega_valid; /* 1 once the estimator has a full-period value (P-14) */
    double s_css[3];     /* unit Sun vector from the CSS (sec 4.2), body frame */
    uint8_t spi_css;     /* 1 if at least one CSS above threshold */
    double s_fss[3];     /* unit Sun vector from the FSS (sec 4.3), body frame, before FSS_BIAS */
    uint8_t spi_fss;     /* FSS_SPI input AND a valid decode */
    double s_sas[3];     /* unit Sun vector from the SAS (sec 4.4), propagated to t_c */
    uint8_t spi_sas;     /* 1 if any SAS pair of the current packet is valid */
} hessi_sense_t;

#ifdef __cplusplus
}
#endif
#endif /* HESSI_SENSE_H */
