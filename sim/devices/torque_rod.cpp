// Torque-rod device model. See torque_rod.hpp.
#include "devices/torque_rod.hpp"

#include <algorithm>
#include <stdexcept>

namespace sim {

TorqueRods::TorqueRods(const TorqueRodConfig& config) : config_(config) {
  if (!(config.current_lsb_A > 0.0) || !(config.sf_A_per_Am2 > 0.0) || !(config.dipole_limit_Am2 > 0.0)) {
    throw std::invalid_argument("TorqueRods: LSB, scale factor and dipole limit must be positive");
  }
  for (auto& a : config_.axis_b) {
    const double n = a.norm();
    if (!(n > 0.0)) {
      throw std::invalid_argument("TorqueRods: rod axis must be non-zero");
    }
    a /= n;
  }
}

void TorqueRods::command(const std::array<std::int16_t, 3>& counts) {
  counts_ = counts;
  for (std::size_t i = 0; i < 3; ++i) {
    current_A_[static_cast<Eigen::Index>(i)] = counts_to_current(counts[i]);
  }
}

void TorqueRods::command_current(const Eigen::Vector3d& current_A) {
  counts_ = {0, 0, 0};
  current_A_ = current_A;
}

Eigen::Vector3d TorqueRods::rod_dipoles_Am2() const {
  const double lim = config_.dipole_limit_Am2;
  Eigen::Vector3d m;
  for (int i = 0; i < 3; ++i) {
    m[i] = std::clamp(current_A_[i] / config_.sf_A_per_Am2, -lim, lim);
  }
  return m;
}

Eigen::Vector3d TorqueRods::dipole_b() const {
  const Eigen::Vector3d m = rod_dipoles_Am2();
  return m.x() * config_.axis_b[0] + m.y() * config_.axis_b[1] + m.z() * config_.axis_b[2] +
         config_.residual_dipole_Am2;
}

Eigen::Vector3d TorqueRods::torque_b(const Eigen::Vector3d& B_b_T) const { return dipole_b().cross(B_b_T); }

}  // namespace sim
