// Unit and transition tests: HESSI ACS mode control and mode control laws (seed Sec 5, 6.1-6.6,
// Tables 5-1, 6-1, 7-1, 7-4; digest H E-PREC-C, E-PREC-F, E-SPINM, E-NORM-P, E-NORM-S, E-IDLE,
// E-TRANS; U-12..U-16, T-01..T-10).
// Expected values come from the spec text, from hand calculation, or from independent computations
// in this file (least squares, closed-form transfer functions on the unit circle, kinematics); the
// inputs are hessi_sense_t pictures built here. Deterministic RNG: SplitMix64 (below).
#include <gtest/gtest.h>
#include "test_rng.hpp"

#include <cmath>
#include <complex>
#include <cstdint>
#include <limits>
#include <vector>

extern "C" {
#include "hessi_acs.h"  // only for the mode / ack number cross-check (P-01, D-010)
#include "hessi_ctrl.h"
}

#include "fsw/hessi/hessi_ctrl_testutil.hpp"

using namespace hessi_ctrl_test;


// P-01 / D-010: the controller's mode numbers and NOT_ALLOWED code are the node's.
TEST(HessiCtrl, ModeNumbersMatchNode_HESSI_5_R1_P01)
{
    EXPECT_EQ(HESSI_CTRL_MODE_ACQ, static_cast<unsigned>(HESSI_MODE_ACQUISITION));
    EXPECT_EQ(HESSI_CTRL_MODE_PREC, static_cast<unsigned>(HESSI_MODE_PRECESSION));
    EXPECT_EQ(HESSI_CTRL_MODE_SPIN, static_cast<unsigned>(HESSI_MODE_SPIN));
    EXPECT_EQ(HESSI_CTRL_MODE_NORMAL, static_cast<unsigned>(HESSI_MODE_NORMAL));
    EXPECT_EQ(HESSI_CTRL_MODE_IDLE, static_cast<unsigned>(HESSI_MODE_IDLE));
    EXPECT_EQ(HESSI_CTRL_NOT_ALLOWED, static_cast<int>(HESSI_ACK_NOT_ALLOWED));
    EXPECT_EQ(HESSI_CTRL_ACCEPTED, static_cast<int>(HESSI_ACK_ACCEPTED));
}

// T-09 / HESSI-5.1-R1, HESSI-7.2-R2: power-on -> mode 1 (MODE_COMMAND default), parameters at the
// Table 7-1 defaults, point_check = spin_check = 1, no hold, flag 0. The asterisked initial states
// are taken from the table.
TEST(HessiCtrl, T09_PowerOnDefaults_HESSI_5_1_R1_HESSI_7_2_R2)
{
    Ctl k;
    for (int id = 1; id < HESSI_PARAM_COUNT; ++id) {
        EXPECT_EQ(k.p.v[id], HESSI_PARAM_DEFS[id].def) << HESSI_PARAM_DEFS[id].name;
    }
    EXPECT_EQ(k.c.mode, 1u);
    EXPECT_EQ(k.c.law.point_check, 1u);
    EXPECT_EQ(k.c.law.spin_check, 1u);
    EXPECT_EQ(k.c.to_idle_flag, 0u);
    EXPECT_EQ(k.c.ground_mode, 0u);
    EXPECT_EQ(k.c.t_in_mode, 0.0);
    EXPECT_EQ(k.c.acq2norm_timer, 0.0);
    EXPECT_EQ(k.c.n_transitions, 0u);
    EXPECT_EQ(k.c.n_ground_rejected, 0u);
    // first cycle: Acquisition law runs (HESSI-5.1-R1)
    hessi_sense_t s = Sense(90 * kDeg, 0.0, 0u, 0u);
    EXPECT_EQ(k.Step(s), HESSI_CTRL_MODE_ACQ);
    // asterisked initial states from the table
    hessi_params_t p;
    hessi_params_init(&p);
    ASSERT_EQ(hessi_params_set(&p, HESSI_P_POINT_CHECK, 0.0), HESSI_PARAM_OK);
    ASSERT_EQ(hessi_params_set(&p, HESSI_P_SPIN_CHECK, 0.0), HESSI_PARAM_OK);
    ASSERT_EQ(hessi_params_set(&p, HESSI_P_MODE_COMMAND, 5.0), HESSI_PARAM_OK);
    hessi_ctrl_state_t c;
    hessi_ctrl_init(&c, &p);
    EXPECT_EQ(c.law.point_check, 0u);
    EXPECT_EQ(c.law.spin_check, 0u);
    EXPECT_EQ(c.mode, HESSI_CTRL_MODE_IDLE);
}

// T-01 / HESSI-6.6-R1, OCR-24: Acq -> Prec when the time since the first Acquisition cycle (cycle 0,
// t = 0) reaches TIME_ACQ2PREC = 9000 s: on cycle 72000 (t = 72000 * 0.125 s = 9000 s), not on cycle
// 71999; no Acq -> Normal condition (beta 10 deg, or no FSS).
TEST(HessiCtrl, T01_AcqToPrecAtCycle72000_HESSI_6_6_R1)
{
    for (uint8_t spi : {1u, 0u}) {
        Ctl k;
        const hessi_sense_t s = Sense(10 * kDeg, 0.035, 1u, spi);
        for (long n = 0; n <= 71999; ++n) {
            ASSERT_DOUBLE_EQ(k.c.t_in_mode, n * kH);
            ASSERT_EQ(k.Step(s), HESSI_CTRL_MODE_ACQ) << "cycle " << n;
        }
        EXPECT_DOUBLE_EQ(k.c.t_in_mode, 9000.0);
        EXPECT_EQ(k.Step(s), HESSI_CTRL_MODE_PREC);  // cycle 72000, t = 9000 s
        EXPECT_EQ(k.c.to_idle_flag, 0u);
        EXPECT_EQ(k.c.n_transitions, 1u);
        EXPECT_EQ(k.c.t_in_mode, kH);  // the transition cycle was Precession's first (t = 0)
    }
}

// T-02 / HESSI-6.6-R2, OCR-37: the whole Acq -> Normal condition must hold continuously for
// TIME_ACQ2NORM = 600 s = 4800 cycles: 4799 true, 1 false, 4800 true -> transition at the end of the
// second run only. SPI_FSS = 0, omega_valid = 0, or Omega_hat <= RATE_ACQ2NORM for one cycle reset it.
TEST(HessiCtrl, T02_AcqToNormalPersistence_HESSI_6_6_R2)
{
    const hessi_sense_t on = Sense(0.1 * kDeg, 1.5708);
    const hessi_sense_t off = Sense(6.0 * kDeg, 1.5708);  // beta >= 5 deg
    {
        Ctl k;
        for (int n = 0; n < 4799; ++n) {
            ASSERT_EQ(k.Step(on), HESSI_CTRL_MODE_ACQ);
        }
        EXPECT_DOUBLE_EQ(k.c.acq2norm_timer, 4799 * kH);
        ASSERT_EQ(k.Step(off), HESSI_CTRL_MODE_ACQ);
        EXPECT_EQ(k.c.acq2norm_timer, 0.0);
        for (int n = 0; n < 4799; ++n) {
            ASSERT_EQ(k.Step(on), HESSI_CTRL_MODE_ACQ) << n;
        }
        EXPECT_EQ(k.Step(on), HESSI_CTRL_MODE_NORMAL);  // 4800th consecutive true cycle
        EXPECT_EQ(k.c.to_idle_flag, 0u);
    }
    // each part of the condition resets the timer (OCR-37: beta, SPI, validity, rate bound)
    std::vector<hessi_sense_t> breakers;
    breakers.push_back(Sense(0.1 * kDeg, 1.5708, 1u, 0u));  // SPI_FSS = 0
    breakers.push_back(Sense(0.1 * kDeg, 1.5708, 0u, 1u));  // omega not valid
    breakers.push_back(Sense(0.1 * kDeg, 0.0126, 1u, 1u));  // Omega = RATE_ACQ2NORM (not >)
    breakers.push_back(Sense(0.0873, 1.5708, 1u, 1u));      // beta = POINT_ACQ2NORM (not <)
    for (const hessi_sense_t &b : breakers) {
        Ctl k;
        for (int n = 0; n < 4000; ++n) {
            ASSERT_EQ(k.Step(on), HESSI_CTRL_MODE_ACQ);
        }
        ASSERT_EQ(k.Step(b), HESSI_CTRL_MODE_ACQ);
        EXPECT_EQ(k.c.acq2norm_timer, 0.0);
        for (int n = 0; n < 4799; ++n) {
            ASSERT_EQ(k.Step(on), HESSI_CTRL_MODE_ACQ);
        }
        EXPECT_EQ(k.Step(on), HESSI_CTRL_MODE_NORMAL);
    }
    // HESSI-6.6-R10: the bound is an uplinkable variable (TIME_ACQ2NORM = 300 s -> 2400 cycles)
    Ctl k;
    ASSERT_EQ(hessi_params_set(&k.p, HESSI_P_TIME_ACQ2NORM, 300.0), HESSI_PARAM_OK);
    for (int n = 0; n < 2399; ++n) {
        ASSERT_EQ(k.Step(on), HESSI_CTRL_MODE_ACQ);
    }
    EXPECT_EQ(k.Step(on), HESSI_CTRL_MODE_NORMAL);
    // the active fine sensor is the SAS when sun_sensor_toggle = 1 (HESSI-4.4-R6)
    Ctl q;
    hessi_sense_t sas = on;
    sas.spi_fss = 0u;
    for (int n = 0; n < 4799; ++n) {
        ASSERT_EQ(q.Step(sas, 1u), HESSI_CTRL_MODE_ACQ);
    }
    EXPECT_EQ(q.Step(sas, 1u), HESSI_CTRL_MODE_NORMAL);
}

