// main_hessi.cpp - pil_hessi: runs a HESSI scenario in lockstep, inproc or over SocketCAN.
// Usually started by ./pil run (tools/pil), which resolves ground-command names against the DBC.
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "core/rng.hpp"
#include "devices/iad.hpp"
#include "hessi/hessi_sim.hpp"
#include "lockstep.hpp"
#include "runner_args.hpp"
#include "scenario_file.hpp"

extern "C" {
#include "hessi_acs.h"
#include "hessi_icd.h"
}

using nlohmann::json;

namespace {

constexpr double kDeg = M_PI / 180.0;

void usage(std::FILE* f) {
    std::fprintf(f,
                 "usage: pil_hessi --scenario FILE.json [--bus inproc|socketcan:IF] [--seed N]\n"
                 "                 [--speed X] [--out DIR] [--duration S] [--fsw PATH] [--no-spawn]\n"
                 "                 [--kill-fsw-at S] [--dead-ticks N] [--tick-timeout-ms MS]\n"
                 "\n"
                 "Runs one HESSI scenario in lockstep at 8 Hz: the simulator (truth, magnetometer, torque\n"
                 "rods) against the HESSI ACS flight node, and writes bus.log (candump -l, simulation\n"
                 "time), truth.csv and run.json into DIR.\n"
                 "  --bus inproc           flight node linked into this process (default)\n"
                 "  --bus socketcan:IF     flight node is its own process on interface IF; started by\n"
                 "                         this program (--fsw PATH, default ../fsw/hessi_fsw next to\n"
                 "                         this binary) unless --no-spawn\n"
                 "  --seed N               seed of every random stream (initial conditions, noise)\n"
                 "  --speed X              pace to X times real time (0 = as fast as possible)\n"
                 "  --kill-fsw-at S        kill the flight node at simulation time S (dead-node test)\n"
                 "  --dead-ticks N         consecutive missed DONEs before a node is declared dead\n"
                 "  --tick-timeout-ms MS   socketcan: wall time to wait for DONE before a tick counts missed\n"
                 "The scenario file's keys are described in hil/scenarios/README.md.\n");
}

double num_or_range(const json& v, sim::Rng& rng) {
    if (v.is_array() && v.size() == 2) return rng.uniform(v[0].get<double>(), v[1].get<double>());
    return v.get<double>();
}

double angle_or_random(const json& obj, const char* key, sim::Rng& rng) {
    if (!obj.contains(key) || obj[key].is_string()) return rng.uniform(0.0, 2.0 * M_PI);  // "random"
    return obj[key].get<double>() * kDeg;
}

Eigen::Quaterniond random_quaternion(sim::Rng& rng) {
    // Shoemake's uniform random rotation.
    const double u1 = rng.uniform(), u2 = rng.uniform(), u3 = rng.uniform();
    const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
    Eigen::Quaterniond q(b * std::cos(2 * M_PI * u3), a * std::sin(2 * M_PI * u2), a * std::cos(2 * M_PI * u2),
                         b * std::sin(2 * M_PI * u3));
    return q.normalized();
}

}  // namespace

