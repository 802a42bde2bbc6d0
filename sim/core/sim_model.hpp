// sim_model.hpp - what the lockstep harness needs from a spacecraft simulator (DESIGN.md sec 4, 6).
// The simulator knows the flight side only through CAN frames laid out by the generated ICD.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace sim {

/// A classic CAN frame as the simulator sees it (11-bit id, 0..8 bytes).
struct CanFrame {
    uint32_t id = 0;
    uint8_t dlc = 0;
    uint8_t data[8] = {0, 0, 0, 0, 0, 0, 0, 0};
};

/// One spacecraft's environment, dynamics and devices, stepped by the harness.
/// Time is integer microseconds of simulation time (DESIGN.md sec 4).
class SimModel {
public:
    virtual ~SimModel() = default;
    /// Sensor frames sampled at t_us, in the order they go on the bus.
    virtual void sensor_frames(uint64_t t_us, std::vector<CanFrame>& out) = 0;
    /// A frame from a flight node (actuator commands); applied from the next propagate().
    virtual void on_frame(const CanFrame& f, uint64_t t_us) = 0;
    /// Integrate truth from t0_us to t1_us with the commands currently held.
    virtual void propagate(uint64_t t0_us, uint64_t t1_us) = 0;
    /// Column names of the truth history (first column is t_s, added by the harness).
    virtual std::vector<std::string> truth_columns() const = 0;
    /// Truth at the current time, one value per truth_columns() entry.
    virtual void truth_row(std::vector<double>& row) const = 0;
};

}  // namespace sim