// T-03 / HESSI-6.6-R2, R5, R9, OCR-16 (implemented literally): with the defaults, Omega_hat = 0.035
// (= Omega_A) and beta = 0.3 deg for 600 s pass the Acq -> Normal test (0.035 > 0.0126), and the
// next cycle Normal -> Idle with flag 4 (|1.57 - 0.035| >= 0.15). With beta = 3 deg the pointing test
// (flag 3) comes first. A discriminating RATE_ACQ2NORM (1.2566 rad/s, 12 rpm) is outside the Table
// 7-1 range 0-0.1 and is rejected on uplink; the in-range maximum 0.1 keeps Omega_A in Acquisition.
TEST(HessiCtrl, T03_Ocr16Consequence_HESSI_6_6_R2_R5_R9)
{
    struct Case {
        double beta;
        uint8_t flag;
    };
    for (const Case &cs : {Case{0.3 * kDeg, 4u}, Case{3.0 * kDeg, 3u}}) {
        Ctl k;
        const hessi_sense_t s = Sense(cs.beta, 0.035);
        for (int n = 0; n < 4799; ++n) {
            ASSERT_EQ(k.Step(s), HESSI_CTRL_MODE_ACQ);
        }
        EXPECT_EQ(k.Step(s), HESSI_CTRL_MODE_NORMAL);  // t = 600 s
        EXPECT_EQ(k.Step(s), HESSI_CTRL_MODE_IDLE);    // next cycle
        EXPECT_EQ(k.c.to_idle_flag, cs.flag);
        EXPECT_EQ(k.c.n_autonomous, 2u);
        EXPECT_EQ(k.i[0], 0.0);
        EXPECT_EQ(k.i[1], 0.0);
        EXPECT_EQ(k.i[2], 0.0);
    }
    Ctl k;
    EXPECT_EQ(hessi_params_set(&k.p, HESSI_P_RATE_ACQ2NORM, 1.2566), HESSI_PARAM_OUT_OF_RANGE);
    ASSERT_EQ(hessi_params_set(&k.p, HESSI_P_RATE_ACQ2NORM, 0.1), HESSI_PARAM_OK);
    const hessi_sense_t s = Sense(0.3 * kDeg, 0.035);
    for (int n = 0; n < 9600; ++n) {
        ASSERT_EQ(k.Step(s), HESSI_CTRL_MODE_ACQ);
    }
}

// T-04 / HESSI-6.6-R3, R4, P-15, OCR-15: Prec -> Normal at beta 0.19 deg, Omega 1.5708; Prec -> Idle
// flag 2 at beta 4.9 deg, Omega 0.035; beta 4.9 deg, Omega 1.55 -> no transition. beta from S_CSS only
// for the 5-deg test while the coarse law runs; rate conditions false while omega_valid = 0.
// The spec's one-cycle test: TIME_BETA_PERSIST = 0 (D-140; the persistence has its own test below).
TEST(HessiCtrl, T04_PrecessionExits_HESSI_6_6_R3_R4)
{
    struct Case {
        hessi_sense_t s;
        uint8_t toggle;
        uint8_t mode;
        uint8_t flag;
        const char *what;
    };
    std::vector<Case> cases;
    cases.push_back({Sense(0.19 * kDeg, 1.5708), 0u, HESSI_CTRL_MODE_NORMAL, 0u, "Prec->Normal"});
    cases.push_back({Sense(4.9 * kDeg, 0.035), 0u, HESSI_CTRL_MODE_IDLE, 2u, "Prec->Idle flag 2"});
    cases.push_back({Sense(4.9 * kDeg, 1.55), 0u, HESSI_CTRL_MODE_PREC, 0u, "in band, beta >= 0.2"});
    cases.push_back({Sense(5.1 * kDeg, 0.035), 0u, HESSI_CTRL_MODE_PREC, 0u, "beta >= 5 deg"});
    cases.push_back({Sense(4.9 * kDeg, 0.035, 0u), 0u, HESSI_CTRL_MODE_PREC, 0u, "omega not valid"});
    {
        hessi_sense_t s = Sense(4.9 * kDeg, 0.035, 1u, 0u);  // coarse law, beta from S_CSS
        cases.push_back({s, 0u, HESSI_CTRL_MODE_IDLE, 2u, "coarse: CSS 4.9 deg"});
        SunAt(6.0 * kDeg, 0.0, s.s_css);
        cases.push_back({s, 0u, HESSI_CTRL_MODE_PREC, 0u, "coarse: CSS 6 deg"});
        s.spi_css = 0u;
        cases.push_back({s, 0u, HESSI_CTRL_MODE_PREC, 0u, "eclipse"});
    }
    {
        hessi_sense_t s = Sense(0.19 * kDeg, 1.5708, 1u, 0u);  // CSS at 0.19 deg cannot enter Normal
        cases.push_back({s, 0u, HESSI_CTRL_MODE_PREC, 0u, "CSS not used for the 0.2-deg test"});
        s = Sense(3.0 * kDeg, 1.5708);
        SunAt(0.19 * kDeg, 1.0, s.s_sas);
        cases.push_back({s, 1u, HESSI_CTRL_MODE_NORMAL, 0u, "SAS selected"});
        cases.push_back({s, 0u, HESSI_CTRL_MODE_PREC, 0u, "FSS selected"});
    }
    for (const Case &cs : cases) {
        Ctl k;
        ASSERT_EQ(hessi_params_set(&k.p, HESSI_P_TIME_BETA_PERSIST, 0.0), HESSI_PARAM_OK);
        k.GoTo(HESSI_CTRL_MODE_PREC);
        uint8_t mode = 0u;
        for (int n = 0; n < 40; ++n) {
            mode = k.Step(cs.s, cs.toggle);
            if (mode != HESSI_CTRL_MODE_PREC) {
                EXPECT_EQ(n, 0) << cs.what << ": transition on the first cycle";
                break;
            }
        }
        EXPECT_EQ(mode, cs.mode) << cs.what;
        EXPECT_EQ(k.c.to_idle_flag, cs.flag) << cs.what;
    }
}

