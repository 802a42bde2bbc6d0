// Interface tests: the GRO simulator's sensor device models (sim/devices/gro_*) -> the bus frames of
// fsw/icd/gro.dbc (generated pack/unpack) -> the OBC sensor processing (fsw/gro/obc/sense, seed Sec 5.2.1).
// Each test checks the end-to-end agreement of one simulator encoder with its flight decoder. The expected
// value is always the physical truth handed to the simulator (rate, Sun direction, field, wheel speed, star
// direction), within the quantisation the DBC implies (its LSB from fsw/icd/gen/gro_icd_scales.h), never a
// number produced by the model. The flight modules' own tests (unit_tests/fsw/gro/obc/sense/) use hand
// calculations and closed forms only; these tests are the place where one model can meet the other.
// Requirements: GRO-5.2.1.1-R1, -R3; GRO-5.2.1.1.1-R1, -R6; GRO-5.2.1.2-R2, -R4..R6; GRO-5.2.1.3-R2, -R9,
// -R11; GRO-5.2.1.4-R1, -R4..R7; GRO-5.2.1.5-R3..R5; GRO-5.2.1.6-R2..R4, -R9.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdint>

#include "core/rng.hpp"
#include "devices/gro_fhst.hpp"
#include "devices/gro_fss.hpp"
#include "devices/gro_iru.hpp"
#include "devices/gro_tach.hpp"
#include "devices/gro_tam.hpp"
#include "gro/gro_fhst_frames.hpp"
#include "gro_icd.h"
#include "gro_icd_scales.h"

extern "C" {
#include "gro_fssproc.h"
#include "gro_gyro.h"
#include "gro_magproc.h"
#include "gro_staravg.h"
#include "gro_stardat.h"
#include "gro_tacpro.h"
}

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kArcsec = kPi / 648000.0;
constexpr double kGsfh = 0.8 * kArcsec;   // IRU high-rate LSB, seed Sec 1.2.1.2 (gro.dbc CM_ BO_ 256)
constexpr double kGsfl = 0.05 * kArcsec;  // IRU low-rate LSB
constexpr double kTanLsb = GRO_ICD_FSS_FSS_H1_ALPHA_SCALE;  // tan per count
constexpr double kTamLsbT = GRO_ICD_TAM1_TAM1_X_SCALE;      // T per count
constexpr double kKst = GRO_ICD_FHST1_FHST1_H_SCALE;        // rad per count
constexpr double kTtog = 1.0e4;                             // G per T (Table 5-2 TTOG)
constexpr double kXtde = 1.02228;                           // count per A m^2 (Table 5-2 XTDE)
constexpr double kIrwSi = 0.848035;                         // wheel inertia kg m^2 (seed line 3093, D-049)
const double kKwsSi = kIrwSi * (2.0 * kPi / 60.0) / 0.256;  // N m s per tach count per 256 ms (60 counts/rev)

// App. A.8 body -> tracker matrices (rows = tracker axes in body, D-054), written out here.
Eigen::Matrix3d FhstMount(int m)
{
    const double r = 1.0 / std::sqrt(2.0);
    Eigen::Matrix3d M;
    if (m == 0) {
        M << -r, -r, 0.0, 0.0, 0.0, 1.0, -r, r, 0.0;
    } else {
        M << -r, r, 0.0, 0.0, 0.0, -1.0, -r, -r, 0.0;
    }
    return M;
}

// Exact LOS in tracker axes for angles (phi = H, theta = V): (-tan theta, tan phi, 1)/|.|.
Eigen::Vector3d ExactLos(double phi, double theta)
{
    return Eigen::Vector3d(-std::tan(theta), std::tan(phi), 1.0).normalized();
}

gro_staravg_input_t StarFrame(int16_t h, int16_t v, uint8_t star, int16_t mag, int8_t temp)
{
    gro_staravg_input_t f{};
    f.h = h;
    f.v = v;
    f.star = star;
    f.mag = mag;
    f.temp = temp;
    return f;
}

}  // namespace

