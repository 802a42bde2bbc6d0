// main_gro.cpp - pil_gro: runs a GRO scenario in lockstep (128-ms ticks on the gro.dbc bus), inproc or over
// SocketCAN, with the GRO simulator (sim/gro/gro_sim.hpp) and the flight nodes the scenario names (the OBC; the ACE
// is a later issue). Usually started by ./pil run (tools/pil).
// The scenario becomes a run in gro_scenario.cpp (pure), the bus in transport_factory.cpp, DDS truth and control
// in gro_dds_control.cpp; this file wires them and writes run.json.
//
// Seed 000 Sec 3 (SCIO: initialization report, repeatable runs, status every 10 %, time-ordered inputs), digest I
// sec 4 (lockstep). Requirements: GRO-3.1.1-R2, GRO-3.1.1-R7, GRO-3.1.2-R1, GRO-3.1.2-R6, GRO-3.1.2-R7,
// GRO-3.1.3-R1, GRO-3.1.3-R2.
#include <cstdio>
#include <exception>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

extern "C" {
#include "gro_icd.h"
#include "gro_obc.h"
}

#include "gro/gro_sim.hpp"
#include "gro_scenario.hpp"
#include "lockstep.hpp"
#include "run_record.hpp"
#include "runner_args.hpp"
#include "scenario_file.hpp"
#include "scenario_schema.hpp"
#include "transport_factory.hpp"

#ifdef PIL_GRO_DDS
#include "gro_dds_control.hpp"
#endif