// T-05 / HESSI-6.6-R5, HESSI-7.3-R1, OCR-23: Normal -> Idle: gamma_f = 0.0089 rad -> flag 3;
// dOmega = 0.151 rad/s -> flag 4; both -> flag 3 (pointing first); during SPI = 0 a stale pointing
// value does not trip; a one-cycle 1-deg sample is filtered (gamma_f, a_f_low) and does not trip.
TEST(HessiCtrl, T05_NormalToIdle_HESSI_6_6_R5_HESSI_7_3_R1)
{
    struct Case {
        double gamma;
        double omega;
        uint8_t flag;
    };
    for (const Case &cs : {Case{0.0089, 1.5708, 3u}, Case{0.1 * kDeg, kOmegaS - 0.151, 4u},
                           Case{0.1 * kDeg, kOmegaS + 0.151, 4u}, Case{0.0089, kOmegaS - 0.151, 3u}}) {
        Ctl k;
        k.GoTo(HESSI_CTRL_MODE_NORMAL);
        EXPECT_EQ(k.Step(Sense(cs.gamma, cs.omega)), HESSI_CTRL_MODE_IDLE);
        EXPECT_EQ(k.c.to_idle_flag, cs.flag);
    }
    // inside the bounds: no transition (0.0087 rad, dOmega 0.149)
    {
        Ctl k;
        k.GoTo(HESSI_CTRL_MODE_NORMAL);
        for (int n = 0; n < 800; ++n) {
            ASSERT_EQ(k.Step(Sense(0.0087, kOmegaS - 0.149)), HESSI_CTRL_MODE_NORMAL);
        }
    }
    // stale pointing during SPI = 0; rate not valid
    {
        Ctl k;
        k.GoTo(HESSI_CTRL_MODE_NORMAL);
        for (int n = 0; n < 100; ++n) {
            ASSERT_EQ(k.Step(Sense(0.1 * kDeg, 1.5708)), HESSI_CTRL_MODE_NORMAL);
        }
        hessi_sense_t ecl = Sense(1.0 * kDeg, 1.5708, 1u, 0u);
        ecl.spi_css = 0u;
        for (int n = 0; n < 200; ++n) {
            ASSERT_EQ(k.Step(ecl), HESSI_CTRL_MODE_NORMAL);
            EXPECT_EQ(k.m[2], 0.0);  // HESSI-6.4.1-R5
        }
        hessi_sense_t inv = Sense(0.1 * kDeg, 0.5, 0u, 1u);  // far off, but not valid
        for (int n = 0; n < 100; ++n) {
            ASSERT_EQ(k.Step(inv), HESSI_CTRL_MODE_NORMAL);
        }
    }
    // single-sample spike, filtered: gamma_f = (gamma_f_old + a*h*gamma)/(1 + a*h), a = A_F_LOW = 1
    {
        Ctl k;
        k.GoTo(HESSI_CTRL_MODE_NORMAL);
        for (int n = 0; n < 100; ++n) {
            ASSERT_EQ(k.Step(Sense(0.1 * kDeg, 1.5708)), HESSI_CTRL_MODE_NORMAL);
        }
        const double g_old = k.c.law.gamma_f;
        EXPECT_NEAR(g_old, 0.1 * kDeg, 1e-12);
        EXPECT_EQ(k.Step(Sense(1.0 * kDeg, 1.5708)), HESSI_CTRL_MODE_NORMAL);
        EXPECT_NEAR(k.c.law.gamma_f, (g_old + 1.0 * kH * 1.0 * kDeg) / (1.0 + kH), 1e-12);
        EXPECT_LT(k.c.law.gamma_f, 0.0088);
        EXPECT_EQ(k.Step(Sense(0.1 * kDeg, 1.5708)), HESSI_CTRL_MODE_NORMAL);
    }
}

// T-06 / HESSI-6.6-R6, R7: Spin -> Normal (dOmega 0.04, beta 0.1 deg); Spin -> Idle flag 5 (dOmega
// 0.04, beta 0.3 deg); dOmega 0.06 -> stay. Decision: both exits need a beta measurement (SPI = 1), so
// the end of spin-up in eclipse stays in Spin until the Sun is seen. The spec's one-cycle test:
// TIME_BETA_PERSIST = 0 (D-140), so the first cycle in band decides.
TEST(HessiCtrl, T06_SpinExits_HESSI_6_6_R6_R7)
{
    struct Case {
        hessi_sense_t s;
        uint8_t mode;
        uint8_t flag;
        const char *what;
    };
    std::vector<Case> cases;
    cases.push_back({Sense(0.1 * kDeg, kOmegaS - 0.04), HESSI_CTRL_MODE_NORMAL, 0u, "Spin->Normal"});
    cases.push_back({Sense(0.1 * kDeg, kOmegaS + 0.04), HESSI_CTRL_MODE_NORMAL, 0u, "Spin->Normal fast"});
    cases.push_back({Sense(0.3 * kDeg, kOmegaS - 0.04), HESSI_CTRL_MODE_IDLE, 5u, "Spin->Idle flag 5"});
    cases.push_back({Sense(0.1 * kDeg, kOmegaS - 0.06), HESSI_CTRL_MODE_SPIN, 0u, "dOmega 0.06"});
    cases.push_back({Sense(0.3 * kDeg, kOmegaS - 0.06), HESSI_CTRL_MODE_SPIN, 0u, "dOmega 0.06 beta 0.3"});
    cases.push_back({Sense(0.3 * kDeg, kOmegaS - 0.04, 1u, 0u), HESSI_CTRL_MODE_SPIN, 0u, "eclipse"});
    cases.push_back({Sense(0.1 * kDeg, kOmegaS - 0.04, 0u, 1u), HESSI_CTRL_MODE_SPIN, 0u, "omega invalid"});
    for (const Case &cs : cases) {
        Ctl k;
        ASSERT_EQ(hessi_params_set(&k.p, HESSI_P_TIME_BETA_PERSIST, 0.0), HESSI_PARAM_OK);
        k.GoTo(HESSI_CTRL_MODE_SPIN);
        uint8_t mode = k.Step(cs.s);
        const bool first = (mode != HESSI_CTRL_MODE_SPIN);
        for (int n = 0; n < 40 && mode == HESSI_CTRL_MODE_SPIN; ++n) {
            mode = k.Step(cs.s);
        }
        EXPECT_EQ(mode, cs.mode) << cs.what;
        EXPECT_EQ(k.c.to_idle_flag, cs.flag) << cs.what;
        if (cs.mode != HESSI_CTRL_MODE_SPIN) {
            EXPECT_TRUE(first) << cs.what << ": the spec decides on the first cycle in band";
        }
    }
}

// D-140 (deviation; HESSI-6.6-R3, R6, R7): with TIME_BETA_PERSIST = T the beta condition of Prec->Normal
// and of both Spin exits must hold for T continuously. Expected cycle by hand: the timer adds h = 0.125 s
// per cycle from 0.125 on the first cycle the condition holds, so T = 4 s is reached on the 32nd such cycle
// (0-based index 31; 0.125 is exact in binary, so no rounding). The D-096 pattern - one sample below the
// gate among samples above it - never enters Normal, and a single sample on the other side restarts the
// count (Spin: neither exit while beta alternates about the gate).
TEST(HessiCtrl, BetaPersistence_D140_HESSI_6_6_R3_R6_R7)
{
    const int kCycles = 32;  // 4.0 s / 0.125 s
    {
        Ctl k;
        EXPECT_EQ(k.p.v[HESSI_P_TIME_BETA_PERSIST], 4.0) << "default: one revolution at 15 rpm";
        k.GoTo(HESSI_CTRL_MODE_PREC);
        for (int n = 0; n < kCycles - 1; ++n) {
            ASSERT_EQ(k.Step(Sense(0.19 * kDeg, 1.5708)), HESSI_CTRL_MODE_PREC) << n;
        }
        EXPECT_EQ(k.Step(Sense(0.19 * kDeg, 1.5708)), HESSI_CTRL_MODE_NORMAL);
    }
    {  // D-096: 0.25 deg with one 0.19-deg sample every 8 cycles, for 600 s: never Normal
        Ctl k;
        k.GoTo(HESSI_CTRL_MODE_PREC);
        for (int n = 0; n < 4800; ++n) {
            const double b = (n % 8 == 7) ? 0.19 * kDeg : 0.25 * kDeg;
            ASSERT_EQ(k.Step(Sense(b, 1.5708)), HESSI_CTRL_MODE_PREC) << n;
        }
    }
    {  // a sample above the gate at cycle 20 restarts the count: Normal 32 cycles after it
        Ctl k;
        k.GoTo(HESSI_CTRL_MODE_PREC);
        int entered = -1;
        for (int n = 0; n < 100 && entered < 0; ++n) {
            const double b = (n == 20) ? 0.21 * kDeg : 0.19 * kDeg;
            if (k.Step(Sense(b, 1.5708)) == HESSI_CTRL_MODE_NORMAL) {
                entered = n;
            }
        }
        EXPECT_EQ(entered, 20 + kCycles);
    }
    for (double beta : {0.1 * kDeg, 0.3 * kDeg}) {  // Spin: Normal / Idle flag 5 on the 32nd cycle
        Ctl k;
        k.GoTo(HESSI_CTRL_MODE_SPIN);
        for (int n = 0; n < kCycles - 1; ++n) {
            ASSERT_EQ(k.Step(Sense(beta, kOmegaS - 0.04)), HESSI_CTRL_MODE_SPIN) << n;
        }
        const uint8_t want = (beta < 0.2 * kDeg) ? HESSI_CTRL_MODE_NORMAL : HESSI_CTRL_MODE_IDLE;
        EXPECT_EQ(k.Step(Sense(beta, kOmegaS - 0.04)), want);
        EXPECT_EQ(k.c.to_idle_flag, (want == HESSI_CTRL_MODE_IDLE) ? 5u : 0u);
    }
    {  // Spin, beta alternating 0.19 / 0.21 deg in band: neither exit; leaving the band resets
        Ctl k;
        k.GoTo(HESSI_CTRL_MODE_SPIN);
        for (int n = 0; n < 800; ++n) {
            const double b = (n % 2 == 0) ? 0.19 * kDeg : 0.21 * kDeg;
            ASSERT_EQ(k.Step(Sense(b, kOmegaS - 0.04)), HESSI_CTRL_MODE_SPIN) << n;
        }
        for (int n = 0; n < kCycles - 1; ++n) {
            ASSERT_EQ(k.Step(Sense(0.1 * kDeg, kOmegaS - 0.04)), HESSI_CTRL_MODE_SPIN);
        }
        ASSERT_EQ(k.Step(Sense(0.1 * kDeg, kOmegaS - 0.06)), HESSI_CTRL_MODE_SPIN);  // out of band
        for (int n = 0; n < kCycles - 1; ++n) {
            ASSERT_EQ(k.Step(Sense(0.1 * kDeg, kOmegaS - 0.04)), HESSI_CTRL_MODE_SPIN) << n;
        }
        EXPECT_EQ(k.Step(Sense(0.1 * kDeg, kOmegaS - 0.04)), HESSI_CTRL_MODE_NORMAL);
    }
}