// FSS (was GroObcFss.EndToEndThroughSimulatorAndBus). GRO-5.2.1.2-R2, -R4..R6: simulator FSS device (noise 0)
// -> FSS frame packed and unpacked with the generated ICD code -> FSSPROC. The Sun is placed at alpha = 10 deg,
// beta = -5 deg in head 1 axes using the App. A.9.1 mounting written out here (rows X = +Y_B,
// Y = (-sin60, 0, cos60), Z = (cos60, 0, sin60)); expected TA = tan 10 deg, TB = tan(-5 deg) within half an LSB.
TEST(GroSensorChain, FssSimulatorBusFssproc)
{
    // Verifies: GRO-5.2.1.2-R2 GRO-5.2.1.2-R4 GRO-5.2.1.2-R5 GRO-5.2.1.2-R6
    sim::GroFssConfig cfg;
    for (auto &h : cfg.heads) {
        h.noise_sigma_alpha_rad = 0.0;
        h.noise_sigma_beta_rad = 0.0;
    }
    sim::GroFss dev(cfg, sim::Rng::stream(7, "gro.fss"));
    const double c60 = 0.5, s60 = std::sqrt(3.0) / 2.0;
    const double ta = std::tan(10.0 * kDeg), tb = std::tan(-5.0 * kDeg);
    // s_head = (ta, tb, 1)/|.|; s_body = M^T s_head
    const double n = std::sqrt(ta * ta + tb * tb + 1.0);
    const double sh[3] = {ta / n, tb / n, 1.0 / n};
    const Eigen::Vector3d sb(-s60 * sh[1] + c60 * sh[2], sh[0], c60 * sh[1] + s60 * sh[2]);
    const sim::GroFssSample smp = dev.sample(sb, false);
    ASSERT_EQ(smp.heads[0].present, 1u);

    gro_icd_fss_t m{};
    m.fss_h1_alpha = smp.heads[0].alpha_counts;
    m.fss_h1_beta = smp.heads[0].beta_counts;
    m.fss_h1_prs = smp.heads[0].present;
    m.fss_h2_alpha = smp.heads[1].alpha_counts;
    m.fss_h2_beta = smp.heads[1].beta_counts;
    m.fss_h2_prs = smp.heads[1].present;
    m.fss_on = smp.on;
    uint8_t buf[8] = {0};
    ASSERT_EQ(gro_icd_fss_pack(buf, &m, sizeof buf), 8);
    gro_icd_fss_t r{};
    ASSERT_EQ(gro_icd_fss_unpack(&r, buf, sizeof buf), 0);

    gro_fss_state_t s;
    gro_fss_init(&s);
    gro_fss_input_t in{};
    in.alpha[0] = r.fss_h1_alpha;
    in.beta[0] = r.fss_h1_beta;
    in.prs[0] = r.fss_h1_prs;
    in.alpha[1] = r.fss_h2_alpha;
    in.beta[1] = r.fss_h2_beta;
    in.prs[1] = r.fss_h2_prs;
    gro_fss_step(&s, &in, 0);
    ASSERT_EQ(s.sunprs, 1u);
    EXPECT_NEAR(s.ta, ta, 0.5 * kTanLsb + 1e-12);
    EXPECT_NEAR(s.tb, tb, 0.5 * kTanLsb + 1e-12);
    // HN = 1 follows head 2's own presence bit, whatever it is for this geometry.
    gro_fss_step(&s, &in, 1);
    EXPECT_EQ(s.sunprs, r.fss_h2_prs);
}

