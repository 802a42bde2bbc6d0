// GRO reaction wheel assembly. See gro_rwa.hpp.
#include "devices/gro_rwa.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sim {

namespace {

// The device's count limit times the DBC factor is the DBC field's stated range (gro.dbc [min|max], printed to ~9
// digits): the register and the interface contract agree.
constexpr bool dbc_range_matches(double limit_physical, double dbc_bound) {
  const double d = limit_physical - dbc_bound, tol = 1e-8 * (dbc_bound < 0 ? -dbc_bound : dbc_bound);
  return d <= tol && -d <= tol;
}
static_assert(dbc_range_matches(kGroRwMaxTorqueNm, GRO_ICD_OBC_RW_RW1_CMD_MAX) &&
                  dbc_range_matches(-kGroRwMaxTorqueNm, GRO_ICD_OBC_RW_RW1_CMD_MIN),
              "RWA: +-2047 counts of 4.2256e-4 N m = the DBC range");

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

double sgn(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }

// Piecewise-linear interpolation on strictly increasing nodes x, clamped to the end values (4-54, 4-55).
double table_lookup(const std::vector<double>& x, const std::vector<double>& y, double v) {
  if (v <= x.front()) return y.front();
  if (v >= x.back()) return y.back();
  const auto it = std::upper_bound(x.begin(), x.end(), v);  // first node > v; v in [x[j-1], x[j])
  const std::size_t j = static_cast<std::size_t>(it - x.begin());
  // (4-54a)/(4-55a) form: y_j + (v - x_j) (y_{j-1} - y_j) / (x_{j-1} - x_j)
  return y[j] + (v - x[j]) * (y[j - 1] - y[j]) / (x[j - 1] - x[j]);
}

void check_table(const std::vector<double>& x, const std::vector<double>& y, const char* what) {
  if (x.size() < 2 || x.size() != y.size()) {
    throw std::invalid_argument(std::string("GroRwa: ") + what + " table needs >= 2 nodes of equal length");
  }
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) {
      throw std::invalid_argument(std::string("GroRwa: ") + what + " table has a non-finite entry");
    }
    if (i > 0 && !(x[i] > x[i - 1])) {
      throw std::invalid_argument(std::string("GroRwa: ") + what + " table nodes must increase strictly");
    }
  }
}

}  // namespace

std::array<Eigen::Vector3d, kGroRwaWheels> gro_pyramid_axes(double alpha_rad, double beta_rad) {
  const double ca = std::cos(alpha_rad), sa = std::sin(alpha_rad);
  const double cb = std::cos(beta_rad), sb = std::sin(beta_rad);
  return {Eigen::Vector3d(cb, -ca * sb, sa * sb), Eigen::Vector3d(cb, sa * sb, ca * sb),
          Eigen::Vector3d(cb, -sa * sb, -ca * sb), Eigen::Vector3d(cb, ca * sb, -sa * sb)};
}

GroRwaConfig::GroRwaConfig()
    : axis_b(gro_pyramid_axes(kGroRwPyramidAlphaDeg * kDegToRad, kGroRwPyramidBetaDeg * kDegToRad)) {}

GroRwa::GroRwa(const GroRwaConfig& config) : config_(config) {
  if (!(config_.inertia_kgm2.array() > 0.0).all())
    throw std::invalid_argument("GroRwa: wheel inertia must be positive");
  if (config_.max_counts <= 0) throw std::invalid_argument("GroRwa: max_counts must be positive");
  if (!(config_.coulomb_Nm >= 0.0) || !(config_.viscous_Nms >= 0.0) || !(config_.high_friction_factor >= 0.0)) {
    throw std::invalid_argument("GroRwa: friction coefficients must be >= 0");
  }
  if (!(config_.overspeed_reset_radps <= config_.overspeed_trip_radps) || !(config_.overspeed_reset_radps >= 0.0)) {
    throw std::invalid_argument("GroRwa: overspeed reset speed must be in [0, trip speed]");
  }
  check_table(config_.duty_counts, config_.duty_value, "duty-cycle");
  check_table(config_.curve_speed_radps, config_.curve_torque_Nm, "torque-speed");
  if (config_.duty_counts.front() < 0.0) throw std::invalid_argument("GroRwa: duty table counts must be >= 0");
  for (double x : config_.duty_value) {
    if (x < 0.0 || x > 1.0) throw std::invalid_argument("GroRwa: duty values must be in [0, 1]");
  }
  for (double a : config_.curve_torque_Nm) {
    if (a < 0.0) throw std::invalid_argument("GroRwa: torque-speed curve must be >= 0");
  }
  for (auto& a : config_.axis_b) {
    const double n = a.norm();
    if (!(n > 0.0)) throw std::invalid_argument("GroRwa: wheel axis must be non-zero");
    a /= n;
  }
}