// T-07 / HESSI-5.5-R1, HESSI-6.6-R8, HESSI-6.5-R1: Idle exits only by ground: with every autonomous
// condition of Table 6-1 true for > 9000 s, Idle holds with zero current; ground Spin -> Spin,
// ground Normal -> Normal; any exit from Idle clears to_idle_flag.
TEST(HessiCtrl, T07_IdleExitOnlyByGround_HESSI_5_5_R1_HESSI_6_6_R8)
{
    Ctl k;
    k.GoTo(HESSI_CTRL_MODE_IDLE);
    const hessi_sense_t a = Sense(0.1 * kDeg, 1.5708);  // Acq->Normal, Prec->Normal, Spin->Normal true
    const hessi_sense_t b = Sense(4.9 * kDeg, 0.035);   // Prec->Idle, Normal->Idle true
    for (long n = 0; n < 80000; ++n) {
        ASSERT_EQ(k.Step((n & 1) ? a : b), HESSI_CTRL_MODE_IDLE);
        ASSERT_EQ(k.i[0], 0.0);
        ASSERT_EQ(k.i[1], 0.0);
        ASSERT_EQ(k.i[2], 0.0);
    }
    EXPECT_EQ(k.Ground(HESSI_CTRL_MODE_SPIN), HESSI_CTRL_ACCEPTED);
    EXPECT_EQ(k.c.mode, HESSI_CTRL_MODE_SPIN);
    EXPECT_EQ(k.Ground(HESSI_CTRL_MODE_IDLE), HESSI_CTRL_ACCEPTED);
    EXPECT_EQ(k.Ground(HESSI_CTRL_MODE_NORMAL), HESSI_CTRL_ACCEPTED);
    EXPECT_EQ(k.c.mode, HESSI_CTRL_MODE_NORMAL);
    // autonomous Idle (flag 3), then ground exit clears the flag
    EXPECT_EQ(k.Ground(0u), HESSI_CTRL_ACCEPTED);
    EXPECT_EQ(k.Step(Sense(1.0 * kDeg, 1.5708)), HESSI_CTRL_MODE_IDLE);
    EXPECT_EQ(k.c.to_idle_flag, 3u);
    for (int n = 0; n < 100; ++n) {
        ASSERT_EQ(k.Step(a), HESSI_CTRL_MODE_IDLE);
    }
    EXPECT_EQ(k.c.to_idle_flag, 3u);
    EXPECT_EQ(k.Ground(HESSI_CTRL_MODE_IDLE), HESSI_CTRL_ACCEPTED);  // hold in Idle keeps the reason
    EXPECT_EQ(k.c.to_idle_flag, 3u);
    EXPECT_EQ(k.Ground(HESSI_CTRL_MODE_PREC), HESSI_CTRL_ACCEPTED);
    EXPECT_EQ(k.c.mode, HESSI_CTRL_MODE_PREC);
    EXPECT_EQ(k.c.to_idle_flag, 0u);
}

// T-08 / P-20, HESSI-6.6-R8, HESSI-7.2-R2, HESSI-7.3-R1: ground paths. Accepted iff the target is
// Idle, or the current mode is Idle, or the target is the current mode (a hold). A rejected command
// changes nothing and is counted. ground_mode = 4 holds Normal against beta > 0.5 deg; 0 releases.
TEST(HessiCtrl, T08_GroundPaths_P20_HESSI_6_6_R8_HESSI_7_2_R2)
{
    for (uint8_t from = 1u; from <= 5u; ++from) {
        for (uint8_t to = 1u; to <= 5u; ++to) {
            Ctl k;
            k.GoTo(from);
            for (int n = 0; n < 3; ++n) {
                k.Step(Sense(10 * kDeg, 1.5708, 1u, 0u));  // no exit condition in any mode
            }
            ASSERT_EQ(k.c.mode, from);
            const hessi_ctrl_state_t before = k.c;
            const bool allowed = (to == from) || (to == 5u) || (from == 5u);
            const int rc = k.Ground(to);
            if (allowed) {
                EXPECT_EQ(rc, HESSI_CTRL_ACCEPTED) << int(from) << "->" << int(to);
                EXPECT_EQ(k.c.mode, to);
                EXPECT_EQ(k.c.ground_mode, to);
                EXPECT_EQ(k.c.to_idle_flag, 0u);
                if (to == from) {
                    EXPECT_EQ(k.c.n_transitions, before.n_transitions);  // hold: no re-entry
                    EXPECT_EQ(k.c.t_in_mode, before.t_in_mode);
                } else {
                    EXPECT_EQ(k.c.n_transitions, before.n_transitions + 1u);
                    EXPECT_EQ(k.c.t_in_mode, 0.0);
                }
            } else {
                EXPECT_EQ(rc, HESSI_CTRL_NOT_ALLOWED) << int(from) << "->" << int(to);
                EXPECT_EQ(k.c.mode, from);
                EXPECT_EQ(k.c.ground_mode, 0u);
                EXPECT_EQ(k.c.n_transitions, before.n_transitions);
                EXPECT_EQ(k.c.t_in_mode, before.t_in_mode);
                EXPECT_EQ(k.c.n_ground_rejected, before.n_ground_rejected + 1u);
            }
        }
    }
    // the T-08 list
    Ctl k;
    k.GoTo(HESSI_CTRL_MODE_NORMAL);
    EXPECT_EQ(k.Ground(HESSI_CTRL_MODE_SPIN), HESSI_CTRL_NOT_ALLOWED);
    EXPECT_EQ(k.c.mode, HESSI_CTRL_MODE_NORMAL);
    EXPECT_EQ(k.c.n_ground_rejected, 1u);
    EXPECT_EQ(k.Ground(6u), HESSI_CTRL_NOT_ALLOWED);  // outside Table 7-2 range
    EXPECT_EQ(k.c.n_ground_rejected, 2u);
    EXPECT_EQ(k.Ground(HESSI_CTRL_MODE_NORMAL), HESSI_CTRL_ACCEPTED);  // hold 4
    const hessi_sense_t bad = Sense(1.0 * kDeg, kOmegaS - 0.3);      // beta > 0.5 deg and rate out
    for (int n = 0; n < 200; ++n) {
        ASSERT_EQ(k.Step(bad), HESSI_CTRL_MODE_NORMAL);
    }
    EXPECT_EQ(k.Ground(0u), HESSI_CTRL_ACCEPTED);  // release
    EXPECT_EQ(k.c.ground_mode, 0u);
    EXPECT_EQ(k.Step(bad), HESSI_CTRL_MODE_IDLE);
    EXPECT_EQ(k.c.to_idle_flag, 3u);
    // a hold in Acquisition also suspends Acq -> Prec; released, the time test resumes at once
    Ctl q;
    EXPECT_EQ(q.Ground(HESSI_CTRL_MODE_ACQ), HESSI_CTRL_ACCEPTED);
    const hessi_sense_t s = Sense(10 * kDeg, 0.035);
    for (long n = 0; n < 72100; ++n) {
        ASSERT_EQ(q.Step(s), HESSI_CTRL_MODE_ACQ);
    }
    EXPECT_EQ(q.Ground(0u), HESSI_CTRL_ACCEPTED);
    EXPECT_EQ(q.Step(s), HESSI_CTRL_MODE_PREC);
}