// IRU (was GroObcGyroE2E.SimulatorIruConstantRate). GRO-5.2.1.1-R1, -R3; GRO-5.2.1.1.1-R1, -R6: the simulator's
// IRU (noise off) at a constant rate, counters started near the wrap, one sample per 128-ms tick through the
// IRU_A / IRU_B frames, GYROD every 256 ms, GYROCOMP every 512 ms. After the filter settles, |W - w| <= 2 GSF /
// ACSINT on every cycle (w the true rate given to the simulator), wrap events included.
TEST(GroSensorChain, IruSimulatorGyrodGyrocomp)
{
    // Verifies: GRO-5.2.1.1-R1 GRO-5.2.1.1-R3 GRO-5.2.1.1.1-R1 GRO-5.2.1.1.1-R6
    sim::GroIruConfig cfg;
    cfg.angle_noise_rad_sqrt_s = 0.0;
    cfg.rate_random_walk_rad_s15 = 0.0;
    cfg.initial_counts = {65000, 65000, 500, 500, 65000, 65000};  // X, Z count up, Y down: all six wrap
    cfg.initial_low_range = {false, true, false};  // gyro 2 low: Y axis low rate, X/Z high
    sim::GroIru iru(cfg, sim::Rng::stream(7, "gro.iru"));
    const Eigen::Vector3d w_true(1e-3, -2e-4, 5e-4);
    gro_gyro_state_t s;
    gro_gyro_init(&s);
    ASSERT_EQ(gro_gyro_set_prefilter(&s, 1u), GRO_GYRO_OK);
    const double tol[3] = {2.0 * kGsfh / 0.512, 2.0 * kGsfl / 0.512, 2.0 * kGsfh / 0.512};
    uint32_t wraps_seen = 0;
    for (int tick = 0; tick < 400; ++tick) {
        const sim::GroIruSample o = iru.sample(w_true, 0.128);
        gro_icd_iru_a_t a{};
        gro_icd_iru_b_t b{};
        a.iru_ch1 = o.counts[0];
        a.iru_ch2 = o.counts[1];
        a.iru_ch3 = o.counts[2];
        a.iru_ch4 = o.counts[3];
        b.iru_ch5 = o.counts[4];
        b.iru_ch6 = o.counts[5];
        b.iru_low_g1 = o.low_range[0];
        b.iru_low_g2 = o.low_range[1];
        b.iru_low_g3 = o.low_range[2];
        b.iru_pwr_g1 = o.power[0];
        b.iru_pwr_g2 = o.power[1];
        b.iru_pwr_g3 = o.power[2];
        b.iru_valid = o.valid;
        uint8_t fa[8] = {0}, fb[8] = {0};
        ASSERT_EQ(gro_icd_iru_a_pack(fa, &a, sizeof fa), 8);
        ASSERT_EQ(gro_icd_iru_b_pack(fb, &b, sizeof fb), 8);
        gro_icd_iru_a_t ra{};
        gro_icd_iru_b_t rb{};
        ASSERT_EQ(gro_icd_iru_a_unpack(&ra, fa, sizeof fa), 0);
        ASSERT_EQ(gro_icd_iru_b_unpack(&rb, fb, sizeof fb), 0);
        gro_iru_sample_t smp{};
        const uint16_t ch[6] = {ra.iru_ch1, ra.iru_ch2, ra.iru_ch3, ra.iru_ch4, rb.iru_ch5, rb.iru_ch6};
        for (int c = 0; c < 6; ++c) smp.ng[c / 2][c % 2] = ch[c];
        smp.low_range[0] = rb.iru_low_g1;
        smp.low_range[1] = rb.iru_low_g2;
        smp.low_range[2] = rb.iru_low_g3;
        smp.power[0] = rb.iru_pwr_g1;
        smp.power[1] = rb.iru_pwr_g2;
        smp.power[2] = rb.iru_pwr_g3;
        smp.valid = rb.iru_valid;
        gro_gyro_sample(&s, &smp);
        if (tick % 2 == 1) gro_gyrod(&s);
        if (tick % 4 == 3) {
            gro_gyrocomp(&s, 512u);
            if (tick > 4 * 60) {
                for (int i = 0; i < 3; ++i) ASSERT_NEAR(s.w[i], w_true(i), tol[i]) << "tick " << tick;
            }
        }
        wraps_seen = s.n_wraps;
    }
    EXPECT_GE(wraps_seen, 6u);  // every channel wrapped at least once (ZB, 264 counts/tick, twice)
    EXPECT_EQ(s.n_dng_implausible, 0u);
}

