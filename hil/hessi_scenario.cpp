// hessi_scenario.cpp - see hessi_scenario.hpp. Moved out of main_hessi.cpp unchanged: the same draws from the
// "scenario.initial" stream in the same order, every expression's order of operations and every default kept
// (the scenarios' bus.log and truth.csv are byte-identical); the checks now name the key's path.
#include "hessi_scenario.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

extern "C" {
#include "hessi_acs.h"
#include "hessi_icd.h"
}

#include "core/rng.hpp"
#include "devices/iad.hpp"
#include "scenario_json.hpp"

namespace hil {

namespace {

using nlohmann::json;
using scenario::num;
using scenario::number_as;
using scenario::vec;

constexpr double kDeg = M_PI / 180.0;

/// A number, or [lo, hi]: uniform in [lo, hi] from rng.
double num_or_range(const json& v, sim::Rng& rng, const std::string& what) {
  if (v.is_array() && v.size() == 2 && v[0].is_number() && v[1].is_number())
    return rng.uniform(v[0].get<double>(), v[1].get<double>());
  if (!v.is_number()) throw std::runtime_error("scenario: " + what + " must be a number or [lo, hi]");
  return v.get<double>();
}

/// obj[key] deg -> rad, or (absent or "random") uniform in [0, 2 pi) from rng.
double angle_or_random(const json& obj, const char* key, sim::Rng& rng, const std::string& where) {
  if (!obj.contains(key)) return rng.uniform(0.0, 2.0 * M_PI);
  const json& v = obj[key];
  if (v.is_string()) {
    if (v.get<std::string>() != "random")
      throw std::runtime_error("scenario: " + scenario::path(where, key) + " must be a number (deg) or \"random\"");
    return rng.uniform(0.0, 2.0 * M_PI);
  }
  if (!v.is_number())
    throw std::runtime_error("scenario: " + scenario::path(where, key) + " must be a number (deg) or \"random\"");
  return v.get<double>() * kDeg;
}

Eigen::Quaterniond random_quaternion(sim::Rng& rng) {
  // Shoemake's uniform random rotation.
  const double u1 = rng.uniform(), u2 = rng.uniform(), u3 = rng.uniform();
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  Eigen::Quaterniond q(b * std::cos(2 * M_PI * u3), a * std::sin(2 * M_PI * u2), a * std::cos(2 * M_PI * u2),
                       b * std::sin(2 * M_PI * u3));
  return q.normalized();
}

/// The simulator config: orbit, initial state, mass properties, devices (draws from `ic` in a fixed order).
void parse_sim_config(const json& sc, sim::Rng& ic, HessiRunSetup& setup) {
  sim::HessiSimConfig& cfg = setup.sim;
  const json orbit = scenario::object(sc, "orbit", "");
  cfg.orbit.altitude_m = num(orbit, "altitude_km", 600.0, "orbit") * 1e3;
  cfg.orbit.inclination_rad = num(orbit, "inclination_deg", 38.0, "orbit") * kDeg;
  cfg.orbit.raan_rad = angle_or_random(orbit, "raan_deg", ic, "orbit");
  cfg.orbit.arg_latitude0_rad = angle_or_random(orbit, "arg_lat_deg", ic, "orbit");
  cfg.field.theta0_rad = angle_or_random(orbit, "earth_angle_deg", ic, "orbit");

  const json init = scenario::object(sc, "initial", "");
  const std::string att = scenario::str(init, "attitude", "random", "initial");
  if (att == "random") cfg.initial.q_ib = random_quaternion(ic);
  else if (att == "identity") cfg.initial.q_ib = Eigen::Quaterniond::Identity();
  else if (att != "sun") throw std::runtime_error("scenario: initial.attitude must be random, identity or sun");
  const double wt =
      num_or_range(init.contains("transverse_rate_deg_s") ? init["transverse_rate_deg_s"] : json(6.0), ic,
                   "initial.transverse_rate_deg_s") * kDeg;
  const double phi = ic.uniform(0.0, 2.0 * M_PI);
  const double wz =
      num_or_range(init.contains("spin_rate_deg_s") ? init["spin_rate_deg_s"] : json(3.0), ic, "initial.spin_rate_deg_s") *
      kDeg;
  cfg.initial.omega_b = Eigen::Vector3d(wt * std::cos(phi), wt * std::sin(phi), wz);
  setup.transverse_rate_rad_s = wt;
  setup.spin_rate_rad_s = wz;

  const json s = scenario::object(sc, "sim", "");
  if (s.contains("inertia_kgm2")) {
    const auto d = vec(s["inertia_kgm2"], "sim.inertia_kgm2 [Ixx, Iyy, Izz]", 3);
    cfg.inertia = Eigen::Vector3d(d[0], d[1], d[2]).asDiagonal();
  }
  if (s.contains("inertia_products_kgm2")) {
    // [Ixy, Ixz, Iyz], kg m2: imbalance (a 0.1 deg principal-axis tilt is Ixz ~ (Iz - Ix) * 1.75e-3)
    const auto d = vec(s["inertia_products_kgm2"], "sim.inertia_products_kgm2 [Ixy, Ixz, Iyz]", 3);
    cfg.inertia(0, 1) = cfg.inertia(1, 0) = d[0];
    cfg.inertia(0, 2) = cfg.inertia(2, 0) = d[1];
    cfg.inertia(1, 2) = cfg.inertia(2, 1) = d[2];
  }
  // IAD settings (seed sec 6.7): the +X / +Y array angles from the micrometer displacements
  const sim::IadConfig& iad = cfg.iad;
  if (s.contains("iad_displacement_m")) {
    const auto d = vec(s["iad_displacement_m"], "sim.iad_displacement_m [d_x, d_y] (m)", 2);
    cfg.inertia += sim::iad_inertia_delta(sim::iad_array_angle(d[0], iad), sim::iad_array_angle(d[1], iad), iad);
    cfg.iad_initial_m[0] = d[0];
    cfg.iad_initial_m[1] = d[1];
  }
  const std::string spin_about = scenario::str(init, "spin_about", "z", "initial");
  const bool about_principal = spin_about == "principal";
  if (about_principal) {
    // steady spin about the principal axis nearest Z_B (the state a balanced-out nutation leaves)
    if (wt != 0.0) throw std::runtime_error("scenario: initial.spin_about = principal needs transverse_rate_deg_s = 0");
    cfg.initial.omega_b = wz * sim::principal_spin_axis(cfg.inertia);
  } else if (spin_about != "z") {
    throw std::runtime_error("scenario: initial.spin_about must be z or principal");
  }
  cfg.gravity_gradient = scenario::flag(s, "gravity_gradient", true, "sim");
  cfg.substeps = number_as<int>(s, "substeps", 4, "sim");
  cfg.mag.noise_sigma_T = num(s, "mag_noise_sigma_T", sim::kMagNoiseSigmaT, "sim");
  const std::string coupling = scenario::str(s, "mag_tqr_coupling", "zero", "sim");
  if (coupling == "P21") cfg.mag.tqr_coupling_V_per_A = sim::kMagTqrCouplingP21;
  else if (coupling != "zero") throw std::runtime_error("scenario: sim.mag_tqr_coupling must be zero or P21");
  if (s.contains("residual_dipole_Am2")) {
    const auto d = vec(s["residual_dipole_Am2"], "sim.residual_dipole_Am2", 3);
    cfg.tqr.residual_dipole_Am2 = Eigen::Vector3d(d[0], d[1], d[2]);
  }
  cfg.sc_time_epoch_ticks = number_as<unsigned>(s, "sc_time_epoch_ticks", 0u, "sim");
  const json sun = scenario::object(sc, "sun", "");
  cfg.sun.ecliptic_longitude0_rad = angle_or_random(sun, "ecliptic_longitude_deg", ic, "sun");
  if (att == "sun") {
    // +Z_B pointed sun_offset_deg away from the Sun (in a seeded direction), seeded roll
    const sim::SunModel sm(cfg.sun);
    const sim::CircularOrbit orb(cfg.orbit);
    const Eigen::Vector3d s_i = sm.direction_from(orb.position_eci(0.0), 0.0);
    const Eigen::Vector3d perp = s_i.unitOrthogonal();
    const double az = ic.uniform(0.0, 2.0 * M_PI);
    const Eigen::Vector3d axis = Eigen::AngleAxisd(az, s_i) * perp;
    const Eigen::Vector3d z_i = Eigen::AngleAxisd(num(init, "sun_offset_deg", 0.0, "initial") * kDeg, axis) * s_i;
    // the body axis put there: Z_B, or (spin_about principal) the angular-momentum direction
    const Eigen::Vector3d a_b = about_principal ? Eigen::Vector3d((cfg.inertia * cfg.initial.omega_b).normalized())
                                                : Eigen::Vector3d::UnitZ();
    const Eigen::Quaterniond q0 = Eigen::Quaterniond::FromTwoVectors(a_b, z_i);
    cfg.initial.q_ib = (q0 * Eigen::AngleAxisd(ic.uniform(0.0, 2.0 * M_PI), a_b)).normalized();
  }
  cfg.albedo.enabled = scenario::flag(s, "albedo", true, "sim");
  const std::string ecl = scenario::str(s, "eclipse", "cylindrical", "sim");
  if (ecl == "conical") cfg.eclipse.model = sim::EclipseModel::kConical;
  else if (ecl != "cylindrical") throw std::runtime_error("scenario: sim.eclipse must be cylindrical or conical");
  cfg.css.noise_sigma_A = num(s, "css_noise_sigma_A", cfg.css.noise_sigma_A, "sim");
}

/// What a sequential entry waits for: when_mode (and with it when_flag, D-142), then delay_s.
void parse_wait(const json& g, const std::string& where, HessiSequentialCommand& q) {
  q.when_mode = number_as<int>(g, "when_mode", -1, where);
  q.when_flag = number_as<int>(g, "when_flag", -1, where);
  if (q.when_flag >= 0 && q.when_mode < 0) throw std::runtime_error("scenario: " + where + ": when_flag needs when_mode");
  q.delay_us = uint64_t(std::llround(num(g, "delay_s", 0.0, where) * 1e6));
}

/// Ground commands: timed entries ({t_s, ...}) go out at their time; sequential entries ({when_mode, delay_s, ...}
/// or {delay_s, ...}) fire in order, each after the previous one, once telemetry (TLM_A.MODE of the last tick)
/// shows `when_mode`, plus `delay_s`.
void parse_ground(const json& sc, HessiRunSetup& setup) {
  uint8_t seq = 0;
  std::size_t i = 0;
  for (const auto& g : scenario::array(sc, "ground", "")) {
    const std::string where = scenario::index_path("ground", i++);
    if (!g.is_object()) throw std::runtime_error("scenario: " + where + " must be an object");
    if (g.contains("balance")) {
      // the sec 6.7 ground balance, a sequential step (D-141)
      if (g.contains("t_s") || g.contains("cmd") || g.contains("value") || g.contains("param_id"))
        throw std::runtime_error("scenario: " + where + ": a balance step is sequential (when_mode, delay_s) and "
                                 "has no t_s, cmd, value or param_id");
      const std::string bw = where + ".balance";
      const json b = scenario::object(g, "balance", where);
      HessiSequentialCommand q;
      parse_wait(g, where, q);
      q.balance = true;
      q.bal.measure_s = num(b, "measure_s", q.bal.measure_s, bw);
      q.bal.settle_s = num(b, "settle_s", q.bal.settle_s, bw);
      q.bal.max_wait_s = num(b, "max_wait_s", q.bal.max_wait_s, bw);
      q.bal.iterations = number_as<int>(b, "iterations", q.bal.iterations, bw);
      q.bal.tol_deg = num(b, "tol_deg", q.bal.tol_deg, bw);
      if (!(q.bal.measure_s > 0) || !(q.bal.settle_s >= 0) || q.bal.iterations < 0 || !(q.bal.tol_deg > 0) ||
          !(q.bal.max_wait_s >= q.bal.measure_s))
        throw std::runtime_error("scenario: " + bw + ": measure_s > 0, settle_s >= 0, iterations >= 0, tol_deg > 0, "
                                 "max_wait_s >= measure_s");
      q.what = "balance (sec 6.7)";
      setup.sequential.push_back(q);
      continue;
    }
    hessi_icd_param_set_t m{};
    if (!g.contains("param_id"))
      throw std::runtime_error("scenario: " + where + " has no param_id (run through ./pil, which resolves names)");
    if (!g.contains("value") || !g["value"].is_number())
      throw std::runtime_error("scenario: " + where + ".value must be a number");
    m.param_id = number_as<uint16_t>(g, "param_id", 0, where);
    m.cmd_seq = number_as<uint8_t>(g, "seq", seq, where);
    ++seq;
    m.cmd_flags = number_as<uint8_t>(g, "flags", uint8_t(0), where);
    m.param_value = g["value"].get<float>();
    fsw_can_frame_t fr{};
    fr.id = HESSI_ICD_PARAM_SET_FRAME_ID;
    fr.dlc = uint8_t(hessi_icd_param_set_pack(fr.data, &m, 8));
    if (g.contains("t_s")) {
      ScheduledFrame sf;
      sf.t_us = uint64_t(std::llround(num(g, "t_s", 0.0, where) * 1e6));
      sf.frame = fr;
      setup.run.ground.push_back(sf);
    } else {
      HessiSequentialCommand q;
      parse_wait(g, where, q);
      q.frame = fr;
      q.what = scenario::str(g, "cmd", std::string("id ") + std::to_string(m.param_id), where) + " = " +
               std::to_string(g["value"].get<double>());
      setup.sequential.push_back(q);
    }
  }
}

void parse_disturbances(const json& sc, HessiRunSetup& setup) {
  const sim::HessiSimConfig& cfg = setup.sim;
  std::size_t i = 0;
  for (const auto& d : scenario::array(sc, "disturbances", "")) {
    // {"t_s", "until_s", "torque_Nm": [x, y, z], "frame": "body" | "inertial" | "sun"}
    const std::string where = scenario::index_path("disturbances", i++);
    if (!d.is_object()) throw std::runtime_error("scenario: " + where + " must be an object");
    if (!d.contains("torque_Nm")) throw std::runtime_error("scenario: " + where + " needs torque_Nm");
    const auto T = vec(d["torque_Nm"], where + ".torque_Nm", 3);
    const std::string frame = scenario::str(d, "frame", "body", where);
    if (frame != "body" && frame != "inertial" && frame != "sun")
      throw std::runtime_error("scenario: " + where + ".frame must be body, inertial or sun");
    Eigen::Vector3d Tv(T[0], T[1], T[2]);
    if (frame == "sun") {
      // inertial axes built on the Sun direction at t = 0: z = Sun, x = a fixed perpendicular
      const sim::SunModel sm(cfg.sun);
      const sim::CircularOrbit orb(cfg.orbit);
      const Eigen::Vector3d z = sm.direction_from(orb.position_eci(0.0), 0.0).normalized();
      const Eigen::Vector3d x = z.unitOrthogonal(), y = z.cross(x);
      Tv = T[0] * x + T[1] * y + T[2] * z;
    }
    const double t0 = num(d, "t_s", 0.0, where), t1 = num(d, "until_s", 1e30, where);
    if (!(t1 > t0)) throw std::runtime_error("scenario: " + where + ": until_s must exceed t_s");
    HessiDisturbance hd;
    hd.t0_us = uint64_t(std::llround(t0 * 1e6));
    hd.t1_us = t1 >= 1e18 ? UINT64_MAX : uint64_t(std::llround(t1 * 1e6));
    hd.torque_Nm = Tv;
    hd.inertial = frame != "body";
    setup.disturbances.push_back(hd);
  }
}

}  // namespace

HessiRunSetup hessi_setup_from_scenario(const json& sc, const RunnerArgs& args) {
  if (!sc.is_object()) throw std::runtime_error("scenario: the scenario must be an object");
  HessiRunSetup setup;
  // ---------------------------------------------------------------- simulator config
  sim::Rng ic = sim::Rng::stream(args.seed, "scenario.initial");
  setup.sim.seed = args.seed;
  parse_sim_config(sc, ic, setup);

  // ---------------------------------------------------------------- run config
  RunConfig& rc = setup.run;
  rc.scenario = scenario::str(sc, "name", "unnamed", "");
  rc.seed = args.seed;
  rc.tick_us = number_as<unsigned long long>(sc, "tick_us", 125000ull, "");
  if (rc.tick_us == 0) throw std::runtime_error("scenario: tick_us must be positive");
  setup.duration_s = args.duration_override > 0 ? args.duration_override : num(sc, "duration_s", 600.0, "");
  rc.duration_us = uint64_t(std::llround(setup.duration_s * 1e6));
  rc.truth_period_us = uint64_t(std::llround(num(sc, "truth_period_s", 1.0, "") * 1e6));
  if (rc.truth_period_us == 0) throw std::runtime_error("scenario: truth_period_s must be positive");
  rc.dead_ticks = uint32_t(args.dead_ticks > 0 ? args.dead_ticks : number_as<int>(sc, "dead_ticks", 8, ""));
  rc.tick_timeout_ms = args.tick_timeout_ms > 0 ? args.tick_timeout_ms : number_as<int>(sc, "tick_timeout_ms", 2000, "");
  rc.speed = args.speed;
  rc.out_dir = args.out_dir;
  rc.step_id = HESSI_ICD_STEP_FRAME_ID;
  rc.ping_id = HESSI_ICD_PING_FRAME_ID;
  rc.ground_to_model = true;  // IAD_CMD goes from the ground to the simulated IADs (sec 6.7)
  rc.stop_flag = HESSI_STEP_FLAG_STOP;
  rc.progress_every_s = num(sc, "progress_every_s", 0.0, "");
  parse_ground(sc, setup);
  if (sc.contains("stop_after_mode")) {
    const json sam = scenario::object(sc, "stop_after_mode", "");
    setup.stop_after = true;
    setup.stop_after_mode.mode = number_as<int>(sam, "mode", 4, "stop_after_mode");
    setup.stop_after_mode.after_s = num(sam, "after_s", 3600.0, "stop_after_mode");
    setup.stop_after_mode.nth = number_as<int>(sam, "nth", 0, "stop_after_mode");  // 0 = first entry
  }
  rc.always_log_ids = {HESSI_ICD_PARAM_SET_FRAME_ID, HESSI_ICD_CMD_ACK_FRAME_ID};
  rc.bus_log_every_ticks = number_as<unsigned>(sc, "bus_log_every_ticks", 1u, "");
  rc.bus_log_full_until_us = uint64_t(std::llround(num(sc, "bus_log_full_until_s", 0.0, "") * 1e6));
  std::stable_sort(rc.ground.begin(), rc.ground.end(),
                   [](const ScheduledFrame& a, const ScheduledFrame& b) { return a.t_us < b.t_us; });

  // ---------------------------------------------------------------- faults, kills, disturbances
  std::size_t i = 0;
  for (const auto& f : scenario::array(sc, "faults", "")) {
    const std::string where = scenario::index_path("faults", i++);
    if (!f.is_object()) throw std::runtime_error("scenario: " + where + " must be an object");
    const uint64_t t_us = uint64_t(std::llround(num(f, "t_s", 0.0, where) * 1e6));
    if (f.contains("kill_node")) rc.kills.emplace_back(t_us, scenario::str(f, "kill_node", "", where));
    if (f.contains("device"))
      setup.device_faults.push_back(HessiDeviceFault{t_us, scenario::str(f, "device", "", where),
                                                     scenario::str(f, "mode", "dead", where)});
  }
  if (args.kill_at >= 0) rc.kills.emplace_back(uint64_t(std::llround(args.kill_at * 1e6)), "ACS");
  std::sort(rc.kills.begin(), rc.kills.end());
  parse_disturbances(sc, setup);
  return setup;
}

}  // namespace hil