// HESSI-7.2-R2, HESSI-7.3-R1, HESSI-6.6-R8 (D-091): MODE_COMMAND initialises the mode once (with the
// entry resets) on a Table 6-1 ground path and does not hold it; not allowed off those paths, while a
// ground hold is active, or outside 1-5.
TEST(HessiCtrl, ModeCommandInitialisesOnce_HESSI_7_2_R2)
{
    Ctl k;
    const uint32_t ign0 = k.c.n_mode_cmd_ignored;
    EXPECT_EQ(hessi_ctrl_mode_command(&k.c, &k.p, HESSI_CTRL_MODE_NORMAL), HESSI_CTRL_NOT_ALLOWED);  // Acq -> Normal: not ground
    EXPECT_EQ(k.c.mode, HESSI_CTRL_MODE_ACQ);
    EXPECT_EQ(k.c.n_mode_cmd_ignored, ign0 + 1u);
    ASSERT_EQ(hessi_ctrl_mode_command(&k.c, &k.p, HESSI_CTRL_MODE_IDLE), HESSI_CTRL_ACCEPTED);
    ASSERT_EQ(hessi_ctrl_mode_command(&k.c, &k.p, HESSI_CTRL_MODE_NORMAL), HESSI_CTRL_ACCEPTED);  // Idle -> Normal
    EXPECT_EQ(k.c.mode, HESSI_CTRL_MODE_NORMAL);
    EXPECT_EQ(k.c.ground_mode, 0u);
    EXPECT_EQ(k.Step(Sense(1.0 * kDeg, 1.5708)), HESSI_CTRL_MODE_IDLE);  // not held
    EXPECT_EQ(k.c.to_idle_flag, 3u);
    EXPECT_EQ(hessi_ctrl_mode_command(&k.c, &k.p, HESSI_CTRL_MODE_PREC), HESSI_CTRL_ACCEPTED);  // exit from Idle clears the flag
    EXPECT_EQ(k.c.mode, HESSI_CTRL_MODE_PREC);
    EXPECT_EQ(k.c.to_idle_flag, 0u);
    EXPECT_EQ(hessi_ctrl_mode_command(&k.c, &k.p, HESSI_CTRL_MODE_IDLE), HESSI_CTRL_ACCEPTED);
    EXPECT_EQ(k.c.mode, HESSI_CTRL_MODE_IDLE);
    EXPECT_EQ(k.c.to_idle_flag, 0u);
    const uint32_t ign = k.c.n_mode_cmd_ignored;
    EXPECT_EQ(hessi_ctrl_mode_command(&k.c, &k.p, 0u), HESSI_CTRL_NOT_ALLOWED);
    EXPECT_EQ(hessi_ctrl_mode_command(&k.c, &k.p, 6u), HESSI_CTRL_NOT_ALLOWED);
    EXPECT_EQ(k.c.n_mode_cmd_ignored, ign + 2u);
    EXPECT_EQ(k.c.mode, HESSI_CTRL_MODE_IDLE);
    ASSERT_EQ(k.Ground(HESSI_CTRL_MODE_IDLE), HESSI_CTRL_ACCEPTED);  // hold
    EXPECT_EQ(hessi_ctrl_mode_command(&k.c, &k.p, HESSI_CTRL_MODE_ACQ), HESSI_CTRL_NOT_ALLOWED);
    EXPECT_EQ(k.c.mode, HESSI_CTRL_MODE_IDLE);
    EXPECT_EQ(k.c.n_mode_cmd_ignored, ign + 3u);
}

// HESSI-6.6-R8 (Table 6-1 "None" cells), HESSI-7.3-R1: property test of the autonomous logic over
// random inputs from every start mode: only Table 6-1 transitions occur, Idle is never left without
// ground, to_idle_flag is 2 (from Prec), 3/4 (from Normal), 5 (from Spin), never 1.
TEST(HessiCtrl, AutonomousTransitionsOnlyTable61_HESSI_6_6_R8_HESSI_7_3_R1)
{
    Rng r(0xC0FFEEull);
    int seen[6][6] = {};
    for (int trial = 0; trial < 240; ++trial) {
        Ctl k;
        const int regime = trial % 3;  // 0 generic, 1 near the Normal bounds, 2 mostly no fine sensor
        const uint8_t start = static_cast<uint8_t>(1 + (trial / 3) % 4);
        k.GoTo(start);
        ASSERT_EQ(hessi_params_set(&k.p, HESSI_P_TIME_ACQ2PREC, 60.0), HESSI_PARAM_OK);
        ASSERT_EQ(hessi_params_set(&k.p, HESSI_P_TIME_ACQ2NORM, 0.5), HESSI_PARAM_OK);
        // D-140 persistence shortened like TIME_ACQ2NORM (two cycles) so random inputs can hold it
        ASSERT_EQ(hessi_params_set(&k.p, HESSI_P_TIME_BETA_PERSIST, 0.25), HESSI_PARAM_OK);
        for (int n = 0; n < 2000; ++n) {
            const double beta = (regime == 1) ? r.U(0.0, 0.004) : r.U(0.0, 0.02);
            const double om = (regime == 1) ? kOmegaS + r.U(-0.06, 0.06)
                                            : (r.P(0.5) ? kOmegaS + r.U(-0.2, 0.2) : r.U(0.0, 2.0));
            const double p_fss = (regime == 2) ? 0.02 : 0.8;
            hessi_sense_t s = Sense(beta, om, r.P(0.9) ? 1u : 0u, r.P(p_fss) ? 1u : 0u);
            SunAt((regime == 2) ? r.U(0.0, 0.2) : beta, 0.3, s.s_css);
            s.spi_css = r.P(0.9) ? 1u : 0u;
            const uint8_t toggle = r.P(0.1) ? 1u : 0u;
            s.spi_sas = r.P(p_fss) ? 1u : 0u;
            const uint8_t from = k.c.mode;
            const uint8_t to = k.Step(s, toggle);
            ASSERT_NE(k.c.to_idle_flag, 1u);
            if (from == to) {
                continue;
            }
            ++seen[from][to];
            ASSERT_NE(from, HESSI_CTRL_MODE_IDLE);
            const bool ok = (from == 1 && (to == 2 || to == 4)) || (from == 2 && (to == 4 || to == 5)) ||
                            (from == 4 && to == 5) || (from == 3 && (to == 4 || to == 5));
            ASSERT_TRUE(ok) << int(from) << "->" << int(to);
            if (to == HESSI_CTRL_MODE_IDLE) {
                const uint8_t f = k.c.to_idle_flag;
                if (from == 2) {
                    ASSERT_EQ(f, 2u);
                } else if (from == 4) {
                    ASSERT_TRUE(f == 3u || f == 4u);
                } else {
                    ASSERT_EQ(f, 5u);
                }
            }
        }
    }
    // every legal transition was exercised
    EXPECT_GT(seen[1][2], 0);
    EXPECT_GT(seen[1][4], 0);
    EXPECT_GT(seen[2][4], 0);
    EXPECT_GT(seen[2][5], 0);
    EXPECT_GT(seen[3][4], 0);
    EXPECT_GT(seen[3][5], 0);
    EXPECT_GT(seen[4][5], 0);
}

