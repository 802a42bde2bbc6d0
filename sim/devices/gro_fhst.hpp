// GRO fixed-head star trackers (FHST 1 and 2, Ball BASD image-dissector trackers) with a real bright-star catalogue.
//
// Spec: seed 000 Sec 4.2.4.4 (FHST model: occultation test, catalogue search, first catalogue star that passes
// every test wins, noisy position, RFOV rectangle), Sec 1.2.1 (hardware: 8 x 8 deg TFOV, 1.5 x 1.5 deg RFOV,
// V +5.7 .. -7, 4 commandable thresholds, search / track / offset modes, STAR PRESENT valid only in track, break
// track when the star leaves the TFOV, falls below the threshold or on command, 10 arcsec 1 sigma, 7 arcsec
// resolution, 0.3 deg/s maximum tolerable rate, acquisition <= 10 s in the TFOV and <= 1.5 s in the RFOV),
// Sec 2.2.2 (star unit vectors, Eq 2-11; aberration Eq 2-12), App. A.8 (mountings), App. D (SCnTHRES 0..3 = 6th ..
// 3rd magnitude, shutter, break track). Digests: A sec 3.2 / sec 4, B sec 6.4 and V-FHST-1..6, I sec 1.1 (K17,
// K19) and fsw/icd/gro.dbc frames FHST1/FHST2 (0x110/0x111) and OBC_FHST1_CMD/OBC_FHST2_CMD (0x046/0x047).
// Requirements: GRO-4.2.4.4-R1..R4, GRO-1.2.1.1-R1, GRO-1.2.1-R1 (two trackers), GRO-4.2.4-R1, GRO-2.2.2.2-R1,
// GRO-2.2.2.3-R1 and GRO-2.1.1-R5 (aberrated star vectors), GRO-A-R1 (FHST1/2 frames).
//
// Frames and units:
//   GCI (inertial, J2000 axes of the catalogue) --q_ib^-1--> body (BCS) --M_BT--> tracker T (App. A: Z_T =
//   boresight). v_B = conj(q_ib) * v_I (core/attitude.hpp), v_T = M_BT v_B, rows of M_BT = tracker axes in body:
//     FHST1: X_T1 = (-1,-1,0)/sqrt2, Y_T1 = +Z_B, Z_T1 = (-1, 1, 0)/sqrt2   (45 deg from -X_B toward +Y_B)
//     FHST2: X_T2 = (-1, 1,0)/sqrt2, Y_T2 = -Z_B, Z_T2 = (-1,-1, 0)/sqrt2   (45 deg from -X_B toward -Y_B)
//   Star line of sight in T, s = (x, y, z): horizontal H = atan2(y, z), vertical V = atan2(-x, z) (rad), the inverse
//   of the OBC's STARDAT LOS = (-tan V, tan H, 1)/|.| (digest I K17). Counts = round(angle / KST) (ties away from
//   zero), clamped to +-2047 (12-bit signed), KST = 3.3937e-5 rad (7 arcsec, the DBC factor).
//   Intensity = V magnitude in counts of 0.01 mag. Angles rad, rates rad/s, time s.
//
// Per update(dt) (the device is sampled at the bus rate, 0.256 s, but any dt works):
//   1. Power off: every output 0 except TEMP and the threshold echo; state kOff (power-on restarts the search).
//   2. Occultation (GRO-4.2.4.4-R1): OCC = 1 if the boresight is within sun_exclusion of the Sun, within
//      (Earth angular radius + earth_limb_margin) of the Earth centre, or within moon_exclusion of the Moon (the seed
//      writes these as S_cam(1) > C_S etc. with the boresight as camera axis 1). OCC or a closed shutter drop any
//      track, and no star can be acquired while they last.
//   3. Track (GRO-1.2.1.1-R1): the acquired star is followed while it stays in the TFOV (|H|, |V| <= 4 deg, z > 0),
//      V <= the threshold magnitude, and its image rate |omega_b x s_B| <= max_rate (0.3 deg/s); otherwise the track
//      is broken and the search restarts (offset mode: in the RFOV at its commanded centre, "the original
//      position"). Other stars never disturb a track. Outputs: H, V counts of the true angle + N(0, sigma^2) per
//      axis (sigma 10 arcsec), intensity counts, STAR_PRESENT = TRACK = 1.
//   4. Search: a raster sweeps the search region (TFOV, or in offset mode the 1.5 x 1.5 deg RFOV centred on the
//      commanded (RFOV_H, RFOV_V) counts, clipped to the TFOV) from top (+V) to bottom (-V) in one frame of
//      tfov_frame_s (10 s) or rfov_frame_s (1.5 s), then starts again at the top. A star is acquired when the line
//      sweeps past its V during this update while it is inside the region, V <= threshold, and its rate is below
//      max_rate. Among the stars swept in one update the first catalogue entry wins (seed R4; the catalogue is
//      ordered by brightness, so this is also the brightest). Frame time 0 = immediate acquisition (the seed's
//      Sec 4 model, which has no scan). Search outputs are "meaningless" (Sec 1.2.1): H = region centre, V = line
//      position, intensity 0, STAR_PRESENT = TRACK = 0. Acquisition takes effect at the end of the update; the
//      first track sample is the next update.
//   The acquisition tests use the true (noise-free) position; noise only enters the reported counts.
//   Aberration (seed Eq 2-12, first order): with an observer velocity v (GCI, m/s) every star direction u becomes
//   (u + v/c)/|u + v/c| before the tests. Not modelled: image smearing by the body rate (the seed has none), the
//   magnetic-field distortion that the OBC calibrates out (STARDAT), proper motion, colour terms.
//
// Commands (OBC_FHSTn_CMD): POWER, SHUTTER_OPEN, SCTHRES 0..3 (= 6, 5, 4, 3 mag; the sensor's own faint limit
// mag_limit = 5.7 also applies), OFFSET_MODE, RFOV_H / RFOV_V (KST counts), and a break-track pulse = a frame whose
// FHST_SEQ differs from the previous frame's with BREAK_TRACK = 1: the track (if any) is dropped and the raster
// restarts at the top of the commanded region. A change of offset mode or RFOV centre while searching also
// restarts the raster; while tracking it takes effect when the track ends.
//
// Random draws per update, always, whatever the state, fault or geometry (so the stream position does not depend on
// them): normals n_H, n_V, n_mag, then the fault draws z_fH, z_fV (normals) and u_f (uniform), in that order.
//
// Faults (sim/devices/gro_fault.hpp, one DeviceFault per tracker) act on the FHSTn register, not on the tracking
// logic, which keeps running: kStuck = the frame reported at the last sample before the fault (flags too); kDead =
// every field 0 (STAR_PRESENT, TRACK, POWER and TEMP included); kBiased / kNoisy = bias / extra sigma in rad added
// to both reported angles H and V (before quantisation) while tracking; kIntermittent = with probability p per
// sample (u_f < p) the whole frame reads as kDead.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/rng.hpp"
#include "core/sim_model.hpp"
#include "devices/gro_fault.hpp"
#include "gro_icd_scales.h"