// TAM (was GroObcMag.ClosedLoopWithSimulatorTam). GRO-5.2.1.5-R3..R5: the simulator's TAM (noise off) with its
// default coupling from the Table 5-2 KB (C = -KB sign convention) and a residual bias; BB = -bias. TAM1 and the
// measured dipoles through the TAM1 / MTA_DPM frames. BE recovers the true field given to the simulator to within
// the count quantisation (half an LSB = 1.66e-4 G per axis).
TEST(GroSensorChain, TamSimulatorMagproc)
{
    // Verifies: GRO-5.2.1.5-R3 GRO-5.2.1.5-R4 GRO-5.2.1.5-R5
    sim::GroTamConfig cfg;
    const Eigen::Vector3d bias_T(3e-7, -2e-7, 1e-7);
    for (auto &u : cfg.units) {
        u.noise_sigma_T = 0.0;
        u.bias_T = bias_T;
    }
    sim::GroTam tam(cfg, sim::Rng::stream(11, "gro.tam"));
    gro_magproc_state_t s;
    gro_magproc_init(&s);
    gro_magproc_cfg_t c = GRO_MAGPROC_CFG_DEFAULT;
    for (int i = 0; i < 3; ++i) c.bb[i] = -bias_T(i) * kTtog;
    ASSERT_EQ(gro_magproc_load(&s, &c), GRO_MAGPROC_OK);
    const Eigen::Vector3d B_T(2.1e-5, -1.3e-5, 3.4e-5);
    const Eigen::Vector3d dipole_counts(1500.0, -800.0, 2000.0);
    const Eigen::Vector3d dipole_Am2 = dipole_counts / kXtde;
    const sim::GroTamSample o = tam.sample(B_T, dipole_Am2);

    gro_icd_tam1_t t{};
    t.tam1_x = o.units[0].counts[0];
    t.tam1_y = o.units[0].counts[1];
    t.tam1_z = o.units[0].counts[2];
    t.tam1_on = o.units[0].on;
    t.tam1_sat_x = o.units[0].saturated[0];
    t.tam1_sat_y = o.units[0].saturated[1];
    t.tam1_sat_z = o.units[0].saturated[2];
    gro_icd_mta_dpm_t d{};
    d.dpm_x = static_cast<int16_t>(dipole_counts(0));
    d.dpm_y = static_cast<int16_t>(dipole_counts(1));
    d.dpm_z = static_cast<int16_t>(dipole_counts(2));
    d.dpm_tde_side = GRO_MAGFIG_A;
    uint8_t ft[8] = {0}, fd[8] = {0};
    ASSERT_EQ(gro_icd_tam1_pack(ft, &t, sizeof ft), 8);
    ASSERT_EQ(gro_icd_mta_dpm_pack(fd, &d, sizeof fd), 8);
    gro_icd_tam1_t rt{};
    gro_icd_mta_dpm_t rd{};
    ASSERT_EQ(gro_icd_tam1_unpack(&rt, ft, sizeof ft), 0);
    ASSERT_EQ(gro_icd_mta_dpm_unpack(&rd, fd, sizeof fd), 0);

    gro_mag_input_t in{};
    in.tam[0][0] = rt.tam1_x;
    in.tam[0][1] = rt.tam1_y;
    in.tam[0][2] = rt.tam1_z;
    in.tam_sat[0][0] = rt.tam1_sat_x;
    in.tam_sat[0][1] = rt.tam1_sat_y;
    in.tam_sat[0][2] = rt.tam1_sat_z;
    in.tam_on[0] = rt.tam1_on;
    in.tam_fresh[0] = 1u;
    in.dpm[0] = rd.dpm_x;
    in.dpm[1] = rd.dpm_y;
    in.dpm[2] = rd.dpm_z;
    in.dpm_side = rd.dpm_tde_side;
    in.dpm_fresh = 1u;
    gro_magproc_step(&s, &in);
    ASSERT_EQ(s.be_valid, 1u);
    // Without compensation the torquer field is large: check the test would fail uncompensated.
    const Eigen::Vector3d raw = Eigen::Vector3d(s.b[0], s.b[1], s.b[2]);
    EXPECT_GT((raw - B_T * kTtog).norm(), 0.05);
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(s.be[i], B_T(i) * kTtog, 0.5 * std::fabs(kTamLsbT) * kTtog + 1e-9) << "axis " << i;
    }
}

