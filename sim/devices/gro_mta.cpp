// GRO magnetic torquer assembly. See gro_mta.hpp.
#include "devices/gro_mta.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sim {

namespace {

// The device's count limit times the DBC factor is the DBC field's stated range (gro.dbc [min|max], printed to ~9
// digits): the register and the interface contract agree.
constexpr bool dbc_range_matches(double limit_physical, double dbc_bound) {
  const double d = limit_physical - dbc_bound, tol = 1e-8 * (dbc_bound < 0 ? -dbc_bound : dbc_bound);
  return d <= tol && -d <= tol;
}
// (the DBC's range is 2047 x its decimal factor 0.97821, not x 1/XTDE: see gro_mta.hpp)
static_assert(dbc_range_matches(kGroMtaMaxCounts * GRO_ICD_OBC_MTA_MTORQ1_SCALE, GRO_ICD_OBC_MTA_MTORQ1_MAX) &&
                  dbc_range_matches(-kGroMtaMaxCounts * GRO_ICD_OBC_MTA_MTORQ1_SCALE, GRO_ICD_OBC_MTA_MTORQ1_MIN),
              "MTA: +-2047 counts = the DBC range");
constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
}  // namespace

std::array<Eigen::Vector3d, kGroTorquers> gro_torquer_axes(double theta_rad, double phi_rad, double psi_rad) {
  const double ct = std::cos(theta_rad), st = std::sin(theta_rad);
  const double cf = std::cos(phi_rad), sf = std::sin(phi_rad);
  const double cp = std::cos(psi_rad), sp = std::sin(psi_rad);
  Eigen::Matrix3d r2, r1, r3;
  r2 << ct, 0, -st, 0, 1, 0, st, 0, ct;
  r1 << 1, 0, 0, 0, cf, sf, 0, -sf, cf;
  r3 << cp, sp, 0, -sp, cp, 0, 0, 0, 1;
  const Eigen::Matrix3d m = r3 * r1 * r2;  // body -> torquer frame; rows = torquer axes in body
  return {m.row(0).transpose(), m.row(1).transpose(), m.row(2).transpose()};
}

GroMtaConfig::GroMtaConfig()
    : axis_b(gro_torquer_axes(kGroMtaThetaDeg * kDegToRad, kGroMtaPhiDeg * kDegToRad, kGroMtaPsiDeg * kDegToRad)) {}

GroMta::GroMta(const GroMtaConfig& config) : config_(config) {
  if (!(config_.scale_Am2_per_count > 0.0) || !(config_.saturation_Am2 > 0.0) ||
      !(config_.dpm_counts_per_Am2 > 0.0)) {
    throw std::invalid_argument("GroMta: S, DP_SAT and the DPM scale must be positive");
  }
  if (!(config_.residual_Am2 >= 0.0) || !(config_.residual_Am2 < config_.saturation_Am2)) {
    throw std::invalid_argument("GroMta: D_r must be in [0, DP_SAT)");
  }
  if (config_.max_counts <= 0 || config_.dpm_max_counts <= 0) {
    throw std::invalid_argument("GroMta: count limits must be positive");
  }
  for (double g : config_.side_scale) {
    if (!std::isfinite(g)) throw std::invalid_argument("GroMta: side scale must be finite");
  }
  for (auto& a : config_.axis_b) {
    const double n = a.norm();
    if (!(n > 0.0)) throw std::invalid_argument("GroMta: coil axis must be non-zero");
    a /= n;
  }
}

std::size_t GroMta::idx(int coil) {
  if (coil < 0 || coil >= kGroTorquers) throw std::out_of_range("GroMta: coil index must be 0..2");
  return static_cast<std::size_t>(coil);
}

std::size_t GroMta::side_idx(int side) {
  if (side < 0 || side > 1) throw std::out_of_range("GroMta: TDE side must be 0 (A) or 1 (B)");
  return static_cast<std::size_t>(side);
}

