// gro_sim.cpp - GRO simulator core: configuration, construction, truth state, integration and the per-tick
// propagate (see gro_sim.hpp). The other roles live beside it: gro_sim_env.cpp (profile), gro_sim_torques.cpp
// (torque assembly), gro_sim_drives.cpp (SA/HGA drive electronics), gro_sim_bus_in.cpp / gro_sim_bus_out.cpp
// (frames in and out, the only files that include the generated ICD), gro_sim_faults.cpp (device faults),
// gro_sim_truth.cpp (truth output); gro_prescribed.cpp (the prescribed attitude).
#include "gro/gro_sim.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "gro/gro_sim_detail.hpp"

#include "env/orbit_j2.hpp"

namespace sim {

using gro_sim_detail::AddElapsed;
using gro_sim_detail::kPi;

namespace {

GroWheelConfig truth_wheels(const GroSimConfig& c) {
  GroWheelConfig w = gro_default_wheels();
  w.inertia_kgm2 = c.wheel_inertia_kgm2;
  return w;
}

GroSimConfig prepared(const GroSimConfig& in) {
  GroSimConfig c = in;
  if (c.tick_us == 0) throw std::invalid_argument("GroSim: tick_us must be positive");
  if (!c.q_ib0.coeffs().allFinite() || c.q_ib0.norm() < 1e-12)
    throw std::invalid_argument("GroSim: initial quaternion must be finite and non-zero");
  c.q_ib0.normalize();
  // One wheel model (D-049 vs D-052): the dynamics' pyramid and the truth wheel inertias (D-133) for the RWA too.
  if (!(c.wheel_inertia_kgm2.array() > 0.0).all() || !c.wheel_inertia_kgm2.allFinite())
    throw std::invalid_argument("GroSim: wheel inertias must be positive");
  const GroWheelConfig w = truth_wheels(c);
  c.rwa.inertia_kgm2 = w.inertia_kgm2;
  c.rwa.axis_b = w.axes_b;
  if (c.unit_errors) {
    Rng iru_unit = Rng::stream(c.seed, "gro.iru.unit");
    draw_gro_iru_unit_errors(c.iru, iru_unit);
    Rng css_unit = Rng::stream(c.seed, "gro.css.unit");
    draw_gro_css_unit_errors(c.css, css_unit);
  }
  if (!c.sensor_noise) {
    c.iru.angle_noise_rad_sqrt_s = 0.0;
    c.iru.rate_random_walk_rad_s15 = 0.0;
    for (auto& h : c.fss.heads) h.noise_sigma_alpha_rad = h.noise_sigma_beta_rad = 0.0;
    c.css.noise_sigma_rad.fill(0.0);
    for (auto& u : c.tam.units) u.noise_sigma_T = 0.0;
    for (auto& f : c.fhst) {
      f.noise_sigma_rad = 0.0;
      f.intensity_noise_sigma_mag = 0.0;
    }
  }
  if (!(c.dry_mass_kg > 0.0) || !(c.propellant_kg >= 0.0))
    throw std::invalid_argument("GroSim: dry mass must be positive and propellant non-negative");
  if (!c.cm_offset_b_m.allFinite()) throw std::invalid_argument("GroSim: CM offset must be finite");
  for (const auto& tk : c.tank_b_m)
    if (!tk.allFinite()) throw std::invalid_argument("GroSim: tank positions must be finite");
  std::stable_sort(c.command_schedule.begin(), c.command_schedule.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  c.amb.frame_s = double(c.tick_us) / 1e6;
  c.amb.max_step_s = 0.0;
  if (c.internal_motion) {
    // the configured whole-spacecraft properties are those of the reference configuration (arrays indexed, HGA at
    // az = el = 0): Table P-1 by default, so a run whose drives never move sees exactly the rigid-body inertia
    c.internal.inertia_ref_b = c.inertia_b;
    c.internal.cm_ref_sc_m = c.cm_sc_m;
  }
  return c;
}

IgrfFieldConfig igrf_config(const GroSimConfig& c) {
  IgrfFieldConfig f;
  f.degree = c.igrf_degree;
  f.year0 = decimal_year_from_jd(c.epoch_jd_tt);
  f.gmst0_rad = gmst_iau1982_rad(c.epoch_jd_tt);  // TT taken for UT1 (D-051: all times TT)
  f.bias_gci_nT = c.field_bias_gci_nT;
  return f;
}

AppCEphemerisConfig eph_config(const GroSimConfig& c) {
  AppCEphemerisConfig e;
  e.epoch_jd = c.epoch_jd_tt;
  e.frame = GciFrame::kMeanOfJ2000;
  return e;
}

Rng stream_of(const GroSimConfig& c, const char* name) { return Rng::stream(c.seed, name); }

TdrsConfig tdrs_config(const GroSimConfig& c) {
  TdrsConfig t;
  t.epoch_jd_tt = c.epoch_jd_tt;
  return t;
}

}  // namespace

// ------------------------------------------------------------------------------------------ Table P-1

Eigen::Matrix3d gro_table_p1_inertia() {
  Eigen::Matrix3d I;
  I << 54696.0, 32.5, -3974.0,  //
      32.5, 82440.0, -6.8,      //
      -3974.0, -6.8, 100991.0;
  return I;
}

// ------------------------------------------------------------------------------------------ configuration

GroSimConfig::GroSimConfig() : inertia_b(gro_table_p1_inertia()) {
  orbit.elements = circular_elements(450.0e3, 28.5 * kPi / 180.0, 0.0, 0.0);
  fhst = {fhst::gro_fhst_config(1), fhst::gro_fhst_config(2)};
}

// ------------------------------------------------------------------------------------------ construction

GroSim::GroSim(const GroSimConfig& cfg)
    : cfg_(prepared(cfg)),
      tick_s_(double(cfg_.tick_us) / 1e6),
      orbit_(cfg_.orbit),
      eph_(eph_config(cfg_)),
      igrf_(igrf_config(cfg_)),
      prec_(precession_j2000_to_date(cfg_.epoch_jd_tt)),
      eclipse_(cfg_.eclipse),
      surfaces_(SurfaceModel::load_csv(default_gro_surfaces_path())),
      dyn_(cfg_.inertia_b, truth_wheels(cfg_)),
      profile_(cfg_.q_ib0, cfg_.mode == GroAttitudeMode::kPrescribed ? cfg_.prescribed : std::vector<AttitudeSegment>{}),
      iru_(cfg_.iru, stream_of(cfg_, "gro.iru")),
      fss_(cfg_.fss, stream_of(cfg_, "gro.fss")),
      css_(cfg_.css, stream_of(cfg_, "gro.css")),
      tam_(cfg_.tam, stream_of(cfg_, "gro.tam")),
      tach_(cfg_.tach, stream_of(cfg_, "gro.tach")),
      catalog_(cfg_.star_catalog_path.empty() ? fhst::StarCatalog::load_default()
                                              : fhst::StarCatalog::load_csv(cfg_.star_catalog_path)),
      rwa_(cfg_.rwa),
      mta_(cfg_.mta),
      thr_(cfg_.thrusters, 0.0),
      act_fault_rng_(stream_of(cfg_, "gro.actuator_faults")),
      tdrs_(tdrs_config(cfg_)) {
  if (!cfg_.inertia_b.allFinite()) throw std::invalid_argument("GroSim: inertia must be finite");
  for (int u = 0; u < 2; ++u) {
    fhst_[static_cast<std::size_t>(u)] = std::make_unique<fhst::StarTracker>(cfg_.fhst[static_cast<std::size_t>(u)], catalog_);
    fhst_rng_[static_cast<std::size_t>(u)] = stream_of(cfg_, u == 0 ? "gro.fhst1" : "gro.fhst2");
  }
  for (int i = 0; i < kGroThrusters; ++i) thr_scale0_[static_cast<std::size_t>(i)] = thr_.spec(i).scale;
  thr_.set_cg_b(Eigen::Vector3d::Zero());  // Table 4-1 origin = the nominal centre of mass [decision]
  init_drives();
  {
    const double sec = (cfg_.epoch_jd_tt - kGroSclkEpochJd) * 86400.0;
    sclk0_int_ = std::floor(sec);
    sclk0_frac_ = sec - sclk0_int_;
  }
  if (cfg_.profile_step_s > 0.0) {
    std::vector<double> ts;
    std::vector<Eigen::VectorXd> vs;
    for (int j = -2; j <= 3; ++j) {
      const double t = j * cfg_.profile_step_s;
      Eigen::VectorXd v(6);
      v.head<3>() = eph_.sun_position_eci(t);
      v.tail<3>() = eph_.moon_position_eci(t);
      ts.push_back(t);
      vs.push_back(v);
    }
    sunmoon_ = std::make_unique<Lagrange5Interpolator>(ts, vs);
  }

  // internal motion: I_T(t), CM(t) and L_SA + L_HGA (+ scanners) from the drive angles (gro_internal.hpp)
  if (cfg_.internal_motion) {
    internal_ = std::make_unique<GroInternalMotion>(cfg_.internal);
    internal_->hold(joints_now());
    dyn_.set_inertia_function([this](double t) { return mass_props(t).inertia_b; });
    dyn_.set_internal_momentum_function([this](double t) {
      const GroMassProperties& m = mass_props(t);
      return Eigen::Vector3d(m.L_sa_b() + m.L_hga_b + internal_->scan_momentum(t));
    });
    thr_.set_cg_b(mass_props(0.0).cm_sc_m - cfg_.cm_sc_m);
  }
  if ((cfg_.cm_offset_b_m.array() != 0.0).any()) thr_.set_cg_b(cm_at(0.0) - cfg_.cm_sc_m);
  gravity_.mu = cfg_.orbit.mu;
  gravity_.j2 = cfg_.orbit.j2;
  gravity_.re_m = cfg_.orbit.re_m;
  gravity_.include_j2 = cfg_.orbit.j2_secular;  // the analytic orbit's model: J2, or Kepler

  // initial state
  const Eigen::Vector4d& Iw = dyn_.wheels().inertia_kgm2;
  const Eigen::Matrix<double, 3, 4>& W = dyn_.wheel_matrix();
  Eigen::Vector3d w0 = cfg_.omega_b0;
  if (cfg_.mode == GroAttitudeMode::kDynamics) {
    GroAttitudeState x0;
    x0.q_ib = cfg_.q_ib0;
    x0.L_wheel = cfg_.wheel_momentum0_Nms;
    x0.L_total_b = dyn_.inertia(0.0) * cfg_.omega_b0 + dyn_.internal_momentum(0.0, cfg_.wheel_momentum0_Nms);
    y_.resize(kGroStateSize + 7);
    y_.head(kGroStateSize) = gro_pack(x0);
    y_.segment<7>(kGroStateSize).setZero();
    dyn_.set_external_torque_function(
        [this](double t, const GroAttitudeState& x) { return external_torque(t, x); });
    dyn_.set_wheel_torque_function([this](double t, const GroAttitudeState& x) {
      return wheel_torque_vec(dyn_.wheel_speeds_relative(t, x));
    });
  } else {
    w0 = profile_.at(0.0).omega_b;
    y_.resize(8);
    y_.head<4>() = cfg_.wheel_momentum0_Nms;
    y_.tail<4>().setZero();
  }
  AmbConfig ac = cfg_.amb;
  ac.abs_tol_vec.resize(y_.size());
  ac.abs_tol_vec.setConstant(cfg_.amb.abs_tol);
  if (cfg_.mode == GroAttitudeMode::kDynamics) {
    ac.abs_tol_vec.segment<4>(kGroStateSize + 3).setConstant(1e-9);  // wheel angles (tach LSB 0.1 rad)
  } else {
    ac.abs_tol_vec.tail<4>().setConstant(1e-9);
  }
  amb_ = std::make_unique<AmbIntegrator>([this](double t, const Eigen::VectorXd& y) { return derivative(t, y); }, ac);
  if (cfg_.integrate_orbit_from_start) start_translation(0.0);

  // the devices ran before t = 0 at the initial rates: their first samples count one period
  const Eigen::Vector4d s0 = cfg_.wheel_momentum0_Nms.cwiseQuotient(Iw) - W.transpose() * w0;
  iru_t_last_ = -tick_s_;
  iru_theta_last_ = -w0 * tick_s_;
  tach_t_last_ = -tick_s_;
  tach_phi_last_ = -s0 * tick_s_;
  fhst_t_last_ = -tick_s_;
  rwa_.set_momentum(Iw.cwiseProduct(s0));
  t_s_ = 0.0;
  env_ = env_at(0.0, true);
  sunlit_held_ = env_.sunlit;
}

// ------------------------------------------------------------------------------------------ state

GroSim::Kinematics GroSim::kin_of(double t, const Eigen::VectorXd& y) const {
  Kinematics k;
  if (cfg_.mode == GroAttitudeMode::kDynamics) {
    const GroAttitudeState st = gro_unpack(y.head(kGroStateSize));
    k.q_ib = st.q_ib;
    k.omega_b = dyn_.body_rate(t, st);
    k.L_mw = st.L_wheel;
    k.theta_b = y.segment<3>(kGroStateSize);
    k.phi_rel = y.segment<4>(kGroStateSize + 3);
  } else {
    const PrescribedAttitude::State p = profile_.at(t);
    k.q_ib = p.q_ib;
    k.omega_b = p.omega_b;
    k.theta_b = p.theta_b;
    k.L_mw = y.head<4>();
    k.phi_rel = y.segment<4>(4);
  }
  return k;
}

GroSim::Kinematics GroSim::kin() const { return kin_of(t_s_, y_); }

const GroMassProperties& GroSim::mass_props(double t) const {
  if (!(t == mp_t_)) {
    mp_ = internal_->at(t);
    mp_t_ = t;
  }
  return mp_;
}

GroArticulation GroSim::articulation_at(double t) const {
  if (internal_) return GroInternalMotion::articulation(internal_->joints(t));
  GroArticulation art;
  art.sa1_rad = sa_[0].angle_rad();
  art.sa2_rad = sa_[1].angle_rad();
  return art;
}

Eigen::Vector3d GroSim::cm_at(double t) const {
  Eigen::Vector3d c = internal_ ? mass_props(t).cm_sc_m : cfg_.cm_sc_m;
  if ((cfg_.cm_offset_b_m.array() != 0.0).any()) c += cfg_.cm_offset_b_m;
  if (mass_active_) {
    // the used propellant leaves the tanks (drained equally): the remainder's CM moves by d = -dm (tank centroid
    // - CM) / m
    Eigen::Vector3d tank_mean = Eigen::Vector3d::Zero();
    for (const auto& tk : cfg_.tank_b_m) tank_mean += 0.25 * tk;
    const Eigen::Vector3d c0 = c - cfg_.cm_sc_m;  // Table 4-1 coordinates, like the tanks
    c += -prop_used_at(t) * (tank_mean - c0) / mass_at(t);
  }
  return c;
}

double GroSim::prop_used_at(double t) const { return prop_used0_ + mdot_held_ * (t - tick_t0_); }

Eigen::Matrix3d GroSim::inertia_at(double t) const {
  Eigen::Matrix3d I = internal_ ? mass_props(t).inertia_b : cfg_.inertia_b;
  if (!mass_active_) return I;
  // I about the CM before the propellant left (c0), minus the point masses that left, moved to the new CM:
  //   I' = I - sum_k dm/4 J(rho_k) - m' J(d),  rho_k = tank_k - c0,  d = -dm (tank centroid - c0) / m'
  auto J = [](const Eigen::Vector3d& x) {
    return Eigen::Matrix3d(x.squaredNorm() * Eigen::Matrix3d::Identity() - x * x.transpose());
  };
  Eigen::Vector3d c0 = (internal_ ? mass_props(t).cm_sc_m : cfg_.cm_sc_m) - cfg_.cm_sc_m;
  if ((cfg_.cm_offset_b_m.array() != 0.0).any()) c0 += cfg_.cm_offset_b_m;
  const double dm = prop_used_at(t), m1 = mass_at(t);
  Eigen::Vector3d tank_mean = Eigen::Vector3d::Zero();
  for (const auto& tk : cfg_.tank_b_m) {
    I -= 0.25 * dm * J(tk - c0);
    tank_mean += 0.25 * tk;
  }
  I -= m1 * J(-dm * (tank_mean - c0) / m1);
  return I;
}

void GroSim::orbit_rv(double t, Eigen::Vector3d& r, Eigen::Vector3d& v) const {
  if (rv_eval_) {  // inside a derivative evaluation: that state's (r, v)
    r = r_eval_;
    v = v_eval_;
  } else if (translating_) {  // the integrated state at t_s_ (callers outside the integrator ask for t_s_ only)
    r = y_.segment<3>(rv_);
    v = y_.segment<3>(rv_ + 3);
  } else {
    orbit_.state_eci(t, r, v);
  }
}

void GroSim::start_translation(double t0) {
  // Cowell from here (D-130): (r, v) of the analytic orbit at the tick start appended to the state; the integrator
  // restarts at t0 with it
  Eigen::Vector3d r, v;
  orbit_.state_eci(t0, r, v);
  rv_ = y_.size();
  y_.conservativeResize(rv_ + 6);
  y_.segment<3>(rv_) = r;
  y_.segment<3>(rv_ + 3) = v;
  Eigen::VectorXd tol = amb_->config().abs_tol_vec;
  tol.conservativeResize(rv_ + 6);
  tol.tail<6>().setConstant(cfg_.amb.abs_tol);  // the relative part (|r| rel_tol) dominates
  amb_->set_abs_tol_vec(tol);
  translating_ = true;
  restart_needed_ = true;
}

Eigen::Matrix3d GroSim::inertia_b() const { return dyn_.inertia(t_s_); }
Eigen::Vector3d GroSim::cm_sc() const { return cm_at(t_s_); }
Eigen::Vector3d GroSim::internal_momentum_b() const {
  return dyn_.internal_momentum(t_s_, Eigen::Vector4d::Zero());
}
GroJointState GroSim::joint_state() const { return internal_ ? internal_->joints(t_s_) : joints_now(); }
Eigen::Vector3d GroSim::tdrs_gci(TdrsId id) const { return tdrs_.position_gci(id, t_s_); }

Eigen::Quaterniond GroSim::attitude() const { return kin().q_ib; }
Eigen::Vector3d GroSim::body_rate() const { return kin().omega_b; }
Eigen::Vector4d GroSim::wheel_momenta() const { return kin().L_mw; }

Eigen::Vector4d GroSim::wheel_speeds_relative() const {
  const Kinematics k = kin();
  return k.L_mw.cwiseQuotient(dyn_.wheels().inertia_kgm2) - dyn_.wheel_matrix().transpose() * k.omega_b;
}

Eigen::Vector3d GroSim::momentum_inertial() const {
  const Kinematics k = kin();
  if (cfg_.mode == GroAttitudeMode::kDynamics) return GroDynamics::momentum_inertial(gro_unpack(y_.head(kGroStateSize)));
  return k.q_ib * Eigen::Vector3d(dyn_.inertia(t_s_) * k.omega_b + dyn_.internal_momentum(t_s_, k.L_mw));
}

Eigen::Vector4d GroSim::wheel_torques() const { return wheel_torque_vec(wheel_speeds_relative()); }

Eigen::Vector3d GroSim::coil_dipoles() const { return mta_.coil_dipoles() + mta_extra_Am2_; }

Eigen::Vector3d GroSim::mta_dipole_b() const {
  Eigen::Vector3d m = mta_.dipole_b();
  for (int k = 0; k < kGroTorquers; ++k) m += mta_extra_Am2_[k] * mta_.config().axis_b[static_cast<std::size_t>(k)];
  return m;
}

AmbCounters GroSim::integrator_counters() const { return amb_ ? amb_->counters() : AmbCounters{}; }

Eigen::Vector3d GroSim::sun_body() const { return attitude().conjugate() * env_.sun_app; }
Eigen::Vector3d GroSim::field_body() const { return attitude().conjugate() * env_.b_gci; }
bool GroSim::in_shadow() const { return env_.sunlit < 0.5; }

Eigen::VectorXd GroSim::derivative(double t, const Eigen::VectorXd& y) const {
  const Eigen::Vector4d& Iw = dyn_.wheels().inertia_kgm2;
  const Eigen::Matrix<double, 3, 4>& W = dyn_.wheel_matrix();
  Eigen::VectorXd d(y.size());
  // translating: the torques inside this evaluation see this state's (r, v)
  struct EvalRv {
    bool& flag;
    ~EvalRv() { flag = false; }
  } guard{rv_eval_};
  if (translating_) {
    rv_eval_ = true;
    r_eval_ = y.segment<3>(rv_);
    v_eval_ = y.segment<3>(rv_ + 3);
  }
  Eigen::Quaterniond q_ib;
  if (cfg_.mode == GroAttitudeMode::kDynamics) {
    const Eigen::VectorXd x = y.head(kGroStateSize);
    d.head(kGroStateSize) = dyn_.derivative(t, x);
    const GroAttitudeState st = gro_unpack(x);
    const Eigen::Vector3d w = dyn_.body_rate(t, st);
    d.segment<3>(kGroStateSize) = w;
    d.segment<4>(kGroStateSize + 3) = st.L_wheel.cwiseQuotient(Iw) - W.transpose() * w;
    q_ib = st.q_ib;
  } else {
    const PrescribedAttitude::State p = profile_.at(t);
    const Eigen::Vector4d s = y.head<4>().cwiseQuotient(Iw) - W.transpose() * p.omega_b;
    d.head<4>() = wheel_torque_vec(s);
    d.segment<4>(4) = s;
    q_ib = p.q_ib;
  }
  if (translating_) {  // Cowell (D-130): gravity of the orbit model plus the tick's thrust, body -> GCI by q_ib(t)
    d.segment<3>(rv_) = v_eval_;
    d.segment<3>(rv_ + 3) = j2_acceleration(r_eval_, gravity_) + (q_ib * thr_force_held_) / mass_at(t);
  }
  return d;
}

// ------------------------------------------------------------------------------------------ propagation

bool GroSim::update_held_inputs(double t0, double t1) {
  const Eigen::Vector4d& Iw = dyn_.wheels().inertia_kgm2;
  // per-tick actuator faults: noisy (a new draw each tick) and intermittent (dead this tick with probability p)
  draw_actuator_faults(t0);

  // wheels: relative speed now, overspeed trip, Coulomb sign held over the tick
  const Kinematics ks = kin();
  const Eigen::Vector4d s = ks.L_mw.cwiseQuotient(Iw) - dyn_.wheel_matrix().transpose() * ks.omega_b;
  rwa_.set_momentum(Iw.cwiseProduct(s));
  const GroRwaConfig& rc = rwa_.config();
  const double dt = t1 - t0;
  for (int i = 0; i < kGroRwaWheels; ++i) {
    const double scale = rwa_.fault(i) == GroRwaFault::kHighFriction ? rc.high_friction_factor : 1.0;
    const double nc = scale * rc.coulomb_Nm;
    const double m = rwa_.motor_torque(i, s[i]) + wheel_extra_torque_[i];
    if (std::abs(s[i]) * Iw[i] <= nc * dt && std::abs(m) <= nc) {
      coulomb_sign_[i] = 0.0;  // friction would stop it within the tick and the drive cannot beat it: held
    } else if (s[i] != 0.0 && (std::abs(s[i]) * Iw[i] > nc * dt || (m > 0.0) == (s[i] > 0.0))) {
      coulomb_sign_[i] = s[i] > 0.0 ? 1.0 : -1.0;
    } else {
      coulomb_sign_[i] = m > 0.0 ? 1.0 : -1.0;  // breaks away (or reverses) in the direction of the drive
    }
  }
  // torquers, thrusters, shadow
  mta_dipole_held_ = cfg_.torques.magnetic ? mta_dipole_b() : Eigen::Vector3d::Zero();
  Eigen::Vector3d F;
  thr_.mean_force_torque(t0, t1, F, thr_torque_held_);
  if (cfg_.thrust_translation) {
    // propellant of this tick from the thrusters' exact impulse (D-131), held as a constant flow over the tick;
    // what the tanks no longer hold is not thrust
    prop_used0_ = prop_used_at(t0);
    tick_t0_ = t0;
    double dm = 0.0;
    for (int i = 0; i < kGroThrusters; ++i)
      dm += thr_.impulse_Ns(i, t0, t1) / (thr_.spec(i).isp_s * kGroThrusterG0);
    const double left = std::max(0.0, cfg_.propellant_kg - prop_used0_);
    if (dm > left) {
      const double f = left / dm;
      F *= f;
      thr_torque_held_ *= f;
      dm = left;
    }
    mdot_held_ = dm / dt;
    thr_force_held_ = F;
    if (!translating_ && (dm > 0.0 || F.squaredNorm() > 0.0)) start_translation(t0);
    if (!mass_active_ && dm > 0.0) {
      mass_active_ = true;
      dyn_.set_inertia_function([this](double t) { return inertia_at(t); });
    }
  }
  if (!cfg_.torques.thrusters) thr_torque_held_.setZero();
  sunlit_held_ = env_.sunlit;

  Eigen::VectorXd key(3 + 3 + 4 + 4 + 4 + 4 + 1 + 2 + 1 + (internal_ ? 5 : 0));
  Eigen::Index j = 0;
  key.segment<3>(j) = mta_dipole_held_;
  j += 3;
  key.segment<3>(j) = thr_torque_held_;
  j += 3;
  key.segment<4>(j) = coulomb_sign_;
  j += 4;
  for (int i = 0; i < kGroRwaWheels; ++i) {
    key[j++] = rwa_.applied_duty(i);
  }
  for (int i = 0; i < kGroRwaWheels; ++i) key[j++] = rwa_.overspeed_tripped(i) ? 1.0 : 0.0;
  key.segment<4>(j) = wheel_extra_torque_;
  j += 4;
  key[j++] = sunlit_held_;
  key[j++] = sa_[0].position_steps();
  key[j++] = sa_[1].position_steps();
  // prescribed mode: a profile boundary at t0 (the rate may jump there)
  double at_boundary = 0.0;
  if (cfg_.mode == GroAttitudeMode::kPrescribed)
    for (double b : profile_.boundaries())
      if (std::abs(b - t0) < 1e-9 && t0 > 0.0) at_boundary = 1.0;
  key[j++] = at_boundary;
  if (translating_) {  // the force and the flow of this tick
    key.conservativeResize(key.size() + 4);
    key.segment<3>(j) = thr_force_held_;
    j += 3;
    key[j++] = mdot_held_;
  }
  if (internal_) {  // the joint rates of this tick (L_INT, so w_B, jumps when they change)
    const GroJointRates& jr = internal_->rates();
    for (double v : {jr.sa1, jr.sa2, jr.hga_boom, jr.hga_az, jr.hga_el}) key[j++] = v;
  }
  const bool changed = held_key_.size() != key.size() || held_key_ != key || at_boundary != 0.0;
  held_key_ = key;
  return changed;
}

void GroSim::integrate(double t0, double t1) {
  const bool changed = update_held_inputs(t0, t1);
  if (cfg_.mode == GroAttitudeMode::kDynamics) {
    // q/|q| at every full restart (D-049), never per step
    Eigen::VectorXd x = y_.head(kGroStateSize);
    if (!started_) {
      gro_renormalize_quaternion(x);
      y_.head(kGroStateSize) = x;
    }
  }
  if (!started_) {
    amb_->restart(t0, y_);
    started_ = true;
  } else if (std::abs(amb_->t() - t0) > 1e-9 || restart_needed_) {
    amb_->restart(t0, y_);
  } else if (changed) {
    amb_->rebase_derivative();
  }
  restart_needed_ = false;
  // prescribed: profile boundaries strictly inside the tick (the rate jumps there): stop, restart
  if (cfg_.mode == GroAttitudeMode::kPrescribed) {
    for (double b : profile_.boundaries()) {
      if (b > t0 + 1e-9 && b < t1 - 1e-9) {
        y_ = amb_->integrate_to(b);
        amb_->restart(b, y_);
      }
    }
  }
  const bool on_grid = std::abs(amb_->frame_start() - t0) < 1e-9 && std::abs(amb_->t() - t0) < 1e-9 &&
                       std::abs((t1 - t0) - amb_->config().frame_s) < 1e-9;
  if (on_grid) {
    amb_->advance_frame();
    y_ = amb_->y();
  } else {
    y_ = amb_->integrate_to(t1);
    amb_->restart(t1, y_);  // the next tick starts on a frame boundary again
  }
}

void GroSim::propagate(uint64_t t0_us, uint64_t t1_us) {
  if (t1_us <= t0_us) throw std::invalid_argument("GroSim::propagate: t1 must be after t0");
  const double t0 = double(t0_us) / 1e6, t1 = double(t1_us) / 1e6;
  // dt = t1 - t0 > 0 is what the drives (GroSaDrive/GroHgaDrive::advance throw for dt <= 0), the thrusters and the
  // integrator need. For t1_us > t0_us it holds while the spacing of doubles stays below 1 us (t < 2^52 us, about
  // 4.5e9 s); beyond, two us counts can round to the same second: refused here, before anything is stepped.
  if (!(t1 > t0)) {
    char msg[200];
    std::snprintf(msg, sizeof msg, "GroSim::propagate: t0_us = %llu and t1_us = %llu give the same time in seconds",
                  static_cast<unsigned long long>(t0_us), static_cast<unsigned long long>(t1_us));
    throw std::logic_error(msg);
  }
  // The state is at t_s_; a tick that starts elsewhere would integrate it from the wrong time (a gap moves the clock
  // without the dynamics, an overlap runs a stretch twice).
  if (std::abs(t0 - t_s_) > 1e-9) {
    char msg[200];
    std::snprintf(msg, sizeof msg, "GroSim::propagate: t0 = %.6f s is not the state's time %.6f s", t0, t_s_);
    throw std::logic_error(msg);
  }
  {
    const AddElapsed timer{&cost_.devices_s};
    apply_faults(t0_us);
    while (schedule_pos_ < cfg_.command_schedule.size() && cfg_.command_schedule[schedule_pos_].first <= t0_us) {
      on_frame(cfg_.command_schedule[schedule_pos_].second, t0_us);
      ++schedule_pos_;
    }
    latch_commands(t0, t1);
    if (internal_) {
      // the drives' motion over this tick is known at its start (the commands are latched): step them first and
      // move the parts linearly from the angles at t0 to those at t1 (gro_internal.hpp), so that I_T, CM and
      // L_INT are continuous in angle and the rates change only at ticks
      const GroJointState q0 = joints_now();
      step_drives(t1 - t0);
      internal_->set_motion(t0, q0, gro_joint_rates_between(q0, joints_now(), t1 - t0));
      mp_t_ = std::numeric_limits<double>::quiet_NaN();
    }
    // the thruster lever arms from the CM at the tick start (internal motion, propellant used, CM offset)
    if (internal_ || mass_active_) thr_.set_cg_b(cm_at(t0) - cfg_.cm_sc_m);
  }
  {
    const AddElapsed timer{&cost_.integrate_s};
    integrate(t0, t1);
  }
  t_s_ = t1;
  {
    const AddElapsed timer{&cost_.devices_s};
    thr_.advance_to(t1);
    if (!internal_) step_drives(t1 - t0);
  }
  const AddElapsed timer{&cost_.env_s};
  env_ = env_at(t1, true);
}

}  // namespace sim
