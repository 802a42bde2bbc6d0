// GRO fixed-head star trackers (sim/devices/gro_fhst.hpp) and the shipped BSC5 catalogue (data/stars/).
// Seed 000 Sec 4.2.4.4, Sec 1.2.1, Sec 2.2.2, App. A.8; digest B sec 6.4 (V-FHST-1..6), digest I K17/K19.
// Expected values are hand calculations from the seed's geometry (App. A matrices, STARDAT's LOS
// (-tan V, tan H, 1)/|.|, Eq 2-11), written out below, or independent computations in the test itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

#include "core/attitude.hpp"
#include "core/rng.hpp"
#include "devices/gro_fhst.hpp"

namespace {

namespace fh = sim::fhst;
constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kKst = 3.3937e-5;  // DBC factor of FHSTn_H/V
constexpr double kArcsec = kDeg / 3600.0;
constexpr double kDt = 0.256;  // FHST frame period (digest I: every 256 ms)

// Eq 2-11, written independently of the code under test.
Eigen::Vector3d radec(double ra_deg, double dec_deg) {
  return Eigen::Vector3d(std::cos(dec_deg * kDeg) * std::cos(ra_deg * kDeg),
                         std::cos(dec_deg * kDeg) * std::sin(ra_deg * kDeg), std::sin(dec_deg * kDeg));
}

// App. A.8.1 by hand: rows X_T1, Y_T1, Z_T1 in body.
Eigen::Matrix3d m_fhst1() {
  const double r = std::sqrt(0.5);
  Eigen::Matrix3d m;
  m << -r, -r, 0, 0, 0, 1, -r, r, 0;
  return m;
}

// STARDAT (seed Sec 5, lines 3040-3046): LOS in tracker axes of horizontal angle H, vertical angle V.
Eigen::Vector3d stardat_los(double h_rad, double v_rad) {
  return Eigen::Vector3d(-std::tan(v_rad), std::tan(h_rad), 1.0).normalized();
}

// Catalogue entry that FHST1 sees at (H, V) when body = GCI (q_ib = identity).
fh::Star star_at_fhst1(int hr, double h_deg, double v_deg, double vmag) {
  const Eigen::Vector3d u = m_fhst1().transpose() * stardat_los(h_deg * kDeg, v_deg * kDeg);
  double ra = std::atan2(u.y(), u.x()) / kDeg;
  if (ra < 0) ra += 360.0;
  return fh::Star{hr, ra, std::asin(u.z()) / kDeg, vmag};
}

const fh::StarCatalog& bsc() {
  static const fh::StarCatalog c = fh::StarCatalog::load_default();
  return c;
}

// Noise-free tracker with immediate acquisition (the seed's Sec 4 model, no raster).
fh::FhstConfig exact_config(int unit) {
  fh::FhstConfig c = fh::gro_fhst_config(unit);
  c.noise_sigma_rad = 0.0;
  c.tfov_frame_s = 0.0;
  c.rfov_frame_s = 0.0;
  return c;
}

fh::FhstSample step(fh::StarTracker& t, const fh::FhstInputs& in, sim::Rng& rng, int n = 1) {
  fh::FhstSample s;
  for (int i = 0; i < n; ++i) s = t.update(kDt, in, rng);
  return s;
}

}  // namespace

// GRO-2.2.2.2-R1 (catalogue RA/Dec -> GCI unit vector, Eq 2-11): the shipped catalogue is BSC5 to V 6.0.
TEST(GroFhst, CatalogueIsBsc5ToSixthMagnitude) {
  const fh::StarCatalog& c = bsc();
  ASSERT_EQ(c.size(), 5080u);  // BSC5 stars with V <= 6.00 (data/stars/README.md)
  for (std::size_t i = 1; i < c.size(); ++i) ASSERT_LE(c.star(i - 1).vmag, c.star(i).vmag) << i;
  EXPECT_LE(c.star(c.size() - 1).vmag, 6.0);
  // Sirius first (task values RA 101.287, Dec -16.716, V -1.46), Canopus second (HR 2326, V -0.72).
  EXPECT_EQ(c.star(0).hr, 2491);
  EXPECT_NEAR(c.star(0).ra_deg, 101.287, 1e-3);
  EXPECT_NEAR(c.star(0).dec_deg, -16.716, 1e-3);
  EXPECT_DOUBLE_EQ(c.star(0).vmag, -1.46);
  EXPECT_EQ(c.star(1).hr, 2326);
  EXPECT_DOUBLE_EQ(c.star(1).vmag, -0.72);
  EXPECT_EQ(c.find_hr(2491), 0);
  EXPECT_EQ(c.find_hr(-5), -1);
  for (std::size_t i : {std::size_t{0}, std::size_t{17}, std::size_t{5079}}) {
    const Eigen::Vector3d u = radec(c.star(i).ra_deg, c.star(i).dec_deg);
    EXPECT_LT((c.unit(i) - u).norm(), 1e-14);
  }
}

