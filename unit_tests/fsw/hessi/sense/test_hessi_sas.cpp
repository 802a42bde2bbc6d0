// Unit tests: HESSI solar aspect system, fsw/hessi/sense/hessi_sas (seed Sec 4.4; digest E-SAS; U-10).
// Requirements: HESSI-4.4-R1..R5, HESSI-3.3-R5. SAS truth: an inertially fixed Sun seen from a body
// spinning at +Omega about Z_B, S_body(t) = R_z(-Omega t) S_I.
// Split from test_hessi_sun.cpp (issue 12: tests named after the module they test); expected values come from
// the digest (golden tables and examples) or from independent models written in the tests.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>

#include "fsw/hessi/sense/hessi_sun_testutil.hpp"

extern "C" {
#include "hessi_params.h"
#include "hessi_sas.h"
}

namespace {

using namespace hessi_sun_test;

// ------------------------------------------------------------------------------------------------
// SAS (seed Sec 4.4)
// ------------------------------------------------------------------------------------------------

class HessiSunSas : public ::testing::Test {
protected:
    void SetUp() override
    {
        hessi_params_init(&p_);
        hessi_sas_init(&st_);
        for (int i = 0; i < 8; i++) {
            x_[i] = -128;
            y_[i] = -128;
        }
    }
    hessi_params_t p_;
    hessi_sas_state_t st_;
    int8_t x_[8];
    int8_t y_[8];
};

// U-10, HESSI-4.4-R4, OCR-28: X = 64, Y = 0, Omega = 1.5708, dT = 2.5 s
// -> (-6.1706e-3, +6.1707e-3, 0.99996192). Pair 1 only, read this cycle (dT_1 = SAS_DELAY).
TEST_F(HessiSunSas, U10_GoldenPropagation_HESSI_4_4_R4)
{
    x_[0] = 64;
    y_[0] = 0;
    hessi_sas_packet(&st_, x_, y_, 997.5, 1000.0);
    hessi_sas_step(&st_, &p_, 1.5708, 1000.0);
    EXPECT_EQ(st_.spi, 1u);
    EXPECT_EQ(st_.n_valid, 1u);
    EXPECT_EQ(st_.spi_i[0], 1u);
    for (int i = 1; i < 8; i++) {
        EXPECT_EQ(st_.spi_i[i], 0u);
    }
    EXPECT_NEAR(st_.s[0], -6.1706e-3, 5e-8);
    EXPECT_NEAR(st_.s[1], +6.1707e-3, 5e-8);
    EXPECT_NEAR(st_.s[2], 0.99996192, 5e-9);
    EXPECT_NEAR(st_.age, 2.5, 1e-12);
    EXPECT_NEAR(st_.latency, 2.5, 1e-12);
}

// U-10, HESSI-4.4-R3: X = -128 or Y = -128 -> SPI_SAS_i = 0; no valid pair -> SPI_SAS = 0, S held.
TEST_F(HessiSunSas, U10_Minus128IsNoSolution_HESSI_4_4_R3)
{
    x_[0] = 10;
    y_[0] = 20;
    hessi_sas_packet(&st_, x_, y_, 0.0, 2.5);
    hessi_sas_step(&st_, &p_, 1.5708, 2.5);
    ASSERT_EQ(st_.spi, 1u);
    const double held[3] = {st_.s[0], st_.s[1], st_.s[2]};
    int8_t x2[8] = {-128, 5, -128, 127, -128, -128, -128, -128};
    int8_t y2[8] = {5, -128, -128, -128, 127, -128, -128, -128};
    x2[3] = -128;  // pair 4: X = -128, Y = -128
    hessi_sas_packet(&st_, x2, y2, 1.0, 3.5);
    hessi_sas_step(&st_, &p_, 1.5708, 3.5);
    EXPECT_EQ(st_.spi, 0u);
    EXPECT_EQ(st_.n_valid, 0u);
    for (int i = 0; i < 8; i++) {
        EXPECT_EQ(st_.spi_i[i], 0u);
    }
    for (int i = 0; i < 3; i++) {
        EXPECT_EQ(st_.s[i], held[i]);
    }
}

// U-10 mixed packet, HESSI-4.4-R3..R5, P-10, OCR-27: the fused vector is the normalised mean of
// the valid pairs only, each propagated through its own dT_i = SAS_DELAY - (i-1) h + t_since_read.
TEST_F(HessiSunSas, U10_MixedPacketFusesValidPairsOnly_HESSI_4_4_R5)
{
    const int8_t x[8] = {64, -128, 30, 100, -128, -20, 5, 127};
    const int8_t y[8] = {-10, 77, -128, 40, -128, -127, 90, 0};
    // valid: pairs 1, 4, 6, 7, 8 (index 0, 3, 5, 6, 7)
    const bool valid[8] = {true, false, false, true, false, true, true, true};
    const double omega = 1.3;
    const double t_read = 500.0;
    const double t_now = 500.375;  // 3 cycles after the read
    hessi_sas_packet(&st_, x, y, 497.5, t_read);
    hessi_sas_step(&st_, &p_, omega, t_now);
    double sum[3] = {0, 0, 0};
    int nv = 0;
    for (int i = 0; i < 8; i++) {
        EXPECT_EQ(st_.spi_i[i], valid[i] ? 1u : 0u) << "pair " << i + 1;
        if (!valid[i]) {
            continue;
        }
        const double dt = 2.5 - i * 0.125 + (t_now - t_read);
        const double ph = omega * dt;
        const double sx = (x[i] * std::cos(ph) + y[i] * std::sin(ph)) / 128.0 * kPi / 180.0;
        const double sy = (y[i] * std::cos(ph) - x[i] * std::sin(ph)) / 128.0 * kPi / 180.0;
        sum[0] += sx;
        sum[1] += sy;
        sum[2] += std::sqrt(1 - sx * sx - sy * sy);
        nv++;
    }
    EXPECT_EQ(st_.n_valid, nv);
    EXPECT_EQ(st_.spi, 1u);
    const V3 expect = Unit({sum[0], sum[1], sum[2]});
    EXPECT_NEAR(st_.s[0], expect.x, 1e-14);
    EXPECT_NEAR(st_.s[1], expect.y, 1e-14);
    EXPECT_NEAR(st_.s[2], expect.z, 1e-14);
    EXPECT_NEAR(st_.age, 2.875, 1e-12);
}

// OCR-27, HESSI-4.4-R2, HESSI-4.4-R5, HESSI-3.3-R5: truth test with the simulator's timing (pair i
// sampled at T0 + (i-1) h, SAS_time = T0, delivered at T0 + 2.5 s). Over the 8 cycles until the
// next packet the fused vector stays within 1 count (28.125") of the true body-frame Sun at t_now;
// the spec-literal single dT = SAS_DELAY for all pairs is much worse at 15 rpm.
TEST_F(HessiSunSas, PerPairTimingMatchesTruth_OCR27_HESSI_4_4_R5)
{
    const double omega = 1.5708;  // [rad/s], 15 rpm
    const double t0 = 1234.0;     // [s]
    const double off = 0.6 * kDeg;
    const V3 s_i = {std::sin(off) * std::cos(0.7), std::sin(off) * std::sin(0.7), std::cos(off)};
    auto body = [&](double t) {  // R_z(-Omega t) S_I
        const double c = std::cos(omega * t), s = std::sin(omega * t);
        return V3{c * s_i.x + s * s_i.y, -s * s_i.x + c * s_i.y, s_i.z};
    };
    int8_t x[8];
    int8_t y[8];
    for (int i = 0; i < 8; i++) {
        const V3 b = body(t0 + i * 0.125);
        x[i] = static_cast<int8_t>(std::lround(std::atan2(b.x, b.z) / kDeg * 128.0));
        y[i] = static_cast<int8_t>(std::lround(std::atan2(b.y, b.z) / kDeg * 128.0));
    }
    hessi_sas_packet(&st_, x, y, t0, t0 + 2.5);
    double worst = 0.0;
    double worst_literal = 0.0;
    for (int j = 0; j < 8; j++) {
        const double t_now = t0 + 2.5 + j * 0.125;
        hessi_sas_step(&st_, &p_, omega, t_now);
        ASSERT_EQ(st_.spi, 1u);
        ASSERT_EQ(st_.n_valid, 8u);
        const V3 truth = body(t_now);
        worst = std::max(worst, Angle(FromArr(st_.s), truth));
        // literal spec: one dT = SAS_DELAY for every pair, no time since read
        double sum[3] = {0, 0, 0};
        for (int i = 0; i < 8; i++) {
            const double ph = omega * 2.5;
            const double sx = (x[i] * std::cos(ph) + y[i] * std::sin(ph)) / 128.0 * kDeg;
            const double sy = (y[i] * std::cos(ph) - x[i] * std::sin(ph)) / 128.0 * kDeg;
            sum[0] += sx;
            sum[1] += sy;
            sum[2] += std::sqrt(1 - sx * sx - sy * sy);
        }
        worst_literal = std::max(worst_literal, Angle(Unit({sum[0], sum[1], sum[2]}), truth));
    }
    EXPECT_LT(worst, kDeg / 128.0);
    EXPECT_GT(worst_literal, 10.0 * worst);
    RecordProperty("worst_arcsec", Sci(worst / kDeg * 3600.0));
    RecordProperty("worst_literal_arcsec", Sci(worst_literal / kDeg * 3600.0));
}

// HESSI-4.4-R5: propagation uses SAS_DELAY (the uplinkable parameter), not SAS_time: with
// SAS_DELAY = 2.0 s the pair-1 angle is Omega (2.0 + t_since_read).
TEST_F(HessiSunSas, UsesSasDelayParameter_HESSI_4_4_R5)
{
    p_.v[HESSI_P_SAS_DELAY] = 2.0;
    x_[0] = 100;
    y_[0] = 0;
    hessi_sas_packet(&st_, x_, y_, 10.0, 12.5);
    hessi_sas_step(&st_, &p_, 0.4, 12.75);
    const double ph = 0.4 * (2.0 + 0.25);
    EXPECT_NEAR(st_.s[0], 100.0 * std::cos(ph) / 128.0 * kDeg, 1e-12);
    EXPECT_NEAR(st_.s[1], -100.0 * std::sin(ph) / 128.0 * kDeg, 1e-12);
    EXPECT_NEAR(st_.age, 2.25, 1e-12);
}

// Staleness (brief; HESSI-4.4-R1 1-Hz packets): no new packet for more than 5 s -> SPI_SAS = 0,
// counted once; a new packet restores it. Before the first packet SPI_SAS = 0.
TEST_F(HessiSunSas, StalePacketDropsSpi_HESSI_4_4_R1)
{
    hessi_sas_step(&st_, &p_, 1.5708, 0.0);
    EXPECT_EQ(st_.spi, 0u);
    EXPECT_EQ(st_.s[2], 0.0);
    x_[2] = 3;
    y_[2] = -4;
    hessi_sas_packet(&st_, x_, y_, 100.0, 102.5);
    hessi_sas_step(&st_, &p_, 1.5708, 107.5);  // exactly 5 s: still usable
    EXPECT_EQ(st_.spi, 1u);
    EXPECT_EQ(st_.stale, 0u);
    hessi_sas_step(&st_, &p_, 1.5708, 107.625);
    EXPECT_EQ(st_.spi, 0u);
    EXPECT_EQ(st_.stale, 1u);
    hessi_sas_step(&st_, &p_, 1.5708, 107.75);
    EXPECT_EQ(st_.spi, 0u);
    EXPECT_EQ(st_.n_stale, 1u);
    EXPECT_TRUE(AllFinite(st_.s, 3));
    hessi_sas_packet(&st_, x_, y_, 106.0, 108.5);
    hessi_sas_step(&st_, &p_, 1.5708, 108.5);
    EXPECT_EQ(st_.spi, 1u);
    EXPECT_EQ(st_.stale, 0u);
    EXPECT_EQ(st_.n_packets, 2u);
}

// DESIGN Sec 7 bad input, HESSI-4.4-R4: NaN/Inf Omega, t_now or SAS_DELAY -> SPI = 0, S held,
// counted; a packet with a NaN time is rejected; time running backwards is counted, never NaN.
TEST_F(HessiSunSas, BadInputCountedNoNaN_HESSI_4_4_R4)
{
    x_[0] = 64;
    y_[0] = 0;
    hessi_sas_packet(&st_, x_, y_, 0.0, 2.5);
    hessi_sas_step(&st_, &p_, 1.5708, 2.5);
    ASSERT_EQ(st_.spi, 1u);
    const double held[3] = {st_.s[0], st_.s[1], st_.s[2]};
    hessi_sas_step(&st_, &p_, kNan, 2.625);
    EXPECT_EQ(st_.spi, 0u);
    EXPECT_EQ(st_.n_bad_input, 1u);
    hessi_sas_step(&st_, &p_, 1.5708, kInf);
    EXPECT_EQ(st_.n_bad_input, 2u);
    p_.v[HESSI_P_SAS_DELAY] = kNan;
    hessi_sas_step(&st_, &p_, 1.5708, 2.75);
    EXPECT_EQ(st_.n_bad_input, 3u);
    EXPECT_EQ(st_.spi, 0u);
    for (int i = 0; i < 3; i++) {
        EXPECT_EQ(st_.s[i], held[i]);
    }
    p_.v[HESSI_P_SAS_DELAY] = 2.5;

    int8_t x2[8] = {1, 1, 1, 1, 1, 1, 1, 1};
    hessi_sas_packet(&st_, x2, x2, kNan, 3.5);
    EXPECT_EQ(st_.n_bad_input, 4u);
    EXPECT_EQ(st_.n_packets, 1u);
    EXPECT_EQ(st_.x[0], 64);  // previous packet kept
    hessi_sas_packet(&st_, nullptr, x2, 1.0, 3.5);
    EXPECT_EQ(st_.n_bad_input, 5u);

    hessi_sas_step(&st_, &p_, 1.5708, 1.0);  // 1.5 s before the read: dT unknown
    EXPECT_EQ(st_.n_bad_time, 1u);
    EXPECT_EQ(st_.spi, 0u);
    EXPECT_TRUE(AllFinite(st_.s, 3));
    hessi_sas_step(&st_, &p_, 1.5708, 2.5 - 0.01);  // same-cycle rounding: accepted as t_since = 0
    EXPECT_EQ(st_.n_bad_time, 1u);
    EXPECT_EQ(st_.spi, 1u);
    EXPECT_NEAR(st_.age, 2.5, 1e-12);
    hessi_sas_step(&st_, &p_, 1e300, 2.625);  // absurd rate: finite output
    EXPECT_TRUE(AllFinite(st_.s, 3));
    hessi_sas_step(nullptr, &p_, 1.0, 1.0);
    hessi_sas_step(&st_, nullptr, 1.0, 1.0);
    EXPECT_EQ(st_.spi, 0u);
}

// Seed Sec 4.4: the packet timing is a validated table (defaults 0.125 s and 5 s); a rejected load
// is counted and changes nothing.
TEST_F(HessiSunSas, TimingValidatedWhole_HESSI_4_4_R5)
{
    EXPECT_DOUBLE_EQ(st_.cfg.h_s, 0.125);
    EXPECT_DOUBLE_EQ(st_.cfg.stale_s, 5.0);
    EXPECT_EQ(hessi_sas_cfg_check(&st_.cfg), HESSI_SUN_OK);
    EXPECT_EQ(hessi_sas_cfg_check(nullptr), HESSI_SUN_EINVAL);
    hessi_sas_cfg_t c = st_.cfg;
    c.h_s = -0.125;
    EXPECT_EQ(hessi_sas_load(&st_, &c), HESSI_SUN_EINVAL);
    c = st_.cfg;
    c.stale_s = kNan;
    EXPECT_EQ(hessi_sas_load(&st_, &c), HESSI_SUN_EINVAL);
    EXPECT_EQ(st_.n_rejected_loads, 2u);
    EXPECT_DOUBLE_EQ(st_.cfg.h_s, 0.125);
    c = st_.cfg;
    c.stale_s = 1.0;  // valid: a packet read 1.5 s ago is now stale
    EXPECT_EQ(hessi_sas_load(&st_, &c), HESSI_SUN_OK);
    x_[0] = 10;
    y_[0] = 10;
    hessi_sas_packet(&st_, x_, y_, 100.0, 102.5);
    hessi_sas_step(&st_, &p_, 0.0, 104.0);
    EXPECT_EQ(st_.stale, 1u);
    EXPECT_EQ(st_.spi, 0u);
    hessi_sas_reset(&st_);
    EXPECT_EQ(st_.have, 0u);
    EXPECT_DOUBLE_EQ(st_.cfg.stale_s, 1.0);
}


}  // namespace