namespace {

constexpr double kDeg = M_PI / 180.0;

void usage(std::FILE* f) {
  std::fprintf(f,
               "usage: pil_gro --scenario FILE.json [--bus inproc|socketcan:IF] [--seed N] [--speed X]\n"
               "               [--out DIR] [--duration S] [--dead-ticks N] [--tick-timeout-ms MS]\n"
               "               [--dds] [--dds-domain N] [--fsw PATH] [--no-spawn]\n"
               "\n"
               "Runs one GRO scenario in lockstep at 128-ms ticks on the gro.dbc bus: the simulator (profile,\n"
               "truth integration, every sensor and actuator in counts) against the flight nodes the scenario\n"
               "names (\"nodes\": [\"OBC\"]; none = open loop; the ACE is a later issue), and writes\n"
               "bus.log (candump -l, simulation time), truth.csv and run.json into DIR.\n"
               "  --bus inproc           nodes linked into this process (default)\n"
               "  --bus socketcan:IF     frames on SocketCAN interface IF; the OBC node is started as its own\n"
               "                         process (build/fsw/gro_obc_fsw, or --fsw PATH) unless --no-spawn\n"
               "  --seed N               seed of every random stream (noise, unit errors; default 1)\n"
               "  --speed X              pace to X times real time (0 = as fast as possible)\n"
               "  --duration S           override the scenario's duration_s\n"
               "  --kill-fsw-at S        kill the OBC node at simulation time S (dead-node test)\n"
               "  --dds                  publish truth and accept PAUSE/RESUME/STOP/FAULT over Cyclone DDS\n"
               "                         (loopback; needs a PIL_DDS build); --dds-domain N picks the domain\n"
               "\n"
               "Scenario keys (all optional except where noted; the file is checked against\n"
               "hil/scenarios/schema/gro.schema.json first: an unknown key, a wrong type or a value out of range\n"
               "exits 2 naming the key, the allowed range and the unit):\n"
               "  name, spacecraft (\"gro\"), description, duration_s (600), tick_us (128000),\n"
               "  truth_period_s (1.0), progress_every_s (10 %% of the run), dead_ticks, tick_timeout_ms,\n"
               "  bus_log_every_ticks, bus_log_full_until_s, criteria (evaluated by ./pil, ignored here),\n"
               "  epoch: {jd_tt: 2448353.5} or {date_tt: \"1991-04-07T00:00:00\"} (TT)\n"
               "  orbit: {altitude_km: 450, inclination_deg: 28.5, raan_deg: 0, arg_lat_deg: 0} (circular) or\n"
               "         {a_km, e, inclination_deg, raan_deg, argp_deg, mean_anomaly_deg}; j2: true\n"
               "  attitude: {mode: dynamics|prescribed, initial: \"identity\" | {q_ib: [w,x,y,z]} |\n"
               "            {target_ra_deg, target_dec_deg} (seed Eqs 2-1..2-4: Z at the target, X toward the\n"
               "            Sun) | {sun_body: [x,y,z], roll_about_sun_deg}, omega_b_deg_s: [3],\n"
               "            wheel_speed_rpm: [4] or wheel_momentum_Nms: [4], wheels: rwa|held}\n"
               "  prescribed: [{type: hold, duration_s} | {type: slew, duration_s, axis: [x,y,z] (body) or\n"
               "              to_q: [w,x,y,z], rate_deg_s (peak for smooth) or angle_deg, profile:\n"
               "              constant|smooth} | {type: maneuver, to_q: [w,x,y,z] (long_way) or axis + angle_deg,\n"
               "              law: trapezoid|sin2|constant, duration_s (0 = shortest), max_rate_deg_s (0.1),\n"
               "              max_accel_deg_s2 (0.001146)}]  (attitude.mode prescribed; maneuvers: seed 2.2.6)\n"
               "  sim: {inertia_kgm2: [Ixx,Iyy,Izz,Ixy,Ixz,Iyz] (Table P-1), cm_m: [3], igrf_degree: 8,\n"
               "        field_bias_nT: [3], torques: {gravity_gradient, aero, srp, residual_dipole, magnetic,\n"
               "        thrusters}, residual_dipole_Am2: [3], density_scale, density_kg_m3,\n"
               "        corotating_atmosphere, eclipse: cylindrical|conical, aberration, profile_step_s (120),\n"
               "        unit_errors, noise, iru_low_range: [3 bools], sa_steps: [2], hga_steps: [2],\n"
               "        internal_motion (false: arrays and HGA as moving parts, I_T(t), CM(t), L_SA + L_HGA),\n"
               "        amb: {rel_tol, abs_tol, k_initial, k_max}, wheel_inertia_kgm2: [4] (truth wheels, D-133),\n"
               "        cm_offset_m: [3] (truth CM - nominal, D-131), propellant_kg (1931), dry_mass_kg (13555)}\n"
               "  faults: [{t_s, device: IRU1-6|FSS1-2|CSS1-4|TAM1-2|FHST1-2|TACH1-4|RW1-4|MTA1-3|ACT1-8|OAT1-4,\n"
               "           mode: none|stuck|dead|biased|noisy|intermittent|high_friction (RW), bias, sigma,\n"
               "           probability, axis (TAM)}]\n"
               "  ground: [{t_s, frames: [{id, data: [bytes]}], what}] - ./pil encodes {t_s, cmd: MNEMONIC, value}\n"
               "          (fsw/gro/obc/cmd/gro_cmd_dict.tsv) and {t_s, uplink_ephemeris: true} into these frames\n"
               "  nodes: [] or [\"OBC\"]\n"
               "  dds: {truth_rate_hz: 10, domain: 0}\n");
}

const char* mode_name(const sim::GroSimConfig& cfg) {
  return cfg.mode == sim::GroAttitudeMode::kPrescribed ? "prescribed" : "dynamics";
}

/// run.json: everything after the common keys (12 significant digits, as the record always had).
hil::RunRecord gro_record(hil::RunRecord rec, const hil::GroRunSetup& setup, const sim::GroSim& model,
                          const hil::RunResult& r, const hil::TransportSetup& t, const gro_obc_t& obc) {
  auto n = [](double v) { return hil::rec_sig(v, 12); };
  const sim::GroSimConfig& cfg = setup.sim;
  const sim::AmbCounters ac = model.integrator_counters();
  const sim::GroSim::CostSplit& cs = model.cost_split();
  const sim::GroFrameCounters& fc = model.frame_counters();
  const Eigen::Quaterniond& q0 = model.config().q_ib0;
  const sim::KeplerElements& el = cfg.orbit.elements;
  rec["spacecraft"] = "gro";
  rec["cost_split_s"] = {{"integrator", n(cs.integrate_s - cs.env_in_integrate_s)},
                         {"environment_in_derivative", n(cs.env_in_integrate_s)},
                         {"environment_profile", n(cs.env_s)},
                         {"devices", n(cs.devices_s)},
                         {"torque_evaluations", cs.torque_evaluations}};
  rec["mode"] = mode_name(cfg);
  rec["epoch_jd_tt"] = n(cfg.epoch_jd_tt);
  rec["sclk_epoch_s"] = n(model.sclk_epoch_s());
  hil::RunRecord init;
  init["q_ib"] = {n(q0.w()), n(q0.x()), n(q0.y()), n(q0.z())};
  init["omega_b"] = {n(cfg.omega_b0.x()), n(cfg.omega_b0.y()), n(cfg.omega_b0.z())};
  init["wheel_momentum_Nms"] = {n(cfg.wheel_momentum0_Nms[0]), n(cfg.wheel_momentum0_Nms[1]),
                                n(cfg.wheel_momentum0_Nms[2]), n(cfg.wheel_momentum0_Nms[3])};
  init["a_km"] = n(el.a_m / 1e3);
  init["e"] = n(el.e);
  init["inclination_deg"] = n(el.i_rad / kDeg);
  init["raan_deg"] = n(el.raan_rad / kDeg);
  init["argp_deg"] = n(el.argp_rad / kDeg);
  init["mean_anomaly_deg"] = n(el.mean_anomaly_rad / kDeg);
  init["j2"] = cfg.orbit.j2_secular;
  rec["initial"] = init;
  const Eigen::Matrix3d& I = model.config().inertia_b;
  hil::RunRecord c;
  c["inertia_kgm2"] = {n(I(0, 0)), n(I(1, 1)), n(I(2, 2)), n(I(0, 1)), n(I(0, 2)), n(I(1, 2))};
  {
    const Eigen::Vector4d& iw = model.rwa().config().inertia_kgm2;
    c["wheel_inertia_kgm2"] = {n(iw[0]), n(iw[1]), n(iw[2]), n(iw[3])};
  }
  c["cm_offset_m"] = {n(cfg.cm_offset_b_m.x()), n(cfg.cm_offset_b_m.y()), n(cfg.cm_offset_b_m.z())};
  c["propellant_kg"] = n(cfg.propellant_kg);
  c["dry_mass_kg"] = n(cfg.dry_mass_kg);
  c["igrf_degree"] = cfg.igrf_degree;
  c["torques"] = {{"gravity_gradient", cfg.torques.gravity_gradient}, {"aero", cfg.torques.aero},
                  {"srp", cfg.torques.srp},  {"residual_dipole", cfg.torques.residual_dipole},
                  {"magnetic", cfg.torques.magnetic}, {"thrusters", cfg.torques.thrusters}};
  c["wheels"] = cfg.wheels_held ? "held" : "rwa";
  c["aberration"] = cfg.aberration;
  c["unit_errors"] = cfg.unit_errors;
  c["internal_motion"] = cfg.internal_motion;
  c["noise"] = cfg.sensor_noise;
  c["profile_step_s"] = n(cfg.profile_step_s);
  c["iru_low_range"] = {cfg.iru.initial_low_range[0], cfg.iru.initial_low_range[1], cfg.iru.initial_low_range[2]};
  rec["config"] = c;
  rec["sim"] = {{"frames_received", fc.received}, {"frames_applied", fc.applied}, {"frames_ignored", fc.ignored},
                {"bad_frames", fc.bad},           {"foreign_frames", fc.foreign},
                {"rejected_frames", fc.rejected}, {"propellant_used_kg", n(model.propellant_used_kg())},
                {"mass_kg", n(model.mass_kg())},  {"orbit_integrated", model.orbit_integrated()}};
  rec["integrator"] = {{"steps", ac.steps},
                       {"rejected", ac.rejected},
                       {"halvings", ac.halvings},
                       {"doublings", ac.doublings},
                       {"halvings_refused", ac.halvings_refused},
                       {"restarts", ac.restarts},
                       {"rebases", ac.rebases},
                       {"evaluations", ac.evaluations},
                       {"startup_evaluations", ac.startup_evaluations},
                       {"evaluations_per_sim_s", n(r.sim_seconds > 0 ? double(ac.evaluations) / r.sim_seconds : 0.0)}};
  if (t.inproc && setup.with_obc) {
    rec["fsw_cycle"] = {{"source", "inproc"},
                        {"steps", t.inproc->steps()},
                        {"mean_us", n(t.inproc->cycle_mean_us())},
                        {"worst_us", n(t.inproc->cycle_worst_us())}};
    rec["obc"] = {{"acadmd", int(obc.acadmd)},
                  {"cmd_accepted", obc.cmd.accepted},
                  {"cmd_rejected", obc.cmd.rejected_total},
                  {"unknown_id", obc.err.unknown_id},
                  {"bad_dlc", obc.err.bad_dlc},
                  {"tx_dropped", obc.tx_dropped},
                  {"eph_load_rejected", obc.err.eph_load_rejected}};
  }
  return rec;
}

}  // namespace

