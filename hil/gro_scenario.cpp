// gro_scenario.cpp - see gro_scenario.hpp. Moved out of main_gro.cpp unchanged: every expression keeps its order
// of operations, every default its value (the scenarios' bus.log and truth.csv are byte-identical).
#include "gro_scenario.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

extern "C" {
#include "gro_icd.h"
}

#include "env/ephem_appc.hpp"
#include "env/orbit_j2.hpp"
#include "scenario_json.hpp"

namespace hil {

namespace {

using nlohmann::json;
using scenario::check_keys;
using scenario::flag;
using scenario::num;
using scenario::quat;
using scenario::vec;

constexpr double kDeg = M_PI / 180.0;
constexpr double kRpm = M_PI / 30.0;

double parse_epoch(const json& sc) {
  if (!sc.contains("epoch")) return 2448353.5;
  const json& e = sc["epoch"];
  check_keys(e, "epoch", {"jd_tt", "date_tt"});
  if (e.contains("jd_tt")) return num(e, "jd_tt", 0.0, "epoch");
  if (e.contains("date_tt")) {
    if (!e["date_tt"].is_string()) throw std::runtime_error("scenario: epoch.date_tt must be a string");
    const std::string s = e["date_tt"].get<std::string>();
    int Y = 0, M = 0, D = 0, h = 0, m = 0;
    double sec = 0.0;
    if (std::sscanf(s.c_str(), "%d-%d-%dT%d:%d:%lf", &Y, &M, &D, &h, &m, &sec) < 3)
      throw std::runtime_error("scenario: epoch.date_tt must be YYYY-MM-DDTHH:MM:SS, got '" + s + "'");
    return sim::julian_date(Y, M, D, h, m, sec);
  }
  throw std::runtime_error("scenario: epoch needs jd_tt or date_tt");
}

void parse_ground(const json& sc, RunConfig& rc) {
  if (!sc.contains("ground")) return;
  if (!sc["ground"].is_array()) throw std::runtime_error("scenario: ground must be a list");
  std::size_t ng = 0;
  for (const auto& g : sc["ground"]) {
    const std::string where = "ground[" + std::to_string(ng++) + "]";
    if (!g.is_object() || !g.contains("frames"))
      throw std::runtime_error("scenario: " + where + " has no frames (run through ./pil, which encodes the "
                               "App. D mnemonics of fsw/gro/obc/cmd/gro_cmd_dict.tsv)");
    const uint64_t t_us = uint64_t(std::llround(num(g, "t_s", 0.0, where) * 1e6));
    if (!g["frames"].is_array()) throw std::runtime_error("scenario: " + where + ".frames must be a list");
    std::size_t nfr = 0;
    for (const auto& fr : g["frames"]) {
      const std::string fw = where + ".frames[" + std::to_string(nfr++) + "]";
      if (!fr.is_object() || !fr.contains("id") || !fr["id"].is_number_unsigned() || !fr.contains("data") ||
          !fr["data"].is_array())
        throw std::runtime_error("scenario: " + fw + " must be {id, data: [bytes]}");
      for (const auto& b : fr["data"])
        if (!b.is_number_integer()) throw std::runtime_error("scenario: " + fw + ".data must hold integers");
      fsw_can_frame_t f{};
      f.id = fr.at("id").get<uint32_t>();
      const auto d = fr.at("data").get<std::vector<int>>();
      if (d.size() > 8 || f.id > 0x7FFu) throw std::runtime_error("scenario: " + where + ": bad frame");
      f.dlc = uint8_t(d.size());
      for (std::size_t i = 0; i < d.size(); ++i) f.data[i] = uint8_t(d[i] & 0xFF);
      ScheduledFrame sf;
      sf.t_us = t_us;
      sf.frame = f;
      rc.ground.push_back(sf);
    }
  }
  // time order, keeping the script's order inside a tick (R*8 halves, stage-then-commit)
  std::stable_sort(rc.ground.begin(), rc.ground.end(),
                   [](const ScheduledFrame& a, const ScheduledFrame& b) { return a.t_us < b.t_us; });
}

void parse_orbit(const json& sc, sim::GroSimConfig& cfg) {
  const json orbit = scenario::object(sc, "orbit", "");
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
}

void parse_sim(const json& sc, sim::GroSimConfig& cfg) {
  const json s = scenario::object(sc, "sim", "");
  check_keys(s, "sim",
             {"inertia_kgm2", "cm_m", "igrf_degree", "field_bias_nT", "torques", "residual_dipole_Am2",
              "density_scale", "density_kg_m3", "corotating_atmosphere", "eclipse", "aberration", "profile_step_s",
              "unit_errors", "noise", "iru_low_range", "sa_steps", "hga_steps", "amb", "internal_motion",
              "wheel_inertia_kgm2", "cm_offset_m", "propellant_kg", "dry_mass_kg", "commands"});
  if (s.contains("commands")) {  // the simulator's prescribed command schedule (GroSimConfig::command_schedule)
    if (!s["commands"].is_array()) throw std::runtime_error("scenario: sim.commands must be a list");
    std::size_t n = 0;
    for (const auto& e : s["commands"]) {
      const std::string w = "sim.commands[" + std::to_string(n++) + "]";
      if (!e.is_object() || !e.contains("id") || !e["id"].is_number_unsigned() || !e.contains("data") ||
          !e["data"].is_array())
        throw std::runtime_error("scenario: " + w + " must be {t_s, id, data: [bytes]}");
      const auto d = e.at("data").get<std::vector<int>>();
      sim::CanFrame f;
      f.id = e.at("id").get<uint32_t>();
      if (d.size() > 8 || f.id > 0x7FFu) throw std::runtime_error("scenario: " + w + ": bad frame");
      f.dlc = uint8_t(d.size());
      for (std::size_t i = 0; i < d.size(); ++i) f.data[i] = uint8_t(d[i] & 0xFF);
      cfg.command_schedule.emplace_back(uint64_t(std::llround(num(e, "t_s", 0.0, w) * 1e6)), f);
    }
  }
  if (s.contains("wheel_inertia_kgm2")) {
    const auto d = vec(s["wheel_inertia_kgm2"], "sim.wheel_inertia_kgm2", 4);
    cfg.wheel_inertia_kgm2 = Eigen::Vector4d(d[0], d[1], d[2], d[3]);
  }
  if (s.contains("cm_offset_m")) {
    const auto d = vec(s["cm_offset_m"], "sim.cm_offset_m", 3);
    cfg.cm_offset_b_m = Eigen::Vector3d(d[0], d[1], d[2]);
  }
  cfg.propellant_kg = num(s, "propellant_kg", cfg.propellant_kg, "sim");
  cfg.dry_mass_kg = num(s, "dry_mass_kg", cfg.dry_mass_kg, "sim");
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
  const std::string ecl = scenario::str(s, "eclipse", "cylindrical", "sim");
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
    for (int g = 0; g < 3; ++g) {
      if (!r[std::size_t(g)].is_boolean()) throw std::runtime_error("scenario: sim.iru_low_range must be [3 bools]");
      cfg.iru.initial_low_range[std::size_t(g)] = r[std::size_t(g)].get<bool>();
    }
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
}

void parse_initial_attitude(const json& att, sim::GroSimConfig& cfg) {
  const json init = att.contains("initial") ? att["initial"] : json("identity");
  if (init.is_string()) {
    if (init.get<std::string>() != "identity")
      throw std::runtime_error("scenario: attitude.initial must be \"identity\" or an object");
    cfg.q_ib0 = Eigen::Quaterniond::Identity();
    return;
  }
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

sim::AttitudeSegment parse_segment(const json& p, const std::string& where) {
  check_keys(p, where, {"type", "duration_s", "axis", "to_q", "rate_deg_s", "angle_deg", "profile", "law",
                        "max_rate_deg_s", "max_accel_deg_s2", "long_way"});
  const std::string type = scenario::str(p, "type", "", where);
  for (const char* k : {"law", "max_rate_deg_s", "max_accel_deg_s2", "long_way"})
    if (p.contains(k) && type != "maneuver") throw std::runtime_error("scenario: " + where + "." + k + " is for type maneuver");
  sim::AttitudeSegment seg;
  seg.duration_s = num(p, "duration_s", 0.0, where);
  if (type == "hold") {
    seg.kind = sim::AttitudeSegment::Kind::kHold;
    for (const char* k : {"axis", "to_q", "rate_deg_s", "angle_deg", "profile"})
      if (p.contains(k)) throw std::runtime_error("scenario: " + where + ": a hold takes only duration_s");
  } else if (type == "slew") {
    seg.kind = sim::AttitudeSegment::Kind::kSlew;
    const std::string prof = scenario::str(p, "profile", "constant", where);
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
    const std::string law = scenario::str(p, "law", "trapezoid", where);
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
  return seg;
}

void parse_attitude(const json& sc, sim::GroSimConfig& cfg) {
  const json att = scenario::object(sc, "attitude", "");
  check_keys(att, "attitude", {"mode", "initial", "omega_b_deg_s", "wheel_speed_rpm", "wheel_momentum_Nms", "wheels"});
  const std::string mode = scenario::str(att, "mode", sc.contains("prescribed") ? "prescribed" : "dynamics", "attitude");
  if (mode == "prescribed") cfg.mode = sim::GroAttitudeMode::kPrescribed;
  else if (mode != "dynamics") throw std::runtime_error("scenario: attitude.mode must be dynamics or prescribed");
  if (sc.contains("prescribed") && cfg.mode != sim::GroAttitudeMode::kPrescribed)
    throw std::runtime_error("scenario: a prescribed profile needs attitude.mode = prescribed");
  const std::string wheels = scenario::str(att, "wheels", "rwa", "attitude");
  if (wheels == "held") cfg.wheels_held = true;
  else if (wheels != "rwa") throw std::runtime_error("scenario: attitude.wheels must be rwa or held");
  if (att.contains("omega_b_deg_s")) {
    if (cfg.mode == sim::GroAttitudeMode::kPrescribed)
      throw std::runtime_error("scenario: attitude.omega_b_deg_s is for dynamics (prescribed: the profile's rate)");
    const auto d = vec(att["omega_b_deg_s"], "attitude.omega_b_deg_s", 3);
    cfg.omega_b0 = Eigen::Vector3d(d[0], d[1], d[2]) * kDeg;
  }
  parse_initial_attitude(att, cfg);
  // prescribed profile
  if (sc.contains("prescribed")) {
    if (!sc["prescribed"].is_array()) throw std::runtime_error("scenario: prescribed must be an array of segments");
    int n = 0;
    for (const auto& p : sc["prescribed"]) cfg.prescribed.push_back(parse_segment(p, "prescribed[" + std::to_string(n++) + "]"));
  }
  // wheels (momentum along w_i; from speeds relative to the body at the initial rate)
  if (att.contains("wheel_speed_rpm") && att.contains("wheel_momentum_Nms"))
    throw std::runtime_error("scenario: give attitude.wheel_speed_rpm or attitude.wheel_momentum_Nms, not both");
  if (att.contains("wheel_momentum_Nms")) {
    const auto d = vec(att["wheel_momentum_Nms"], "attitude.wheel_momentum_Nms", 4);
    cfg.wheel_momentum0_Nms = Eigen::Vector4d(d[0], d[1], d[2], d[3]);
  } else if (att.contains("wheel_speed_rpm")) {
    const auto d = vec(att["wheel_speed_rpm"], "attitude.wheel_speed_rpm", 4);
    const sim::GroWheelConfig wc = sim::gro_default_wheels();  // axes; the inertias are the truth wheels'
    Eigen::Vector3d w0 = cfg.omega_b0;
    if (cfg.mode == sim::GroAttitudeMode::kPrescribed) w0 = sim::PrescribedAttitude(cfg.q_ib0, cfg.prescribed).at(0).omega_b;
    for (int i = 0; i < 4; ++i)
      cfg.wheel_momentum0_Nms[i] =
          cfg.wheel_inertia_kgm2[i] * (d[std::size_t(i)] * kRpm + wc.axes_b[std::size_t(i)].dot(w0));
  }
}

void parse_faults(const json& sc, GroRunSetup& setup) {
  int nf = 0;
  for (const auto& f : scenario::array(sc, "faults", "")) {
    const std::string where = "faults[" + std::to_string(nf++) + "]";
    check_keys(f, where, {"t_s", "device", "mode", "bias", "sigma", "probability", "axis", "kill_node"});
    const uint64_t t_us = uint64_t(std::llround(num(f, "t_s", 0.0, where) * 1e6));
    if (f.contains("kill_node")) {
      setup.run.kills.emplace_back(t_us, scenario::str(f, "kill_node", "", where));
      continue;
    }
    if (!f.contains("device") || !f.contains("mode"))
      throw std::runtime_error("scenario: " + where + " needs device and mode (or kill_node)");
    GroFaultSpec spec;
    spec.where = where;
    spec.t_us = t_us;
    spec.params.bias = num(f, "bias", 0.0, where);
    spec.params.sigma = num(f, "sigma", 0.0, where);
    spec.params.probability = num(f, "probability", 0.0, where);
    spec.params.axis = int(num(f, "axis", -1, where));
    spec.device = scenario::str(f, "device", "", where);
    spec.mode = scenario::str(f, "mode", "", where);
    setup.faults.push_back(spec);
  }
}

}  // namespace

GroRunSetup gro_setup_from_scenario(const json& sc, const RunnerArgs& args) {
  GroRunSetup setup;
  sim::GroSimConfig& cfg = setup.sim;
  RunConfig& rc = setup.run;
  check_keys(sc, "",
             {"name", "spacecraft", "description", "duration_s", "tick_us", "truth_period_s", "progress_every_s",
              "dead_ticks", "tick_timeout_ms", "bus_log_every_ticks", "bus_log_full_until_s", "criteria", "epoch",
              "orbit", "attitude", "prescribed", "sim", "faults", "ground", "nodes", "dds", "notes"});
  if (scenario::str(sc, "spacecraft", "gro", "") != "gro")
    throw std::runtime_error("scenario: spacecraft must be \"gro\" for pil_gro");
  if (sc.contains("nodes")) {
    if (!sc["nodes"].is_array()) throw std::runtime_error("scenario: nodes must be a list, e.g. [\"OBC\"]");
    for (const auto& n : sc["nodes"]) {
      if (!n.is_string() || n.get<std::string>() != "OBC")
        throw std::runtime_error("scenario: nodes may only name \"OBC\" (the ACE is a later issue)");
      setup.with_obc = true;
    }
  }
  parse_ground(sc, rc);
  cfg.seed = args.seed;
  cfg.epoch_jd_tt = parse_epoch(sc);
  parse_orbit(sc, cfg);
  parse_sim(sc, cfg);
  parse_attitude(sc, cfg);

  // ---------------------------------------------------------------- run
  rc.scenario = scenario::str(sc, "name", "unnamed", "");
  rc.seed = args.seed;
  rc.tick_us = uint64_t(num(sc, "tick_us", double(sim::kGroTickUs), ""));
  if (rc.tick_us == 0) throw std::runtime_error("scenario: tick_us must be positive");
  cfg.tick_us = rc.tick_us;
  const double dur = args.duration_override > 0 ? args.duration_override : num(sc, "duration_s", 600.0, "");
  rc.duration_us = uint64_t(std::llround(dur * 1e6));
  rc.truth_period_us = uint64_t(std::llround(num(sc, "truth_period_s", 1.0, "") * 1e6));
  if (rc.truth_period_us == 0) throw std::runtime_error("scenario: truth_period_s must be positive");
  rc.dead_ticks = uint32_t(args.dead_ticks > 0 ? args.dead_ticks : int(num(sc, "dead_ticks", 8, "")));
  rc.tick_timeout_ms = args.tick_timeout_ms > 0 ? args.tick_timeout_ms : int(num(sc, "tick_timeout_ms", 2000, ""));
  rc.speed = args.speed;
  rc.out_dir = args.out_dir;
  rc.step_id = GRO_ICD_STEP_FRAME_ID;
  rc.ping_id = GRO_ICD_PING_FRAME_ID;
  rc.stop_flag = 0x01;
  rc.progress_every_s = num(sc, "progress_every_s", 0.0, "");
  rc.bus_log_every_ticks = uint32_t(num(sc, "bus_log_every_ticks", 1, ""));
  rc.bus_log_full_until_us = uint64_t(std::llround(num(sc, "bus_log_full_until_s", 0.0, "") * 1e6));
  if (sc.contains("dds")) {
    const json& d = sc["dds"];
    check_keys(d, "dds", {"truth_rate_hz", "domain"});
    setup.dds.truth_rate_hz = num(d, "truth_rate_hz", 10.0, "dds");
    if (d.contains("domain")) setup.dds.domain = int(num(d, "domain", 0, "dds"));
  }

  // ---------------------------------------------------------------- faults and kills
  parse_faults(sc, setup);
  if (args.kill_at >= 0) {
    if (setup.with_obc) rc.kills.emplace_back(uint64_t(std::llround(args.kill_at * 1e6)), "OBC");
    else setup.warnings.push_back("--kill-fsw-at ignored: no flight node in this run");
  }
  std::sort(rc.kills.begin(), rc.kills.end());
  return setup;
}

}  // namespace hil
