// main_gro.cpp - pil_gro: runs a GRO scenario in lockstep (128-ms ticks on the gro.dbc bus), inproc or over
// SocketCAN, with the GRO simulator (sim/gro/gro_sim.hpp) and the flight nodes configured (none yet: the OBC and
// ACE are issues 5-6, so the simulator runs open loop). Usually started by ./pil run (tools/pil).
//
// Seed 000 Sec 3 (SCIO: initialization report, repeatable runs, status every 10 %, time-ordered inputs), digest I
// sec 4 (lockstep). Requirements: GRO-3.1.1-R2, GRO-3.1.1-R7, GRO-3.1.2-R1, GRO-3.1.2-R6, GRO-3.1.2-R7,
// GRO-3.1.3-R1, GRO-3.1.3-R2.
#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

extern "C" {
#include "gro_icd.h"
#include "gro_obc.h"
}

#include "env/ephem_appc.hpp"
#include "env/orbit_j2.hpp"
#include "gro/gro_sim.hpp"
#include "lockstep.hpp"
#include "runner_args.hpp"
#include "scenario_file.hpp"

#ifdef PIL_GRO_DDS
#include <chrono>
#include <thread>

#include "truth_bridge.hpp"
#endif

extern "C" {
#include "gro_icd.h"
}

using nlohmann::json;

namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kRpm = M_PI / 30.0;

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
               "Scenario keys (all optional except where noted; unknown keys are errors):\n"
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
               "        amb: {rel_tol, abs_tol, k_initial, k_max}}\n"
               "  faults: [{t_s, device: IRU1-6|FSS1-2|CSS1-4|TAM1-2|FHST1-2|TACH1-4|RW1-4|MTA1-3|ACT1-8|OAT1-4,\n"
               "           mode: none|stuck|dead|biased|noisy|intermittent|high_friction (RW), bias, sigma,\n"
               "           probability, axis (TAM)}]\n"
               "  ground: [{t_s, frames: [{id, data: [bytes]}], what}] - ./pil encodes {t_s, cmd: MNEMONIC, value}\n"
               "          (fsw/gro/obc/cmd/gro_cmd_dict.tsv) and {t_s, uplink_ephemeris: true} into these frames\n"
               "  nodes: [] or [\"OBC\"]\n"
               "  dds: {truth_rate_hz: 10, domain: 0}\n");
}

// ---------------------------------------------------------------------------------------------- scenario helpers

void check_keys(const json& obj, const std::string& where, const std::set<std::string>& allowed) {
  if (!obj.is_object()) throw std::runtime_error("scenario: " + where + " must be an object");
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    if (!allowed.count(it.key())) {
      std::string known;
      for (const auto& k : allowed) known += (known.empty() ? "" : ", ") + k;
      throw std::runtime_error("scenario: unknown key '" + it.key() + "' in " + where + " (known: " + known + ")");
    }
  }
}

std::vector<double> vec(const json& j, const std::string& what, std::size_t n) {
  if (!j.is_array() || j.size() != n)
    throw std::runtime_error("scenario: " + what + " must be an array of " + std::to_string(n) + " numbers");
  std::vector<double> v;
  for (const auto& x : j) {
    if (!x.is_number()) throw std::runtime_error("scenario: " + what + " must hold numbers");
    v.push_back(x.get<double>());
  }
  return v;
}

double num(const json& obj, const char* key, double dflt, const std::string& where) {
  if (!obj.contains(key)) return dflt;
  if (!obj[key].is_number()) throw std::runtime_error(std::string("scenario: ") + where + "." + key + " must be a number");
  return obj[key].get<double>();
}

bool flag(const json& obj, const char* key, bool dflt, const std::string& where) {
  if (!obj.contains(key)) return dflt;
  if (!obj[key].is_boolean()) throw std::runtime_error(std::string("scenario: ") + where + "." + key + " must be true or false");
  return obj[key].get<bool>();
}

Eigen::Quaterniond quat(const json& j, const std::string& what) {
  const auto q = vec(j, what + " [w, x, y, z]", 4);
  Eigen::Quaterniond r(q[0], q[1], q[2], q[3]);
  if (!(r.norm() > 1e-9)) throw std::runtime_error("scenario: " + what + " is a zero quaternion");
  return r.normalized();
}

double parse_epoch(const json& sc) {
  if (!sc.contains("epoch")) return 2448353.5;
  const json& e = sc["epoch"];
  check_keys(e, "epoch", {"jd_tt", "date_tt"});
  if (e.contains("jd_tt")) return num(e, "jd_tt", 0.0, "epoch");
  if (e.contains("date_tt")) {
    const std::string s = e["date_tt"].get<std::string>();
    int Y = 0, M = 0, D = 0, h = 0, m = 0;
    double sec = 0.0;
    if (std::sscanf(s.c_str(), "%d-%d-%dT%d:%d:%lf", &Y, &M, &D, &h, &m, &sec) < 3)
      throw std::runtime_error("scenario: epoch.date_tt must be YYYY-MM-DDTHH:MM:SS, got '" + s + "'");
    return sim::julian_date(Y, M, D, h, m, sec);
  }
  throw std::runtime_error("scenario: epoch needs jd_tt or date_tt");
}

