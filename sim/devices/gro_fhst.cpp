// GRO fixed-head star trackers. See gro_fhst.hpp.
#include "devices/gro_fhst.hpp"
#include "core/data_path.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace sim::fhst {

// ----------------------------------------------------------------------------------------------- catalogue

Eigen::Vector3d radec_to_unit(double ra_rad, double dec_rad) {
  const double cd = std::cos(dec_rad);
  return Eigen::Vector3d(cd * std::cos(ra_rad), cd * std::sin(ra_rad), std::sin(dec_rad));
}

std::string default_star_catalog_path() { return find_data_file("PIL_STAR_CATALOG", "data/stars/bsc5_v6.csv"); }

StarCatalog::StarCatalog(std::vector<Star> stars) : stars_(std::move(stars)) {
  x_.reserve(stars_.size());
  y_.reserve(stars_.size());
  z_.reserve(stars_.size());
  for (const Star& s : stars_) {
    const Eigen::Vector3d u = radec_to_unit(s.ra_deg * kDegToRad, s.dec_deg * kDegToRad);
    x_.push_back(u.x());
    y_.push_back(u.y());
    z_.push_back(u.z());
  }
}

StarCatalog StarCatalog::load_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("StarCatalog: cannot open " + path);
  std::vector<Star> stars;
  std::string line;
  bool header = false;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      if (line != "hr,ra_deg,dec_deg,vmag") {
        throw std::runtime_error("StarCatalog: " + path + ": expected header hr,ra_deg,dec_deg,vmag");
      }
      header = true;
      continue;
    }
    Star s;
    const char* p = line.c_str();
    char* end = nullptr;
    const long hr = std::strtol(p, &end, 10);
    bool ok = end != p && *end == ',';
    double v[3] = {0.0, 0.0, 0.0};
    for (int k = 0; ok && k < 3; ++k) {
      p = end + 1;
      v[k] = std::strtod(p, &end);
      ok = end != p && (k < 2 ? *end == ',' : *end == '\0') && std::isfinite(v[k]);
    }
    if (!ok || v[1] < -90.0 || v[1] > 90.0) {
      throw std::runtime_error("StarCatalog: " + path + ": malformed line " + std::to_string(line_no));
    }
    s.hr = static_cast<int>(hr);
    s.ra_deg = v[0];
    s.dec_deg = v[1];
    s.vmag = v[2];
    stars.push_back(s);
  }
  if (!header) throw std::runtime_error("StarCatalog: " + path + ": no header line");
  return StarCatalog(std::move(stars));
}

StarCatalog StarCatalog::load_default() { return load_csv(default_star_catalog_path()); }

int StarCatalog::find_hr(int hr) const {
  for (std::size_t i = 0; i < stars_.size(); ++i) {
    if (stars_[i].hr == hr) return static_cast<int>(i);
  }
  return -1;
}

void StarCatalog::query_cone(const Eigen::Vector3d& axis, double half_angle_rad, std::vector<int>& out) const {
  out.clear();
  const Eigen::Vector3d a = axis.normalized();
  const double c = std::cos(std::min(half_angle_rad, kPi));
  const double ax = a.x(), ay = a.y(), az = a.z();
  const std::size_t n = x_.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (x_[i] * ax + y_[i] * ay + z_[i] * az >= c) out.push_back(static_cast<int>(i));
  }
}

// ----------------------------------------------------------------------------------------------- geometry

Eigen::Matrix3d gro_fhst_mounting(int unit) {
  const double r = std::sqrt(0.5);
  Eigen::Matrix3d m;
  if (unit == 1) {
    m << -r, -r, 0.0,  //
        0.0, 0.0, 1.0,  //
        -r, r, 0.0;
  } else if (unit == 2) {
    m << -r, r, 0.0,  //
        0.0, 0.0, -1.0,  //
        -r, -r, 0.0;
  } else {
    throw std::invalid_argument("gro_fhst_mounting: unit must be 1 or 2");
  }
  return m;
}

FhstConfig gro_fhst_config(int unit) {
  FhstConfig c;
  c.body_to_tracker = gro_fhst_mounting(unit);
  return c;
}

Eigen::Vector2d tracker_angles(const Eigen::Vector3d& s_t) {
  return Eigen::Vector2d(std::atan2(s_t.y(), s_t.z()), std::atan2(-s_t.x(), s_t.z()));
}