// U-13 / HESSI-6.2.2-R1, R2: pure spin with a constant Sun offset (S_perp rotating at -Omega) gives
// omega_f -> 0: the residual is only the BDF2 error, equal to the closed form
// |H_low (Omega - j D) H_high| * eps on the unit circle, < 1e-6 rad/s for eps = 10 arcsec at 15 rpm.
// A constant body transverse rate (S_perp = (w_x, w_y)/Omega, from dS/dt = S x omega) is recovered.
TEST(HessiCtrl, U13_TransverseRateEstimate_HESSI_6_2_2_R1_R2)
{
    const double w = 1.5708;
    for (double eps : {4.85e-5, 1.5e-3}) {
        Ctl k;
        k.GoTo(HESSI_CTRL_MODE_PREC, true);
        hessi_sense_t s = Sense(0.0, w);
        double max_after = 0.0;
        for (int n = 0; n < 960; ++n) {
            PureSpin(s, n * kH, w, eps, 0.4, 30e-6, 1.1, 20e-6);
            k.Step(s);
            ASSERT_EQ(k.c.law.fine_source, HESSI_LAW_SRC_FSS);
            if (n >= 480) {
                max_after = std::max(max_after, std::hypot(k.c.law.w_f[0], k.c.law.w_f[1]));
            }
        }
        const cd z0 = std::exp(cd(0.0, -w * kH));
        const double resid = std::abs(Hlp(1.0, z0) * (w - cd(0.0, 1.0) * Dbdf2(z0)) * Hlp(10.0, z0)) * eps;
        EXPECT_NEAR(max_after, resid, 1e-3 * resid + 1e-13) << eps;
        EXPECT_LT(resid, 0.02 * w * eps);  // BDF2 error only (<= 2 % of the offset's apparent rate)
        if (eps < 1e-4) {
            EXPECT_LT(max_after, 1e-6);
        }
    }
    // constant transverse rate (w_x, w_y) with S_perp = (w_x, w_y)/Omega constant
    Ctl k;
    k.GoTo(HESSI_CTRL_MODE_PREC, true);
    const double wx = 1e-3, wy = -5e-4;
    hessi_sense_t s = Sense(0.0, w);
    s.s_fss[0] = wx / w;
    s.s_fss[1] = wy / w;
    s.s_fss[2] = std::sqrt(1.0 - s.s_fss[0] * s.s_fss[0] - s.s_fss[1] * s.s_fss[1]);
    for (int n = 0; n < 480; ++n) {
        k.Step(s);
    }
    EXPECT_NEAR(k.c.law.w_f[0], wx, 1e-9);
    EXPECT_NEAR(k.c.law.w_f[1], wy, 1e-9);
    // tau = k_P*Omega*S_f - k_N*omega_f (HESSI-6.2.2-R3)
    EXPECT_NEAR(k.c.law.tau[0], 1.5 * w * (wx / w) - 4.5 * wx, 1e-9);
    EXPECT_NEAR(k.c.law.tau[1], 1.5 * w * (wy / w) - 4.5 * wy, 1e-9);
}

// U-13 / P-12, OCR-04, HESSI-6.2.2-R4, HESSI-6.3-R1, HESSI-6.4.1-R4, HESSI-6.4.2-R1: saturation in
// each mode over random inputs: Prec |Mz| <= 60 and Mx = My = 0; Spin |Mz| <= 60, |(Mx, My)| <= 60;
// Normal |Mz| <= 30, |(Mx, My)| <= 10. The limits are reached.
TEST(HessiCtrl, U13_SaturationLimitsPerMode_P12_OCR04)
{
    struct Lim {
        uint8_t mode;
        double mz, mxy;
    };
    for (const Lim &l : {Lim{HESSI_CTRL_MODE_PREC, 60.0, 0.0}, Lim{HESSI_CTRL_MODE_SPIN, 60.0, 60.0},
                         Lim{HESSI_CTRL_MODE_NORMAL, 30.0, 10.0}}) {
        Ctl k;
        k.GoTo(l.mode, true);
        Rng r(100 + l.mode);
        double max_z = 0, max_xy = 0;
        for (int n = 0; n < 4000; ++n) {
            hessi_sense_t s = Sense(r.U(0.0, 0.05), r.U(0.0, 2.0));
            SunAt(r.U(0.0, 0.05), r.U(0.0, 2 * kPi), s.s_fss);
            s.bf[0] = r.U(-4e-5, 4e-5);
            s.bf[1] = r.U(-4e-5, 4e-5);
            s.bf[2] = r.U(-4e-5, 4e-5);
            k.Step(s);
            const double mxy = std::hypot(k.m[0], k.m[1]);
            ASSERT_LE(std::fabs(k.m[2]), l.mz * (1 + 1e-12));
            ASSERT_LE(mxy, l.mxy * (1 + 1e-12) + 1e-300);
            max_z = std::max(max_z, std::fabs(k.m[2]));
            max_xy = std::max(max_xy, mxy);
            for (int i = 0; i < 3; ++i) {
                ASSERT_NEAR(k.i[i], k.m[i] * 0.25 / 60.0, 1e-15);  // I = SF_TQR*M, inside 0.25 A
            }
        }
        EXPECT_NEAR(max_z, l.mz, 1e-9);
        EXPECT_NEAR(max_xy, l.mxy, 1e-9);
    }
}

// U-16 / HESSI-6.5-R1, HESSI-5.5-R1, HESSI-5-R3, Table 7-3: property test over random inputs (with
// some non-finite and implausible values): Idle outputs exactly 0 every cycle; every mode keeps every
// rod within +-TQR_I_MAX = 0.25 A and finite; Precession never uses the transverse rods (Table 5-1).
// Also with SF_TQR = 0.01 and TQR_SAT_* = 100 so that the per-rod clip is active.
TEST(HessiCtrl, U16_IdleZeroAndCurrentBound_HESSI_6_5_R1_HESSI_5_R3)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    for (int cfg = 0; cfg < 2; ++cfg) {
        for (uint8_t mode = 1u; mode <= 5u; ++mode) {
            Ctl k;
            if (cfg == 1) {
                ASSERT_EQ(hessi_params_set(&k.p, HESSI_P_SF_TQR, 0.01), HESSI_PARAM_OK);
                ASSERT_EQ(hessi_params_set(&k.p, HESSI_P_TQR_SAT_HIGH, 100.0), HESSI_PARAM_OK);
                ASSERT_EQ(hessi_params_set(&k.p, HESSI_P_TQR_SAT_POINT_LOW, 100.0), HESSI_PARAM_OK);
                ASSERT_EQ(hessi_params_set(&k.p, HESSI_P_TQR_SAT_SPIN_LOW, 100.0), HESSI_PARAM_OK);
            }
            k.GoTo(mode, true);
            Rng r(1000u * static_cast<unsigned>(cfg) + mode);
            double imax_seen = 0.0;
            for (int n = 0; n < 5000; ++n) {
                hessi_sense_t s{};
                for (int i = 0; i < 3; ++i) {
                    s.bf[i] = s.b[i] = r.P(0.05) ? r.U(-1e-7, 1e-7) : r.U(-6e-5, 6e-5);
                }
                s.omega_hat = r.U(0.0, 2.0);
                s.omega_valid = r.P(0.8) ? 1u : 0u;
                SunAt(r.U(0.0, 35 * kDeg), r.U(0, 2 * kPi), s.s_fss);
                SunAt(r.U(0.0, 1 * kDeg), r.U(0, 2 * kPi), s.s_sas);
                SunAt(std::acos(r.U(-1, 1)), r.U(0, 2 * kPi), s.s_css);
                s.spi_fss = r.P(0.7) ? 1u : 0u;
                s.spi_sas = r.P(0.5) ? 1u : 0u;
                s.spi_css = r.P(0.8) ? 1u : 0u;
                if (r.P(0.03)) {  // bad input: non-finite or implausible somewhere
                    double *targets[] = {&s.bf[0], &s.bf[2], &s.omega_hat, &s.s_fss[0], &s.s_sas[1], &s.s_css[2]};
                    const double vals[] = {nan, inf, -inf, 1e300};
                    *targets[r.Next() % 6] = vals[r.Next() % 4];
                }
                const uint8_t toggle = r.P(0.2) ? 1u : 0u;
                const double h = r.P(0.01) ? nan : kH;
                hessi_ctrl_step(&k.c, &k.p, &s, toggle, h, k.m, k.i);
                ASSERT_EQ(k.c.mode, mode);  // held
                for (int i = 0; i < 3; ++i) {
                    ASSERT_TRUE(std::isfinite(k.m[i]));
                    ASSERT_TRUE(std::isfinite(k.i[i]));
                    ASSERT_LE(std::fabs(k.i[i]), 0.25);
                    ASSERT_EQ(k.i[i], k.c.i_cmd[i]);
                    imax_seen = std::max(imax_seen, std::fabs(k.i[i]));
                    if (mode == HESSI_CTRL_MODE_IDLE) {
                        ASSERT_EQ(k.i[i], 0.0);
                        ASSERT_EQ(k.m[i], 0.0);
                    }
                }
                if (mode == HESSI_CTRL_MODE_PREC) {
                    ASSERT_EQ(k.m[0], 0.0);
                    ASSERT_EQ(k.m[1], 0.0);
                }
                ASSERT_TRUE(std::isfinite(k.c.law.w_f[0]) && std::isfinite(k.c.law.w_f[1]));
                ASSERT_TRUE(std::isfinite(k.c.law.tau[0]) && std::isfinite(k.c.law.tau[1]));
                ASSERT_TRUE(std::isfinite(k.c.law.gamma_f) && std::isfinite(k.c.beta_pt));
            }
            EXPECT_GT(k.c.n_bad_input, 0u);
            if (cfg == 1 && mode != HESSI_CTRL_MODE_IDLE) {
                EXPECT_NEAR(imax_seen, 0.25, 1e-12) << int(mode);  // clip reached
            } else if (mode == HESSI_CTRL_MODE_NORMAL) {
                EXPECT_NEAR(imax_seen, 30.0 * 0.25 / 60.0, 1e-12);  // Mz at M_low_P
            } else if (mode == HESSI_CTRL_MODE_PREC || mode == HESSI_CTRL_MODE_SPIN) {
                EXPECT_NEAR(imax_seen, 0.25, 1e-12);  // Mz at M_high
            } else if (mode == HESSI_CTRL_MODE_ACQ) {
                EXPECT_GT(imax_seen, 0.2);  // vector limit 60 in a random direction
            }
            if (cfg == 1 && mode != HESSI_CTRL_MODE_IDLE) {
                EXPECT_GT(k.c.n_clip, 0u);
            }
        }
    }
}