double GroMta::hysteresis(double d_cmd, double d_last, double d_r, double dp_sat) {
  double d = d_last;                                  // (4-58c)
  if (d_cmd - d_last > d_r) d = d_cmd - d_r;          // (4-58a)
  else if (d_cmd - d_last < -d_r) d = d_cmd + d_r;    // (4-58b)
  return std::clamp(d, -dp_sat, dp_sat);              // |D_C| <= DP_SAT
}

double GroMta::gated_command(std::size_t k) const {
  if (fault_[k] == GroMtaFault::kStuck) return stuck_cmd_[k];
  const std::size_t s = static_cast<std::size_t>(side_);
  if (!power_[k] || fault_[k] == GroMtaFault::kOpen || side_failed_[s]) return 0.0;
  const double z = config_.zero_counts[s];
  const double i_cmd = zero_ ? z : static_cast<double>(counts_[k]);
  return config_.side_scale[s] * config_.scale_Am2_per_count * (i_cmd - z);  // (4-57)
}

void GroMta::sample() {
  for (std::size_t k = 0; k < kGroTorquers; ++k) {
    const Eigen::Index e = static_cast<Eigen::Index>(k);
    d_cmd_[e] = gated_command(k);
    d_c_[e] = hysteresis(d_cmd_[e], d_c_[e], config_.residual_Am2, config_.saturation_Am2);
  }
}

void GroMta::command(const std::array<std::int16_t, kGroTorquers>& counts, int tde_side, bool zero_command) {
  side_ = static_cast<int>(side_idx(tde_side));
  zero_ = zero_command;
  for (std::size_t k = 0; k < kGroTorquers; ++k) {
    counts_[k] = std::clamp(static_cast<int>(counts[k]), -config_.max_counts, config_.max_counts);
  }
  sample();
}

void GroMta::command_dipole(const Eigen::Vector3d& d_cmd_Am2) {
  for (int k = 0; k < kGroTorquers; ++k) {
    d_cmd_[k] = d_cmd_Am2[k];
    d_c_[k] = hysteresis(d_cmd_[k], d_c_[k], config_.residual_Am2, config_.saturation_Am2);
  }
}

void GroMta::set_power(int coil, bool on) {
  power_[idx(coil)] = on;
  sample();
}

void GroMta::set_fault(int coil, GroMtaFault fault) {
  const std::size_t k = idx(coil);
  if (fault == GroMtaFault::kStuck && fault_[k] != GroMtaFault::kStuck) {
    stuck_cmd_[k] = d_cmd_[static_cast<Eigen::Index>(k)];
  }
  fault_[k] = fault;
  sample();
}

void GroMta::set_side_failed(int tde_side, bool failed) {
  side_failed_[side_idx(tde_side)] = failed;
  sample();
}

void GroMta::reset() {
  d_cmd_.setZero();
  d_c_.setZero();
}

Eigen::Vector3d GroMta::dipole_b() const {
  Eigen::Vector3d m = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < kGroTorquers; ++k) m += d_c_[static_cast<Eigen::Index>(k)] * config_.axis_b[k];
  return m;
}

Eigen::Vector3d GroMta::torque_b(const Eigen::Vector3d& B_b_T) const { return dipole_b().cross(B_b_T); }

std::array<std::int16_t, kGroTorquers> GroMta::dpm_counts() const {
  std::array<std::int16_t, kGroTorquers> c{};
  if (side_failed_[static_cast<std::size_t>(side_)]) return c;
  const double lim = static_cast<double>(config_.dpm_max_counts);
  for (std::size_t k = 0; k < kGroTorquers; ++k) {
    const double v = std::round(d_c_[static_cast<Eigen::Index>(k)] * config_.dpm_counts_per_Am2);
    c[k] = static_cast<std::int16_t>(std::clamp(v, -lim, lim));
  }
  return c;
}

}  // namespace sim