std::size_t GroRwa::idx(int wheel) {
  if (wheel < 0 || wheel >= kGroRwaWheels) throw std::out_of_range("GroRwa: wheel index must be 0..3");
  return static_cast<std::size_t>(wheel);
}

void GroRwa::command(const std::array<std::int16_t, kGroRwaWheels>& counts) {
  for (std::size_t i = 0; i < kGroRwaWheels; ++i) {
    counts_[i] = std::clamp(static_cast<int>(counts[i]), -config_.max_counts, config_.max_counts);
  }
}

void GroRwa::set_power(int wheel, bool on) { power_[idx(wheel)] = on; }

void GroRwa::set_overspeed_protection(int wheel, bool enabled) {
  os_enabled_[idx(wheel)] = enabled;
  update_trip(wheel);
}

void GroRwa::set_fault(int wheel, GroRwaFault fault) {
  const std::size_t i = idx(wheel);
  if (fault == GroRwaFault::kStuckDuty && fault_[i] != GroRwaFault::kStuckDuty) {
    stuck_duty_[i] = applied_duty(wheel);  // frozen at the value before the fault
  }
  fault_[i] = fault;
}

double GroRwa::duty_cycle(int counts) const {
  const double mag = table_lookup(config_.duty_counts, config_.duty_value, std::abs(static_cast<double>(counts)));
  return counts < 0 ? -mag : mag;  // (4-54b)
}

double GroRwa::em_torque(double s_eff_radps) const {
  return table_lookup(config_.curve_speed_radps, config_.curve_torque_Nm, s_eff_radps);
}

double GroRwa::friction_scale(int wheel) const {
  return fault_[idx(wheel)] == GroRwaFault::kHighFriction ? config_.high_friction_factor : 1.0;
}

double GroRwa::friction(int wheel, double speed_radps) const {
  return friction_scale(wheel) * (config_.coulomb_Nm * sgn(speed_radps) + config_.viscous_Nms * speed_radps);
}

double GroRwa::applied_duty(int wheel) const {
  const std::size_t i = idx(wheel);
  if (!power_[i] || fault_[i] == GroRwaFault::kDead) return 0.0;
  if (fault_[i] == GroRwaFault::kStuckDuty) return stuck_duty_[i];
  return duty_cycle(counts_[i]);
}

double GroRwa::motor_torque(int wheel, double speed_radps) const {
  const double x = applied_duty(wheel);
  if (x == 0.0) return 0.0;
  const double n = x * em_torque(sgn(x) * speed_radps);
  if (os_tripped_[idx(wheel)] && n * speed_radps > 0.0) return 0.0;  // overspeed: no motoring
  return n;
}

double GroRwa::wheel_torque(int wheel, double speed_radps) const {
  const double m = motor_torque(wheel, speed_radps);
  if (speed_radps == 0.0) {
    const double nc = friction_scale(wheel) * config_.coulomb_Nm;  // static friction holds up to N_coul
    return m - std::clamp(m, -nc, nc);
  }
  return m - friction(wheel, speed_radps);
}

Eigen::Vector4d GroRwa::wheel_torques(const Eigen::Vector4d& speeds_radps) const {
  Eigen::Vector4d n;
  for (int i = 0; i < kGroRwaWheels; ++i) n[i] = wheel_torque(i, speeds_radps[i]);
  return n;
}