Eigen::Vector3d tracker_los(double h_rad, double v_rad) {
  return Eigen::Vector3d(-std::tan(v_rad), std::tan(h_rad), 1.0).normalized();
}

std::int16_t angle_counts(double angle_rad, double lsb_rad, int limit) {
  const double c = std::round(angle_rad / lsb_rad);  // ties away from zero
  if (std::isnan(c)) return 0;
  const double l = static_cast<double>(limit);
  return static_cast<std::int16_t>(std::clamp(c, -l, l));
}

namespace {

// The device's count limit times the DBC factor is the DBC field's stated range (gro.dbc [min|max], printed to ~9
// digits): the register and the interface contract agree.
constexpr bool dbc_range_matches(double limit_physical, double dbc_bound) {
  const double d = limit_physical - dbc_bound, tol = 1e-8 * (dbc_bound < 0 ? -dbc_bound : dbc_bound);
  return d <= tol && -d <= tol;
}
static_assert(dbc_range_matches(kCountLimit * kKstRad, GRO_ICD_FHST1_FHST1_H_MAX) &&
                  dbc_range_matches(-kCountLimit * kKstRad, GRO_ICD_FHST1_FHST1_H_MIN),
              "FHST H/V: +-2047 counts of KST = the DBC range");

// FHSTn_MAG: a signed field of GRO_ICD_FHST1_FHST1_MAG_BITS (16) bits (gro.dbc)
static_assert(GRO_ICD_FHST1_FHST1_MAG_BITS == 16 && GRO_ICD_FHST1_FHST1_MAG_SIGNED == 1 &&
                  GRO_ICD_FHST2_FHST2_MAG_BITS == 16 && GRO_ICD_FHST2_FHST2_MAG_SIGNED == 1,
              "FHSTn_MAG is packed from an int16");
constexpr double kMagCountMin = -static_cast<double>(1L << (GRO_ICD_FHST1_FHST1_MAG_BITS - 1));
constexpr double kMagCountMax = static_cast<double>((1L << (GRO_ICD_FHST1_FHST1_MAG_BITS - 1)) - 1);

std::int16_t mag_counts(double mag, double lsb) {
  const double c = std::round(mag / lsb);
  if (std::isnan(c)) return 0;
  return static_cast<std::int16_t>(std::clamp(c, kMagCountMin, kMagCountMax));
}

/// True if unit vector `body_dir` (may be zero = absent) lies within `half_angle` of the boresight.
bool within(const Eigen::Vector3d& boresight_b, const Eigen::Vector3d& body_dir, double half_angle) {
  const double n = body_dir.norm();
  if (!(n > 0.0)) return false;
  if (half_angle >= kPi) return true;
  if (half_angle <= 0.0) return false;
  return boresight_b.dot(body_dir) / n > std::cos(half_angle);
}

}  // namespace

// ----------------------------------------------------------------------------------------------- tracker