namespace sim::fhst {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;
constexpr double kArcsecToRad = kPi / 648000.0;
constexpr double kKstRad = GRO_ICD_FHST1_FHST1_H_SCALE;  ///< H, V LSB: 7 arcsec, 3.3937e-5 rad (gro.dbc, digest I K17)
static_assert(GRO_ICD_FHST1_FHST1_V_SCALE == kKstRad && GRO_ICD_FHST2_FHST2_H_SCALE == kKstRad &&
                  GRO_ICD_FHST2_FHST2_V_SCALE == kKstRad && GRO_ICD_OBC_FHST1_CMD_RFOV_H_SCALE == kKstRad &&
                  GRO_ICD_OBC_FHST1_CMD_RFOV_V_SCALE == kKstRad && GRO_ICD_OBC_FHST2_CMD_RFOV_H_SCALE == kKstRad &&
                  GRO_ICD_OBC_FHST2_CMD_RFOV_V_SCALE == kKstRad,
              "gro.dbc: one KST for both trackers' H, V and RFOV");
/// 12-bit signed H, V: the tracker's own register, carried in the 16-bit DBC field (a device limit, not the DBC's)
constexpr int kCountLimit = 2047;
constexpr double kIntensityLsbMag = GRO_ICD_FHST1_FHST1_MAG_SCALE;  ///< intensity in 0.01 mag (gro.dbc, digest I)
static_assert(GRO_ICD_FHST2_FHST2_MAG_SCALE == kIntensityLsbMag, "gro.dbc: one intensity LSB for both trackers");
constexpr double kTfovHalfRad = 4.0 * kDegToRad;      ///< 8 x 8 deg TFOV
constexpr double kRfovHalfRad = 0.75 * kDegToRad;     ///< 1.5 x 1.5 deg RFOV
constexpr double kNoiseSigmaRad = 10.0 * kArcsecToRad;  ///< 10 arcsec 1 sigma
constexpr double kMaxRateRadS = 0.3 * kDegToRad;      ///< maximum tolerable vehicle rate
constexpr double kSpeedOfLightMS = 299792458.0;

// ---------------------------------------------------------------------------------------------------------------
// Star catalogue

struct Star {
  int hr = 0;          ///< BSC5 number
  double ra_deg = 0.0;   ///< J2000
  double dec_deg = 0.0;  ///< J2000
  double vmag = 0.0;
};

/// Seed Eq 2-11: GCI unit vector of right ascension ra, declination dec (rad): (cos d cos a, cos d sin a, sin d).
Eigen::Vector3d radec_to_unit(double ra_rad, double dec_rad);

/// Path of the shipped catalogue: $PIL_STAR_CATALOG if set and non-empty; else <source tree>/data/stars/bsc5_v6.csv
/// located from this file's compile-time path; else the first data/stars/bsc5_v6.csv found walking up from the
/// working directory. Throws std::runtime_error if none exists.
std::string default_star_catalog_path();

/// The catalogue in its file order, with the unit vectors precomputed (structure of arrays for the cone scan).
class StarCatalog {
 public:
  StarCatalog() = default;
  explicit StarCatalog(std::vector<Star> stars);

