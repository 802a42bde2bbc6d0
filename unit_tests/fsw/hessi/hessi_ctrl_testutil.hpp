// Shared fixture of the HESSI mode-control and control-law tests (modes/test_hessi_ctrl.cpp,
// control/test_hessi_law.cpp): processed-sensor pictures built here, the controller driven through its
// public step, and independent reference formulas (closed-form transfer functions, de-weighting, in-plane angle).
#pragma once

#include <cmath>
#include <complex>
#include <cstdint>

#include <gtest/gtest.h>

#include "test_rng.hpp"

extern "C" {
#include "hessi_ctrl.h"
}

namespace hessi_ctrl_test {


constexpr double kH = 0.125;  // [s], 8 Hz
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kOmegaS = 1.57;  // NORM_SPIN_COM default [rad/s]
using cd = std::complex<double>;

using testutil::Rng;

// Sun vector at pointing error beta [rad] in the x-z plane (azimuth az [rad]).
inline void SunAt(double beta, double az, double s[3])
{
    s[0] = std::sin(beta) * std::cos(az);
    s[1] = std::sin(beta) * std::sin(az);
    s[2] = std::cos(beta);
}

// A processed sensor picture: fixed field, Sun at beta on FSS, SAS and CSS, spin estimate omega.
inline hessi_sense_t Sense(double beta, double omega, uint8_t omega_valid = 1u, uint8_t spi_fss = 1u)
{
    hessi_sense_t s{};
    s.t_c = 0.0;
    s.b[0] = s.bf[0] = 20e-6;
    s.b[1] = s.bf[1] = -15e-6;
    s.b[2] = s.bf[2] = 25e-6;
    s.omega_hat = omega;
    s.omega_valid = omega_valid;
    SunAt(beta, 0.3, s.s_fss);
    SunAt(beta, 0.3, s.s_sas);
    SunAt(beta, 0.3, s.s_css);
    s.spi_fss = spi_fss;
    s.spi_sas = spi_fss;
    s.spi_css = 1u;
    return s;
}

struct Ctl {
    hessi_params_t p{};
    hessi_ctrl_state_t c{};
    double m[3] = {0, 0, 0};
    double i[3] = {0, 0, 0};
    Ctl()
    {
        hessi_params_init(&p);
        hessi_ctrl_init(&c, &p);
    }
    uint8_t Step(const hessi_sense_t &s, uint8_t toggle = 0u)
    {
        hessi_ctrl_step(&c, &p, &s, toggle, kH, m, i);
        return c.mode;
    }
    int Ground(uint8_t gm) { return hessi_ctrl_ground_mode(&c, &p, gm); }
    // Reach `mode` by the Table 6-1 ground paths (via Idle); hold it if `hold`, else release.
    void GoTo(uint8_t mode, bool hold = false)
    {
        if (c.mode != mode) {
            if (c.mode != HESSI_CTRL_MODE_IDLE) {
                ASSERT_EQ(Ground(HESSI_CTRL_MODE_IDLE), HESSI_CTRL_ACCEPTED);
            }
            if (mode != HESSI_CTRL_MODE_IDLE) {
                ASSERT_EQ(Ground(mode), HESSI_CTRL_ACCEPTED);
            }
        }
        ASSERT_EQ(c.mode, mode);
        ASSERT_EQ(Ground(hold ? mode : 0u), HESSI_CTRL_ACCEPTED);
    }
};

// Closed-form transfer functions at z (digest Sec 2): LP_a (unity DC gain) and BDF2.
inline cd Hlp(double a, cd z) { return a * kH * z / ((1.0 + a * kH) * z - 1.0); }
inline cd Dbdf2(cd z) { return (3.0 * z * z - 4.0 * z + 1.0) / (2.0 * kH * z * z); }

// Independent de-weighting (seed Sec 6.2.2) and in-plane angle via atan2 (not acos).
inline double WRef(double th) { return th <= kPi / 2 ? 2.0 * th / kPi : 2.0 - 2.0 * th / kPi; }
inline double ThetaRef(double bx, double by, double sx, double sy)
{
    return std::fabs(std::atan2(bx * sy - by * sx, bx * sx + by * sy));
}

// Pure-spin picture at time t: S_perp = eps*e^{-j(W t - phs)}, B_perp = Bp*e^{-j(W t - phb)} (inertially
// fixed Sun and field seen from a body spinning at +W about Z_B; digest Sec 0 kinematics).
inline void PureSpin(hessi_sense_t &s, double t, double w, double eps, double phs, double bp, double phb, double bz)
{
    const double as = -w * t + phs;
    const double ab = -w * t + phb;
    s.s_fss[0] = eps * std::cos(as);
    s.s_fss[1] = eps * std::sin(as);
    s.s_fss[2] = std::sqrt(1.0 - eps * eps);
    s.bf[0] = s.b[0] = bp * std::cos(ab);
    s.bf[1] = s.b[1] = bp * std::sin(ab);
    s.bf[2] = s.b[2] = bz;
}


}  // namespace hessi_ctrl_test