StarTracker::StarTracker(const FhstConfig& config, const StarCatalog& catalog) : config_(config), catalog_(&catalog) {
  const Eigen::Matrix3d& m = config.body_to_tracker;
  if (!(config.tfov_half_rad > 0.0) || !(config.rfov_half_rad > 0.0) || !(config.lsb_rad > 0.0) ||
      !(config.noise_sigma_rad >= 0.0) || !(config.intensity_noise_sigma_mag >= 0.0) ||
      !(config.intensity_lsb_mag > 0.0) || config.count_limit <= 0) {
    throw std::invalid_argument("StarTracker: FOV sizes, LSBs and count limit must be positive, sigmas >= 0");
  }
  if (!((m * m.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-9) || !(m.determinant() > 0.0)) {
    throw std::invalid_argument("StarTracker: body_to_tracker must be a rotation matrix");
  }
  restart_search();
}

void StarTracker::command(const FhstCommand& cmd_in) {
  FhstCommand cmd = cmd_in;
  cmd.threshold = static_cast<std::uint8_t>(std::min<int>(cmd.threshold, 3));
  const bool pulse = cmd.break_track && (!have_seq_ || cmd.seq != cmd_.seq);
  const bool region_changed =
      cmd.offset_mode != cmd_.offset_mode ||
      (cmd.offset_mode && (cmd.rfov_h != cmd_.rfov_h || cmd.rfov_v != cmd_.rfov_v));
  cmd_ = cmd;
  have_seq_ = true;
  if (state_ == State::kOff) return;
  if (pulse) {
    state_ = State::kSearch;
    tracked_ = -1;
    restart_search();
  } else if (region_changed && state_ == State::kSearch) {
    restart_search();
  }
}

void StarTracker::set_fault(const DeviceFault& fault) {
  check_fault(fault, "StarTracker");
  fault_ = fault;
}

void StarTracker::restart_search() { raster_phase_ = 0.0; }

StarTracker::Region StarTracker::search_region() const {
  const double t = config_.tfov_half_rad;
  if (!cmd_.offset_mode) return Region{-t, t, -t, t};
  const double hc = cmd_.rfov_h * config_.lsb_rad;
  const double vc = cmd_.rfov_v * config_.lsb_rad;
  const double r = config_.rfov_half_rad;
  return Region{std::max(hc - r, -t), std::min(hc + r, t), std::max(vc - r, -t), std::min(vc + r, t)};
}

bool StarTracker::detectable(int index) const {
  const double v = catalog_->star(static_cast<std::size_t>(index)).vmag;
  const double faint = std::min(config_.threshold_mag[cmd_.threshold & 3u], config_.mag_limit);
  return v <= faint && v >= config_.mag_bright_limit;
}

bool StarTracker::rate_ok(const Eigen::Vector3d& s_b, const Eigen::Vector3d& omega_b) const {
  if (!(config_.max_rate_rad_s > 0.0)) return true;
  return omega_b.cross(s_b).norm() <= config_.max_rate_rad_s;
}

bool StarTracker::occulted(const FhstInputs& in) const {
  const Eigen::Vector3d b = config_.body_to_tracker.row(2).transpose();  // boresight Z_T in body
  return within(b, in.sun_b, config_.sun_exclusion_rad) ||
         within(b, in.earth_b, in.earth_angular_radius_rad + config_.earth_limb_margin_rad) ||
         within(b, in.moon_b, config_.moon_exclusion_rad);
}

FhstSample StarTracker::flags_only(bool occ) const {
  FhstSample s;
  s.offset = cmd_.offset_mode;
  s.shutter_open = cmd_.shutter_open;
  s.power = true;
  s.occulted = occ;
  s.threshold = cmd_.threshold;
  s.temperature_C = config_.temperature_C;
  return s;
}

FhstSample StarTracker::update(double dt_s, const FhstInputs& in, Rng& rng) {
  const double n_h = rng.gaussian();
  const double n_v = rng.gaussian();
  const double n_m = rng.gaussian();
  const double z_fh = rng.gaussian();
  const double z_fv = rng.gaussian();
  const double u_f = rng.uniform();

  const FhstSample live = produce(dt_s, in, n_h, n_v, n_m, z_fh, z_fv);
  switch (fault_output(fault_, u_f)) {
    case FaultOutput::kFrozen:
      return last_;
    case FaultOutput::kZero:
      last_ = FhstSample{};
      return last_;
    case FaultOutput::kLive:
      break;
  }
  last_ = live;
  return live;
}

FhstSample StarTracker::produce(double dt_s, const FhstInputs& in, double n_h, double n_v, double n_m, double z_fh,
                                double z_fv) {
  if (!cmd_.power) {
    state_ = State::kOff;
    tracked_ = -1;
    candidates_.clear();
    FhstSample off;
    off.temperature_C = config_.temperature_C;  // thermistor read by the spacecraft, unit unpowered
    off.threshold = cmd_.threshold;
    return off;
  }
  if (state_ == State::kOff) {  // power-on: search from the top of the region
    state_ = State::kSearch;
    tracked_ = -1;
    restart_search();
  }

  const Eigen::Matrix3d& m_bt = config_.body_to_tracker;
  const Eigen::Matrix3d r_ti = m_bt * in.q_ib.normalized().conjugate().toRotationMatrix();  // GCI -> tracker
  const Eigen::Matrix3d r_bi = m_bt.transpose() * r_ti;                                       // GCI -> body
  const Eigen::Vector3d beta = in.velocity_gci_mps / kSpeedOfLightMS;
  const bool aberrate = beta.squaredNorm() > 0.0;
  auto apparent_gci = [&](int idx) {
    Eigen::Vector3d u = catalog_->unit(static_cast<std::size_t>(idx));
    if (aberrate) u = (u + beta).normalized();
    return u;
  };

  const bool occ = occulted(in);
  const bool blind = occ || !cmd_.shutter_open;
  FhstSample out = flags_only(occ);
  const double t = config_.tfov_half_rad;

  bool search_now = true;
  if (state_ == State::kTrack) {
    bool keep = !blind && detectable(tracked_);
    Eigen::Vector2d hv(0.0, 0.0);
    if (keep) {
      const Eigen::Vector3d u = apparent_gci(tracked_);
      const Eigen::Vector3d s_t = r_ti * u;
      hv = tracker_angles(s_t);
      keep = s_t.z() > 0.0 && std::abs(hv.x()) <= t && std::abs(hv.y()) <= t && rate_ok(r_bi * u, in.omega_b);
    }
    if (keep) {
      const Eigen::Vector2d meas(fault_perturb(fault_, hv.x() + config_.noise_sigma_rad * n_h, z_fh),
                                 fault_perturb(fault_, hv.y() + config_.noise_sigma_rad * n_v, z_fv));
      const Star& st = catalog_->star(static_cast<std::size_t>(tracked_));
      out.h = angle_counts(meas.x(), config_.lsb_rad, config_.count_limit);
      out.v = angle_counts(meas.y(), config_.lsb_rad, config_.count_limit);
      out.mag = mag_counts(st.vmag + config_.intensity_noise_sigma_mag * n_m, config_.intensity_lsb_mag);
      out.star_present = true;
      out.track = true;
      out.star_index = tracked_;
      out.star_hr = st.hr;
      out.h_true_rad = hv.x();
      out.v_true_rad = hv.y();
      return out;
    }
    state_ = State::kSearch;  // break track; the raster restarts (offset mode: at the commanded RFOV)
    tracked_ = -1;
    restart_search();
    search_now = false;  // the search itself starts with the next update
  }

  // Search: sweep the band of the raster covered during this update.
  const Region reg = search_region();
  const bool region_ok = reg.h_lo <= reg.h_hi && reg.v_lo <= reg.v_hi;
  const double frame = cmd_.offset_mode ? config_.rfov_frame_s : config_.tfov_frame_s;
  const double p0 = raster_phase_;
  const double dp = !search_now ? 0.0 : (frame > 0.0 ? std::max(dt_s, 0.0) / frame : 1.0);
  const bool whole = dp >= 1.0;
  const double p1 = p0 + dp;
  candidates_.clear();
  if (!blind && region_ok && dp > 0.0) {
    const Eigen::Vector3d boresight_gci = r_ti.row(2).transpose();
    // TFOV half-diagonal plus a margin for aberration (<= 26 arcsec) and rounding.
    const double cone = std::atan(std::sqrt(2.0) * std::tan(t)) + 2e-4;
    catalog_->query_cone(boresight_gci, cone, candidates_);
    const double height = reg.v_hi - reg.v_lo;
    for (int idx : candidates_) {
      if (!detectable(idx)) continue;
      const Eigen::Vector3d u = apparent_gci(idx);
      const Eigen::Vector3d s_t = r_ti * u;
      if (!(s_t.z() > 0.0)) continue;
      const Eigen::Vector2d hv = tracker_angles(s_t);
      if (hv.x() < reg.h_lo || hv.x() > reg.h_hi || hv.y() < reg.v_lo || hv.y() > reg.v_hi) continue;
      if (!whole) {
        const double d = height > 0.0 ? (reg.v_hi - hv.y()) / height : 0.0;  // 0 = top line, 1 = bottom line
        const bool swept = p1 >= 1.0 ? (d >= p0 || d < p1 - 1.0) : (d >= p0 && d < p1);
        if (!swept) continue;
      }
      if (!rate_ok(r_bi * u, in.omega_b)) continue;
      state_ = State::kTrack;  // first catalogue entry swept in this update wins (seed R4)
      tracked_ = idx;
      break;
    }
  }
  raster_phase_ = whole ? 0.0 : std::fmod(p1, 1.0);
  if (region_ok) {
    out.h = angle_counts(0.5 * (reg.h_lo + reg.h_hi), config_.lsb_rad, config_.count_limit);
    out.v = angle_counts(reg.v_hi - raster_phase_ * (reg.v_hi - reg.v_lo), config_.lsb_rad, config_.count_limit);
  }
  return out;
}

}  // namespace sim::fhst