// Tach (was GroObcTach.SimulatorTachMomentum). GRO-5.2.1.4-R1, R4..R7: the simulator's tach at constant wheel
// speeds (including 6000 rpm and reversed wheels, with many register wraps) through the TACH frame, TACPRO every
// 256 ms: HW = I_rw w (w the wheel speed given to the simulator) within one count of KWS on every cycle, and
// exactly on average (the count carry telescopes).
TEST(GroSensorChain, TachSimulatorTacpro)
{
    // Verifies: GRO-5.2.1.4-R1 GRO-5.2.1.4-R4 GRO-5.2.1.4-R5 GRO-5.2.1.4-R6 GRO-5.2.1.4-R7
    sim::GroTachConfig cfg;
    cfg.initial_counts = {4000, 10, 2048, 0};
    sim::GroTach tach(cfg, sim::Rng::stream(3, "gro.tach"));
    const Eigen::Vector4d w(300.0, -300.0, 6000.0 * 2.0 * kPi / 60.0, -123.4);  // rad/s
    gro_tacpro_state_t s;
    gro_tacpro_init(&s);
    Eigen::Vector4d sum = Eigen::Vector4d::Zero();
    const int n = 500;
    for (int k = 0; k <= n; ++k) {
        const sim::GroTachSample o = tach.sample(w, 0.256);
        gro_icd_tach_t f{};
        f.tach1_count = o.counts[0];
        f.tach2_count = o.counts[1];
        f.tach3_count = o.counts[2];
        f.tach4_count = o.counts[3];
        f.tach1_rwon = o.rw_on[0];
        f.tach2_rwon = o.rw_on[1];
        f.tach3_rwon = o.rw_on[2];
        f.tach4_rwon = o.rw_on[3];
        uint8_t buf[8] = {0};
        ASSERT_EQ(gro_icd_tach_pack(buf, &f, sizeof buf), 8);
        gro_icd_tach_t r{};
        ASSERT_EQ(gro_icd_tach_unpack(&r, buf, sizeof buf), 0);
        gro_tach_input_t in{};
        const uint16_t cnt[4] = {r.tach1_count, r.tach2_count, r.tach3_count, r.tach4_count};
        const uint8_t on[4] = {r.tach1_rwon, r.tach2_rwon, r.tach3_rwon, r.tach4_rwon};
        for (int i = 0; i < 4; ++i) {
            in.count[i] = cnt[i];
            in.rw_on[i] = on[i];
        }
        in.fresh = 1u;
        gro_tacpro_step(&s, &in);
        if (k == 0) continue;  // MINIT cycle
        for (int i = 0; i < 4; ++i) {
            ASSERT_EQ(s.hw_valid[i], 1u);
            ASSERT_NEAR(s.hw_nms[i], kIrwSi * w(i), kKwsSi * 1.0000001) << "wheel " << i << " k " << k;
            sum(i) += s.hw_nms[i];
        }
    }
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(sum(i) / n, kIrwSi * w(i), 2.0 * kKwsSi / n);
    // 6000 rpm = 1536 counts per 256 ms: inside the 2047 window and the 1600 plausibility limit.
    EXPECT_EQ(std::abs(s.nw[2]), 1536);
    EXPECT_GT(s.n_rollover, 100u);
    EXPECT_EQ(s.n_implausible, 0u);
}

// FHST mountings (was the simulator half of GroObcStar.DefaultAxesMatchSimulatorMountings_R11).
// GRO-5.2.1.3-R2, R11: the STARDAT default axes XT, YT, ZT equal the simulator's App. A mountings (the two must
// not drift), and both equal the App. A.8 matrices written out here.
TEST(GroSensorChain, FhstMountingsMatchStardatDefaults)
{
    // Verifies: GRO-5.2.1.3-R2 GRO-5.2.1.3-R11
    gro_stardat_cfg_t c;
    gro_stardat_cfg_default(&c);
    for (int m = 0; m < 2; ++m) {
        const Eigen::Matrix3d M = sim::fhst::gro_fhst_mounting(m + 1);
        EXPECT_LT((M - FhstMount(m)).norm(), 1e-15);
        for (int i = 0; i < 3; ++i) {
            EXPECT_NEAR(c.xt[m][i], M(0, i), 1e-15);
            EXPECT_NEAR(c.yt[m][i], M(1, i), 1e-15);
            EXPECT_NEAR(c.zt[m][i], M(2, i), 1e-15);
        }
    }
}