// GRO-4.2.4.4-R2: the cone scan returns exactly the stars within the half-angle (independent: haversine).
TEST(GroFhst, ConeQueryMatchesHaversineDistance) {
  const fh::StarCatalog& c = bsc();
  const double ra0 = 101.2875 * kDeg, dec0 = -16.7161 * kDeg, half = 5.0 * kDeg;
  std::vector<int> want;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const double ra = c.star(i).ra_deg * kDeg, dec = c.star(i).dec_deg * kDeg;
    const double a = std::pow(std::sin(0.5 * (dec - dec0)), 2) +
                     std::cos(dec) * std::cos(dec0) * std::pow(std::sin(0.5 * (ra - ra0)), 2);
    if (2.0 * std::asin(std::sqrt(a)) <= half) want.push_back(static_cast<int>(i));
  }
  std::vector<int> got;
  c.query_cone(radec(101.2875, -16.7161), half, got);
  EXPECT_EQ(got, want);
  EXPECT_GE(got.size(), 5u);
}

// GRO-A-R1, GRO-1.2.1-R1 (two FHSTs): App. A.8 mountings; boresights 90 deg apart, each 45 deg from -X_B.
TEST(GroFhst, MountingsFollowAppendixA) {
  const Eigen::Matrix3d m1 = fh::gro_fhst_mounting(1), m2 = fh::gro_fhst_mounting(2);
  EXPECT_LT((m1 - m_fhst1()).norm(), 1e-15);
  const double r = std::sqrt(0.5);
  Eigen::Matrix3d m2_hand;
  m2_hand << -r, r, 0, 0, 0, -1, -r, -r, 0;
  EXPECT_LT((m2 - m2_hand).norm(), 1e-15);
  for (const Eigen::Matrix3d& m : {m1, m2}) {
    EXPECT_LT((m * m.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-15);
    EXPECT_NEAR(m.determinant(), 1.0, 1e-15);
    EXPECT_NEAR(std::acos(m.row(2).dot(Eigen::RowVector3d(-1, 0, 0))), 45.0 * kDeg, 1e-12);
  }
  EXPECT_NEAR(std::acos(m1.row(2).dot(m2.row(2))), 90.0 * kDeg, 1e-12);
  EXPECT_GT(m1.row(2).y(), 0.0);  // FHST1 toward +Y_B
  EXPECT_THROW(fh::gro_fhst_mounting(3), std::invalid_argument);

  // V-FHST-1 for both units, body = GCI: FHST1 boresight = RA 135 deg, FHST2 = RA 225 deg (Dec 0).
  const fh::StarCatalog cat(std::vector<fh::Star>{{1, 225.0, 0.0, 2.0}});
  fh::StarTracker t1(exact_config(1), cat), t2(exact_config(2), cat);
  sim::Rng rng(1);
  const fh::FhstInputs in;
  const fh::FhstSample a = step(t1, in, rng, 2), b = step(t2, in, rng, 2);
  EXPECT_FALSE(a.track);
  ASSERT_TRUE(b.track);
  EXPECT_EQ(b.h, 0);
  EXPECT_EQ(b.v, 0);
}

// GRO-4.2.4.4-R3, R4: a star at RA 136 deg, Dec 0.5 deg seen by FHST1 with body = GCI.
// By hand: z_T = cos(0.5) cos(1), x_T = cos(0.5) sin(1), y_T = sin(0.5) (deg), so
//   H = atan(tan 0.5 / cos 1) = 0.50008 deg = 257.18 counts -> 257,  V = atan2(-x_T, z_T) = -1 deg = -514.29 -> -514.
TEST(GroFhst, KnownOffsetGivesHandComputedCounts) {
  const fh::StarCatalog cat(std::vector<fh::Star>{{7, 136.0, 0.5, 2.0}});
  fh::StarTracker t(exact_config(1), cat);
  sim::Rng rng(2);
  const fh::FhstInputs in;
  const fh::FhstSample s0 = t.update(kDt, in, rng);  // acquisition (search output)
  EXPECT_FALSE(s0.star_present);
  EXPECT_FALSE(s0.track);
  EXPECT_EQ(s0.mag, 0);
  const fh::FhstSample s = t.update(kDt, in, rng);
  ASSERT_TRUE(s.track);
  EXPECT_TRUE(s.star_present);
  EXPECT_EQ(s.h, 257);
  EXPECT_EQ(s.v, -514);
  EXPECT_EQ(s.mag, 200);  // V 2.00 in 0.01 mag
  EXPECT_NEAR(s.h_true_rad, std::atan(std::tan(0.5 * kDeg) / std::cos(1.0 * kDeg)), 1e-12);
  EXPECT_NEAR(s.v_true_rad, -1.0 * kDeg, 1e-12);
  EXPECT_EQ(s.star_hr, 7);
  EXPECT_TRUE(s.power);
  EXPECT_TRUE(s.shutter_open);
  EXPECT_FALSE(s.occulted);
  EXPECT_EQ(s.temperature_C, 20);
}

// GRO-4.2.4.4-R3, R4 with the real catalogue: the attitude puts Sirius at H = +2.0 deg, V = -1.5 deg in FHST1.
// By hand: 2.0 deg = 0.0349066 rad / 3.3937e-5 = 1028.57 -> 1029; -1.5 deg -> -771.43 -> -771; V -1.46 -> -146.
TEST(GroFhst, SiriusAtKnownOffset) {
  const fh::StarCatalog& c = bsc();
  const Eigen::Vector3d u_sirius = radec(c.star(0).ra_deg, c.star(0).dec_deg);
  const Eigen::Vector3d u_body = m_fhst1().transpose() * stardat_los(2.0 * kDeg, -1.5 * kDeg);
  fh::FhstInputs in;
  in.q_ib = Eigen::Quaterniond::FromTwoVectors(u_body, u_sirius);  // v_I = q_ib v_B
  ASSERT_LT((in.q_ib * u_body - u_sirius).norm(), 1e-14);
  fh::StarTracker t(exact_config(1), c);
  sim::Rng rng(3);
  const fh::FhstSample s = step(t, in, rng, 2);
  ASSERT_TRUE(s.track);
  EXPECT_EQ(s.star_hr, 2491);
  EXPECT_EQ(s.h, 1029);
  EXPECT_EQ(s.v, -771);
  EXPECT_EQ(s.mag, -146);
  EXPECT_GT(t.last_candidates(), 0u);
}

// GRO-1.2.1.1-R1 (TFOV 8 x 8 deg), GRO-4.2.4.4-R2: V = -4.01 deg is outside, -3.99 deg inside. By hand -3.99 deg =
// -2052.0 counts, clamped to the 12-bit limit -2047. H = 4.01 deg (Dec 4.01 deg on the boresight meridian) is outside.
TEST(GroFhst, StarJustOutsideTfovIsNotTracked) {
  sim::Rng rng(4);
  const fh::FhstInputs in;
  {
    const fh::StarCatalog cat(std::vector<fh::Star>{{1, 139.01, 0.0, 1.0}, {2, 135.0, 4.01, 1.0}});
    fh::StarTracker t(exact_config(1), cat);
    const fh::FhstSample s = step(t, in, rng, 4);
    EXPECT_FALSE(s.track);
    EXPECT_EQ(t.state(), fh::State::kSearch);
  }
  {
    const fh::StarCatalog cat(std::vector<fh::Star>{{1, 138.99, 0.0, 1.0}});
    fh::StarTracker t(exact_config(1), cat);
    const fh::FhstSample s = step(t, in, rng, 2);
    ASSERT_TRUE(s.track);
    EXPECT_NEAR(s.v_true_rad, -3.99 * kDeg, 1e-12);
    EXPECT_EQ(s.v, -2047);
    EXPECT_EQ(s.h, 0);
  }
}

// GRO-1.2.1.1-R1 (4 thresholds; track breaks when the star falls below the commanded threshold), App. D SCnTHRES:
// 3 = 3rd magnitude rejects V 3.6, 2 = 4th magnitude accepts it; the sensor limit 5.7 (Sec 1.2.1) rejects V 5.85
// even at threshold 0 (6th magnitude).
TEST(GroFhst, ThresholdRejectsFainterStar) {
  const fh::StarCatalog cat(std::vector<fh::Star>{star_at_fhst1(1, 0.5, 0.5, 3.6), star_at_fhst1(2, -1.0, 1.0, 5.85)});
  fh::StarTracker t(exact_config(1), cat);
  sim::Rng rng(5);
  const fh::FhstInputs in;
  fh::FhstCommand cmd;
  cmd.threshold = 3;
  t.command(cmd);
  fh::FhstSample s = step(t, in, rng, 4);
  EXPECT_FALSE(s.track);
  EXPECT_EQ(s.threshold, 3);
  cmd.threshold = 2;
  t.command(cmd);
  s = step(t, in, rng, 2);
  ASSERT_TRUE(s.track);
  EXPECT_EQ(s.star_hr, 1);
  EXPECT_EQ(s.mag, 360);
  cmd.threshold = 3;  // threshold raised while tracking: the star falls below it
  t.command(cmd);
  s = step(t, in, rng, 1);
  EXPECT_FALSE(s.track);
  EXPECT_FALSE(s.star_present);
  cmd.threshold = 0;  // only the V 3.6 star comes back: V 5.85 is beyond the 5.7 limit
  t.command(cmd);
  s = step(t, in, rng, 2);
  ASSERT_TRUE(s.track);
  EXPECT_EQ(s.star_hr, 1);
  const fh::StarCatalog faint(std::vector<fh::Star>{star_at_fhst1(2, -1.0, 1.0, 5.85)});
  fh::StarTracker tf(exact_config(1), faint);
  EXPECT_FALSE(step(tf, in, rng, 3).track);
}

// GRO-4.2.4.4-R4 (V-FHST-5): with two stars in the field the first catalogue entry wins, whatever its brightness.
TEST(GroFhst, FirstCatalogueEntryWins) {
  const fh::StarCatalog cat(std::vector<fh::Star>{star_at_fhst1(10, 1.0, 1.0, 2.5), star_at_fhst1(11, -1.0, -1.0, 1.0)});
  fh::StarTracker t(exact_config(1), cat);
  sim::Rng rng(6);
  const fh::FhstSample s = step(t, fh::FhstInputs{}, rng, 2);
  ASSERT_TRUE(s.track);
  EXPECT_EQ(s.star_hr, 10);
}

// GRO-1.2.1.1-R1 (search / offset modes, break track, tracked throughout the TFOV, reduced scan resumes at the
// original RFOV position), GRO-4.2.4.4-R3/R4 (RFOV rectangle). Raster timing by hand, dt = 0.256 s:
//   TFOV (10 s, V +4..-4 deg): depth d = (4 - V)/8; swept in update k = floor(d / 0.0256) + 1.
//     A at V = +2: d = 0.25 -> k = 10.   B at V = -1: d = 0.625 -> k = 25. So A is acquired first.
//   RFOV centred on B (H 2, V -1 deg = 1029, -514 counts; V range -0.25..-1.75 deg, 1.5 s frame): d = 0.5,
//     0.5 / (0.256/1.5) = 2.93 -> acquired in update 3 after the break-track pulse (0.77 s <= 1.5 s).
TEST(GroFhst, BreakTrackThenSearchAcquiresStarInCommandedRfov) {
  const fh::StarCatalog cat(std::vector<fh::Star>{star_at_fhst1(1, -2.0, 2.0, 1.0), star_at_fhst1(2, 2.0, -1.0, 3.0)});
  fh::FhstConfig cfg = fh::gro_fhst_config(1);
  cfg.noise_sigma_rad = 0.0;
  fh::StarTracker t(cfg, cat);
  sim::Rng rng(7);
  fh::FhstInputs in;
  for (int k = 1; k <= 9; ++k) {
    t.update(kDt, in, rng);
    ASSERT_EQ(t.tracked_index(), -1) << k;
  }
  t.update(kDt, in, rng);  // update 10
  EXPECT_EQ(t.tracked_index(), 0);
  fh::FhstSample s = t.update(kDt, in, rng);
  ASSERT_TRUE(s.track);
  EXPECT_EQ(s.star_hr, 1);

  fh::FhstCommand cmd;
  cmd.seq = 1;
  cmd.break_track = true;
  cmd.offset_mode = true;
  cmd.rfov_h = 1029;
  cmd.rfov_v = -514;
  t.command(cmd);
  EXPECT_EQ(t.state(), fh::State::kSearch);
  for (int k = 1; k <= 2; ++k) {
    s = t.update(kDt, in, rng);
    EXPECT_FALSE(s.track) << k;
    EXPECT_TRUE(s.offset);
    EXPECT_EQ(t.tracked_index(), -1) << k;
  }
  t.update(kDt, in, rng);  // update 3
  EXPECT_EQ(t.tracked_index(), 1);
  s = t.update(kDt, in, rng);
  ASSERT_TRUE(s.track);
  EXPECT_EQ(s.star_hr, 2);
  EXPECT_EQ(s.h, 1029);  // 2 deg
  EXPECT_EQ(s.v, -514);  // -1 deg

  // Acquired in the RFOV, tracked over the whole TFOV: turn the body about Y_T1 (= +Z_B) so B moves to V = -3 deg.
  // Turning the body by theta about Y_T turns the fixed star by phi = -theta in tracker axes; with x = -rho sin V,
  // z = rho cos V that gives x' = x cos phi + z sin phi = -rho sin(V - phi), z' = rho cos(V - phi): V' = V + theta.
  cmd.break_track = true;  // same seq: no new pulse
  t.command(cmd);
  in.q_ib = sim::quat_from_axis_angle(m_fhst1().row(1).transpose(), -2.0 * kDeg);
  s = t.update(kDt, in, rng);
  ASSERT_TRUE(s.track);
  EXPECT_EQ(s.star_hr, 2);
  EXPECT_NEAR(s.v_true_rad, -3.0 * kDeg, 0.01 * kDeg);
  // A new pulse: the reduced scan restarts at the commanded RFOV, where no star is now; B (V = -3) is not taken.
  cmd.seq = 2;
  t.command(cmd);
  for (int k = 0; k < 12; ++k) {
    s = t.update(kDt, in, rng);
    EXPECT_FALSE(s.track) << k;
  }
  EXPECT_EQ(s.mag, 0);
}

// GRO-4.2.4.4-R3, GRO-1.2.1-R1 (accuracy 10 arcsec 1 sigma): the measured H, V scatter is 10 arcsec within 10 %
// (7 arcsec quantisation adds LSB^2/12 in variance: sqrt(10^2 + 7^2/12) = 10.2 arcsec expected).
TEST(GroFhst, NoiseSigmaIsTenArcsec) {
  const fh::StarCatalog cat(std::vector<fh::Star>{star_at_fhst1(1, 0.7, -1.3, 2.0)});
  fh::FhstConfig cfg = fh::gro_fhst_config(1);
  cfg.tfov_frame_s = 0.0;
  fh::StarTracker t(cfg, cat);
  sim::Rng rng(8);
  const fh::FhstInputs in;
  step(t, in, rng, 1);
  const int n = 4000;
  double sh = 0, sv = 0, sh2 = 0, sv2 = 0;
  for (int i = 0; i < n; ++i) {
    const fh::FhstSample s = t.update(kDt, in, rng);
    ASSERT_TRUE(s.track);
    const double eh = (s.h * kKst - 0.7 * kDeg) / kArcsec, ev = (s.v * kKst + 1.3 * kDeg) / kArcsec;
    sh += eh, sv += ev, sh2 += eh * eh, sv2 += ev * ev;
  }
  const double mh = sh / n, mv = sv / n;
  const double sig_h = std::sqrt(sh2 / n - mh * mh), sig_v = std::sqrt(sv2 / n - mv * mv);
  std::cout << "[ FHST     ] noise over " << n << " samples: sigma H " << sig_h << " arcsec, V " << sig_v
            << " arcsec; mean H " << mh << ", V " << mv << " arcsec\n";
  EXPECT_NEAR(sig_h, 10.0, 1.0);
  EXPECT_NEAR(sig_v, 10.0, 1.0);
  // Mean error: the star's own quantisation offset (< 3.5 arcsec) plus 10/sqrt(4000) arcsec.
  EXPECT_LT(std::abs(mh), 3.5 + 1.0);
  EXPECT_LT(std::abs(mv), 3.5 + 1.0);
}

// GRO-4.2.4.4-R1 (V-FHST-6): Sun, Earth or Moon inside its exclusion cone sets OCC and loses the star. Exclusions:
// Sun 45 deg, Earth angular radius + 5.648 deg, Moon 10 deg (decisions). Body vectors at a given angle from the
// FHST1 boresight (azimuth 135 deg in the X_B-Y_B plane): (cos(135 - a), sin(135 - a), 0).
TEST(GroFhst, BrightObjectInExclusionConeSetsOcc) {
  const fh::StarCatalog cat(std::vector<fh::Star>{star_at_fhst1(1, 0.0, 0.0, 2.0)});
  fh::StarTracker t(exact_config(1), cat);
  sim::Rng rng(9);
  fh::FhstInputs in;
  auto at = [](double a_deg) { return Eigen::Vector3d(std::cos((135.0 - a_deg) * kDeg), std::sin((135.0 - a_deg) * kDeg), 0); };
  ASSERT_TRUE(step(t, in, rng, 2).track);
  in.sun_b = at(44.0);
  fh::FhstSample s = step(t, in, rng, 1);
  EXPECT_TRUE(s.occulted);
  EXPECT_FALSE(s.track);
  EXPECT_FALSE(s.star_present);
  EXPECT_EQ(s.mag, 0);
  EXPECT_EQ(t.tracked_index(), -1);
  s = step(t, in, rng, 3);  // nothing is acquired while occulted
  EXPECT_TRUE(s.occulted);
  EXPECT_FALSE(s.track);
  in.sun_b = at(46.0);
  s = step(t, in, rng, 2);
  EXPECT_FALSE(s.occulted);
  EXPECT_TRUE(s.track);

  in.sun_b.setZero();
  in.earth_b = at(75.0);
  in.earth_angular_radius_rad = 70.0 * kDeg;  // 75 < 70 + 5.648
  EXPECT_TRUE(t.occulted(in));
  in.earth_b = at(76.0);
  EXPECT_FALSE(t.occulted(in));
  in.earth_b.setZero();
  in.moon_b = at(9.9);
  EXPECT_TRUE(t.occulted(in));
  in.moon_b = at(10.1);
  EXPECT_FALSE(t.occulted(in));
  // The other tracker, 90 deg away, is not blinded by a Sun on FHST1's boresight.
  fh::StarTracker t2(exact_config(2), cat);
  in.moon_b.setZero();
  in.sun_b = at(0.0);
  EXPECT_TRUE(t.occulted(in));
  EXPECT_FALSE(t2.occulted(in));
}

// GRO-1.2.1.1-R1 (track breaks when the star leaves the TFOV): body rate w = 0.2 deg/s about X_T1 moves a star
// that starts on the boresight in +H at w (s_dot = -w x s = (0, w z, -w y)). H(t) = 0.2 t deg leaves the 4 deg TFOV
// at t = 20 s: sample 78 (19.968 s, H = 3.9936 deg) still tracks, sample 79 (20.224 s) reports the loss.
// Above the maximum tolerable rate (0.3 deg/s, Sec 1.2.1) the track breaks at once.
TEST(GroFhst, SlewTakesStarOutOfFovAndTrackerReportsLoss) {
  const fh::StarCatalog cat(std::vector<fh::Star>{star_at_fhst1(1, 0.0, 0.0, 2.0)});
  fh::StarTracker t(exact_config(1), cat);
  sim::Rng rng(10);
  fh::FhstInputs in;
  const Eigen::Vector3d x_t1 = m_fhst1().row(0).transpose();
  in.omega_b = 0.2 * kDeg * x_t1;
  const Eigen::Quaterniond q0 = Eigen::Quaterniond::Identity();
  for (int k = 0; k <= 80; ++k) {
    in.q_ib = q0 * sim::quat_exp(in.omega_b * (k * kDt));
    const fh::FhstSample s = t.update(kDt, in, rng);
    if (k == 0) continue;  // acquisition update
    const double h = 0.2 * k * kDt;  // deg
    if (k <= 78) {
      ASSERT_TRUE(s.track) << k;
      ASSERT_NEAR(s.h_true_rad, h * kDeg, 1e-9) << k;
      ASSERT_EQ(s.h, std::min(2047L, std::lround(h * kDeg / kKst))) << k;
      ASSERT_EQ(s.v, 0) << k;
    } else {
      EXPECT_FALSE(s.track) << k;
      EXPECT_FALSE(s.star_present) << k;
    }
  }
  EXPECT_EQ(t.state(), fh::State::kSearch);
  // Sample 40 by hand: H = 2.048 deg = 0.0357443 rad = 1053.3 counts.
  fh::StarTracker t40(exact_config(1), cat);
  in.q_ib = q0;
  t40.update(kDt, in, rng);
  in.q_ib = q0 * sim::quat_exp(in.omega_b * (40 * kDt));
  EXPECT_EQ(t40.update(kDt, in, rng).h, 1053);

  fh::StarTracker tr(exact_config(1), cat);
  in.q_ib = q0;
  in.omega_b.setZero();
  ASSERT_TRUE(step(tr, in, rng, 2).track);
  in.omega_b = 0.4 * kDeg * x_t1;
  EXPECT_FALSE(step(tr, in, rng, 1).track);
  EXPECT_FALSE(step(tr, in, rng, 3).track);  // not reacquired at that rate
  in.omega_b = 0.25 * kDeg * x_t1;
  EXPECT_TRUE(step(tr, in, rng, 2).track);
}

// GRO-1.2.1.1-R1: other stars in the TFOV do not affect the track. A (first catalogue entry, V 0) and B (V 3) are
// both in the TFOV; B is acquired through an RFOV, then offset mode is turned off without a break-track pulse.
TEST(GroFhst, OtherStarsDoNotDisturbTrack) {
  const fh::StarCatalog cat(std::vector<fh::Star>{star_at_fhst1(1, -1.0, 1.0, 0.0), star_at_fhst1(2, 1.0, -1.0, 3.0)});
  fh::StarTracker t(exact_config(1), cat);
  sim::Rng rng(11);
  const fh::FhstInputs in;
  fh::FhstCommand cmd;
  cmd.seq = 1;
  cmd.break_track = true;
  cmd.offset_mode = true;
  cmd.rfov_h = 514;   // +1 deg
  cmd.rfov_v = -514;  // -1 deg
  t.command(cmd);
  ASSERT_EQ(step(t, in, rng, 2).star_hr, 2);
  cmd.break_track = false;
  cmd.offset_mode = false;
  t.command(cmd);
  for (int k = 0; k < 20; ++k) {
    const fh::FhstSample s = t.update(kDt, in, rng);
    ASSERT_TRUE(s.track);
    ASSERT_EQ(s.star_hr, 2);
    EXPECT_FALSE(s.offset);
  }
}

// GRO-1.2.1.1-R1 (App. D commands: power, shutter), GRO-4.2.4-R1 with the device faults of sim/devices/gro_fault.hpp
// (DESIGN.md sec 6).
TEST(GroFhst, PowerShutterAndFaults) {
  const fh::StarCatalog cat(std::vector<fh::Star>{star_at_fhst1(1, 0.0, 0.0, 2.0)});
  fh::StarTracker t(exact_config(1), cat);
  sim::Rng rng(12);
  fh::FhstInputs in;
  fh::FhstCommand cmd;
  ASSERT_TRUE(step(t, in, rng, 2).track);

  cmd.power = false;
  t.command(cmd);
  fh::FhstSample s = step(t, in, rng, 1);
  EXPECT_EQ(t.state(), fh::State::kOff);
  EXPECT_FALSE(s.power);
  EXPECT_FALSE(s.track);
  EXPECT_EQ(s.h, 0);
  EXPECT_EQ(s.v, 0);
  EXPECT_EQ(s.mag, 0);
  cmd.power = true;
  t.command(cmd);
  EXPECT_TRUE(step(t, in, rng, 2).track);

  cmd.shutter_open = false;
  t.command(cmd);
  s = step(t, in, rng, 2);
  EXPECT_FALSE(s.track);
  EXPECT_FALSE(s.shutter_open);
  cmd.shutter_open = true;
  t.command(cmd);
  s = step(t, in, rng, 2);
  ASSERT_TRUE(s.track);

  // Biased: +100 arcsec on both reported angles = 4.8481e-4 rad / 3.3937e-5 = 14.29 counts -> 14, 14.
  t.set_fault(sim::DeviceFault::biased(100.0 * kArcsec));
  s = step(t, in, rng, 1);
  EXPECT_EQ(s.h, 14);
  EXPECT_EQ(s.v, 14);
  EXPECT_NEAR(s.h_true_rad, 0.0, 1e-12);  // the tracking itself is not biased

  // Stuck: the frame no longer follows the geometry.
  t.set_fault(sim::DeviceFault::stuck());
  in.q_ib = sim::quat_from_axis_angle(m_fhst1().row(0).transpose(), 1.0 * kDeg);
  const fh::FhstSample stuck = step(t, in, rng, 3);
  EXPECT_EQ(stuck.h, 14);
  EXPECT_TRUE(stuck.track);
  t.set_fault(sim::DeviceFault::none());
  s = step(t, in, rng, 1);
  ASSERT_TRUE(s.track);
  EXPECT_EQ(s.h, 514);  // 1 deg, by the rotation about X_T1 (same sign as the slew test)

  // Dead: every field 0, power and temperature included; the tracker behind keeps its track.
  t.set_fault(sim::DeviceFault::dead());
  s = step(t, in, rng, 1);
  EXPECT_FALSE(s.power);
  EXPECT_FALSE(s.track);
  EXPECT_EQ(s.h, 0);
  EXPECT_EQ(s.temperature_C, 0);
  EXPECT_EQ(t.state(), fh::State::kTrack);
  t.set_fault(sim::DeviceFault::intermittent(1.0));
  EXPECT_FALSE(step(t, in, rng, 1).power);
  t.set_fault(sim::DeviceFault::intermittent(0.0));
  s = step(t, in, rng, 1);
  EXPECT_TRUE(s.track);
  EXPECT_EQ(s.h, 514);
  // Noisy: 1 deg extra sigma moves the reported H far from 514 counts in at least one of 5 samples.
  t.set_fault(sim::DeviceFault::noisy(1.0 * kDeg));
  int far = 0;
  for (int k = 0; k < 5; ++k) far += std::abs(step(t, in, rng, 1).h - 514) > 50 ? 1 : 0;
  EXPECT_GE(far, 1);
  EXPECT_THROW(t.set_fault(sim::DeviceFault::noisy(-1.0)), std::invalid_argument);
}

// GRO-2.2.2.3-R1, GRO-2.1.1-R5 (aberrated star vectors in the FHST FOV): at 29.78 km/s perpendicular to the line of
// sight the star moves toward the velocity by atan(v/c) = 20.49 arcsec = 2.93 counts -> 3; at the apex it does not.
TEST(GroFhst, AberrationShiftsTheApparentStar) {
  const fh::StarCatalog cat(std::vector<fh::Star>{{1, 135.0, 0.0, 2.0}});  // FHST1 boresight, body = GCI
  fh::StarTracker t(exact_config(1), cat);
  sim::Rng rng(13);
  fh::FhstInputs in;
  in.velocity_gci_mps = Eigen::Vector3d(0, 0, 29780.0);  // +Z_GCI = +Y_T1
  fh::FhstSample s = step(t, in, rng, 2);
  ASSERT_TRUE(s.track);
  EXPECT_EQ(s.h, 3);
  EXPECT_EQ(s.v, 0);
  EXPECT_NEAR(s.h_true_rad, std::atan(29780.0 / 299792458.0), 1e-12);
  in.velocity_gci_mps = 29780.0 * radec(135.0, 0.0);
  s = step(t, in, rng, 1);
  EXPECT_EQ(s.h, 0);
  EXPECT_NEAR(s.h_true_rad, 0.0, 1e-15);
}

// GRO-4.2.4.4-R2 with the real catalogue: at 300 attitudes the search tests exactly the stars that an independent
// angular-distance count puts within the TFOV half-diagonal (+ margin). No wall clock in unit tests (shared
// machine): the FHST's cost is part of the device share that `./pil bench` reports.
TEST(GroFhst, SearchOverRealCatalogueTestsTheConeStars) {
  const fh::StarCatalog& c = bsc();
  fh::FhstConfig cfg = fh::gro_fhst_config(2);
  cfg.tfov_frame_s = 0.0;
  fh::StarTracker t(cfg, c);
  sim::Rng rng(14), att(15);
  fh::FhstInputs in;
  fh::FhstCommand cmd;
  cmd.threshold = 3;  // 3rd magnitude: most attitudes stay in search, the costly case
  t.command(cmd);
  const double cone = std::atan(std::sqrt(2.0) * std::tan(4.0 * kDeg)) + 2e-4;
  const int n = 300;
  int tracked = 0;
  std::size_t total_candidates = 0;
  for (int i = 0; i < n; ++i) {
    Eigen::Quaterniond q(att.gaussian(), att.gaussian(), att.gaussian(), att.gaussian());
    in.q_ib = q.normalized();
    const Eigen::Vector3d bore_gci = in.q_ib * fh::gro_fhst_mounting(2).row(2).transpose();
    std::size_t want = 0;
    for (std::size_t k = 0; k < c.size(); ++k) {
      if (std::acos(std::clamp(bore_gci.dot(radec(c.star(k).ra_deg, c.star(k).dec_deg)), -1.0, 1.0)) <= cone) ++want;
    }
    t.command(cmd);
    cmd.seq = static_cast<std::uint8_t>(cmd.seq + 1);
    cmd.break_track = true;  // every call searches
    t.update(kDt, in, rng);
    if (t.tracked_index() >= 0) ++tracked;
    ASSERT_EQ(t.last_candidates(), want) << i;
    total_candidates += t.last_candidates();
  }
  std::cout << "[ FHST     ] search update over " << c.size() << " stars: "
            << static_cast<double>(total_candidates) / n
            << " candidates in the cone, " << tracked << "/" << n << " attitudes acquired a V <= 3 star\n";
  EXPECT_GT(tracked, 0);
  EXPECT_LT(tracked, n);
}