std::string jnum(double v) {
  std::ostringstream o;
  o.precision(12);
  o << v;
  return o.str();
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
  const std::string& scenario_path = args.scenario_path;
  const std::string& bus = args.bus;
  const std::string& out_dir = args.out_dir;
  const uint64_t seed = args.seed;
  const double speed = args.speed, duration_override = args.duration_override, kill_at = args.kill_at;
  const int dead_ticks = args.dead_ticks, tick_timeout_ms = args.tick_timeout_ms;
#ifndef PIL_GRO_DDS
  (void)dds_domain;
  if (use_dds) {
    std::fprintf(stderr, "pil_gro: --dds needs a build with PIL_DDS=ON (Cyclone DDS)\n");
    return 2;
  }
#endif
  json sc;
  if (const int rs = hil::read_scenario("pil_gro", scenario_path, out_dir, sc); rs >= 0) return rs;
  bool with_obc = false;

  sim::GroSimConfig cfg;
  hil::RunConfig rc;
  json dds_cfg = json::object();
  try {
    check_keys(sc, "the scenario",
               {"name", "spacecraft", "description", "duration_s", "tick_us", "truth_period_s", "progress_every_s",
                "dead_ticks", "tick_timeout_ms", "bus_log_every_ticks", "bus_log_full_until_s", "criteria", "epoch",
                "orbit", "attitude", "prescribed", "sim", "faults", "ground", "nodes", "dds", "notes"});
    if (sc.value("spacecraft", std::string("gro")) != "gro")
      throw std::runtime_error("scenario: spacecraft must be \"gro\" for pil_gro");
    if (sc.contains("nodes")) {
      if (!sc["nodes"].is_array()) throw std::runtime_error("scenario: nodes must be a list, e.g. [\"OBC\"]");
      for (const auto& n : sc["nodes"]) {
        if (!n.is_string() || n.get<std::string>() != "OBC")
          throw std::runtime_error("scenario: nodes may only name \"OBC\" (the ACE is a later issue)");
        with_obc = true;
      }
    }
    if (sc.contains("ground")) {
      if (!sc["ground"].is_array()) throw std::runtime_error("scenario: ground must be a list");
      std::size_t ng = 0;
      for (const auto& g : sc["ground"]) {
        const std::string where = "ground[" + std::to_string(ng++) + "]";
        if (!g.is_object() || !g.contains("frames"))
          throw std::runtime_error("scenario: " + where + " has no frames (run through ./pil, which encodes the "
                                   "App. D mnemonics of fsw/gro/obc/cmd/gro_cmd_dict.tsv)");
        const uint64_t t_us = uint64_t(std::llround(num(g, "t_s", 0.0, where) * 1e6));
        for (const auto& fr : g["frames"]) {
          fsw_can_frame_t f{};
          f.id = fr.at("id").get<uint32_t>();
          const auto d = fr.at("data").get<std::vector<int>>();
          if (d.size() > 8 || f.id > 0x7FFu) throw std::runtime_error("scenario: " + where + ": bad frame");
          f.dlc = uint8_t(d.size());
          for (std::size_t i = 0; i < d.size(); ++i) f.data[i] = uint8_t(d[i] & 0xFF);
          hil::ScheduledFrame sf;
          sf.t_us = t_us;
          sf.frame = f;
          rc.ground.push_back(sf);
        }
      }
      // time order, keeping the script's order inside a tick (R*8 halves, stage-then-commit)
      std::stable_sort(rc.ground.begin(), rc.ground.end(),
                       [](const hil::ScheduledFrame& a, const hil::ScheduledFrame& b) { return a.t_us < b.t_us; });
    }
    cfg.seed = seed;
    cfg.epoch_jd_tt = parse_epoch(sc);

    // ---------------------------------------------------------------- orbit
    const json orbit = sc.value("orbit", json::object());
    check_keys(orbit, "orbit",
               {"altitude_km", "inclination_deg", "raan_deg", "arg_lat_deg", "a_km", "e", "argp_deg",
                "mean_anomaly_deg", "j2"});
    if (orbit.contains("a_km")) {
      if (orbit.contains("altitude_km") || orbit.contains("arg_lat_deg"))
        throw std::runtime_error("scenario: orbit takes either altitude_km/arg_lat_deg (circular) or a_km/e/argp_deg/mean_anomaly_deg");
      sim::KeplerElements el;
      el.a_m = num(orbit, "a_km", 0.0, "orbit") * 1e3;
      el.e = num(orbit, "e", 0.0, "orbit");
      el.i_rad = num(orbit, "inclination_deg", 28.5, "orbit") * kDeg;
      el.raan_rad = num(orbit, "raan_deg", 0.0, "orbit") * kDeg;
      el.argp_rad = num(orbit, "argp_deg", 0.0, "orbit") * kDeg;
      el.mean_anomaly_rad = num(orbit, "mean_anomaly_deg", 0.0, "orbit") * kDeg;
      cfg.orbit.elements = el;
    } else {
      cfg.orbit.elements = sim::circular_elements(num(orbit, "altitude_km", 450.0, "orbit") * 1e3,
                                                  num(orbit, "inclination_deg", 28.5, "orbit") * kDeg,
                                                  num(orbit, "raan_deg", 0.0, "orbit") * kDeg,
                                                  num(orbit, "arg_lat_deg", 0.0, "orbit") * kDeg);
    }
    cfg.orbit.j2_secular = flag(orbit, "j2", true, "orbit");

    // ---------------------------------------------------------------- sim
    const json s = sc.value("sim", json::object());
    check_keys(s, "sim",
               {"inertia_kgm2", "cm_m", "igrf_degree", "field_bias_nT", "torques", "residual_dipole_Am2",
                "density_scale", "density_kg_m3", "corotating_atmosphere", "eclipse", "aberration", "profile_step_s",
                "unit_errors", "noise", "iru_low_range", "sa_steps", "hga_steps", "amb", "internal_motion"});
    if (s.contains("inertia_kgm2")) {
      const auto d = vec(s["inertia_kgm2"], "sim.inertia_kgm2 [Ixx, Iyy, Izz, Ixy, Ixz, Iyz]", 6);
      cfg.inertia_b << d[0], d[3], d[4], d[3], d[1], d[5], d[4], d[5], d[2];
    }
    if (s.contains("cm_m")) {
      const auto d = vec(s["cm_m"], "sim.cm_m", 3);
      cfg.cm_sc_m = Eigen::Vector3d(d[0], d[1], d[2]);
    }
    cfg.igrf_degree = int(num(s, "igrf_degree", 8, "sim"));
    if (s.contains("field_bias_nT")) {
      const auto d = vec(s["field_bias_nT"], "sim.field_bias_nT", 3);
      cfg.field_bias_gci_nT = Eigen::Vector3d(d[0], d[1], d[2]);
    }
    if (s.contains("torques")) {
      const json& t = s["torques"];
      check_keys(t, "sim.torques", {"gravity_gradient", "aero", "srp", "residual_dipole", "magnetic", "thrusters"});
      cfg.torques.gravity_gradient = flag(t, "gravity_gradient", true, "sim.torques");
      cfg.torques.aero = flag(t, "aero", true, "sim.torques");
      cfg.torques.srp = flag(t, "srp", true, "sim.torques");
      cfg.torques.residual_dipole = flag(t, "residual_dipole", true, "sim.torques");
      cfg.torques.magnetic = flag(t, "magnetic", true, "sim.torques");
      cfg.torques.thrusters = flag(t, "thrusters", true, "sim.torques");
    }
    if (s.contains("residual_dipole_Am2")) {
      const auto d = vec(s["residual_dipole_Am2"], "sim.residual_dipole_Am2", 3);
      cfg.residual_dipole_b_Am2 = Eigen::Vector3d(d[0], d[1], d[2]);
    }
    cfg.atmosphere.density_scale = num(s, "density_scale", 1.0, "sim");
    if (s.contains("density_kg_m3")) cfg.atmosphere.density_override_kg_m3 = num(s, "density_kg_m3", 0.0, "sim");
    cfg.corotating_atmosphere = flag(s, "corotating_atmosphere", false, "sim");
    const std::string ecl = s.value("eclipse", std::string("cylindrical"));
    if (ecl == "conical") cfg.eclipse.model = sim::EclipseModel::kConical;
    else if (ecl != "cylindrical") throw std::runtime_error("scenario: sim.eclipse must be cylindrical or conical");
    cfg.aberration = flag(s, "aberration", true, "sim");
    cfg.profile_step_s = num(s, "profile_step_s", 120.0, "sim");
    cfg.unit_errors = flag(s, "unit_errors", true, "sim");
    cfg.sensor_noise = flag(s, "noise", true, "sim");
    cfg.internal_motion = flag(s, "internal_motion", false, "sim");
    if (s.contains("iru_low_range")) {
      const json& r = s["iru_low_range"];
      if (!r.is_array() || r.size() != 3) throw std::runtime_error("scenario: sim.iru_low_range must be [3 bools]");
      for (int g = 0; g < 3; ++g) cfg.iru.initial_low_range[std::size_t(g)] = r[std::size_t(g)].get<bool>();
    }
    if (s.contains("sa_steps")) {
      const auto d = vec(s["sa_steps"], "sim.sa_steps", 2);
      cfg.sa_steps0 = {int(d[0]), int(d[1])};
    }
    if (s.contains("hga_steps")) {
      const auto d = vec(s["hga_steps"], "sim.hga_steps", 2);
      cfg.hga_steps0 = {int(d[0]), int(d[1])};
    }
    if (s.contains("amb")) {
      const json& a = s["amb"];
      check_keys(a, "sim.amb", {"rel_tol", "abs_tol", "k_initial", "k_max"});
      cfg.amb.rel_tol = num(a, "rel_tol", cfg.amb.rel_tol, "sim.amb");
      cfg.amb.abs_tol = num(a, "abs_tol", cfg.amb.abs_tol, "sim.amb");
      cfg.amb.k_initial = int(num(a, "k_initial", cfg.amb.k_initial, "sim.amb"));
      cfg.amb.k_max = int(num(a, "k_max", cfg.amb.k_max, "sim.amb"));
    }

    // ---------------------------------------------------------------- attitude
    const json att = sc.value("attitude", json::object());
    check_keys(att, "attitude", {"mode", "initial", "omega_b_deg_s", "wheel_speed_rpm", "wheel_momentum_Nms", "wheels"});
    const std::string mode = att.value("mode", std::string(sc.contains("prescribed") ? "prescribed" : "dynamics"));
    if (mode == "prescribed") cfg.mode = sim::GroAttitudeMode::kPrescribed;
    else if (mode != "dynamics") throw std::runtime_error("scenario: attitude.mode must be dynamics or prescribed");
    if (sc.contains("prescribed") && cfg.mode != sim::GroAttitudeMode::kPrescribed)
      throw std::runtime_error("scenario: a prescribed profile needs attitude.mode = prescribed");
    const std::string wheels = att.value("wheels", std::string("rwa"));
    if (wheels == "held") cfg.wheels_held = true;
    else if (wheels != "rwa") throw std::runtime_error("scenario: attitude.wheels must be rwa or held");
    if (att.contains("omega_b_deg_s")) {
      if (cfg.mode == sim::GroAttitudeMode::kPrescribed)
        throw std::runtime_error("scenario: attitude.omega_b_deg_s is for dynamics (prescribed: the profile's rate)");
      const auto d = vec(att["omega_b_deg_s"], "attitude.omega_b_deg_s", 3);
      cfg.omega_b0 = Eigen::Vector3d(d[0], d[1], d[2]) * kDeg;
    }
    {
      const json init = att.value("initial", json("identity"));
      if (init.is_string()) {
        if (init.get<std::string>() != "identity")
          throw std::runtime_error("scenario: attitude.initial must be \"identity\" or an object");
        cfg.q_ib0 = Eigen::Quaterniond::Identity();
      } else {
        check_keys(init, "attitude.initial", {"q_ib", "target_ra_deg", "target_dec_deg", "sun_body", "roll_about_sun_deg"});
        sim::AppCEphemerisConfig ec;
        ec.epoch_jd = cfg.epoch_jd_tt;
        const sim::AppCEphemeris eph(ec);
        const sim::OrbitJ2 orb(cfg.orbit);
        const Eigen::Vector3d sun_i = eph.sun_direction_from(orb.position_eci(0.0), 0.0);
        if (init.contains("q_ib")) {
          cfg.q_ib0 = quat(init["q_ib"], "attitude.initial.q_ib");
        } else if (init.contains("target_ra_deg")) {
          // seed Eqs 2-1..2-4 (method 1): Z at the target, Y = Z x S / |.|, X = Y x Z (Sun side)
          const double ra = num(init, "target_ra_deg", 0.0, "attitude.initial") * kDeg;
          const double de = num(init, "target_dec_deg", 0.0, "attitude.initial") * kDeg;
          const Eigen::Vector3d Z(std::cos(de) * std::cos(ra), std::cos(de) * std::sin(ra), std::sin(de));
          const Eigen::Vector3d y = Z.cross(sun_i);
          if (y.norm() < 1e-6) throw std::runtime_error("scenario: attitude.initial target is along the Sun (Eq 2-3 singular)");
          const Eigen::Vector3d Y = y.normalized(), X = Y.cross(Z);
          Eigen::Matrix3d R;
          R.col(0) = X;
          R.col(1) = Y;
          R.col(2) = Z;
          cfg.q_ib0 = Eigen::Quaterniond(R).normalized();
        } else if (init.contains("sun_body")) {
          const auto b = vec(init["sun_body"], "attitude.initial.sun_body", 3);
          const Eigen::Vector3d bb = Eigen::Vector3d(b[0], b[1], b[2]).normalized();
          const Eigen::Quaterniond q1 = Eigen::Quaterniond::FromTwoVectors(bb, sun_i);
          const double roll = num(init, "roll_about_sun_deg", 0.0, "attitude.initial") * kDeg;
          cfg.q_ib0 = (Eigen::Quaterniond(Eigen::AngleAxisd(roll, sun_i)) * q1).normalized();
        } else {
          throw std::runtime_error("scenario: attitude.initial needs q_ib, target_ra_deg/target_dec_deg or sun_body");
        }
      }
    }
    // prescribed profile
    if (sc.contains("prescribed")) {
      if (!sc["prescribed"].is_array()) throw std::runtime_error("scenario: prescribed must be an array of segments");
      int n = 0;
      for (const auto& p : sc["prescribed"]) {
        const std::string where = "prescribed[" + std::to_string(n++) + "]";
        check_keys(p, where, {"type", "duration_s", "axis", "to_q", "rate_deg_s", "angle_deg", "profile", "law",
                              "max_rate_deg_s", "max_accel_deg_s2", "long_way"});
        for (const char* k : {"law", "max_rate_deg_s", "max_accel_deg_s2", "long_way"})
          if (p.contains(k) && p.value("type", std::string("")) != "maneuver")
            throw std::runtime_error("scenario: " + where + "." + k + " is for type maneuver");
        sim::AttitudeSegment seg;
        const std::string type = p.value("type", std::string(""));
        seg.duration_s = num(p, "duration_s", 0.0, where);
        if (type == "hold") {
          seg.kind = sim::AttitudeSegment::Kind::kHold;
          for (const char* k : {"axis", "to_q", "rate_deg_s", "angle_deg", "profile"})
            if (p.contains(k)) throw std::runtime_error("scenario: " + where + ": a hold takes only duration_s");
        } else if (type == "slew") {
          seg.kind = sim::AttitudeSegment::Kind::kSlew;
          const std::string prof = p.value("profile", std::string("constant"));
          if (prof != "constant" && prof != "smooth")
            throw std::runtime_error("scenario: " + where + ".profile must be constant or smooth");
          seg.smooth = prof == "smooth";
          const double k = seg.smooth ? 2.0 : 1.0;
          if (p.contains("to_q")) {
            if (p.contains("axis") || p.contains("angle_deg"))
              throw std::runtime_error("scenario: " + where + ": to_q excludes axis and angle_deg");
            seg.has_target = true;
            seg.target_q_ib = quat(p["to_q"], where + ".to_q");
            seg.rate_rad_s = num(p, "rate_deg_s", 0.0, where) * kDeg;
          } else {
            const auto ax = vec(p.value("axis", json()), where + ".axis", 3);
            seg.axis_b = Eigen::Vector3d(ax[0], ax[1], ax[2]);
            if (p.contains("rate_deg_s") == p.contains("angle_deg"))
              throw std::runtime_error("scenario: " + where + ": give exactly one of rate_deg_s and angle_deg");
            if (!(seg.duration_s > 0.0)) throw std::runtime_error("scenario: " + where + ".duration_s must be positive");
            seg.rate_rad_s = p.contains("rate_deg_s") ? num(p, "rate_deg_s", 0.0, where) * kDeg
                                                      : k * num(p, "angle_deg", 0.0, where) * kDeg / seg.duration_s;
          }
        } else if (type == "maneuver") {
          // seed 2.2.6 eigen-axis maneuver (sim/gro/gro_maneuver.hpp)
          seg.kind = sim::AttitudeSegment::Kind::kManeuver;
          for (const char* k : {"rate_deg_s", "profile"})
            if (p.contains(k)) throw std::runtime_error("scenario: " + where + ": a maneuver takes law and max_rate_deg_s");
          const std::string law = p.value("law", std::string("trapezoid"));
          sim::GroSlewLaw gl = sim::GroSlewLaw::kTrapezoid;
          if (law == "sin2") gl = sim::GroSlewLaw::kSineSquared;
          else if (law == "constant") gl = sim::GroSlewLaw::kConstantRate;
          else if (law != "trapezoid") throw std::runtime_error("scenario: " + where + ".law must be trapezoid, sin2 or constant");
          sim::GroSlewLimits lim;
          lim.max_rate_rad_s = num(p, "max_rate_deg_s", lim.max_rate_rad_s / kDeg, where) * kDeg;
          lim.max_accel_rad_s2 = num(p, "max_accel_deg_s2", lim.max_accel_rad_s2 / kDeg, where) * kDeg;
          if (!(lim.max_rate_rad_s > 0.0) || !(lim.max_accel_rad_s2 > 0.0))
            throw std::runtime_error("scenario: " + where + ": max_rate_deg_s and max_accel_deg_s2 must be positive");
          if (!(seg.duration_s >= 0.0)) throw std::runtime_error("scenario: " + where + ".duration_s must be >= 0");
          if (p.contains("to_q")) {
            if (p.contains("axis") || p.contains("angle_deg"))
              throw std::runtime_error("scenario: " + where + ": to_q excludes axis and angle_deg");
            seg.maneuver = sim::GroManeuverSegment::slew_to(quat(p["to_q"], where + ".to_q"), gl, seg.duration_s, lim,
                                                            flag(p, "long_way", false, where));
          } else {
            if (p.contains("long_way")) throw std::runtime_error("scenario: " + where + ".long_way needs to_q");
            const auto ax = vec(p.value("axis", json()), where + ".axis", 3);
            seg.maneuver = sim::GroManeuverSegment::slew_about(Eigen::Vector3d(ax[0], ax[1], ax[2]),
                                                               num(p, "angle_deg", 0.0, where) * kDeg, gl,
                                                               seg.duration_s, lim);
          }
        } else {
          throw std::runtime_error("scenario: " + where + ".type must be hold, slew or maneuver");
        }
        cfg.prescribed.push_back(seg);
      }
    }
    // wheels (momentum along w_i; from speeds relative to the body at the initial rate)
    if (att.contains("wheel_speed_rpm") && att.contains("wheel_momentum_Nms"))
      throw std::runtime_error("scenario: give attitude.wheel_speed_rpm or attitude.wheel_momentum_Nms, not both");
    if (att.contains("wheel_momentum_Nms")) {
      const auto d = vec(att["wheel_momentum_Nms"], "attitude.wheel_momentum_Nms", 4);
      cfg.wheel_momentum0_Nms = Eigen::Vector4d(d[0], d[1], d[2], d[3]);
    } else if (att.contains("wheel_speed_rpm")) {
      const auto d = vec(att["wheel_speed_rpm"], "attitude.wheel_speed_rpm", 4);
      const sim::GroWheelConfig wc = sim::gro_default_wheels();
      Eigen::Vector3d w0 = cfg.omega_b0;
      if (cfg.mode == sim::GroAttitudeMode::kPrescribed) w0 = sim::PrescribedAttitude(cfg.q_ib0, cfg.prescribed).at(0).omega_b;
      for (int i = 0; i < 4; ++i)
        cfg.wheel_momentum0_Nms[i] = wc.inertia_kgm2 * (d[std::size_t(i)] * kRpm + wc.axes_b[std::size_t(i)].dot(w0));
    }

    // ---------------------------------------------------------------- run
    rc.scenario = sc.value("name", std::string("unnamed"));
    rc.seed = seed;
    rc.tick_us = uint64_t(num(sc, "tick_us", double(sim::kGroTickUs), "scenario"));
    if (rc.tick_us == 0) throw std::runtime_error("scenario: tick_us must be positive");
    cfg.tick_us = rc.tick_us;
    const double dur = duration_override > 0 ? duration_override : num(sc, "duration_s", 600.0, "scenario");
    rc.duration_us = uint64_t(std::llround(dur * 1e6));
    rc.truth_period_us = uint64_t(std::llround(num(sc, "truth_period_s", 1.0, "scenario") * 1e6));
    if (rc.truth_period_us == 0) throw std::runtime_error("scenario: truth_period_s must be positive");
    rc.dead_ticks = uint32_t(dead_ticks > 0 ? dead_ticks : int(num(sc, "dead_ticks", 8, "scenario")));
    rc.tick_timeout_ms = tick_timeout_ms > 0 ? tick_timeout_ms : int(num(sc, "tick_timeout_ms", 2000, "scenario"));
    rc.speed = speed;
    rc.out_dir = out_dir;
    rc.step_id = GRO_ICD_STEP_FRAME_ID;
    rc.ping_id = GRO_ICD_PING_FRAME_ID;
    rc.stop_flag = 0x01;
    rc.progress_every_s = num(sc, "progress_every_s", 0.0, "scenario");
    rc.bus_log_every_ticks = uint32_t(num(sc, "bus_log_every_ticks", 1, "scenario"));
    rc.bus_log_full_until_us = uint64_t(std::llround(num(sc, "bus_log_full_until_s", 0.0, "scenario") * 1e6));
    if (sc.contains("dds")) {
      dds_cfg = sc["dds"];
      check_keys(dds_cfg, "dds", {"truth_rate_hz", "domain"});
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pil_gro: %s\n", e.what());
    return 2;
  }

  try {
    // ---------------------------------------------------------------- simulator and faults
    sim::GroSim model(cfg);
    int nf = 0;
    for (const auto& f : sc.value("faults", json::array())) {
      const std::string where = "faults[" + std::to_string(nf++) + "]";
      check_keys(f, where, {"t_s", "device", "mode", "bias", "sigma", "probability", "axis", "kill_node"});
      const uint64_t t_us = uint64_t(std::llround(num(f, "t_s", 0.0, where) * 1e6));
      if (f.contains("kill_node")) {
        rc.kills.emplace_back(t_us, f["kill_node"].get<std::string>());
        continue;
      }
      if (!f.contains("device") || !f.contains("mode"))
        throw std::runtime_error("scenario: " + where + " needs device and mode (or kill_node)");
      sim::GroFaultParams p;
      p.bias = num(f, "bias", 0.0, where);
      p.sigma = num(f, "sigma", 0.0, where);
      p.probability = num(f, "probability", 0.0, where);
      p.axis = int(num(f, "axis", -1, where));
      try {
        model.schedule_fault(t_us, f["device"].get<std::string>(), f["mode"].get<std::string>(), p);
      } catch (const std::invalid_argument& e) {
        throw std::runtime_error("scenario: " + where + ": " + e.what());
      }
    }
    if (kill_at >= 0) {
      if (with_obc) rc.kills.emplace_back(uint64_t(std::llround(kill_at * 1e6)), "OBC");
      else std::fprintf(stderr, "pil_gro: --kill-fsw-at ignored: no flight node in this run\n");
    }
    std::sort(rc.kills.begin(), rc.kills.end());

    // ---------------------------------------------------------------- nodes and transport
    static gro_obc_t obc;  // the linked OBC flight node (inproc); one state struct
    gro_obc_init(&obc);
    std::vector<hil::NodeSpec> nodes;
    if (with_obc) {
      hil::NodeSpec n;
      n.name = "OBC";
      n.done_id = GRO_ICD_DONE_OBC_FRAME_ID;
      n.hello_id = GRO_ICD_HELLO_OBC_FRAME_ID;
      nodes.push_back(n);
    }
    std::unique_ptr<hil::Transport> transport;
    hil::InprocTransport* inproc = nullptr;
    std::string transport_name;
    if (bus == "inproc") {
      for (auto& n : nodes) {
        n.ops = &GRO_OBC_OPS;
        n.node = &obc;
      }
      auto t = std::make_unique<hil::InprocTransport>(nodes, rc.step_id);
      inproc = t.get();
      transport = std::move(t);
      transport_name = "inproc";
    } else if (bus.rfind("socketcan:", 0) == 0 && bus.size() > 10) {
      if (args.spawn)
        for (auto& n : nodes) n.spawn_argv = {hil::flight_binary(args, "gro_obc_fsw"), "--bus", bus};
      transport = std::make_unique<hil::SocketcanTransport>(bus.substr(10), nodes, out_dir);
      transport_name = bus;
    } else {
      std::fprintf(stderr, "pil_gro: --bus must be inproc or socketcan:<if>, got '%s'\n", bus.c_str());
      return 2;
    }

#ifdef PIL_GRO_DDS
    // ---------------------------------------------------------------- optional DDS truth and control
    std::unique_ptr<pil::dds::TruthPublisher> pub;
    struct DdsState {
      uint64_t every_ticks = 1;
      uint32_t last_seq = 0;
      bool last_ok = true;
      bool stop = false;
      uint64_t controls = 0;
    };
    auto dds_state = std::make_shared<DdsState>();
    if (use_dds) {
      pil::dds::TruthPublisher::Options o;
      o.spacecraft = "gro";
      o.domain_id = uint32_t(dds_domain >= 0 ? dds_domain : int(num(dds_cfg, "domain", 0, "dds")));
      if (const char* d = std::getenv("PIL_DDS_DOMAIN"); d && dds_domain < 0 && !dds_cfg.contains("domain"))
        o.domain_id = uint32_t(std::atoi(d));
      pub = std::make_unique<pil::dds::TruthPublisher>(o);
      const double hz = num(dds_cfg, "truth_rate_hz", 10.0, "dds");
      dds_state->every_ticks = std::max<uint64_t>(1, uint64_t(std::llround(1e6 / (hz * double(rc.tick_us)))));
      std::fprintf(stderr, "pil: DDS truth every %llu ticks on domain %u (%s)\n",
                   (unsigned long long)dds_state->every_ticks, o.domain_id, pub->config_in_use().c_str());
      pub->publish_status(0, pil::dds::SimState::Running, 0, true);
      pil::dds::TruthPublisher* p = pub.get();
      sim::GroSim* m = &model;
      const uint64_t tick_us = rc.tick_us;
      rc.stop_when = [p, m, dds_state, tick_us](uint64_t k, uint64_t t) -> bool {
        const uint64_t t1 = t + tick_us;  // the state after this tick
        if ((k + 1) % dds_state->every_ticks == 0) {
          pil::dds::TruthSample s;
          s.sim_time_us = int64_t(t1);
          const Eigen::Quaterniond q = m->attitude();
          s.q_ib = {q.w(), q.x(), q.y(), q.z()};
          const Eigen::Vector3d w = m->body_rate();
          s.omega_b = {w.x(), w.y(), w.z()};
          const Eigen::Vector4d ws = m->wheel_speeds_relative();
          s.wheel_speed = {ws[0], ws[1], ws[2], ws[3]};
          std::vector<double> row;
          m->truth_row(row);
          const auto cols = m->truth_columns();
          auto col = [&](const char* name) {
            for (std::size_t i = 0; i < cols.size(); ++i)
              if (cols[i] == name) return row[i];
            return 0.0;
          };
          s.r_i = {col("r_x"), col("r_y"), col("r_z")};
          s.v_i = {col("v_x"), col("v_y"), col("v_z")};
          s.sun_b = {col("sun_bx"), col("sun_by"), col("sun_bz")};
          s.b_b = {col("bx"), col("by"), col("bz")};
          s.torque_gg_b = {col("tgg_x"), col("tgg_y"), col("tgg_z")};
          s.torque_aero_b = {col("taero_x"), col("taero_y"), col("taero_z")};
          s.torque_srp_b = {col("tsrp_x"), col("tsrp_y"), col("tsrp_z")};
          s.torque_mag_b = {col("tmag_x") + col("tres_x"), col("tmag_y") + col("tres_y"), col("tmag_z") + col("tres_z")};
          s.torque_thr_b = {col("tthr_x"), col("tthr_y"), col("tthr_z")};
          for (int a = 0; a < 3; ++a) {
            const char* ax[3] = {"x", "y", "z"};
            double sum = 0.0;
            for (const char* pre : {"tgg_", "taero_", "tsrp_", "tmag_", "tres_", "tthr_"})
              sum += col((std::string(pre) + ax[a]).c_str());
            s.torque_total_b[std::size_t(a)] = sum;
          }
          p->publish(s);
        }
        // control at the end of the cycle (GRO-3.1.1-R5): PAUSE blocks here until RESUME or STOP
        bool paused = false;
        for (;;) {
          std::vector<pil::dds::ControlCmd> cmds;
          p->poll_control(cmds);
          for (const auto& c : cmds) {
            ++dds_state->controls;
            dds_state->last_seq = c.seq;
            dds_state->last_ok = true;
            switch (c.kind) {
              case pil::dds::ControlKind::Pause:
                paused = true;
                break;
              case pil::dds::ControlKind::Resume:
                paused = false;
                break;
              case pil::dds::ControlKind::Stop:
                dds_state->stop = true;
                paused = false;
                break;
              case pil::dds::ControlKind::Fault:
                try {
                  // FAULT: device as in the scenario (IRU3, RW1, ...), mode "stuck", "dead", ..., from the given time
                  // (or the next tick if it is in the past)
                  const uint64_t tf = std::max<uint64_t>(uint64_t(std::max<int64_t>(c.fault_time_us, 0)), t1);
                  m->schedule_fault(tf, c.fault_device, c.fault_mode);
                  std::fprintf(stderr, "pil: t=%.3f s: DDS fault %s %s from t=%.3f s\n", double(t1) / 1e6,
                               c.fault_device.c_str(), c.fault_mode.c_str(), double(tf) / 1e6);
                } catch (const std::exception& e) {
                  dds_state->last_ok = false;
                  std::fprintf(stderr, "pil: DDS fault rejected: %s\n", e.what());
                }
                break;
            }
            p->publish_status(int64_t(t1), dds_state->stop ? pil::dds::SimState::Stopped
                                                           : (paused ? pil::dds::SimState::Paused : pil::dds::SimState::Running),
                              dds_state->last_seq, dds_state->last_ok);
          }
          if (!paused) break;
          std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
        return dds_state->stop;
      };
    }
#endif

    const sim::KeplerElements& el = cfg.orbit.elements;
    std::fprintf(stderr,
                 "pil: %s on %s, seed %llu, %.0f s, tick %.0f ms, %s attitude: epoch JD %.5f TT, orbit a %.1f km e %.4f "
                 "i %.2f deg, IGRF degree %d, %s\n",
                 rc.scenario.c_str(), transport_name.c_str(), (unsigned long long)seed, double(rc.duration_us) / 1e6,
                 double(rc.tick_us) / 1e3, cfg.mode == sim::GroAttitudeMode::kPrescribed ? "prescribed" : "dynamics",
                 cfg.epoch_jd_tt, el.a_m / 1e3, el.e, el.i_rad / kDeg, cfg.igrf_degree,
                 with_obc ? "OBC flight node" : "no flight node (open loop)");
    const hil::RunResult r = hil::run_lockstep(rc, model, *transport, nodes);
    if (auto* sct = dynamic_cast<hil::SocketcanTransport*>(transport.get())) sct->reap(5000);

    // ---------------------------------------------------------------- run record
    const sim::AmbCounters ac = model.integrator_counters();
    const sim::GroSim::CostSplit& cs = model.cost_split();
    const sim::GroFrameCounters& fc = model.frame_counters();
    const Eigen::Quaterniond& q0 = model.config().q_ib0;
    std::ostringstream x;
    x.precision(12);
    x << "  \"spacecraft\": \"gro\",\n";
    x << "  \"cost_split_s\": {\"integrator\": " << jnum(cs.integrate_s - cs.env_in_integrate_s)
      << ", \"environment_in_derivative\": " << jnum(cs.env_in_integrate_s) << ", \"environment_profile\": "
      << jnum(cs.env_s) << ", \"devices\": " << jnum(cs.devices_s) << ", \"torque_evaluations\": "
      << cs.torque_evaluations << "},\n";
    x << "  \"mode\": \"" << (cfg.mode == sim::GroAttitudeMode::kPrescribed ? "prescribed" : "dynamics") << "\",\n";
    x << "  \"epoch_jd_tt\": " << jnum(cfg.epoch_jd_tt) << ",\n";
    x << "  \"sclk_epoch_s\": " << jnum(model.sclk_epoch_s()) << ",\n";
    x << "  \"initial\": {\"q_ib\": [" << q0.w() << ", " << q0.x() << ", " << q0.y() << ", " << q0.z()
      << "], \"omega_b\": [" << cfg.omega_b0.x() << ", " << cfg.omega_b0.y() << ", " << cfg.omega_b0.z()
      << "], \"wheel_momentum_Nms\": [" << cfg.wheel_momentum0_Nms[0] << ", " << cfg.wheel_momentum0_Nms[1] << ", "
      << cfg.wheel_momentum0_Nms[2] << ", " << cfg.wheel_momentum0_Nms[3] << "], \"a_km\": " << el.a_m / 1e3
      << ", \"e\": " << el.e << ", \"inclination_deg\": " << el.i_rad / kDeg << ", \"raan_deg\": " << el.raan_rad / kDeg
      << ", \"argp_deg\": " << el.argp_rad / kDeg << ", \"mean_anomaly_deg\": " << el.mean_anomaly_rad / kDeg
      << ", \"j2\": " << (cfg.orbit.j2_secular ? "true" : "false") << "},\n";
    const Eigen::Matrix3d& I = model.config().inertia_b;
    x << "  \"config\": {\"inertia_kgm2\": [" << I(0, 0) << ", " << I(1, 1) << ", " << I(2, 2) << ", " << I(0, 1) << ", "
      << I(0, 2) << ", " << I(1, 2) << "], \"wheel_inertia_kgm2\": " << model.rwa().config().inertia_kgm2
      << ", \"igrf_degree\": " << cfg.igrf_degree << ", \"torques\": {\"gravity_gradient\": "
      << (cfg.torques.gravity_gradient ? "true" : "false") << ", \"aero\": " << (cfg.torques.aero ? "true" : "false")
      << ", \"srp\": " << (cfg.torques.srp ? "true" : "false")
      << ", \"residual_dipole\": " << (cfg.torques.residual_dipole ? "true" : "false")
      << ", \"magnetic\": " << (cfg.torques.magnetic ? "true" : "false")
      << ", \"thrusters\": " << (cfg.torques.thrusters ? "true" : "false") << "}, \"wheels\": \""
      << (cfg.wheels_held ? "held" : "rwa") << "\", \"aberration\": " << (cfg.aberration ? "true" : "false")
      << ", \"unit_errors\": " << (cfg.unit_errors ? "true" : "false")
      << ", \"internal_motion\": " << (cfg.internal_motion ? "true" : "false")
      << ", \"noise\": " << (cfg.sensor_noise ? "true" : "false") << ", \"profile_step_s\": " << cfg.profile_step_s
      << ", \"iru_low_range\": [" << (cfg.iru.initial_low_range[0] ? "true" : "false") << ", "
      << (cfg.iru.initial_low_range[1] ? "true" : "false") << ", " << (cfg.iru.initial_low_range[2] ? "true" : "false")
      << "]},\n";
    x << "  \"sim\": {\"frames_received\": " << fc.received << ", \"frames_applied\": " << fc.applied
      << ", \"frames_ignored\": " << fc.ignored << ", \"bad_frames\": " << fc.bad << ", \"foreign_frames\": " << fc.foreign
      << "},\n";
    x << "  \"integrator\": {\"steps\": " << ac.steps << ", \"rejected\": " << ac.rejected << ", \"halvings\": "
      << ac.halvings << ", \"doublings\": " << ac.doublings << ", \"halvings_refused\": " << ac.halvings_refused
      << ", \"restarts\": " << ac.restarts << ", \"rebases\": " << ac.rebases << ", \"evaluations\": " << ac.evaluations
      << ", \"startup_evaluations\": " << ac.startup_evaluations << ", \"evaluations_per_sim_s\": "
      << (r.sim_seconds > 0 ? double(ac.evaluations) / r.sim_seconds : 0.0) << "}";
    if (inproc && with_obc) {
      x << ",\n  \"fsw_cycle\": {\"source\": \"inproc\", \"steps\": " << inproc->steps()
        << ", \"mean_us\": " << inproc->cycle_mean_us() << ", \"worst_us\": " << inproc->cycle_worst_us() << "}";
      x << ",\n  \"obc\": {\"acadmd\": " << int(obc.acadmd) << ", \"cmd_accepted\": " << obc.cmd.accepted
        << ", \"cmd_rejected\": " << obc.cmd.rejected_total << ", \"unknown_id\": " << obc.err.unknown_id
        << ", \"bad_dlc\": " << obc.err.bad_dlc << ", \"tx_dropped\": " << obc.tx_dropped
        << ", \"eph_load_rejected\": " << obc.err.eph_load_rejected << "}";
    }
#ifdef PIL_GRO_DDS
    if (pub) {
      x << ",\n  \"dds\": {\"controls\": " << dds_state->controls << ", \"stopped\": " << (dds_state->stop ? "true" : "false")
        << "}";
      pub->publish_status(int64_t(r.ticks * rc.tick_us), pil::dds::SimState::Stopped, dds_state->last_seq,
                          dds_state->last_ok);
      pub->wait_status_acked(1.0);
    }
#endif
    hil::write_run_json(out_dir + "/run.json", rc, r, transport_name, x.str());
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