Eigen::Vector3d GroRwa::body_torque(const Eigen::Vector4d& speeds_radps) const {
  const Eigen::Vector4d n = wheel_torques(speeds_radps);
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  for (int i = 0; i < kGroRwaWheels; ++i) t -= n[i] * config_.axis_b[static_cast<std::size_t>(i)];
  return t;
}

void GroRwa::set_momentum(const Eigen::Vector4d& h_Nms) {
  h_ = h_Nms;
  for (int i = 0; i < kGroRwaWheels; ++i) update_trip(i);
}

Eigen::Vector3d GroRwa::momentum_b() const {
  Eigen::Vector3d h = Eigen::Vector3d::Zero();
  for (int i = 0; i < kGroRwaWheels; ++i) h += h_[i] * config_.axis_b[static_cast<std::size_t>(i)];
  return h;
}

void GroRwa::update_trip(int wheel) {
  const std::size_t i = idx(wheel);
  const double s = std::abs(h_[static_cast<Eigen::Index>(i)] / config_.inertia_kgm2[static_cast<Eigen::Index>(i)]);
  if (!os_enabled_[i]) {
    os_tripped_[i] = false;
  } else if (s >= config_.overspeed_trip_radps) {
    os_tripped_[i] = true;
  } else if (s <= config_.overspeed_reset_radps) {
    os_tripped_[i] = false;
  }
}

double GroRwa::net_torque(int wheel, double speed_radps, double coulomb_sign) const {
  return motor_torque(wheel, speed_radps) -
         friction_scale(wheel) * (config_.coulomb_Nm * coulomb_sign + config_.viscous_Nms * speed_radps);
}

void GroRwa::propagate(double duration, int substeps) {
  if (substeps < 1) throw std::invalid_argument("GroRwa::propagate: substeps must be >= 1");
  if (!(duration >= 0.0)) throw std::invalid_argument("GroRwa::propagate: duration must be >= 0");
  const double dt = duration / substeps;
  for (int k = 0; k < substeps; ++k) {
    for (int i = 0; i < kGroRwaWheels; ++i) {
      const double inv_i = 1.0 / config_.inertia_kgm2[i];
      update_trip(i);
      double h = h_[i];
      double remaining = dt;
      // At most: run to a zero crossing, then the rest of the step from rest.
      for (int pass = 0; pass < 3 && remaining > 0.0; ++pass) {
        double cs = sgn(h);  // the Coulomb sign is frozen over a (part) step: the right-hand side stays smooth
        if (h == 0.0) {
          const double n0 = wheel_torque(i, 0.0);
          if (n0 == 0.0) break;  // static friction holds the wheel
          cs = sgn(n0);
        }
        auto f = [&](double hh) { return net_torque(i, hh * inv_i, cs); };
        // RK4 on (h, phi): h' = N_wheel(h / I), phi' = h / I.
        const double k1 = f(h);
        const double h1 = h + 0.5 * remaining * k1;
        const double k2 = f(h1);
        const double h2 = h + 0.5 * remaining * k2;
        const double k3 = f(h2);
        const double h3 = h + remaining * k3;
        const double k4 = f(h3);
        const double hn = h + remaining / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        if (hn * cs > 0.0) {
          phi_[i] += remaining / 6.0 * inv_i * (h + 2.0 * h1 + 2.0 * h2 + h3);
          h = hn;
          break;
        }
        // The speed reaches zero inside the step (on the smooth branch, nearly a straight line there): stop at
        // zero, the angle integrates the triangle, and the rest of the step starts from rest.
        const double t_cross = (h != 0.0) ? remaining * h / (h - hn) : 0.0;
        phi_[i] += 0.5 * h * inv_i * t_cross;
        h = 0.0;
        remaining -= t_cross;
      }
      h_[i] = h;
    }
  }
  for (int i = 0; i < kGroRwaWheels; ++i) update_trip(i);
}

}  // namespace sim