  /// Reads the CSV written by tools/make_star_catalog.py ('#' comments, header "hr,ra_deg,dec_deg,vmag").
  /// Throws std::runtime_error on a missing file or a malformed line.
  static StarCatalog load_csv(const std::string& path);
  /// load_csv(default_star_catalog_path()).
  static StarCatalog load_default();

  std::size_t size() const { return stars_.size(); }
  const Star& star(std::size_t i) const { return stars_[i]; }
  Eigen::Vector3d unit(std::size_t i) const { return Eigen::Vector3d(x_[i], y_[i], z_[i]); }
  /// Index of the star with BSC number hr, or -1.
  int find_hr(int hr) const;

  /// Indices (ascending = catalogue order) of the stars within half_angle of the unit vector axis (GCI); a
  /// brute-force dot-product scan, cos(angle) >= cos(half_angle).
  void query_cone(const Eigen::Vector3d& axis, double half_angle_rad, std::vector<int>& out) const;

 private:
  std::vector<Star> stars_;
  std::vector<double> x_, y_, z_;
};

// ---------------------------------------------------------------------------------------------------------------
// Tracker

enum class State : std::uint8_t { kOff = 0, kSearch, kTrack };

/// Body -> tracker matrix M_BT (rows = tracker axes in body) of FHST unit 1 or 2 (App. A.8.1, A.8.2).
/// Throws std::invalid_argument for another unit.
Eigen::Matrix3d gro_fhst_mounting(int unit);

struct FhstConfig {
  Eigen::Matrix3d body_to_tracker = Eigen::Matrix3d::Identity();  ///< M_BT
  double tfov_half_rad = kTfovHalfRad;
  double rfov_half_rad = kRfovHalfRad;
  double noise_sigma_rad = kNoiseSigmaRad;   ///< per axis, on H and V
  double lsb_rad = kKstRad;
  int count_limit = kCountLimit;
  double mag_limit = 5.7;                    ///< faintest star the tracker can hold (Sec 1.2.1 range)
  double mag_bright_limit = -7.0;            ///< brightest (Sec 1.2.1 range)
  double threshold_mag[4] = {6.0, 5.0, 4.0, 3.0};  ///< SCTHRES 0..3 (App. D)
  double intensity_lsb_mag = kIntensityLsbMag;
  double intensity_noise_sigma_mag = 0.0;    ///< seed silent: catalogue V, quantised, no noise by default
  double sun_exclusion_rad = 45.0 * kDegToRad;     ///< decision (seed C_S TBD)
  double earth_limb_margin_rad = 5.648 * kDegToRad;  ///< decision: TFOV half-diagonal atan(sqrt2 tan 4 deg)
  double moon_exclusion_rad = 10.0 * kDegToRad;    ///< decision (seed C_M TBD)
  double max_rate_rad_s = kMaxRateRadS;      ///< <= 0 disables the rate test
  double tfov_frame_s = 10.0;                ///< raster frame, TFOV search (<= 0: immediate)
  double rfov_frame_s = 1.5;                 ///< raster frame, RFOV (offset) search (<= 0: immediate)
  std::int8_t temperature_C = 20;            ///< reported STT
};

/// FHST 1 or 2 with the App. A mounting and the defaults above.
FhstConfig gro_fhst_config(int unit);

/// Decoded OBC_FHSTn_CMD. Defaults = the App. D defaults (open shutter, threshold 0, track) with power on.
struct FhstCommand {
  std::uint8_t seq = 0;
  bool break_track = false;
  bool offset_mode = false;
  bool shutter_open = true;
  bool power = true;
  std::uint8_t threshold = 0;   ///< 0..3
  std::int16_t rfov_h = 0;      ///< RFOV centre, KST counts
  std::int16_t rfov_v = 0;
};

/// Geometry and environment at the sample time.
struct FhstInputs {
  Eigen::Quaterniond q_ib = Eigen::Quaterniond::Identity();  ///< body -> inertial (GCI)
  Eigen::Vector3d omega_b = Eigen::Vector3d::Zero();          ///< body rate, rad/s, body axes
  Eigen::Vector3d sun_b = Eigen::Vector3d::Zero();            ///< unit vectors in body; zero = absent
  Eigen::Vector3d earth_b = Eigen::Vector3d::Zero();          ///< toward the Earth centre
  double earth_angular_radius_rad = 0.0;                      ///< asin(R_E / r)
  Eigen::Vector3d moon_b = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_gci_mps = Eigen::Vector3d::Zero();  ///< observer velocity for aberration; zero = none
};

/// One FHSTn frame plus truth.
struct FhstSample {
  std::int16_t h = 0;        ///< FHSTn_H, KST counts
  std::int16_t v = 0;        ///< FHSTn_V
  std::int16_t mag = 0;      ///< FHSTn_MAG, 0.01 mag
  bool star_present = false;
  bool track = false;
  bool offset = false;
  bool shutter_open = false;
  bool power = false;
  bool occulted = false;
  std::uint8_t threshold = 0;
  std::int8_t temperature_C = 0;
  // Truth (logs and tests).
  int star_index = -1;       ///< catalogue index of the tracked star, -1 if none
  int star_hr = 0;
  double h_true_rad = 0.0;   ///< noise-free angles of the tracked star
  double v_true_rad = 0.0;
};

/// Star line of sight in tracker axes -> (H, V) = (atan2(y, z), atan2(-x, z)) in rad.
Eigen::Vector2d tracker_angles(const Eigen::Vector3d& s_t);
/// Inverse: (H, V) -> unit LOS in tracker axes, (-tan V, tan H, 1)/|.| (STARDAT).
Eigen::Vector3d tracker_los(double h_rad, double v_rad);
/// round(angle / lsb), ties away from zero, clamped to +-limit; NaN -> 0.
std::int16_t angle_counts(double angle_rad, double lsb_rad = kKstRad, int limit = kCountLimit);

class StarTracker {
 public:
  /// `catalog` must outlive the tracker. Throws std::invalid_argument for non-positive FOV sizes or LSB, a
  /// negative sigma, or a non-orthonormal mounting.
  StarTracker(const FhstConfig& config, const StarCatalog& catalog);

