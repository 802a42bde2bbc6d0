// lockstep.hpp - the lockstep runner and its two transports (DESIGN.md sec 4-5).
//
// Each tick k the runner sends the ground frames due at t_k, every sensor frame sampled at t_k,
// then STEP(k); it collects frames until every live flight node has sent DONE(k), applies the
// actuator frames to the simulator and integrates to t_{k+1}. A node that misses DONE for
// `dead_ticks` consecutive ticks is declared dead and the run continues without it. Every frame
// is written to a candump -l log stamped with simulation time.
#pragma once

#include <cstdint>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/sim_model.hpp"
#include "fsw_can.h"

namespace hil {

/// A flight node known to the runner: its DONE/HELLO frame ids for lockstep bookkeeping.
struct NodeSpec {
    std::string name;
    uint32_t done_id = 0;
    uint32_t hello_id = 0;
    /// socketcan only: command line of the node process the runner starts (empty = started
    /// elsewhere); inproc only: the linked node.
    std::vector<std::string> spawn_argv;
    const fsw_node_ops_t* ops = nullptr;
    void* node = nullptr;
};

/// Transport seen from the simulator side.
class Transport {
public:
    virtual ~Transport() = default;
    virtual std::string channel() const = 0;
    virtual void send(const fsw_can_frame_t& f) = 0;
    /// Next frame from the bus; waits at most timeout_ms of wall time (socketcan). Inproc never
    /// waits: it returns false as soon as nothing is pending.
    virtual bool recv(fsw_can_frame_t& f, int timeout_ms) = 0;
    /// Make a node stop responding (inproc: unlinked; socketcan: its process is killed).
    virtual void kill_node(const std::string& name) = 0;
    virtual bool is_inproc() const = 0;
};

/// In-process bus: nodes linked into this process; frames delivered in send order.
class InprocTransport : public Transport {
public:
    InprocTransport(std::vector<NodeSpec> nodes, uint32_t step_id);
    std::string channel() const override { return "inproc"; }
    void send(const fsw_can_frame_t& f) override;
    bool recv(fsw_can_frame_t& f, int timeout_ms) override;
    void kill_node(const std::string& name) override;
    bool is_inproc() const override { return true; }
    /// Flight-node cycle time (STEP delivered -> node returned), wall clock, microseconds.
    double cycle_mean_us() const { return steps_ ? cycle_sum_us_ / double(steps_) : 0.0; }
    double cycle_worst_us() const { return cycle_worst_us_; }
    uint64_t steps() const { return steps_; }

private:
    void deliver(const fsw_can_frame_t& f, int from_node);
    struct Linked {
        NodeSpec spec;
        bool alive = true;
    };
    std::vector<Linked> nodes_;
    std::vector<fsw_can_frame_t> inbound_;
    size_t inbound_pos_ = 0;
    uint32_t step_id_;
    double cycle_sum_us_ = 0.0;
    double cycle_worst_us_ = 0.0;
    uint64_t steps_ = 0;
};

/// Real SocketCAN interface; each flight node is its own process.
class SocketcanTransport : public Transport {
public:
    SocketcanTransport(const std::string& ifname, std::vector<NodeSpec> nodes,
                       const std::string& out_dir);
    ~SocketcanTransport() override;
    std::string channel() const override { return ifname_; }
    void send(const fsw_can_frame_t& f) override;
    bool recv(fsw_can_frame_t& f, int timeout_ms) override;
    void kill_node(const std::string& name) override;
    bool is_inproc() const override { return false; }
    /// Wait for the spawned processes to exit (after the STOP tick); kills stragglers.
    void reap(int grace_ms);

private:
    std::string ifname_;
    int fd_ = -1;
    struct Proc {
        std::string name;
        int pid = -1;
    };
    std::vector<Proc> procs_;
};

/// A ground command or other frame the scenario puts on the bus at a simulation time.
struct ScheduledFrame {
    uint64_t t_us = 0;
    fsw_can_frame_t frame{};
};

struct RunConfig {
    std::string scenario;
    uint64_t seed = 0;
    uint64_t tick_us = 125000;
    uint64_t duration_us = 0;
    uint64_t truth_period_us = 1000000;
    uint32_t dead_ticks = 8;          ///< consecutive missed DONEs before a node is dead
    int tick_timeout_ms = 2000;       ///< socketcan: wall wait for DONE per tick before a miss
    double speed = 0.0;               ///< 0 = as fast as possible; 1.0 = real time
    std::string out_dir;
    uint32_t step_id = 0;
    uint32_t ping_id = 0;
    uint8_t stop_flag = 0x01;
    std::vector<ScheduledFrame> ground;            ///< sorted by t_us
    std::vector<std::pair<uint64_t, std::string>> kills;  ///< (t_us, node name)
    double progress_every_s = 0.0;    ///< 0 = every 10 % of the run
    /// bus.log holds every frame of ticks k with k % bus_log_every_ticks == 0 (1 = every frame).
    /// Long scenarios decimate to keep the log and its decoding small; the run record says so.
    uint32_t bus_log_every_ticks = 1;
    /// Ticks with t < bus_log_full_until_us are logged in full despite the decimation (e.g. a burst
    /// of ground commands and the telemetry that shows their effect).
    uint64_t bus_log_full_until_us = 0;
    /// Frame ids written to bus.log on every tick regardless of decimation (ground commands, acks).
    std::vector<uint32_t> always_log_ids;
    /// Called after every tick; returning true makes the next tick the last one (STOP flag set).
    std::function<bool(uint64_t tick, uint64_t t_us)> stop_when;
    /// Ground operator: called every tick before the scheduled ground frames; may append frames
    /// (e.g. a command that waits for a telemetry condition).
    std::function<void(uint64_t tick, uint64_t t_us, std::vector<fsw_can_frame_t>& out)> ground_hook;
    /// Sees every frame received from the bus (telemetry for the ground operator).
    std::function<void(const fsw_can_frame_t& f, uint64_t t_us)> observe;
    /// Sees every frame the simulator sends (raw sensor data a ground tool reads, e.g. HESSI's SAS packets).
    std::function<void(const fsw_can_frame_t& f, uint64_t t_us)> observe_sim;
    /// Also hand the ground frames (timed and ground_hook) to the model's on_frame: for ground commands to
    /// simulated devices that no flight node relays (HESSI IAD_CMD, sec 6.7). Off for GRO.
    bool ground_to_model = false;
};

struct NodeResult {
    std::string name;
    bool dead = false;
    uint64_t dead_at_tick = 0;
    uint64_t missed_ticks = 0;
    uint64_t late_frames = 0;
};

struct RunResult {
    uint64_t ticks = 0;
    uint64_t frames_logged = 0;
    double sim_seconds = 0.0;
    double wall_seconds = 0.0;
    uint64_t overruns = 0;  ///< ticks that started after their real-time instant (speed > 0)
    std::vector<NodeResult> nodes;
    bool handshake_ok = true;
};

/// Runs one scenario: writes bus.log and truth.csv into cfg.out_dir.
RunResult run_lockstep(const RunConfig& cfg, sim::SimModel& model, Transport& bus,
                       const std::vector<NodeSpec>& nodes);

}  // namespace hil