// Bad input is normal input (DESIGN.md Sec 7), P-17: non-finite field, spin estimate, Sun vector or
// cycle period give finite (zero) outputs, are counted, and do not stop the logic.
TEST(HessiCtrl, NonFiniteInputsCounted_P17)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    Ctl k;
    k.GoTo(HESSI_CTRL_MODE_NORMAL, true);
    hessi_sense_t s = Sense(0.2 * kDeg, kOmegaS - 0.2);
    k.Step(s);
    ASSERT_GT(std::fabs(k.m[2]), 0.0);
    uint32_t bad = k.c.n_bad_input;
    s.bf[1] = nan;
    k.Step(s);
    EXPECT_EQ(k.c.n_bad_input, bad + 1u);
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(k.m[i], 0.0);
        EXPECT_EQ(k.i[i], 0.0);
    }
    s = Sense(0.2 * kDeg, nan);
    bad = k.c.n_bad_input;
    k.Step(s);
    EXPECT_EQ(k.c.n_bad_input, bad + 1u);
    EXPECT_EQ(k.c.law.spin_on, 0u);
    s = Sense(0.2 * kDeg, 1.5708);
    s.s_fss[0] = nan;
    bad = k.c.n_bad_input;
    k.Step(s);
    EXPECT_EQ(k.c.n_bad_input, bad + 1u);
    EXPECT_EQ(k.c.law.fine_source, HESSI_LAW_SRC_NONE);  // treated as SPI = 0
    EXPECT_EQ(k.m[2], 0.0);
    bad = k.c.n_bad_input;
    const double t_before = k.c.t_in_mode;
    for (double h : {nan, 0.0, -0.125}) {
        hessi_ctrl_step(&k.c, &k.p, &s, 0u, h, k.m, k.i);
    }
    EXPECT_EQ(k.c.n_bad_input, bad + 3u);
    EXPECT_EQ(k.c.t_in_mode, t_before);
    hessi_ctrl_step(&k.c, &k.p, nullptr, 0u, kH, k.m, k.i);
    hessi_ctrl_step(nullptr, &k.p, &s, 0u, kH, k.m, k.i);
    EXPECT_EQ(k.i[2], 0.0);
    EXPECT_EQ(hessi_ctrl_ground_mode(nullptr, &k.p, 5u), HESSI_CTRL_NOT_ALLOWED);
    hessi_ctrl_mode_command(nullptr, &k.p, 5u);
    hessi_ctrl_init(nullptr, &k.p);
    // recovers on good input
    k.Step(Sense(0.2 * kDeg, 1.5708));
    EXPECT_EQ(k.c.law.fine_source, HESSI_LAW_SRC_FSS);
}

// HESSI-6.2-R1, HESSI-4.4-R6, HESSI-6.4.1-R1, OCR-21: Precession selects fine (active fine sensor)
// / coarse (CSS) / none; FSS_BIAS is removed in Normal only, and only from the FSS.
TEST(HessiCtrl, LawSelectionAndFssBias_HESSI_6_2_R1_OCR21)
{
    Ctl k;
    k.GoTo(HESSI_CTRL_MODE_PREC, true);
    hessi_sense_t s = Sense(2.0 * kDeg, 0.5);
    k.Step(s);
    EXPECT_EQ(k.c.law.fine_source, HESSI_LAW_SRC_FSS);
    k.Step(s, 1u);
    EXPECT_EQ(k.c.law.fine_source, HESSI_LAW_SRC_SAS);
    s.spi_sas = 0u;
    k.Step(s, 1u);  // SAS selected but not in view: coarse law, although the FSS sees the Sun
    EXPECT_EQ(k.c.law.fine_source, HESSI_LAW_SRC_CSS);
    s.spi_fss = 0u;
    k.Step(s);
    EXPECT_EQ(k.c.law.fine_source, HESSI_LAW_SRC_CSS);
    EXPECT_NEAR(std::fabs(k.m[2]), 60.0, 1e-9);
    s.spi_css = 0u;
    k.Step(s);
    EXPECT_EQ(k.c.law.fine_source, HESSI_LAW_SRC_NONE);
    EXPECT_EQ(k.m[2], 0.0);
    EXPECT_EQ(k.i[2], 0.0);
    // FSS bias
    const double bx = 0.002, by = -0.001;
    for (uint8_t mode : {HESSI_CTRL_MODE_PREC, HESSI_CTRL_MODE_SPIN, HESSI_CTRL_MODE_NORMAL}) {
        Ctl q;
        ASSERT_EQ(hessi_params_set(&q.p, HESSI_P_FSS_BIAS_X, bx), HESSI_PARAM_OK);
        ASSERT_EQ(hessi_params_set(&q.p, HESSI_P_FSS_BIAS_Y, by), HESSI_PARAM_OK);
        q.GoTo(mode, true);
        hessi_sense_t t = Sense(0.0, 1.5708);
        t.s_fss[0] = bx;
        t.s_fss[1] = by;
        t.s_fss[2] = std::sqrt(1.0 - bx * bx - by * by);
        t.s_sas[0] = bx;
        t.s_sas[1] = by;
        t.s_sas[2] = t.s_fss[2];
        q.Step(t);
        const double raw = std::acos(t.s_fss[2]);
        EXPECT_NEAR(q.c.beta_pt, raw, 1e-12);  // transitions see the raw FSS beta except in Normal
        if (mode == HESSI_CTRL_MODE_NORMAL) {
            EXPECT_NEAR(q.c.law.gamma, 0.0, 1e-12);
            EXPECT_NEAR(q.c.law.fine.s_in[0], 0.0, 1e-15);
            q.Step(t, 1u);  // the SAS is not corrected by the FSS bias
            EXPECT_NEAR(q.c.law.gamma, raw, 1e-12);
        } else {
            EXPECT_NEAR(q.c.law.gamma, raw, 1e-12);
            EXPECT_DOUBLE_EQ(q.c.law.fine.s_in[0], bx);
        }
    }
}