  const FhstConfig& config() const { return config_; }

  /// Applies one OBC command frame (see the header comment for the break-track pulse).
  void command(const FhstCommand& cmd);
  const FhstCommand& last_command() const { return cmd_; }

  /// Advances the tracker by dt_s (raster, state) at the geometry `in` and returns the frame (5 normals, 1 uniform).
  FhstSample update(double dt_s, const FhstInputs& in, Rng& rng);

  State state() const { return state_; }
  /// Catalogue index of the tracked star, -1 when not tracking.
  int tracked_index() const { return state_ == State::kTrack ? tracked_ : -1; }
  /// Number of stars tested against the search region in the last update (diagnostic).
  std::size_t last_candidates() const { return candidates_.size(); }

  /// Throws std::invalid_argument for an invalid fault (check_fault).
  void set_fault(const DeviceFault& fault);
  const DeviceFault& fault() const { return fault_; }

  /// True if the bright-object test trips for these inputs (GRO-4.2.4.4-R1).
  bool occulted(const FhstInputs& in) const;

 private:
  struct Region {
    double h_lo, h_hi, v_lo, v_hi;
  };
  Region search_region() const;
  void restart_search();
  FhstSample produce(double dt_s, const FhstInputs& in, double n_h, double n_v, double n_m, double z_fh, double z_fv);
  bool detectable(int index) const;
  bool rate_ok(const Eigen::Vector3d& s_b, const Eigen::Vector3d& omega_b) const;
  FhstSample flags_only(bool occ) const;

  FhstConfig config_;
  const StarCatalog* catalog_;
  FhstCommand cmd_{};
  bool have_seq_ = false;
  State state_ = State::kSearch;
  int tracked_ = -1;
  double raster_phase_ = 0.0;   ///< 0 = top of the region, 1 = bottom
  DeviceFault fault_{};
  FhstSample last_{};   ///< last frame reported (for kStuck)
  std::vector<int> candidates_;
};

}  // namespace sim::fhst
