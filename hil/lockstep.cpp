// lockstep.cpp - lockstep runner, inproc and socketcan transports (DESIGN.md sec 4-5).
#include "lockstep.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#include <fcntl.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <thread>

#include "fsw_socketcan.h"

namespace hil {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

uint32_t le32(const uint8_t* d) {
    return uint32_t(d[0]) | (uint32_t(d[1]) << 8) | (uint32_t(d[2]) << 16) | (uint32_t(d[3]) << 24);
}

void put_le32(uint8_t* d, uint32_t v) {
    d[0] = uint8_t(v);
    d[1] = uint8_t(v >> 8);
    d[2] = uint8_t(v >> 16);
    d[3] = uint8_t(v >> 24);
}

/// candump -l line: "(sec.usec) channel ID#DATA"
class BusLog {
public:
    BusLog(const std::string& path, std::string channel) : channel_(std::move(channel)) {
        f_ = std::fopen(path.c_str(), "w");
        if (!f_) throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
        std::setvbuf(f_, nullptr, _IOFBF, 1 << 20);
    }
    ~BusLog() {
        if (f_) std::fclose(f_);
    }
    bool enabled = true;
    std::vector<uint32_t> always;
    void write(uint64_t t_us, const fsw_can_frame_t& fr) {
        if (!enabled && std::find(always.begin(), always.end(), fr.id) == always.end()) return;
        static const char hex[] = "0123456789ABCDEF";
        char data[17];
        for (unsigned i = 0; i < fr.dlc && i < 8; ++i) {
            data[2 * i] = hex[fr.data[i] >> 4];
            data[2 * i + 1] = hex[fr.data[i] & 0xF];
        }
        data[2 * std::min<unsigned>(fr.dlc, 8)] = '\0';
        std::fprintf(f_, "(%010llu.%06llu) %s %03X#%s\n", (unsigned long long)(t_us / 1000000),
                     (unsigned long long)(t_us % 1000000), channel_.c_str(), unsigned(fr.id), data);
        ++count_;
    }
    uint64_t count() const { return count_; }

private:
    std::FILE* f_ = nullptr;
    std::string channel_;
    uint64_t count_ = 0;
};

fsw_can_frame_t to_fsw(const sim::CanFrame& s) {
    fsw_can_frame_t f{};
    f.id = s.id;
    f.dlc = s.dlc;
    std::memcpy(f.data, s.data, 8);
    return f;
}

sim::CanFrame to_sim(const fsw_can_frame_t& f) {
    sim::CanFrame s;
    s.id = f.id;
    s.dlc = f.dlc;
    std::memcpy(s.data, f.data, 8);
    return s;
}

}  // namespace

// ------------------------------------------------------------------ inproc

InprocTransport::InprocTransport(std::vector<NodeSpec> nodes, uint32_t step_id) : step_id_(step_id) {
    for (auto& n : nodes) {
        if (!n.ops || !n.node) throw std::runtime_error("inproc node " + n.name + " has no linked code");
        nodes_.push_back(Linked{n, true});
    }
}

void InprocTransport::deliver(const fsw_can_frame_t& f, int from_node) {
    // Breadth-first: a node's outputs are seen by the simulator and by every other node, in the
    // order they were queued, exactly as on a shared bus.
    std::vector<std::pair<fsw_can_frame_t, int>> pending{{f, from_node}};
    for (size_t p = 0; p < pending.size(); ++p) {
        const fsw_can_frame_t fr = pending[p].first;
        const int src = pending[p].second;
        if (src >= 0) inbound_.push_back(fr);
        for (size_t i = 0; i < nodes_.size(); ++i) {
            if (int(i) == src || !nodes_[i].alive) continue;
            auto& n = nodes_[i].spec;
            const bool is_step = fr.id == step_id_;
            const auto t0 = Clock::now();
            n.ops->rx(n.node, &fr);
            fsw_can_frame_t out;
            while (n.ops->tx_pop(n.node, &out) == 1) pending.emplace_back(out, int(i));
            if (is_step) {
                const double us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
                cycle_sum_us_ += us;
                cycle_worst_us_ = std::max(cycle_worst_us_, us);
                ++steps_;
            }
        }
    }
}