int main(int argc, char** argv) {
  hil::RunnerArgs args;
  int dds_domain = -1;
  bool use_dds = false;
  const int st = hil::parse_runner_args(argc, argv, "pil_gro", usage, args,
                                        [&](const std::string& o, const std::function<std::string()>& value) {
                                          if (o == "--dds") use_dds = true;
                                          else if (o == "--dds-domain") dds_domain = std::stoi(value());
                                          else return false;
                                          return true;
                                        });
  if (st >= 0) return st;
#ifndef PIL_GRO_DDS
  (void)dds_domain;
  if (use_dds) {
    std::fprintf(stderr, "pil_gro: --dds needs a build with PIL_DDS=ON (Cyclone DDS)\n");
    return 2;
  }
#endif
  nlohmann::json sc;
  if (const int rs = hil::read_scenario("pil_gro", args.scenario_path, args.out_dir, sc); rs >= 0) return rs;
  if (const int rs = hil::check_scenario_schema("pil_gro", args.scenario_path, sc, "gro"); rs >= 0) return rs;
  hil::GroRunSetup setup;
  try {
    setup = hil::gro_setup_from_scenario(sc, args);
    hil::parse_bus(args.bus);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pil_gro: %s\n", e.what());
    return 2;
  }
  for (const auto& w : setup.warnings) std::fprintf(stderr, "pil_gro: %s\n", w.c_str());

  try {
    const sim::GroSimConfig& cfg = setup.sim;
    hil::RunConfig& rc = setup.run;
    // ---------------------------------------------------------------- simulator and faults
    sim::GroSim model(cfg);
    for (const auto& f : setup.faults) {
      try {
        model.schedule_fault(f.t_us, f.device, f.mode, f.params);
      } catch (const std::invalid_argument& e) {
        throw std::runtime_error("scenario: " + f.where + ": " + e.what());
      }
    }

    // ---------------------------------------------------------------- nodes and transport
    static gro_obc_t obc;  // the linked OBC flight node (inproc); one state struct
    gro_obc_init(&obc);
    std::vector<hil::NodeWanted> wanted;
    if (setup.with_obc) {
      hil::NodeWanted n;
      n.name = "OBC";
      n.done_id = GRO_ICD_DONE_OBC_FRAME_ID;
      n.hello_id = GRO_ICD_HELLO_OBC_FRAME_ID;
      n.ops = &GRO_OBC_OPS;
      n.node = &obc;
      n.fsw_name = "gro_obc_fsw";
      wanted.push_back(n);
    }
    hil::TransportSetup t = hil::make_transport(args, rc.step_id, wanted);

#ifdef PIL_GRO_DDS
    // ---------------------------------------------------------------- optional DDS truth and control
    std::unique_ptr<hil::GroDdsControl> dds;
    if (use_dds) {
      dds = std::make_unique<hil::GroDdsControl>(setup.dds, dds_domain, rc.tick_us, model);
      rc.stop_when = dds->stop_when();
    }
#endif

    const sim::KeplerElements& el = cfg.orbit.elements;
    std::fprintf(stderr,
                 "pil: %s on %s, seed %llu, %.0f s, tick %.0f ms, %s attitude: epoch JD %.5f TT, orbit a %.1f km e %.4f "
                 "i %.2f deg, IGRF degree %d, %s\n",
                 rc.scenario.c_str(), t.name.c_str(), (unsigned long long)args.seed, double(rc.duration_us) / 1e6,
                 double(rc.tick_us) / 1e3, mode_name(cfg), cfg.epoch_jd_tt, el.a_m / 1e3, el.e, el.i_rad / kDeg,
                 cfg.igrf_degree, setup.with_obc ? "OBC flight node" : "no flight node (open loop)");
    const hil::RunResult r = hil::run_lockstep(rc, model, *t.transport, t.nodes);
    if (auto* sct = dynamic_cast<hil::SocketcanTransport*>(t.transport.get())) sct->reap(5000);

    // ---------------------------------------------------------------- run record
    hil::RunRecord rec = gro_record(hil::run_record(rc, r, t.name), setup, model, r, t, obc);
#ifdef PIL_GRO_DDS
    if (dds) {
      rec["dds"] = dds->record();
      dds->finish(r);
    }
#endif
    hil::write_run_record(args.out_dir + "/run.json", rec);
    const sim::AmbCounters ac = model.integrator_counters();
    const sim::GroFrameCounters& fc = model.frame_counters();
    std::fprintf(stderr,
                 "pil: done: %.1f sim s in %.2f wall s (%.0fx real time), %llu frames; integrator %llu steps, %llu "
                 "evaluations, %llu halvings, %llu doublings, %llu restarts; frames in %llu (bad %llu)\n",
                 r.sim_seconds, r.wall_seconds, r.wall_seconds > 0 ? r.sim_seconds / r.wall_seconds : 0.0,
                 (unsigned long long)r.frames_logged, (unsigned long long)ac.steps, (unsigned long long)ac.evaluations,
                 (unsigned long long)ac.halvings, (unsigned long long)ac.doublings, (unsigned long long)ac.restarts,
                 (unsigned long long)fc.received, (unsigned long long)fc.bad);
    return r.handshake_ok ? 0 : 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pil_gro: error: %s\n", e.what());
    return 1;
  }
}