int main(int argc, char** argv) {
    hil::RunnerArgs args;
    const int st = hil::parse_runner_args(argc, argv, "pil_hessi", usage, args, nullptr);
    if (st >= 0) return st;
    const std::string& scenario_path = args.scenario_path;
    const std::string& bus = args.bus;
    const std::string& out_dir = args.out_dir;
    const uint64_t seed = args.seed;
    const double speed = args.speed, duration_override = args.duration_override, kill_at = args.kill_at;
    const int dead_ticks = args.dead_ticks, tick_timeout_ms = args.tick_timeout_ms;
    json sc;
    if (const int rs = hil::read_scenario("pil_hessi", scenario_path, out_dir, sc); rs >= 0) return rs;

    try {
        // ---------------------------------------------------------------- simulator config
        sim::Rng ic = sim::Rng::stream(seed, "scenario.initial");
        sim::HessiSimConfig cfg;
        cfg.seed = seed;
        const json orbit = sc.value("orbit", json::object());
        cfg.orbit.altitude_m = orbit.value("altitude_km", 600.0) * 1e3;
        cfg.orbit.inclination_rad = orbit.value("inclination_deg", 38.0) * kDeg;
        cfg.orbit.raan_rad = angle_or_random(orbit, "raan_deg", ic);
        cfg.orbit.arg_latitude0_rad = angle_or_random(orbit, "arg_lat_deg", ic);
        cfg.field.theta0_rad = angle_or_random(orbit, "earth_angle_deg", ic);

        const json init = sc.value("initial", json::object());
        const std::string att = init.value("attitude", std::string("random"));
        if (att == "random") cfg.initial.q_ib = random_quaternion(ic);
        else if (att == "identity") cfg.initial.q_ib = Eigen::Quaterniond::Identity();
        else if (att != "sun") throw std::runtime_error("initial.attitude must be random, identity or sun");
        const double wt = num_or_range(init.value("transverse_rate_deg_s", json(6.0)), ic) * kDeg;
        const double phi = ic.uniform(0.0, 2.0 * M_PI);
        const double wz = num_or_range(init.value("spin_rate_deg_s", json(3.0)), ic) * kDeg;
        cfg.initial.omega_b = Eigen::Vector3d(wt * std::cos(phi), wt * std::sin(phi), wz);

        const json s = sc.value("sim", json::object());
        if (s.contains("inertia_kgm2")) {
            const auto d = s["inertia_kgm2"].get<std::vector<double>>();
            if (d.size() != 3) throw std::runtime_error("sim.inertia_kgm2 must have 3 entries");
            cfg.inertia = Eigen::Vector3d(d[0], d[1], d[2]).asDiagonal();
        }
        if (s.contains("inertia_products_kgm2")) {
            // [Ixy, Ixz, Iyz], kg m2: imbalance (a 0.1 deg principal-axis tilt is Ixz ~ (Iz - Ix) * 1.75e-3)
            const auto d = s["inertia_products_kgm2"].get<std::vector<double>>();
            if (d.size() != 3) throw std::runtime_error("sim.inertia_products_kgm2 must have 3 entries");
            cfg.inertia(0, 1) = cfg.inertia(1, 0) = d[0];
            cfg.inertia(0, 2) = cfg.inertia(2, 0) = d[1];
            cfg.inertia(1, 2) = cfg.inertia(2, 1) = d[2];
        }
        // IAD settings (seed sec 6.7): the +X / +Y array angles from the micrometer displacements
        const sim::IadConfig iad;
        if (s.contains("iad_displacement_m")) {
            const auto d = s["iad_displacement_m"].get<std::vector<double>>();
            if (d.size() != 2) throw std::runtime_error("sim.iad_displacement_m must be [d_x, d_y] (m)");
            cfg.inertia += sim::iad_inertia_delta(sim::iad_array_angle(d[0], iad), sim::iad_array_angle(d[1], iad), iad);
        }
        const bool about_principal = init.value("spin_about", std::string("z")) == "principal";
        if (about_principal) {
            // steady spin about the principal axis nearest Z_B (the state a balanced-out nutation leaves)
            if (wt != 0.0) throw std::runtime_error("initial.spin_about = principal needs transverse_rate_deg_s = 0");
            cfg.initial.omega_b = wz * sim::principal_spin_axis(cfg.inertia);
        } else if (init.contains("spin_about") && init["spin_about"] != "z") {
            throw std::runtime_error("initial.spin_about must be z or principal");
        }
        cfg.gravity_gradient = s.value("gravity_gradient", true);
        cfg.substeps = s.value("substeps", 4);
        cfg.mag.noise_sigma_T = s.value("mag_noise_sigma_T", sim::kMagNoiseSigmaT);
        if (s.value("mag_tqr_coupling", std::string("zero")) == "P21") cfg.mag.tqr_coupling_V_per_A = sim::kMagTqrCouplingP21;
        if (s.contains("residual_dipole_Am2")) {
            const auto d = s["residual_dipole_Am2"].get<std::vector<double>>();
            cfg.tqr.residual_dipole_Am2 = Eigen::Vector3d(d.at(0), d.at(1), d.at(2));
        }
        cfg.sc_time_epoch_ticks = s.value("sc_time_epoch_ticks", 0u);
        const json sun = sc.value("sun", json::object());
        cfg.sun.ecliptic_longitude0_rad = angle_or_random(sun, "ecliptic_longitude_deg", ic);
        if (att == "sun") {
            // +Z_B pointed sun_offset_deg away from the Sun (in a seeded direction), seeded roll
            const sim::SunModel sm(cfg.sun);
            const sim::CircularOrbit orb(cfg.orbit);
            const Eigen::Vector3d s_i = sm.direction_from(orb.position_eci(0.0), 0.0);
            const Eigen::Vector3d perp = s_i.unitOrthogonal();
            const double az = ic.uniform(0.0, 2.0 * M_PI);
            const Eigen::Vector3d axis = Eigen::AngleAxisd(az, s_i) * perp;
            const Eigen::Vector3d z_i = Eigen::AngleAxisd(init.value("sun_offset_deg", 0.0) * kDeg, axis) * s_i;
            // the body axis put there: Z_B, or (spin_about principal) the angular-momentum direction
            const Eigen::Vector3d a_b = about_principal ? Eigen::Vector3d((cfg.inertia * cfg.initial.omega_b).normalized())
                                                        : Eigen::Vector3d::UnitZ();
            const Eigen::Quaterniond q0 = Eigen::Quaterniond::FromTwoVectors(a_b, z_i);
            cfg.initial.q_ib = (q0 * Eigen::AngleAxisd(ic.uniform(0.0, 2.0 * M_PI), a_b)).normalized();
        }
        cfg.albedo.enabled = s.value("albedo", true);
        if (s.value("eclipse", std::string("cylindrical")) == "conical") cfg.eclipse.model = sim::EclipseModel::kConical;
        cfg.css.noise_sigma_A = s.value("css_noise_sigma_A", cfg.css.noise_sigma_A);

        // ---------------------------------------------------------------- run config
        hil::RunConfig rc;
        rc.scenario = sc.value("name", std::string("unnamed"));
        rc.seed = seed;
        rc.tick_us = sc.value("tick_us", 125000ull);
        const double dur = duration_override > 0 ? duration_override : sc.value("duration_s", 600.0);
        rc.duration_us = uint64_t(std::llround(dur * 1e6));
        rc.truth_period_us = uint64_t(std::llround(sc.value("truth_period_s", 1.0) * 1e6));
        rc.dead_ticks = uint32_t(dead_ticks > 0 ? dead_ticks : sc.value("dead_ticks", 8));
        rc.tick_timeout_ms = tick_timeout_ms > 0 ? tick_timeout_ms : sc.value("tick_timeout_ms", 2000);
        rc.speed = speed;
        rc.out_dir = out_dir;
        rc.step_id = HESSI_ICD_STEP_FRAME_ID;
        rc.ping_id = HESSI_ICD_PING_FRAME_ID;
        rc.stop_flag = HESSI_STEP_FLAG_STOP;
        rc.progress_every_s = sc.value("progress_every_s", 0.0);
        uint8_t seq = 0;
        // Ground operator: timed entries ({t_s, ...}) go out at their time; sequential entries
        // ({when_mode, delay_s, ...} or {delay_s, ...}) fire in order, each after the previous one,
        // once telemetry (TLM_A.MODE of the last tick) shows `when_mode`, plus `delay_s`.
        struct Sequential {
            int when_mode = -1;
            uint64_t delay_us = 0;
            fsw_can_frame_t frame{};
            std::string what;
        };
        auto sequential = std::make_shared<std::vector<Sequential>>();
        for (const auto& g : sc.value("ground", json::array())) {
            hessi_icd_param_set_t m{};
            if (!g.contains("param_id"))
                throw std::runtime_error("ground entry without param_id (run through ./pil, which resolves names)");
            m.param_id = g["param_id"].get<uint16_t>();
            m.cmd_seq = g.value("seq", seq);
            ++seq;
            m.cmd_flags = g.value("flags", uint8_t(0));
            m.param_value = g["value"].get<float>();
            fsw_can_frame_t fr{};
            fr.id = HESSI_ICD_PARAM_SET_FRAME_ID;
            fr.dlc = uint8_t(hessi_icd_param_set_pack(fr.data, &m, 8));
            if (g.contains("t_s")) {
                hil::ScheduledFrame sf;
                sf.t_us = uint64_t(std::llround(g["t_s"].get<double>() * 1e6));
                sf.frame = fr;
                rc.ground.push_back(sf);
            } else {
                Sequential q;
                q.when_mode = g.value("when_mode", -1);
                q.delay_us = uint64_t(std::llround(g.value("delay_s", 0.0) * 1e6));
                q.frame = fr;
                q.what = g.value("cmd", std::string("id ") + std::to_string(m.param_id)) + " = " +
                         std::to_string(g["value"].get<double>());
                sequential->push_back(q);
            }
        }
        struct OperatorState {
            size_t pos = 0;
            int mode = -1;
            bool armed = false;
            uint64_t armed_us = 0;
            std::vector<std::pair<double, std::string>> fired;
        };
        auto op = std::make_shared<OperatorState>();
        struct ModeChange {
            double t_s;
            int mode;
            int flag;
        };
        auto modes = std::make_shared<std::vector<ModeChange>>();
        rc.observe = [op, modes](const fsw_can_frame_t& f, uint64_t t) {
            if (f.id != HESSI_ICD_TLM_A_FRAME_ID || f.dlc != HESSI_ICD_TLM_A_LENGTH) return;
            hessi_icd_tlm_a_t m{};
            if (hessi_icd_tlm_a_unpack(&m, f.data, f.dlc) != 0) return;
            op->mode = m.mode;
            if (modes->empty() || modes->back().mode != m.mode || modes->back().flag != m.to_idle_flag)
                modes->push_back(ModeChange{double(t) / 1e6, m.mode, m.to_idle_flag});
        };
        if (!sequential->empty()) {
            rc.ground_hook = [op, sequential](uint64_t, uint64_t t, std::vector<fsw_can_frame_t>& out) {
                while (op->pos < sequential->size()) {
                    const Sequential& q = (*sequential)[op->pos];
                    if (!op->armed) {
                        if (q.when_mode >= 0 && op->mode != q.when_mode) return;
                        op->armed = true;
                        op->armed_us = t;
                    }
                    if (t < op->armed_us + q.delay_us) return;
                    out.push_back(q.frame);
                    op->fired.emplace_back(double(t) / 1e6, q.what);
                    std::fprintf(stderr, "pil: t=%.3f s: ground operator sends %s\n", double(t) / 1e6, q.what.c_str());
                    op->armed = false;
                    ++op->pos;
                }
            };
        }
        if (sc.contains("stop_after_mode")) {
            // end the run `after_s` after telemetry first shows `mode` (e.g. 2 h into Normal)
            const int stop_mode = sc["stop_after_mode"].value("mode", 4);
            const double after_s = sc["stop_after_mode"].value("after_s", 3600.0);
            const int nth = sc["stop_after_mode"].value("nth", 0);  // 0 = first entry
            rc.stop_when = [modes, stop_mode, after_s, nth](uint64_t, uint64_t t) {
                int n = 0;
                for (size_t i = 0; i < modes->size(); ++i) {
                    const auto& mc = (*modes)[i];
                    if (mc.mode != stop_mode || (i > 0 && (*modes)[i - 1].mode == stop_mode)) continue;
                    if (n++ == nth) return double(t) / 1e6 >= mc.t_s + after_s;
                }
                return false;
            };
        }
        rc.always_log_ids = {HESSI_ICD_PARAM_SET_FRAME_ID, HESSI_ICD_CMD_ACK_FRAME_ID};
        rc.bus_log_every_ticks = sc.value("bus_log_every_ticks", 1u);
        rc.bus_log_full_until_us = uint64_t(std::llround(sc.value("bus_log_full_until_s", 0.0) * 1e6));
        std::stable_sort(rc.ground.begin(), rc.ground.end(),
                         [](const hil::ScheduledFrame& a, const hil::ScheduledFrame& b) { return a.t_us < b.t_us; });
        for (const auto& f : sc.value("faults", json::array()))
            if (f.contains("kill_node"))
                rc.kills.emplace_back(uint64_t(std::llround(f.value("t_s", 0.0) * 1e6)), f["kill_node"].get<std::string>());
        if (kill_at >= 0) rc.kills.emplace_back(uint64_t(std::llround(kill_at * 1e6)), "ACS");
        std::sort(rc.kills.begin(), rc.kills.end());

        // ---------------------------------------------------------------- nodes and transport
        static hessi_acs_t acs;  // the linked flight node (inproc); one state struct
        hessi_acs_init(&acs);
        hil::NodeSpec node;
        node.name = "ACS";
        node.done_id = HESSI_ICD_DONE_ACS_FRAME_ID;
        node.hello_id = HESSI_ICD_HELLO_ACS_FRAME_ID;
        std::unique_ptr<hil::Transport> transport;
        hil::InprocTransport* inproc = nullptr;
        std::string transport_name;
        if (bus == "inproc") {
            node.ops = &HESSI_ACS_OPS;
            node.node = &acs;
            auto t = std::make_unique<hil::InprocTransport>(std::vector<hil::NodeSpec>{node}, rc.step_id);
            inproc = t.get();
            transport = std::move(t);
            transport_name = "inproc";
        } else if (bus.rfind("socketcan:", 0) == 0 && bus.size() > 10) {
            if (args.spawn) node.spawn_argv = {hil::flight_binary(args, "hessi_fsw"), "--bus", bus};
            transport = std::make_unique<hil::SocketcanTransport>(bus.substr(10), std::vector<hil::NodeSpec>{node}, out_dir);
            transport_name = bus;
        } else {
            std::fprintf(stderr, "pil_hessi: --bus must be inproc or socketcan:<if>, got '%s'\n", bus.c_str());
            return 2;
        }

        sim::HessiSim model(cfg);
        for (const auto& d : sc.value("disturbances", json::array())) {
            // {"t_s", "until_s", "torque_Nm": [x, y, z], "frame": "body" | "inertial"}
            const auto T = d.at("torque_Nm").get<std::vector<double>>();
            if (T.size() != 3) throw std::runtime_error("disturbances[].torque_Nm must have 3 entries");
            const std::string frame = d.value("frame", std::string("body"));
            if (frame != "body" && frame != "inertial" && frame != "sun")
                throw std::runtime_error("disturbances[].frame must be body, inertial or sun");
            Eigen::Vector3d Tv(T[0], T[1], T[2]);
            if (frame == "sun") {
                // inertial axes built on the Sun direction at t = 0: z = Sun, x = a fixed perpendicular
                const sim::SunModel sm(cfg.sun);
                const sim::CircularOrbit orb(cfg.orbit);
                const Eigen::Vector3d z = sm.direction_from(orb.position_eci(0.0), 0.0).normalized();
                const Eigen::Vector3d x = z.unitOrthogonal(), y = z.cross(x);
                Tv = T[0] * x + T[1] * y + T[2] * z;
            }
            const double t0 = d.value("t_s", 0.0), t1 = d.value("until_s", 1e30);
            if (!(t1 > t0)) throw std::runtime_error("disturbances[]: until_s must exceed t_s");
            model.schedule_disturbance(uint64_t(std::llround(t0 * 1e6)),
                                       t1 >= 1e18 ? UINT64_MAX : uint64_t(std::llround(t1 * 1e6)),
                                       Tv, frame != "body");
        }
        for (const auto& f : sc.value("faults", json::array()))
            if (f.contains("device"))
                model.schedule_fault(uint64_t(std::llround(f.value("t_s", 0.0) * 1e6)), f["device"].get<std::string>(),
                                     f.value("mode", std::string("dead")));
        std::fprintf(stderr,
                     "pil: %s on %s, seed %llu, %.0f s: orbit %.0f km / %.1f deg, tip-off |w_t| = %.2f deg/s, "
                     "spin %.2f deg/s\n",
                     rc.scenario.c_str(), transport_name.c_str(), (unsigned long long)seed, dur,
                     cfg.orbit.altitude_m / 1e3, cfg.orbit.inclination_rad / kDeg, wt / kDeg, wz / kDeg);
        const hil::RunResult r = hil::run_lockstep(rc, model, *transport, {node});
        if (auto* sct = dynamic_cast<hil::SocketcanTransport*>(transport.get())) sct->reap(5000);

        std::ostringstream extra;
        extra.precision(10);
        extra << "  \"initial\": {\"q_ib\": [" << cfg.initial.q_ib.w() << ", " << cfg.initial.q_ib.x() << ", "
              << cfg.initial.q_ib.y() << ", " << cfg.initial.q_ib.z() << "], \"omega_b\": [" << cfg.initial.omega_b.x()
              << ", " << cfg.initial.omega_b.y() << ", " << cfg.initial.omega_b.z()
              << "], \"raan_deg\": " << cfg.orbit.raan_rad / kDeg << ", \"arg_lat_deg\": "
              << cfg.orbit.arg_latitude0_rad / kDeg << ", \"altitude_km\": " << cfg.orbit.altitude_m / 1e3
              << ", \"inclination_deg\": " << cfg.orbit.inclination_rad / kDeg
              << ", \"sun_ecliptic_longitude_deg\": " << cfg.sun.ecliptic_longitude0_rad / kDeg
              << ", \"principal_axis_tilt_deg\": " << sim::principal_axis_tilt(cfg.inertia) / kDeg
              << ", \"principal_axis_b\": [" << sim::principal_spin_axis(cfg.inertia).x() << ", "
              << sim::principal_spin_axis(cfg.inertia).y() << ", " << sim::principal_spin_axis(cfg.inertia).z()
              << "]},\n";
        extra << "  \"mode_log\": [";
        for (size_t i = 0; i < modes->size(); ++i)
            extra << (i ? ", " : "") << "{\"t_s\": " << (*modes)[i].t_s << ", \"mode\": " << (*modes)[i].mode
                  << ", \"to_idle_flag\": " << (*modes)[i].flag << "}";
        extra << "],\n";
        extra << "  \"ground_operator\": [";
        for (size_t i = 0; i < op->fired.size(); ++i)
            extra << (i ? ", " : "") << "{\"t_s\": " << op->fired[i].first << ", \"cmd\": \"" << op->fired[i].second << "\"}";
        extra << "],\n";
        extra << "  \"sim\": {\"tqr_frames\": " << model.tqr_frames() << ", \"bad_frames\": " << model.bad_frames()
              << "}";
        if (inproc) {
            extra << ",\n  \"fsw_cycle\": {\"source\": \"inproc\", \"steps\": " << inproc->steps()
                  << ", \"mean_us\": " << inproc->cycle_mean_us() << ", \"worst_us\": " << inproc->cycle_worst_us()
                  << "}";
        }
        hil::write_run_json(out_dir + "/run.json", rc, r, transport_name, extra.str());
        std::fprintf(stderr, "pil: done: %.1f sim s in %.2f wall s (%.0fx real time), %llu frames\n", r.sim_seconds,
                     r.wall_seconds, r.wall_seconds > 0 ? r.sim_seconds / r.wall_seconds : 0.0,
                     (unsigned long long)r.frames_logged);
        return r.handshake_ok ? 0 : 3;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "pil_hessi: error: %s\n", e.what());
        return 1;
    }
}
