// gro_sim_detail.hpp - private to the GroSim implementation files (sim/gro/gro_sim*.cpp): shared constants and the
// benchmark's wall-clock cost timer (GroSim::CostSplit; the simulator is not flight code). Not part of the API.
#pragma once

#include <chrono>

namespace sim::gro_sim_detail {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMuGravityGradient = 3.986005e14;  ///< GRO-2.2.5.3-R1: the seed's mu for Eq 2-37

inline double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

struct AddElapsed {  // adds the scope's wall time to *acc
  double* acc;
  double t0 = now_s();
  ~AddElapsed() { *acc += now_s() - t0; }
};

}  // namespace sim::gro_sim_detail