void InprocTransport::send(const fsw_can_frame_t& f) { deliver(f, -1); }

bool InprocTransport::recv(fsw_can_frame_t& f, int) {
    if (inbound_pos_ >= inbound_.size()) {
        inbound_.clear();
        inbound_pos_ = 0;
        return false;
    }
    f = inbound_[inbound_pos_++];
    return true;
}

void InprocTransport::kill_node(const std::string& name) {
    for (auto& n : nodes_)
        if (n.spec.name == name) n.alive = false;
}

// ------------------------------------------------------------------ socketcan

SocketcanTransport::SocketcanTransport(const std::string& ifname, std::vector<NodeSpec> nodes,
                                       const std::string& out_dir)
    : ifname_(ifname) {
    fd_ = fsw_socketcan_open(ifname.c_str());
    if (fd_ < 0)
        throw std::runtime_error("cannot open socketcan:" + ifname + ": " + std::strerror(errno) +
                                 " (does the interface exist? try ./pil vm)");
    for (auto& n : nodes) {
        if (n.spawn_argv.empty()) continue;
        const std::string log = out_dir + "/" + n.name + ".log";
        const pid_t pid = fork();
        if (pid < 0) throw std::runtime_error("fork failed");
        if (pid == 0) {
            int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
            if (fd >= 0) {
                dup2(fd, 1);
                dup2(fd, 2);
                close(fd);
            }
            std::vector<char*> argv;
            for (auto& a : n.spawn_argv) argv.push_back(const_cast<char*>(a.c_str()));
            argv.push_back(nullptr);
            execvp(argv[0], argv.data());
            std::fprintf(stderr, "exec %s failed: %s\n", argv[0], std::strerror(errno));
            _exit(127);
        }
        procs_.push_back(Proc{n.name, int(pid)});
        std::fprintf(stderr, "pil: started %s (pid %d), log %s\n", n.name.c_str(), int(pid), log.c_str());
    }
}

SocketcanTransport::~SocketcanTransport() {
    reap(0);
    fsw_socketcan_close(fd_);
}

void SocketcanTransport::send(const fsw_can_frame_t& f) {
    if (fsw_socketcan_send(fd_, &f) != 0)
        throw std::runtime_error(std::string("socketcan send failed: ") + std::strerror(errno));
}

bool SocketcanTransport::recv(fsw_can_frame_t& f, int timeout_ms) {
    const int r = fsw_socketcan_recv(fd_, &f, timeout_ms);
    if (r < 0) throw std::runtime_error(std::string("socketcan recv failed: ") + std::strerror(errno));
    return r == 1;
}

void SocketcanTransport::kill_node(const std::string& name) {
    for (auto& p : procs_) {
        if (p.name == name && p.pid > 0) {
            ::kill(p.pid, SIGKILL);  // only the process this runner started, by its pid
            waitpid(p.pid, nullptr, 0);
            std::fprintf(stderr, "pil: killed %s (pid %d)\n", name.c_str(), p.pid);
            p.pid = -1;
        }
    }
}