// T-10 / HESSI-4.4-R6, HESSI-6.4.1-R6, P-16: sun_sensor_toggle = 1 makes the SAS vector and SPI drive
// E-PREC-F / E-NORM-P (and with the FSS failed, SAS in view, pointing control continues); the switch
// FSS -> SAS -> FSS re-initialises the fine chain once per switch, and the dipole after each switch
// differs by < 1 A*m^2 from a controller that used the new sensor all along (no spike attributable to
// the switch). Pure spin at 15 rpm, the SAS reading ~2.5e-5 rad off the FSS. In Precession the literal
// P-16 start (taps = first sample, omega filters 0) would already miss by more than 2 A*m^2 on the
// first cycle: computed independently in closed form at the switch.
TEST(HessiCtrl, T10_SensorToggleNoSpike_HESSI_4_4_R6_HESSI_6_4_1_R6_P16)
{
    struct Cfg {
        uint8_t mode;
        double eps_f, eps_s, ph_f, ph_s, ph_b, m_lim;
    };
    const double w = 1.5708;
    const int kw = 480;  // 60 s per window
    for (const Cfg &g : {Cfg{HESSI_CTRL_MODE_PREC, 3.0e-4, 3.05e-4, 0.40, 0.41, 0.41 + kPi / 2, 60.0},
                         Cfg{HESSI_CTRL_MODE_NORMAL, 1.5e-3, 1.52e-3, 0.40, 0.41, 1.1, 30.0}}) {
        Ctl a, ref_sas, ref_fss;
        for (Ctl *k : {&a, &ref_sas, &ref_fss}) {
            k->GoTo(g.mode, true);
        }
        auto sense_at = [&](int n) {
            hessi_sense_t s = Sense(0.0, w);
            PureSpin(s, n * kH, w, g.eps_f, g.ph_f, 30e-6, g.ph_b, 20e-6);
            const double as = -w * n * kH + g.ph_s;
            s.s_sas[0] = g.eps_s * std::cos(as);
            s.s_sas[1] = g.eps_s * std::sin(as);
            s.s_sas[2] = std::sqrt(1.0 - g.eps_s * g.eps_s);
            s.spi_sas = 1u;
            return s;
        };
        double max_diff = 0.0, max_mz = 0.0;
        for (int n = 0; n < 3 * kw; ++n) {
            const hessi_sense_t s = sense_at(n);
            const uint8_t tog = (n >= kw && n < 2 * kw) ? 1u : 0u;
            const uint32_t resets0 = a.c.law.fine.n_resets;
            a.Step(s, tog);
            ref_sas.Step(s, 1u);
            ref_fss.Step(s, 0u);
            EXPECT_EQ(a.c.law.fine.n_resets, resets0 + ((n == 0 || n == kw || n == 2 * kw) ? 1u : 0u)) << n;
            if (n == kw && g.mode == HESSI_CTRL_MODE_PREC) {
                // literal P-16 first sample on the SAS: S_f = S, dS = 0, omega = Omega*S,
                // omega_f = a h/(1 + a h)*omega, tau = k_P*Omega*S_f - k_N*omega_f
                const double sx = s.s_sas[0], sy = s.s_sas[1];
                const double gl = kH / (1.0 + kH);
                const double tau_l[2] = {1.5 * w * sx - 4.5 * gl * w * sx, 1.5 * w * sy - 4.5 * gl * w * sy};
                const double sf_l[2] = {sx, sy};
                const double mz_lit = hessi_law_fine_mz(s.bf, sf_l, tau_l, g.m_lim, nullptr, nullptr, nullptr);
                EXPECT_GT(std::fabs(mz_lit - ref_sas.m[2]), 2.0);
            }
            if (n >= kw) {
                const Ctl &r = (tog != 0u) ? ref_sas : ref_fss;
                EXPECT_EQ(a.c.law.fine_source, tog ? HESSI_LAW_SRC_SAS : HESSI_LAW_SRC_FSS);
                for (int i = 0; i < 3; ++i) {
                    max_diff = std::max(max_diff, std::fabs(a.m[i] - r.m[i]));
                }
                max_mz = std::max(max_mz, std::fabs(a.m[2]));
                ASSERT_LT(std::fabs(a.m[2]), g.m_lim);  // linear zone: the comparison is meaningful
            }
        }
        EXPECT_LT(max_diff, 1.0) << int(g.mode);
        EXPECT_GT(max_mz, 2.0) << int(g.mode);
        // FSS failed (SPI 0), SAS selected and in view: the SAS drives the law
        hessi_sense_t s = sense_at(3 * kw);
        s.spi_fss = 0u;
        a.Step(s, 1u);
        EXPECT_EQ(a.c.law.fine_source, HESSI_LAW_SRC_SAS);
        EXPECT_GT(std::fabs(a.m[2]), 0.0);
        // SAS selected, not in view: no fine law although the FSS sees the Sun
        s.spi_sas = 0u;
        s.spi_fss = 1u;
        s.spi_css = 0u;
        a.Step(s, 1u);
        EXPECT_EQ(a.c.law.fine_source, HESSI_LAW_SRC_NONE);
        EXPECT_EQ(a.m[2], 0.0);
    }
}

// P-16, HESSI-6.4.1-R5, S-08: after an eclipse (all SPI = 0 for 25 s) the fine chain re-initialises
// on SPI 0->1 and the dipole matches, within 1 A*m^2, a controller that saw the Sun throughout.
TEST(HessiCtrl, P16_EclipseExitNoSpike_HESSI_6_4_1_R5)
{
    const double w = 1.5708;
    Ctl e, ref;
    e.GoTo(HESSI_CTRL_MODE_NORMAL, true);
    ref.GoTo(HESSI_CTRL_MODE_NORMAL, true);
    double max_diff = 0.0;
    for (int n = 0; n < 1200; ++n) {
        hessi_sense_t s = Sense(0.0, w);
        PureSpin(s, n * kH, w, 1.6e-3, 0.2, 35e-6, -0.7, 15e-6);
        ref.Step(s);
        const bool dark = (n >= 400 && n < 600);
        if (dark) {
            s.spi_fss = s.spi_sas = s.spi_css = 0u;
        }
        e.Step(s);
        if (dark) {
            ASSERT_EQ(e.m[2], 0.0);
        } else if (n >= 600) {
            max_diff = std::max(max_diff, std::fabs(e.m[2] - ref.m[2]));
        }
    }
    EXPECT_LT(max_diff, 1.0);
    EXPECT_EQ(e.c.law.fine.n_resets, 2u);  // mode entry + SPI 0->1
}

// DEVIATION D-041 (HESSI-5.1-R2, HESSI-6.6-R2): in Acquisition a valid spin estimate above
// ACQ_REBOOT_RATE (default 0.5 rad/s: a reboot at 15 rpm, not a release at <= 6 deg/s) holds the
// dipole at zero; with ACQ_REBOOT_RATE = 0 (the spec) the B-dot law acts: at 15 rpm with a rotating
// field its command is saturated at |M| = TQR_SAT_HIGH (E-ACQ with k_A = 1e11).
TEST(HessiCtrl, RebootRateHoldsAcquisitionDipole_D041_HESSI_5_1_R2)
{
    for (double rate_param : {0.5, 0.0}) {
        Ctl k;
        k.p.v[HESSI_P_ACQ_REBOOT_RATE] = rate_param;
        double mmax = 0.0;
        for (int n = 0; n < 200; ++n) {
            hessi_sense_t s = Sense(0.3 * kDeg, 1.5708);
            const double a = -1.5708 * kH * n;  // inertially fixed field seen from a body at 15 rpm
            s.bf[0] = s.b[0] = 25e-6 * std::cos(a);
            s.bf[1] = s.b[1] = 25e-6 * std::sin(a);
            ASSERT_EQ(k.Step(s), HESSI_CTRL_MODE_ACQ);
            if (n > 10) mmax = std::max(mmax, std::sqrt(k.m[0] * k.m[0] + k.m[1] * k.m[1] + k.m[2] * k.m[2]));
        }
        if (rate_param > 0.0) {
            EXPECT_EQ(mmax, 0.0) << "reboot detected: no dipole";
            EXPECT_EQ(k.c.law.reboot_hold, 1u);
        } else {
            EXPECT_NEAR(mmax, 60.0, 1e-6) << "spec: the B-dot law acts, saturated";
            EXPECT_EQ(k.c.law.reboot_hold, 0u);
        }
    }
    // a release-like spin estimate (0.052 rad/s, 3 deg/s) is below the bound: the law acts
    Ctl k;
    hessi_sense_t s = Sense(30 * kDeg, 0.052);
    for (int n = 0; n < 50; ++n) {
        const double a = -0.3 * kH * n;
        s.bf[0] = s.b[0] = 25e-6 * std::cos(a);
        s.bf[1] = s.b[1] = 25e-6 * std::sin(a);
        k.Step(s);
    }
    EXPECT_EQ(k.c.law.reboot_hold, 0u);
    EXPECT_GT(std::fabs(k.m[0]) + std::fabs(k.m[1]) + std::fabs(k.m[2]), 1.0);
}