// FHST (was GroObcStar.EndToEndSimulatorBusStaravgStardat, T-FHST-E2E). GRO-5.2.1.6-R2..R4, R9, GRO-5.2.1.3-R2,
// R9, R11: a star at a known body direction -> the simulator's tracker encoding (sim::fhst::tracker_angles /
// angle_counts, FHSTn frame through the generated ICD code) -> STARAVG (4 cycles) -> STARDAT with the averaged
// counts -> LOS rotated to body by XT, YT, ZT. With the identity calibration the body direction given to the
// simulator is reproduced to the count quantisation: each axis within half a count, so the angle error
// <= sqrt(2)/2 KST = 2.4e-5 rad.
TEST(GroSensorChain, FhstSimulatorBusStaravgStardat)
{
    // Verifies: GRO-5.2.1.6-R2 GRO-5.2.1.6-R3 GRO-5.2.1.6-R4 GRO-5.2.1.6-R9 GRO-5.2.1.3-R2 GRO-5.2.1.3-R9 GRO-5.2.1.3-R11
    const double dirs[][2] = {{1.0, -2.0}, {-3.5, 3.0}, {0.0, 0.0}};
    for (int unit = 1; unit <= 2; ++unit) {
        for (const auto &d : dirs) {
            const Eigen::Vector3d s_b = FhstMount(unit - 1).transpose() * ExactLos(d[0] * kDeg, d[1] * kDeg);
            const Eigen::Vector2d hv = sim::fhst::tracker_angles(sim::fhst::gro_fhst_mounting(unit) * s_b);
            sim::fhst::FhstSample smp;
            smp.h = sim::fhst::angle_counts(hv.x());
            smp.v = sim::fhst::angle_counts(hv.y());
            smp.mag = 312;
            smp.star_present = true;
            smp.track = true;
            smp.power = true;
            smp.shutter_open = true;
            smp.temperature_C = 21;
            const sim::CanFrame f = sim::fhst::encode_fhst_frame(unit, smp);
            gro_staravg_input_t fr{};
            if (unit == 1) {
                gro_icd_fhst1_t r{};
                ASSERT_EQ(gro_icd_fhst1_unpack(&r, f.data, f.dlc), 0);
                fr = StarFrame(r.fhst1_h, r.fhst1_v, r.fhst1_star, r.fhst1_mag, r.fhst1_temp);
            } else {
                gro_icd_fhst2_t r{};
                ASSERT_EQ(gro_icd_fhst2_unpack(&r, f.data, f.dlc), 0);
                fr = StarFrame(r.fhst2_h, r.fhst2_v, r.fhst2_star, r.fhst2_mag, r.fhst2_temp);
            }
            gro_staravg_state_t avg;
            gro_staravg_init(&avg);
            for (uint32_t k = 0; k < 4; ++k) {
                gro_staravg_input_t in[2] = {StarFrame(0, 0, 0, 250, 20), StarFrame(0, 0, 0, 250, 20)};
                in[unit - 1] = fr;
                gro_staravg_step(&avg, in, k);
            }
            const gro_staravg_unit_t &u = avg.u[unit - 1];
            ASSERT_EQ(u.ivasd, 1u);
            EXPECT_EQ(u.fhm, 312);
            EXPECT_EQ(u.fht, 21);

            gro_stardat_state_t sd;
            gro_stardat_init(&sd);
            gro_stardat_input_t in{};
            const unsigned m = static_cast<unsigned>(unit - 1);
            in.h[m] = u.fhha;
            in.v[m] = u.fhva;
            in.ts[m] = u.fht;
            in.is[m] = u.fhm;
            gro_stardat_step(&sd, &in, m);
            ASSERT_EQ(sd.valid, 1u);
            const Eigen::Vector3d xt(sd.xt[0], sd.xt[1], sd.xt[2]), yt(sd.yt[0], sd.yt[1], sd.yt[2]),
                zt(sd.zt[0], sd.zt[1], sd.zt[2]);
            const Eigen::Vector3d b = sd.xsc * xt + sd.ysc * yt + sd.zsc * zt;
            const double ang = std::atan2(b.cross(s_b).norm(), b.dot(s_b));
            EXPECT_LE(ang, 1.01 * 0.5 * std::sqrt(2.0) * kKst) << unit << " " << d[0] << " " << d[1];
            EXPECT_EQ(sd.is, 312.0);
        }
    }
}