void SocketcanTransport::reap(int grace_ms) {
    const auto t0 = Clock::now();
    for (auto& p : procs_) {
        if (p.pid <= 0) continue;
        for (;;) {
            int st = 0;
            const pid_t r = waitpid(p.pid, &st, WNOHANG);
            if (r == p.pid) {
                p.pid = -1;
                break;
            }
            if (seconds_since(t0) * 1000.0 >= grace_ms) {
                ::kill(p.pid, SIGTERM);
                waitpid(p.pid, nullptr, 0);
                p.pid = -1;
                break;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
    }
}

// ------------------------------------------------------------------ runner

RunResult run_lockstep(const RunConfig& cfg, sim::SimModel& model, Transport& bus,
                       const std::vector<NodeSpec>& nodes) {
    RunResult res;
    const auto wall0 = Clock::now();
    BusLog log(cfg.out_dir + "/bus.log", bus.channel());
    log.always = cfg.always_log_ids;

    std::FILE* truth = std::fopen((cfg.out_dir + "/truth.csv").c_str(), "w");
    if (!truth) throw std::runtime_error("cannot write truth.csv in " + cfg.out_dir);
    std::setvbuf(truth, nullptr, _IOFBF, 1 << 20);
    {
        std::fprintf(truth, "t_s");
        for (auto& c : model.truth_columns()) std::fprintf(truth, ",%s", c.c_str());
        std::fprintf(truth, "\n");
    }

    struct NodeState {
        NodeResult r;
        uint32_t done_id;
        uint32_t hello_id;
        uint64_t consecutive_missed = 0;
        bool done_this_tick = false;
    };
    std::vector<NodeState> ns;
    for (auto& n : nodes) ns.push_back(NodeState{NodeResult{n.name}, n.done_id, n.hello_id});

    // Pre-run handshake (socketcan): PING until every node has said HELLO. Not simulation
    // traffic, so not in bus.log; inproc nodes are linked and need none.
    if (!bus.is_inproc()) {
        std::vector<bool> hello(ns.size(), false);
        const uint32_t session = uint32_t(cfg.seed & 0xFFFFFFFFu);
        const auto t0 = Clock::now();
        std::fprintf(stderr, "pil: waiting for flight nodes on %s ...\n", bus.channel().c_str());
        while (!std::all_of(hello.begin(), hello.end(), [](bool b) { return b; })) {
            if (seconds_since(t0) > 30.0) {
                res.handshake_ok = false;
                std::fprintf(stderr, "pil: no HELLO from every node within 30 s\n");
                break;
            }
            fsw_can_frame_t ping{};
            ping.id = cfg.ping_id;
            ping.dlc = 8;
            put_le32(ping.data, session);
            bus.send(ping);
            const auto t1 = Clock::now();
            fsw_can_frame_t f;
            while (seconds_since(t1) < 0.1) {
                if (!bus.recv(f, 20)) continue;
                for (size_t i = 0; i < ns.size(); ++i)
                    if (f.id == ns[i].hello_id && f.dlc >= 4 && le32(f.data) == session) hello[i] = true;
            }
        }
        // Drain handshake leftovers so tick 0 starts on a quiet bus.
        fsw_can_frame_t f;
        while (bus.recv(f, 50)) {
        }
    }

    uint64_t n_ticks = cfg.duration_us / cfg.tick_us;
    const uint64_t progress_every_us =
        cfg.progress_every_s > 0 ? uint64_t(cfg.progress_every_s * 1e6) : std::max<uint64_t>(cfg.duration_us / 10, 1);
    uint64_t next_progress = progress_every_us;
    uint64_t next_truth = 0;
    size_t ground_pos = 0;
    size_t kill_pos = 0;
    std::vector<sim::CanFrame> sensors;
    std::vector<double> row;

    for (uint64_t k = 0; k < n_ticks; ++k) {
        const uint64_t t = k * cfg.tick_us;
        if (cfg.speed > 0.0) {
            const auto due = wall0 + std::chrono::duration_cast<Clock::duration>(
                                         std::chrono::duration<double>(double(t) / 1e6 / cfg.speed));
            if (Clock::now() > due + std::chrono::milliseconds(1))
                ++res.overruns;
            else
                std::this_thread::sleep_until(due);
        }
        while (kill_pos < cfg.kills.size() && cfg.kills[kill_pos].first <= t) {
            bus.kill_node(cfg.kills[kill_pos].second);
            std::fprintf(stderr, "pil: t=%.3f s: fault: %s stops (node killed)\n", double(t) / 1e6,
                         cfg.kills[kill_pos].second.c_str());
            ++kill_pos;
        }
        // Truth at t_k, before the frames of tick k.
        if (t >= next_truth) {
            model.truth_row(row);
            std::fprintf(truth, "%.6f", double(t) / 1e6);
            for (double v : row) std::fprintf(truth, ",%.10g", v);
            std::fprintf(truth, "\n");
            next_truth += cfg.truth_period_us;
        }
        log.enabled = cfg.bus_log_every_ticks <= 1 || (k % cfg.bus_log_every_ticks) == 0 ||
                      t < cfg.bus_log_full_until_us;
        if (cfg.ground_hook) {
            std::vector<fsw_can_frame_t> extra;
            cfg.ground_hook(k, t, extra);
            for (auto& g : extra) {
                log.write(t, g);
                bus.send(g);
                // the harness's own frames do not come back to it from the bus: a ground command addressed to a
                // simulated device (HESSI's IAD_CMD) is handed to the model here
                if (cfg.ground_to_model) model.on_frame(to_sim(g), t);
            }
        }
        while (ground_pos < cfg.ground.size() && cfg.ground[ground_pos].t_us <= t) {
            log.write(t, cfg.ground[ground_pos].frame);
            bus.send(cfg.ground[ground_pos].frame);
            if (cfg.ground_to_model) model.on_frame(to_sim(cfg.ground[ground_pos].frame), t);
            ++ground_pos;
        }
        sensors.clear();
        model.sensor_frames(t, sensors);
        for (auto& s : sensors) {
            const fsw_can_frame_t f = to_fsw(s);
            log.write(t, f);
            bus.send(f);
            if (cfg.observe_sim) cfg.observe_sim(f, t);
        }
        fsw_can_frame_t step{};
        step.id = cfg.step_id;
        step.dlc = 8;
        put_le32(step.data, uint32_t(k));
        step.data[4] = (k + 1 == n_ticks) ? cfg.stop_flag : 0;
        log.write(t, step);
        bus.send(step);

        for (auto& n : ns) n.done_this_tick = false;
        auto all_done = [&]() {
            for (auto& n : ns)
                if (!n.r.dead && !n.done_this_tick) return false;
            return true;
        };
        const auto tick_wall0 = Clock::now();
        fsw_can_frame_t f;
        while (!all_done()) {
            int wait_ms = 0;
            if (!bus.is_inproc()) {
                wait_ms = cfg.tick_timeout_ms - int(seconds_since(tick_wall0) * 1000.0);
                if (wait_ms <= 0) break;
            }
            if (!bus.recv(f, wait_ms)) {
                if (bus.is_inproc()) break;  // nothing pending: the missing DONEs will not come
                continue;
            }
            log.write(t, f);
            bool lockstep_frame = false;
            for (auto& n : ns) {
                if (f.id == n.done_id) {
                    lockstep_frame = true;
                    if (f.dlc >= 4 && le32(f.data) == uint32_t(k))
                        n.done_this_tick = true;
                    else
                        ++n.r.late_frames;
                }
            }
            if (!lockstep_frame) {
                model.on_frame(to_sim(f), t);
                if (cfg.observe) cfg.observe(f, t);
            }
        }
        for (auto& n : ns) {
            if (n.r.dead) continue;
            if (n.done_this_tick) {
                n.consecutive_missed = 0;
                continue;
            }
            ++n.r.missed_ticks;
            if (++n.consecutive_missed >= cfg.dead_ticks) {
                n.r.dead = true;
                n.r.dead_at_tick = k;
                std::fprintf(stderr, "pil: t=%.3f s: node %s declared DEAD after %u missed ticks\n",
                             double(t) / 1e6, n.r.name.c_str(), unsigned(cfg.dead_ticks));
            }
        }
        model.propagate(t, t + cfg.tick_us);
        res.ticks = k + 1;
        if (cfg.stop_when && k + 2 < n_ticks && cfg.stop_when(k, t)) {
            n_ticks = k + 2;  // one more tick, carrying the STOP flag
            std::fprintf(stderr, "pil: t=%.3f s: scenario stop condition met; last tick next\n", double(t) / 1e6);
        }
        if (t + cfg.tick_us >= next_progress) {
            std::fprintf(stderr, "pil: sim t = %8.1f / %.1f s (%3.0f%%), wall %.1f s\n",
                         double(t + cfg.tick_us) / 1e6, double(cfg.duration_us) / 1e6,
                         100.0 * double(t + cfg.tick_us) / double(cfg.duration_us), seconds_since(wall0));
            next_progress += progress_every_us;
        }
    }
    // Frames a node sends after the last DONE (none expected) still belong in the log.
    if (!bus.is_inproc()) {
        fsw_can_frame_t f;
        log.enabled = true;
        while (bus.recv(f, 100)) log.write(n_ticks * cfg.tick_us, f);
    }
    std::fclose(truth);
    res.frames_logged = log.count();
    res.sim_seconds = double(res.ticks * cfg.tick_us) / 1e6;
    res.wall_seconds = seconds_since(wall0);
    for (auto& n : ns) res.nodes.push_back(n.r);
    return res;
}

}  // namespace hil
