// gro_sim.cpp - GRO simulator glue: profile, truth integration, devices, frames (see gro_sim.hpp).
#include "gro/gro_sim.hpp"

#include <chrono>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "env/gravity_gradient.hpp"
#include "gro_icd.h"

namespace sim {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMuGravityGradient = 3.986005e14;  ///< GRO-2.2.5.3-R1: the seed's mu for Eq 2-37

int16_t sat16(long v) {
  return static_cast<int16_t>(std::clamp<long>(v, -32768, 32767));
}

CanFrame make_frame(uint32_t id, int len, const uint8_t* data) {
  CanFrame f;
  f.id = id;
  f.dlc = static_cast<uint8_t>(len < 0 ? 0 : len);
  std::memcpy(f.data, data, 8);
  return f;
}

template <typename Msg, typename PackFn>
void push(std::vector<CanFrame>& out, uint32_t id, const Msg& m, PackFn pack) {
  uint8_t buf[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  const int n = pack(buf, &m, sizeof(buf));
  if (n < 0) throw std::logic_error("GroSim: gro_icd pack failed for frame id " + std::to_string(id));
  out.push_back(make_frame(id, n, buf));
}

bool is_ace(uint32_t id) { return id >= 0x060u && id <= 0x07Fu; }

bool consumed_id(uint32_t id) {
  switch (id) {
    case GRO_ICD_ACE_AUTH_FRAME_ID:
    case GRO_ICD_OBC_ACT_FRAME_ID:
    case GRO_ICD_OBC_OAT_FRAME_ID:
    case GRO_ICD_OBC_RW_FRAME_ID:
    case GRO_ICD_OBC_MTA_FRAME_ID:
    case GRO_ICD_OBC_HGA_FRAME_ID:
    case GRO_ICD_OBC_SA_FRAME_ID:
    case GRO_ICD_OBC_FHST1_CMD_FRAME_ID:
    case GRO_ICD_OBC_FHST2_CMD_FRAME_ID:
    case GRO_ICD_OBC_HW_CMD_FRAME_ID:
    case GRO_ICD_ACE_ACT_FRAME_ID:
    case GRO_ICD_ACE_OAT_FRAME_ID:
    case GRO_ICD_ACE_RW_FRAME_ID:
    case GRO_ICD_ACE_MTA_FRAME_ID:
    case GRO_ICD_ACE_SA_FRAME_ID:
    case GRO_ICD_ACE_HW_CMD_FRAME_ID:
      return true;
    default:
      return false;
  }
}

bool known_not_for_sim(uint32_t id) {
  switch (id) {
    case GRO_ICD_STEP_FRAME_ID:
    case GRO_ICD_PING_FRAME_ID:
    case GRO_ICD_DONE_OBC_FRAME_ID:
    case GRO_ICD_DONE_ACE_FRAME_ID:
    case GRO_ICD_HELLO_OBC_FRAME_ID:
    case GRO_ICD_HELLO_ACE_FRAME_ID:
    case GRO_ICD_OBC_ACE_MODE_FRAME_ID:
    case GRO_ICD_OBC_ACE_TRWD_X_FRAME_ID:
    case GRO_ICD_OBC_ACE_TRWD_Y_FRAME_ID:
    case GRO_ICD_OBC_ACE_TRWD_Z_FRAME_ID:
      return true;
    default:
      return false;
  }
}

GroSimConfig prepared(const GroSimConfig& in) {
  GroSimConfig c = in;
  if (c.tick_us == 0) throw std::invalid_argument("GroSim: tick_us must be positive");
  if (!c.q_ib0.coeffs().allFinite() || c.q_ib0.norm() < 1e-12)
    throw std::invalid_argument("GroSim: initial quaternion must be finite and non-zero");
  c.q_ib0.normalize();
  // One wheel model (D-049 vs D-052): the dynamics' pyramid and the seed's 0.848035 kg m^2 for the RWA too.
  const GroWheelConfig w = gro_default_wheels();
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

bool parse_device(const std::string& s, std::string& kind, int& n) {
  std::size_t i = 0;
  while (i < s.size() && std::isalpha(static_cast<unsigned char>(s[i]))) ++i;
  if (i == 0 || i == s.size()) return false;
  kind = s.substr(0, i);
  for (auto& ch : kind) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  for (std::size_t j = i; j < s.size(); ++j)
    if (!std::isdigit(static_cast<unsigned char>(s[j]))) return false;
  n = std::stoi(s.substr(i));
  return true;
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

// ------------------------------------------------------------------------------------------ prescribed attitude

namespace {
/// Limits that never bind: the legacy holds and slews fix their own rate and duration.
GroSlewLimits unbounded_limits() {
  GroSlewLimits l;
  l.max_rate_rad_s = 1e6;
  l.max_accel_rad_s2 = 1e6;
  return l;
}
}  // namespace

PrescribedAttitude::PrescribedAttitude(const Eigen::Quaterniond& q0, const std::vector<AttitudeSegment>& segments)
    : q0_(q0.normalized()) {
  if (!q0.coeffs().allFinite() || !(q0.norm() > 0.0))
    throw std::invalid_argument("PrescribedAttitude: initial quaternion must be finite and non-zero");
  // Every segment becomes one GroManeuverPlan segment (the legacy holds and slews resolved here, exactly as before;
  // kManeuver passed through). The plan is rebuilt after each segment so that a later to-target slew starts from
  // the attitude the earlier ones reach.
  std::vector<GroManeuverSegment> ms;
  Eigen::Quaterniond q = q0_;
  for (AttitudeSegment s : segments) {
    double ang = 0.0;
    if (s.kind == AttitudeSegment::Kind::kManeuver) {
      ms.push_back(s.maneuver);
      const GroManeuverPlan p(0.0, q0_, ms);  // throws std::invalid_argument for a bad maneuver
      const GroManeuverPlan::Resolved& r = p.segment(ms.size() - 1);
      s.duration_s = r.t_end_s - r.t_start_s;
      s.axis_b = r.axis_b;
      ang = r.profile.angle_rad;
      s.rate_rad_s = r.profile.peak_rate_rad_s;
      s.smooth = r.profile.law != GroSlewLaw::kConstantRate;
      seg_.push_back(s);
      angle_.push_back(ang);
      q = p.final_attitude();
      continue;
    }
    if (s.kind == AttitudeSegment::Kind::kSlew) {
      const double k = s.smooth ? 2.0 : 1.0;  // duration * rate = k * angle
      if (s.has_target) {
        Eigen::Quaterniond dq = q.conjugate() * s.target_q_ib.normalized();  // q_target = q dq (body rotation)
        if (dq.w() < 0.0) dq.coeffs() *= -1.0;                                // shortest way
        const Eigen::AngleAxisd aa(dq);
        s.axis_b = aa.angle() > 0.0 ? aa.axis() : Eigen::Vector3d::UnitZ();
        if (s.rate_rad_s > 0.0) {
          s.duration_s = k * aa.angle() / s.rate_rad_s;
        } else if (s.duration_s > 0.0) {
          s.rate_rad_s = k * aa.angle() / s.duration_s;
        } else {
          throw std::invalid_argument("PrescribedAttitude: a slew to a target needs a rate or a duration");
        }
        if (!(s.duration_s > 0.0)) s.duration_s = 1e-9;  // zero-angle slew
      } else {
        if (!(s.axis_b.norm() > 0.0) || !s.axis_b.allFinite())
          throw std::invalid_argument("PrescribedAttitude: slew axis must be finite and non-zero");
        if (!std::isfinite(s.rate_rad_s)) throw std::invalid_argument("PrescribedAttitude: slew rate must be finite");
      }
      s.axis_b.normalize();
      ang = s.rate_rad_s * s.duration_s / k;
    }
    if (!(s.duration_s > 0.0) || !std::isfinite(s.duration_s))
      throw std::invalid_argument("PrescribedAttitude: segment durations must be positive and finite");
    if (s.kind == AttitudeSegment::Kind::kHold) {
      ms.push_back(GroManeuverSegment::hold(s.duration_s));
    } else {
      ms.push_back(GroManeuverSegment::slew_about(
          s.axis_b, ang, s.smooth ? GroSlewLaw::kSineSquared : GroSlewLaw::kConstantRate, s.duration_s,
          unbounded_limits()));
      q = (q * Eigen::Quaterniond(Eigen::AngleAxisd(ang, s.axis_b))).normalized();
    }
    seg_.push_back(s);
    angle_.push_back(ang);
  }
  plan_ = GroManeuverPlan(0.0, q0_, ms);
  bounds_ = plan_.breakpoints();
  if (bounds_.empty()) bounds_.push_back(0.0);
  t_end_ = plan_.end_time();
}

PrescribedAttitude::State PrescribedAttitude::at(double t_s) const {
  const GroManeuverState m = plan_.at(t_s);
  State st;
  st.q_ib = m.q_ib;
  st.omega_b = m.omega_b;
  st.omega_dot_b = m.omega_dot_b;
  st.theta_b = m.theta_b;
  return st;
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
      dyn_(cfg_.inertia_b, gro_default_wheels()),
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
  hga_steps_ = cfg_.hga_steps0;
  for (std::size_t a = 0; a < 2; ++a) {
    sa_[a].pos = std::clamp(cfg_.sa_steps0[a], -kGroSaTravelSteps, kGroSaTravelSteps);
    sa_[a].target = sa_[a].pos;
  }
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

  // initial state
  const double Iw = dyn_.wheels().inertia_kgm2;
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

  // the devices ran before t = 0 at the initial rates: their first samples count one period
  const Eigen::Vector4d s0 = cfg_.wheel_momentum0_Nms / Iw - W.transpose() * w0;
  iru_t_last_ = -tick_s_;
  iru_theta_last_ = -w0 * tick_s_;
  tach_t_last_ = -tick_s_;
  tach_phi_last_ = -s0 * tick_s_;
  fhst_t_last_ = -tick_s_;
  rwa_.set_momentum(Iw * s0);
  t_s_ = 0.0;
  env_ = env_at(0.0, true);
  sunlit_held_ = env_.sunlit;
}

// ------------------------------------------------------------------------------------------ environment

Eigen::Vector3d GroSim::sun_moon(double t, Eigen::Vector3d& moon) const {
  if (!sunmoon_) {
    moon = eph_.moon_position_eci(t);
    return eph_.sun_position_eci(t);
  }
  while (sunmoon_->t_last() < t + 3.0 * cfg_.profile_step_s) {
    const double tn = sunmoon_->t_last() + cfg_.profile_step_s;
    Eigen::VectorXd v(6);
    v.head<3>() = eph_.sun_position_eci(tn);
    v.tail<3>() = eph_.moon_position_eci(tn);
    sunmoon_->append(tn, v);
  }
  const Eigen::VectorXd v = sunmoon_->at(t);
  moon = v.tail<3>();
  return v.head<3>();
}

Eigen::Vector3d GroSim::field_gci(const Eigen::Vector3d& r, double t) const {
  return prec_.transpose() * igrf_.B_gci(prec_ * r, t);
}

GroSim::Env GroSim::env_at(double t, bool with_moon) const {
  Env e;
  e.t = t;
  orbit_.state_eci(t, e.r, e.v);
  Eigen::Vector3d moon;
  e.sun_pos = sun_moon(t, moon);
  if (with_moon) e.moon_pos = moon;
  e.sun_sc = (e.sun_pos - e.r).normalized();
  if (cfg_.aberration) {
    e.v_obs = eph_.earth_velocity_eci(t) + e.v;
    e.sun_app = aberrate(e.sun_sc, e.v_obs);
  } else {
    e.sun_app = e.sun_sc;
  }
  e.b_gci = field_gci(e.r, t);
  e.sunlit = eclipse_.sunlit_fraction(e.r, e.sun_pos);
  return e;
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
    k.phi_rel = y.tail<4>();
  }
  return k;
}

GroSim::Kinematics GroSim::kin() const { return kin_of(t_s_, y_); }

GroJointState GroSim::joints_now() const {
  GroJointState q;
  q.sa1_rad = sa_[0].pos * kGroSaStepRad;
  q.sa2_rad = sa_[1].pos * kGroSaStepRad;
  q.hga_boom_rad = cfg_.internal.reference_joints.hga_boom_rad;
  q.hga_az_rad = hga_steps_[0] * kGroHgaStepRad;
  q.hga_el_rad = hga_steps_[1] * kGroHgaStepRad;
  return q;
}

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
  art.sa1_rad = sa_[0].pos * kGroSaStepRad;
  art.sa2_rad = sa_[1].pos * kGroSaStepRad;
  return art;
}

Eigen::Vector3d GroSim::cm_at(double t) const { return internal_ ? mass_props(t).cm_sc_m : cfg_.cm_sc_m; }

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
  return k.L_mw / dyn_.wheels().inertia_kgm2 - dyn_.wheel_matrix().transpose() * k.omega_b;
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

Eigen::Vector4d GroSim::wheel_torque_vec(const Eigen::Vector4d& s_rel) const {
  Eigen::Vector4d n = Eigen::Vector4d::Zero();
  if (cfg_.wheels_held) return n;
  const GroRwaConfig& rc = rwa_.config();
  for (int i = 0; i < kGroRwaWheels; ++i) {
    if (coulomb_sign_[i] == 0.0) continue;  // held at rest over this tick
    const double s = s_rel[i];
    const double scale = rwa_.fault(i) == GroRwaFault::kHighFriction ? rc.high_friction_factor : 1.0;
    n[i] = rwa_.motor_torque(i, s) + wheel_extra_torque_[i] -
           scale * (rc.coulomb_Nm * coulomb_sign_[i] + rc.viscous_Nms * s);
  }
  return n;
}

namespace {
double now_s() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }
struct AddElapsed {  // adds the scope's wall time to *acc
  double* acc;
  double t0 = now_s();
  ~AddElapsed() { *acc += now_s() - t0; }
};
}  // namespace

Eigen::Vector3d GroSim::external_torque(double t, const GroAttitudeState& x) const {
  const AddElapsed timer{&cost_.env_in_integrate_s};
  ++cost_.torque_evaluations;
  const GroTorqueSwitches& sw = cfg_.torques;
  Eigen::Vector3d r, v;
  orbit_.state_eci(t, r, v);
  const Eigen::Quaterniond q_bi = x.q_ib.conjugate();
  Eigen::Vector3d T = Eigen::Vector3d::Zero();
  if (sw.magnetic || sw.residual_dipole) {
    const Eigen::Vector3d B_b = q_bi * field_gci(r, t);
    if (sw.magnetic) T += mta_dipole_held_.cross(B_b);
    if (sw.residual_dipole) T += residual_dipole_torque_body(cfg_.residual_dipole_b_Am2, B_b);
  }
  if (sw.gravity_gradient) T += gravity_gradient_torque(dyn_.inertia(t), x.q_ib, r, kMuGravityGradient);
  if (sw.aero || sw.srp) {
    const GroArticulation art = articulation_at(t);
    const Eigen::Vector3d cm = cm_at(t);
    if (sw.aero) {
      const double rho = atmosphere_density_kg_m3(cfg_.atmosphere, r.norm() - kEarthRadius);
      Eigen::Vector3d v_rel = v;
      if (cfg_.corotating_atmosphere) v_rel -= Eigen::Vector3d(0, 0, kEarthRotationRadPerS).cross(r);
      T += aero_force_torque(surfaces_, art, cm, rho, q_bi * v_rel).torque_b_Nm;
    }
    if (sw.srp && sunlit_held_ > 0.0) {
      Eigen::Vector3d moon;
      const Eigen::Vector3d d = sun_moon(t, moon) - r;
      T += srp_force_torque(surfaces_, art, cm, q_bi * d, d.norm(), sunlit_held_).torque_b_Nm;
    }
  }
  if (sw.thrusters) T += thr_torque_held_;
  return T;
}

Eigen::VectorXd GroSim::derivative(double t, const Eigen::VectorXd& y) const {
  const double Iw = dyn_.wheels().inertia_kgm2;
  const Eigen::Matrix<double, 3, 4>& W = dyn_.wheel_matrix();
  Eigen::VectorXd d(y.size());
  if (cfg_.mode == GroAttitudeMode::kDynamics) {
    const Eigen::VectorXd x = y.head(kGroStateSize);
    d.head(kGroStateSize) = dyn_.derivative(t, x);
    const GroAttitudeState st = gro_unpack(x);
    const Eigen::Vector3d w = dyn_.body_rate(t, st);
    d.segment<3>(kGroStateSize) = w;
    d.segment<4>(kGroStateSize + 3) = st.L_wheel / Iw - W.transpose() * w;
    return d;
  }
  const Eigen::Vector3d w = profile_.at(t).omega_b;
  const Eigen::Vector4d s = y.head<4>() / Iw - W.transpose() * w;
  d.head<4>() = wheel_torque_vec(s);
  d.tail<4>() = s;
  return d;
}

GroSim::Torques GroSim::torques_now() const {
  Torques tq;
  const Kinematics k = kin();
  const GroTorqueSwitches& sw = cfg_.torques;
  const Eigen::Quaterniond q_bi = k.q_ib.conjugate();
  const Eigen::Vector3d B_b = q_bi * env_.b_gci;
  if (sw.magnetic) tq.mag = mta_dipole_held_.cross(B_b);
  if (sw.residual_dipole) tq.res = residual_dipole_torque_body(cfg_.residual_dipole_b_Am2, B_b);
  if (sw.gravity_gradient) tq.gg = gravity_gradient_torque(dyn_.inertia(t_s_), k.q_ib, env_.r, kMuGravityGradient);
  const GroArticulation art = articulation_at(t_s_);
  const Eigen::Vector3d cm = cm_at(t_s_);
  if (sw.aero) {
    const double rho = atmosphere_density_kg_m3(cfg_.atmosphere, env_.r.norm() - kEarthRadius);
    Eigen::Vector3d v_rel = env_.v;
    if (cfg_.corotating_atmosphere) v_rel -= Eigen::Vector3d(0, 0, kEarthRotationRadPerS).cross(env_.r);
    tq.aero = aero_force_torque(surfaces_, art, cm, rho, q_bi * v_rel).torque_b_Nm;
  }
  if (sw.srp && sunlit_held_ > 0.0) {
    const Eigen::Vector3d d = env_.sun_pos - env_.r;
    tq.srp = srp_force_torque(surfaces_, art, cm, q_bi * d, d.norm(), sunlit_held_).torque_b_Nm;
  }
  if (sw.thrusters) tq.thr = thr_torque_held_;
  tq.wheels = -(dyn_.wheel_matrix() * wheel_torques());
  return tq;
}

// ------------------------------------------------------------------------------------------ faults

void GroSim::schedule_fault(uint64_t t_us, const std::string& device, const std::string& mode,
                            const GroFaultParams& p) {
  std::string kind;
  int n = 0;
  if (!parse_device(device, kind, n))
    throw std::invalid_argument("GroSim: fault device '" + device + "' is not NAME<number> (e.g. IRU3, RW1, ACT5)");
  struct K {
    const char* name;
    Dev dev;
    int count;
    int offset;
  };
  static const K kinds[] = {{"IRU", Dev::kIru, kGroIruChannels, 0}, {"FSS", Dev::kFss, kGroFssHeads, 0},
                            {"CSS", Dev::kCss, kGroCssCells, 0},     {"TAM", Dev::kTam, kGroTams, 0},
                            {"FHST", Dev::kFhst, 2, 0},              {"TACH", Dev::kTach, kGroTachWheels, 0},
                            {"RW", Dev::kRw, kGroRwaWheels, 0},      {"MTA", Dev::kMta, kGroTorquers, 0},
                            {"ACT", Dev::kThr, kGroActs, 0},         {"OAT", Dev::kThr, kGroOats, kGroActs}};
  const K* k = nullptr;
  for (const auto& c : kinds)
    if (kind == c.name) k = &c;
  if (!k)
    throw std::invalid_argument("GroSim: unknown fault device '" + device +
                                "' (known: IRU1-6, FSS1-2, CSS1-4, TAM1-2, FHST1-2, TACH1-4, RW1-4, MTA1-3, ACT1-8, OAT1-4)");
  if (n < 1 || n > k->count)
    throw std::invalid_argument("GroSim: fault device '" + device + "': number out of range 1.." +
                                std::to_string(k->count));
  ScheduledFault f;
  f.t_us = t_us;
  f.dev = k->dev;
  f.index = k->offset + n - 1;
  f.mode = mode;
  f.axis = p.axis;
  f.high_friction = false;
  if (mode == "high_friction" && k->dev == Dev::kRw) {
    f.high_friction = true;
  } else {
    FaultMode m;
    if (!parse_fault_mode(mode, m))
      throw std::invalid_argument("GroSim: unknown fault mode '" + mode +
                                  "' (known: none, stuck, dead, biased, noisy, intermittent; RW also high_friction)");
    f.fault = DeviceFault{m, p.bias, p.sigma, p.probability};
    check_fault(f.fault, "GroSim::schedule_fault");
  }
  if (k->dev == Dev::kTam && (p.axis < -1 || p.axis > 2))
    throw std::invalid_argument("GroSim: TAM fault axis must be 0..2 or -1 (all)");
  const auto pos = std::upper_bound(faults_.begin() + static_cast<std::ptrdiff_t>(fault_pos_), faults_.end(), f,
                                    [](const ScheduledFault& a, const ScheduledFault& b) { return a.t_us < b.t_us; });
  faults_.insert(pos, f);
}

void GroSim::apply_faults(uint64_t t_us) {
  while (fault_pos_ < faults_.size() && faults_[fault_pos_].t_us <= t_us) {
    const ScheduledFault& f = faults_[fault_pos_++];
    const int i = f.index;
    switch (f.dev) {
      case Dev::kIru:
        iru_.set_fault(i, f.fault);
        break;
      case Dev::kFss:
        fss_.set_fault(i, f.fault);
        break;
      case Dev::kCss:
        css_.set_fault(i, f.fault);
        break;
      case Dev::kTam:
        for (int a = 0; a < 3; ++a)
          if (f.axis < 0 || f.axis == a) tam_.set_fault(i, a, f.fault);
        break;
      case Dev::kFhst:
        fhst_[static_cast<std::size_t>(i)]->set_fault(f.fault);
        break;
      case Dev::kTach:
        tach_.set_fault(i, f.fault);
        break;
      case Dev::kRw: {
        ActuatorFault& a = rw_fault_[static_cast<std::size_t>(i)];
        a.f = f.fault;
        a.high_friction = f.high_friction;
        GroRwaFault rf = GroRwaFault::kNone;
        if (f.high_friction) rf = GroRwaFault::kHighFriction;
        else if (f.fault.mode == FaultMode::kDead) rf = GroRwaFault::kDead;
        else if (f.fault.mode == FaultMode::kStuck) rf = GroRwaFault::kStuckDuty;
        rwa_.set_fault(i, rf);
        break;
      }
      case Dev::kMta: {
        mta_fault_[static_cast<std::size_t>(i)].f = f.fault;
        GroMtaFault mf = GroMtaFault::kNone;
        if (f.fault.mode == FaultMode::kDead) mf = GroMtaFault::kOpen;
        else if (f.fault.mode == FaultMode::kStuck) mf = GroMtaFault::kStuck;
        mta_.set_fault(i, mf);
        mta_extra_Am2_[i] = f.fault.mode == FaultMode::kBiased ? f.fault.bias : 0.0;
        break;
      }
      case Dev::kThr: {
        thr_fault_[static_cast<std::size_t>(i)].f = f.fault;
        GroThrusterFault tf = GroThrusterFault::kNone;
        if (f.fault.mode == FaultMode::kDead) tf = GroThrusterFault::kFailedClosed;
        else if (f.fault.mode == FaultMode::kStuck) tf = GroThrusterFault::kStuckOpen;
        thr_.set_fault(i, tf, std::max(thr_.time(), double(t_us) / 1e6));
        const double s0 = thr_scale0_[static_cast<std::size_t>(i)];
        thr_.set_scale(i, f.fault.mode == FaultMode::kBiased ? std::max(0.0, s0 * (1.0 + f.fault.bias)) : s0);
        break;
      }
    }
  }
}

// ------------------------------------------------------------------------------------------ frames in

void GroSim::on_frame(const CanFrame& f, uint64_t) {
  const AddElapsed timer{&cost_.devices_s};
  ++frames_.received;
  if (consumed_id(f.id)) {
    if (f.dlc != 8) {  // every command frame of gro.dbc is 8 bytes
      ++frames_.bad;
      return;
    }
    pending_.push_back(f);
    return;
  }
  if (known_not_for_sim(f.id) || !(f.id >= 0x020u && f.id <= 0x1FFu)) {
    ++frames_.foreign;  // lockstep, node-to-node, telemetry, ground
    return;
  }
  ++frames_.bad;  // an id the ICD does not define in the command or sensor bands
}

void GroSim::apply_hw(unsigned group, unsigned mask, unsigned value) {
  auto set = [&](bool& level, bool v) {
    if (level != v) hw_changed_ = true;
    level = v;
  };
  for (int i = 0; i < 8; ++i) {
    if (!((mask >> i) & 1u)) continue;
    const bool v = (value >> i) & 1u;
    switch (group) {
      case 1:  // IRU range, 1 = low
        if (i < kGroIruGyros && iru_.low_range(i) != v) {
          iru_.set_low_range(i, v);
          hw_changed_ = true;
        }
        break;
      case 2:
        if (i < kGroIruGyros && iru_.power(i) != v) {
          iru_.set_power(i, v);
          hw_changed_ = true;
        }
        break;
      case 3:
        if (i < kGroRwaWheels && rwa_.power(i) != v) {
          rwa_.set_power(i, v);
          hw_changed_ = true;
        }
        break;
      case 4:
        if (i < kGroRwaWheels && rwa_.overspeed_protection(i) != v) {
          rwa_.set_overspeed_protection(i, v);
          hw_changed_ = true;
        }
        break;
      case 5:
        if (i < kGroTams) {
          set(tam_pwr_[i], v);
          tam_.set_power(i, v);
        }
        break;
      case 6:
        if (i < kGroTorquers && mta_.power(i) != v) {
          mta_.set_power(i, v);
          hw_changed_ = true;
        }
        break;
      case 7:
        if (i < kGroCssCells) {
          set(css_en_[i], v);
          css_.set_enabled(i, v);
        }
        break;
      case 8:
        if (i == 0) {
          set(fss_en_, v);
          fss_.set_power(v);
        }
        break;
      case 9:
        if (i == 0) set(hga_pwr_, v);
        break;
      default:
        break;
    }
  }
}

void GroSim::latch_commands(double t0, double) {
  // ACE_AUTH of this tick (digest I sec 3.2): the last one received; else the previous one; after 3 silent ticks,
  // and before any, the hardware default CONTROL = 0 (OBC).
  const CanFrame* auth = nullptr;
  for (const auto& f : pending_)
    if (f.id == GRO_ICD_ACE_AUTH_FRAME_ID) auth = &f;
  if (auth) {
    gro_icd_ace_auth_t m{};
    if (gro_icd_ace_auth_unpack(&m, auth->data, auth->dlc) == 0) {
      auth_control_ = m.control;
      auth_tcm_ = m.tcm != 0;
      auth_comm_ = m.comm != 0;
      auth_seen_ = true;
      auth_silent_ticks_ = 0;
    }
  } else if (auth_seen_ && ++auth_silent_ticks_ >= 3) {
    auth_control_ = 0;
    auth_tcm_ = auth_comm_ = false;
  }
  const GroDriveSources ns = gro_drive_sources(auth_control_, auth_tcm_, auth_comm_);
  if (ns.rwea != sources_.rwea) rwa_.command({0, 0, 0, 0});
  if (ns.tde != sources_.tde) mta_.command({0, 0, 0}, mta_.tde_side(), false);
  if (ns.sade != sources_.sade)
    for (auto& d : sa_) d.mode = 0;
  if (ns.pe_act != sources_.pe_act || ns.pe_oat != sources_.pe_oat) thr_.abort_all(t0);
  sources_ = ns;
  hga_cmd_ = {0, 0};
  hga_cmdant_ = false;

  std::stable_sort(pending_.begin(), pending_.end(), [](const CanFrame& a, const CanFrame& b) { return a.id < b.id; });
  auto owns = [](GroDriveSource s, uint32_t id) { return s == (is_ace(id) ? GroDriveSource::kAce : GroDriveSource::kObc); };
  for (const CanFrame& f : pending_) {
    const uint32_t id = f.id;
    bool ok = false;  // decoded and acted on
    switch (id) {
      case GRO_ICD_ACE_AUTH_FRAME_ID:
        ok = true;
        break;
      case GRO_ICD_OBC_RW_FRAME_ID:
      case GRO_ICD_ACE_RW_FRAME_ID: {
        if (!owns(sources_.rwea, id)) {
          ++frames_.ignored;
          continue;
        }
        gro_icd_obc_rw_t m{};
        static_assert(sizeof(gro_icd_obc_rw_t) == sizeof(gro_icd_ace_rw_t), "same layout");
        if (gro_icd_obc_rw_unpack(&m, f.data, f.dlc) != 0) break;
        rwa_.command({m.rw1_cmd, m.rw2_cmd, m.rw3_cmd, m.rw4_cmd});
        ok = true;
        break;
      }
      case GRO_ICD_OBC_MTA_FRAME_ID:
      case GRO_ICD_ACE_MTA_FRAME_ID: {
        if (!owns(sources_.tde, id)) {
          ++frames_.ignored;
          continue;
        }
        gro_icd_obc_mta_t m{};
        if (gro_icd_obc_mta_unpack(&m, f.data, f.dlc) != 0) break;
        const int side_before = mta_.tde_side();
        mta_.command({m.mtorq1, m.mtorq2, m.mtorq3}, m.mta_tde_side ? 1 : 0, m.mta_zero_cmd != 0);
        if (mta_.tde_side() != side_before) hw_changed_ = true;
        ok = true;
        break;
      }
      case GRO_ICD_OBC_ACT_FRAME_ID:
      case GRO_ICD_ACE_ACT_FRAME_ID: {
        if (!owns(sources_.pe_act, id)) {
          ++frames_.ignored;
          continue;
        }
        gro_icd_obc_act_t m{};
        if (gro_icd_obc_act_unpack(&m, f.data, f.dlc) != 0) break;
        GroActCommand c;
        c.valve_mask = m.valve_mask;
        c.on_time_ms = m.on_time;
        c.seq = m.act_seq;
        c.llt_en = m.llt_en != 0;
        c.inhibit = m.inhibit != 0;
        if (c.llt_en != act_llt_en_ || c.inhibit != act_inhibit_) hw_changed_ = true;
        act_llt_en_ = c.llt_en;
        act_inhibit_ = c.inhibit;
        thr_.command_act(t0, c);
        ok = true;
        break;
      }
      case GRO_ICD_OBC_OAT_FRAME_ID:
      case GRO_ICD_ACE_OAT_FRAME_ID: {
        gro_icd_obc_oat_t m{};
        if (gro_icd_obc_oat_unpack(&m, f.data, f.dlc) != 0) break;
        const bool off = !m.arm || m.oat_inhibit || m.icntl == 0;
        // digest I sec 3.2: only the owner fires; the ACE's "OAT off" frame is applied always
        if (!owns(sources_.pe_oat, id) && !(is_ace(id) && off)) {
          ++frames_.ignored;
          continue;
        }
        GroOatCommand c;
        c.icntl = m.icntl;
        c.arm = m.arm != 0;
        c.bank1 = m.bank1 != 0;
        c.bank2 = m.bank2 != 0;
        c.inhibit = m.oat_inhibit != 0;
        c.chl = m.chl;
        c.timer_load = m.timer_load;
        c.seq = m.oat_seq;
        if (c.arm != oat_arm_ || c.bank1 != oat_bank1_ || c.bank2 != oat_bank2_) hw_changed_ = true;
        oat_arm_ = c.arm;
        oat_bank1_ = c.bank1;
        oat_bank2_ = c.bank2;
        thr_.command_oat(t0, c);
        ok = true;
        break;
      }
      case GRO_ICD_OBC_SA_FRAME_ID:
      case GRO_ICD_ACE_SA_FRAME_ID: {
        if (!owns(sources_.sade, id)) {
          ++frames_.ignored;
          continue;
        }
        gro_icd_obc_sa_t m{};
        if (gro_icd_obc_sa_unpack(&m, f.data, f.dlc) != 0) break;
        const unsigned modes[2] = {m.sa1_mode, m.sa2_mode};
        const bool neg[2] = {m.sa1_dir_neg != 0, m.sa2_dir_neg != 0};
        const unsigned per[2] = {m.sa1_per_code, m.sa2_per_code};
        const bool on[2] = {m.sa1_on != 0, m.sa2_on != 0};
        const int tgt[2] = {m.sa1_target, m.sa2_target};
        for (std::size_t a = 0; a < 2; ++a) {
          if (sa_[a].on != on[a]) hw_changed_ = true;
          sa_[a].mode = modes[a];
          sa_[a].dir_neg = neg[a];
          sa_[a].per_code = per[a];
          sa_[a].on = on[a];
          sa_[a].target = std::clamp(tgt[a], -kGroSaTravelSteps, kGroSaTravelSteps);
        }
        ok = true;
        break;
      }
      case GRO_ICD_OBC_HGA_FRAME_ID: {
        if (sources_.hgade != GroDriveSource::kObc) {
          ++frames_.ignored;
          continue;
        }
        gro_icd_obc_hga_t m{};
        if (gro_icd_obc_hga_unpack(&m, f.data, f.dlc) != 0) break;
        hga_cmdant_ = m.cmdant != 0;
        hga_cmd_ = {hga_cmdant_ ? m.anaz : 0, hga_cmdant_ ? m.anel : 0};
        ok = true;
        break;
      }
      case GRO_ICD_OBC_FHST1_CMD_FRAME_ID:
      case GRO_ICD_OBC_FHST2_CMD_FRAME_ID: {
        fhst::FhstCommand c;
        int unit = 0;
        if (!fhst::decode_fhst_command(f, c, unit)) break;
        fhst_[static_cast<std::size_t>(unit - 1)]->command(c);
        ok = true;
        break;
      }
      case GRO_ICD_OBC_HW_CMD_FRAME_ID:
      case GRO_ICD_ACE_HW_CMD_FRAME_ID: {
        gro_icd_obc_hw_cmd_t m{};
        if (gro_icd_obc_hw_cmd_unpack(&m, f.data, f.dlc) != 0) break;
        if (m.hw_group < 1 || m.hw_group > 9) break;
        apply_hw(m.hw_group, m.hw_mask, m.hw_value);
        ok = true;
        break;
      }
      default:
        break;
    }
    if (ok) ++frames_.applied;
    else ++frames_.bad;
  }
  pending_.clear();
}

// ------------------------------------------------------------------------------------------ propagation

bool GroSim::update_held_inputs(double t0, double t1) {
  const double Iw = dyn_.wheels().inertia_kgm2;
  // per-tick actuator faults: noisy (a new draw each tick) and intermittent (dead this tick with probability p)
  for (int i = 0; i < kGroRwaWheels; ++i) {
    const ActuatorFault& a = rw_fault_[static_cast<std::size_t>(i)];
    double extra = 0.0;
    if (a.high_friction) {
      // the RWA fault stays kHighFriction
    } else if (a.f.mode == FaultMode::kBiased) {
      extra = a.f.bias;
    } else if (a.f.mode == FaultMode::kNoisy) {
      extra = a.f.sigma * act_fault_rng_.gaussian();
    } else if (a.f.mode == FaultMode::kIntermittent) {
      const bool lost = act_fault_rng_.uniform() < a.f.probability;
      const GroRwaFault want = lost ? GroRwaFault::kDead : GroRwaFault::kNone;
      if (rwa_.fault(i) != want) rwa_.set_fault(i, want);
    }
    wheel_extra_torque_[i] = extra;
  }
  for (int k = 0; k < kGroTorquers; ++k) {
    const DeviceFault& f = mta_fault_[static_cast<std::size_t>(k)].f;
    if (f.mode == FaultMode::kNoisy) {
      mta_extra_Am2_[k] = f.sigma * act_fault_rng_.gaussian();
    } else if (f.mode == FaultMode::kIntermittent) {
      const GroMtaFault want = act_fault_rng_.uniform() < f.probability ? GroMtaFault::kOpen : GroMtaFault::kNone;
      if (mta_.fault(k) != want) mta_.set_fault(k, want);
    }
  }
  for (int i = 0; i < kGroThrusters; ++i) {
    const DeviceFault& f = thr_fault_[static_cast<std::size_t>(i)].f;
    const double s0 = thr_scale0_[static_cast<std::size_t>(i)];
    if (f.mode == FaultMode::kNoisy) {
      thr_.set_scale(i, std::max(0.0, s0 * (1.0 + f.sigma * act_fault_rng_.gaussian())));
    } else if (f.mode == FaultMode::kIntermittent) {
      const GroThrusterFault want =
          act_fault_rng_.uniform() < f.probability ? GroThrusterFault::kFailedClosed : GroThrusterFault::kNone;
      if (thr_.fault(i) != want) thr_.set_fault(i, want, t0);
    }
  }

  // wheels: relative speed now, overspeed trip, Coulomb sign held over the tick
  const Kinematics ks = kin();
  const Eigen::Vector4d s = ks.L_mw / Iw - dyn_.wheel_matrix().transpose() * ks.omega_b;
  rwa_.set_momentum(Iw * s);
  const GroRwaConfig& rc = rwa_.config();
  const double dt = t1 - t0;
  for (int i = 0; i < kGroRwaWheels; ++i) {
    const double scale = rwa_.fault(i) == GroRwaFault::kHighFriction ? rc.high_friction_factor : 1.0;
    const double nc = scale * rc.coulomb_Nm;
    const double m = rwa_.motor_torque(i, s[i]) + wheel_extra_torque_[i];
    if (std::abs(s[i]) * Iw <= nc * dt && std::abs(m) <= nc) {
      coulomb_sign_[i] = 0.0;  // friction would stop it within the tick and the drive cannot beat it: held
    } else if (s[i] != 0.0 && (std::abs(s[i]) * Iw > nc * dt || (m > 0.0) == (s[i] > 0.0))) {
      coulomb_sign_[i] = s[i] > 0.0 ? 1.0 : -1.0;
    } else {
      coulomb_sign_[i] = m > 0.0 ? 1.0 : -1.0;  // breaks away (or reverses) in the direction of the drive
    }
  }
  // torquers, thrusters, shadow
  mta_dipole_held_ = cfg_.torques.magnetic ? mta_dipole_b() : Eigen::Vector3d::Zero();
  Eigen::Vector3d F;
  thr_.mean_force_torque(t0, t1, F, thr_torque_held_);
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
  key[j++] = sa_[0].pos;
  key[j++] = sa_[1].pos;
  // prescribed mode: a profile boundary at t0 (the rate may jump there)
  double at_boundary = 0.0;
  if (cfg_.mode == GroAttitudeMode::kPrescribed)
    for (double b : profile_.boundaries())
      if (std::abs(b - t0) < 1e-9 && t0 > 0.0) at_boundary = 1.0;
  key[j++] = at_boundary;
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
  } else if (std::abs(amb_->t() - t0) > 1e-9) {
    amb_->restart(t0, y_);
  } else if (changed) {
    amb_->rebase_derivative();
  }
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

void GroSim::step_drives(double dt) {
  // HGA: the commanded steps of this tick (ANTCON), clamped at the mechanical stops
  hga_stop_ = {false, false, false, false};
  if (hga_pwr_ && hga_cmdant_) {
    const int lim[2] = {kGroHgaAzStopSteps, kGroHgaElStopSteps};
    for (std::size_t a = 0; a < 2; ++a) {
      const int p = hga_steps_[a] + hga_cmd_[a];
      hga_steps_[a] = std::clamp(p, -lim[a], lim[a]);
    }
  }
  hga_stop_ = {hga_steps_[0] >= kGroHgaAzStopSteps, hga_steps_[0] <= -kGroHgaAzStopSteps,
               hga_steps_[1] >= kGroHgaElStopSteps, hga_steps_[1] <= -kGroHgaElStopSteps};
  // solar-array drives: one step per period toward the target (mode 3) or the index (mode 4)
  for (auto& d : sa_) {
    const int goal = d.mode == 4 ? 0 : d.target;
    if (d.on && (d.mode == 3 || d.mode == 4) && d.pos != goal) {
      const double period = 0.004 * double(1u << std::min(d.per_code, 7u));
      d.carry_s += dt;
      const int n = static_cast<int>(std::floor(d.carry_s / period + 1e-9));
      d.carry_s -= n * period;
      const int move = std::min(n, std::abs(goal - d.pos));
      d.pos += goal > d.pos ? move : -move;
      d.moving = d.pos != goal;
      if (!d.moving) d.carry_s = 0.0;
    } else {
      d.moving = false;
      d.carry_s = 0.0;
    }
    d.limit = std::abs(d.pos) >= kGroSaTravelSteps;
  }
}

void GroSim::propagate(uint64_t t0_us, uint64_t t1_us) {
  if (t1_us <= t0_us) throw std::invalid_argument("GroSim::propagate: t1 must be after t0");
  const double t0 = double(t0_us) / 1e6, t1 = double(t1_us) / 1e6;
  {
    const AddElapsed timer{&cost_.devices_s};
    apply_faults(t0_us);
    latch_commands(t0, t1);
    if (internal_) {
      // the drives' motion over this tick is known at its start (the commands are latched): step them first and
      // move the parts linearly from the angles at t0 to those at t1 (gro_internal.hpp), so that I_T, CM and
      // L_INT are continuous in angle and the rates change only at ticks
      const GroJointState q0 = joints_now();
      step_drives(t1 - t0);
      internal_->set_motion(t0, q0, gro_joint_rates_between(q0, joints_now(), t1 - t0));
      mp_t_ = std::numeric_limits<double>::quiet_NaN();
      thr_.set_cg_b(mass_props(t0).cm_sc_m - cfg_.cm_sc_m);
    }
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

// ------------------------------------------------------------------------------------------ frames out

void GroSim::push_sensors_every(uint64_t k, const Env&, const Kinematics& s, std::vector<CanFrame>& out) {
  // IRU: the body angle counted since the last sample
  const double dt = t_s_ - iru_t_last_;
  const GroIruSample g = iru_.sample_increment(s.theta_b - iru_theta_last_, dt > 0.0 ? dt : tick_s_);
  iru_theta_last_ = s.theta_b;
  iru_t_last_ = t_s_;
  iru_bias_last_ = g.rate_bias_rad_s;
  {
    gro_icd_iru_a_t m{};
    m.iru_ch1 = g.counts[0];
    m.iru_ch2 = g.counts[1];
    m.iru_ch3 = g.counts[2];
    m.iru_ch4 = g.counts[3];
    push(out, GRO_ICD_IRU_A_FRAME_ID, m, gro_icd_iru_a_pack);
  }
  {
    gro_icd_iru_b_t m{};
    m.iru_ch5 = g.counts[4];
    m.iru_ch6 = g.counts[5];
    m.iru_low_g1 = g.low_range[0];
    m.iru_low_g2 = g.low_range[1];
    m.iru_low_g3 = g.low_range[2];
    m.iru_pwr_g1 = g.power[0];
    m.iru_pwr_g2 = g.power[1];
    m.iru_pwr_g3 = g.power[2];
    m.iru_valid = g.valid;
    m.iru_temp = g.temperature_degC;
    m.iru_seq = static_cast<uint8_t>(k & 0xFFu);
    push(out, GRO_ICD_IRU_B_FRAME_ID, m, gro_icd_iru_b_pack);
  }
  {
    gro_icd_hga_pos_t m{};
    m.azres = sat16(hga_steps_[0]);
    m.elres = sat16(hga_steps_[1]);
    m.hga_on = hga_pwr_ ? 1 : 0;
    m.az_pstop = hga_stop_[0];
    m.az_nstop = hga_stop_[1];
    m.el_pstop = hga_stop_[2];
    m.el_nstop = hga_stop_[3];
    push(out, GRO_ICD_HGA_POS_FRAME_ID, m, gro_icd_hga_pos_pack);
  }
  {
    // SCLK: seconds since 1957-09-01 0h and a 2^-16 s fraction (truncated, as a counter reads)
    const uint64_t t_us = static_cast<uint64_t>(std::llround(t_s_ * 1e6));
    double frac = sclk0_frac_ + double(t_us % 1000000u) / 1e6;
    double whole = sclk0_int_ + double(t_us / 1000000u);
    if (frac >= 1.0) {
      frac -= 1.0;
      whole += 1.0;
    }
    gro_icd_sclk_t m{};
    m.sclk_s = static_cast<uint32_t>(std::fmod(whole, 4294967296.0));
    m.sclk_frac = static_cast<uint16_t>(std::min(65535.0, std::floor(frac * 65536.0)));
    m.sclk_valid = 1;
    m.sclk_sync = 1;
    m.sclk_seq = static_cast<uint8_t>(k & 0xFFu);
    push(out, GRO_ICD_SCLK_FRAME_ID, m, gro_icd_sclk_pack);
  }
}

void GroSim::push_sensors_odd(uint64_t, const Env& e, const Kinematics& s, std::vector<CanFrame>& out) {
  const Eigen::Quaterniond q_bi = s.q_ib.conjugate();
  const Eigen::Vector3d sun_b = q_bi * e.sun_app;
  const bool shadow = e.sunlit < 0.5;
  {
    for (int i = 0; i < kGroTachWheels; ++i)
      tach_.set_status(i, rwa_.power(i), rwa_.overspeed_protection(i), rwa_.overspeed_tripped(i));
    const double dt = t_s_ - tach_t_last_;
    const GroTachSample ts = tach_.sample_angle(s.phi_rel - tach_phi_last_, dt > 0.0 ? dt : 2.0 * tick_s_);
    tach_phi_last_ = s.phi_rel;
    tach_t_last_ = t_s_;
    gro_icd_tach_t m{};
    uint16_t* c[4] = {&m.tach1_count, &m.tach2_count, &m.tach3_count, &m.tach4_count};
    uint8_t* on[4] = {&m.tach1_rwon, &m.tach2_rwon, &m.tach3_rwon, &m.tach4_rwon};
    uint8_t* os[4] = {&m.tach1_rwos, &m.tach2_rwos, &m.tach3_rwos, &m.tach4_rwos};
    uint8_t* tr[4] = {&m.tach1_trip, &m.tach2_trip, &m.tach3_trip, &m.tach4_trip};
    for (std::size_t i = 0; i < 4; ++i) {
      *c[i] = ts.counts[i];
      *on[i] = ts.rw_on[i];
      *os[i] = ts.os_enable[i];
      *tr[i] = ts.trip[i];
    }
    push(out, GRO_ICD_TACH_FRAME_ID, m, gro_icd_tach_pack);
  }
  {
    const GroFssSample fs = fss_.sample(sun_b, shadow);
    gro_icd_fss_t m{};
    m.fss_h1_alpha = fs.heads[0].alpha_counts;
    m.fss_h1_beta = fs.heads[0].beta_counts;
    m.fss_h1_prs = fs.heads[0].present;
    m.fss_h2_alpha = fs.heads[1].alpha_counts;
    m.fss_h2_beta = fs.heads[1].beta_counts;
    m.fss_h2_prs = fs.heads[1].present;
    m.fss_on = fs.on;
    push(out, GRO_ICD_FSS_FRAME_ID, m, gro_icd_fss_pack);
  }
  {
    const GroCssSample cs =
        css_.sample(sun_b, shadow, std::array<double, 2>{sa_[0].pos * kGroSaStepRad, sa_[1].pos * kGroSaStepRad});
    gro_icd_css_t m{};
    m.css1_count = cs.counts[0];
    m.css2_count = cs.counts[1];
    m.css3_count = cs.counts[2];
    m.css4_count = cs.counts[3];
    m.css1_on = cs.on[0];
    m.css2_on = cs.on[1];
    m.css3_on = cs.on[2];
    m.css4_on = cs.on[3];
    push(out, GRO_ICD_CSS_FRAME_ID, m, gro_icd_css_pack);
  }
  {
    const GroTamSample tm = tam_.sample(q_bi * e.b_gci, coil_dipoles());
    gro_icd_tam1_t a{};
    a.tam1_x = tm.units[0].counts[0];
    a.tam1_y = tm.units[0].counts[1];
    a.tam1_z = tm.units[0].counts[2];
    a.tam1_on = tm.units[0].on;
    a.tam1_sat_x = tm.units[0].saturated[0];
    a.tam1_sat_y = tm.units[0].saturated[1];
    a.tam1_sat_z = tm.units[0].saturated[2];
    a.tam1_seq = tam_seq_[0]++;
    push(out, GRO_ICD_TAM1_FRAME_ID, a, gro_icd_tam1_pack);
    gro_icd_tam2_t b{};
    b.tam2_x = tm.units[1].counts[0];
    b.tam2_y = tm.units[1].counts[1];
    b.tam2_z = tm.units[1].counts[2];
    b.tam2_on = tm.units[1].on;
    b.tam2_sat_x = tm.units[1].saturated[0];
    b.tam2_sat_y = tm.units[1].saturated[1];
    b.tam2_sat_z = tm.units[1].saturated[2];
    b.tam2_seq = tam_seq_[1]++;
    push(out, GRO_ICD_TAM2_FRAME_ID, b, gro_icd_tam2_pack);
  }
  {
    fhst::FhstInputs in;
    in.q_ib = s.q_ib;
    in.omega_b = s.omega_b;
    in.sun_b = q_bi * e.sun_sc;
    const double rn = e.r.norm();
    in.earth_b = q_bi * (-e.r / rn);
    in.earth_angular_radius_rad = std::asin(std::min(1.0, kEarthRadius / rn));
    in.moon_b = q_bi * (e.moon_pos - e.r).normalized();
    in.velocity_gci_mps = cfg_.aberration ? e.v_obs : Eigen::Vector3d::Zero();
    const double dt = t_s_ - fhst_t_last_;
    fhst_t_last_ = t_s_;
    for (int u = 0; u < 2; ++u) {
      const std::size_t iu = static_cast<std::size_t>(u);
      const fhst::FhstSample fs = fhst_[iu]->update(dt > 0.0 ? dt : 2.0 * tick_s_, in, fhst_rng_[iu]);
      out.push_back(fhst::encode_fhst_frame(u + 1, fs));
    }
  }
  {
    gro_icd_sa_pos_t m{};
    m.sa1_pos = sat16(sa_[0].pos);
    m.sa2_pos = sat16(sa_[1].pos);
    m.sa1_on_st = sa_[0].on;
    m.sa1_indexed = sa_[0].pos == 0;
    m.sa1_moving = sa_[0].moving;
    m.sa1_limit = sa_[0].limit;
    m.sa2_on_st = sa_[1].on;
    m.sa2_indexed = sa_[1].pos == 0;
    m.sa2_moving = sa_[1].moving;
    m.sa2_limit = sa_[1].limit;
    push(out, GRO_ICD_SA_POS_FRAME_ID, m, gro_icd_sa_pos_pack);
  }
}

void GroSim::sensor_frames(uint64_t t_us, std::vector<CanFrame>& out) {
  const AddElapsed timer{&cost_.devices_s};
  apply_faults(t_us);
  const double t = double(t_us) / 1e6;
  if (std::abs(t - t_s_) > 1e-9) {
    // The harness samples at the propagated time; a caller that does not is given the truth state at t_s_.
    t_s_ = t;
  }
  if (env_.t != t_s_) env_ = env_at(t_s_, true);
  const uint64_t k = t_us / cfg_.tick_us;
  const std::size_t n0 = out.size();
  const Kinematics s = kin();
  push_sensors_every(k, env_, s, out);
  if (k % 2 == 1) push_sensors_odd(k, env_, s, out);
  if (k % 4 == 1) {
    gro_icd_mta_dpm_t m{};
    const int side = mta_.tde_side();
    if (!mta_.side_failed(side)) {
      const Eigen::Vector3d d = coil_dipoles();
      const double lim = mta_.config().dpm_max_counts;
      int16_t* c[3] = {&m.dpm_x, &m.dpm_y, &m.dpm_z};
      for (int j = 0; j < 3; ++j)
        *c[j] = static_cast<int16_t>(std::clamp(std::round(d[j] * mta_.config().dpm_counts_per_Am2), -lim, lim));
    }
    m.dpm_tde_side = static_cast<uint8_t>(side);
    m.mta_on1 = mta_.power(0);
    m.mta_on2 = mta_.power(1);
    m.mta_on3 = mta_.power(2);
    m.dpm_seq = dpm_seq_++;
    push(out, GRO_ICD_MTA_DPM_FRAME_ID, m, gro_icd_mta_dpm_pack);
  }
  if (k % 8 == 1 || hw_changed_) {
    gro_icd_hw_status_t m{};
    for (int i = 0; i < 4; ++i) {
      m.rw_pwr |= static_cast<uint8_t>((rwa_.power(i) ? 1u : 0u) << i);
      m.rw_os_en |= static_cast<uint8_t>((rwa_.overspeed_protection(i) ? 1u : 0u) << i);
      m.css_en |= static_cast<uint8_t>((css_en_[i] ? 1u : 0u) << i);
    }
    for (int i = 0; i < 3; ++i) {
      m.iru_pwr |= static_cast<uint8_t>((iru_.power(i) ? 1u : 0u) << i);
      m.iru_low |= static_cast<uint8_t>((iru_.low_range(i) ? 1u : 0u) << i);
      m.mta_pwr |= static_cast<uint8_t>((mta_.power(i) ? 1u : 0u) << i);
    }
    for (int i = 0; i < 2; ++i) m.tam_pwr |= static_cast<uint8_t>((tam_pwr_[i] ? 1u : 0u) << i);
    m.tde_side = static_cast<uint8_t>(mta_.tde_side());
    m.fss_en = fss_en_;
    m.hga_pwr = hga_pwr_;
    m.pe_llt_en = act_llt_en_;
    m.pe_inhibit = act_inhibit_;
    m.pe_arm = oat_arm_;
    m.pe_bank1 = oat_bank1_;
    m.pe_bank2 = oat_bank2_;
    m.pe_source = static_cast<uint8_t>(sources_.pe_act);
    m.oat_timer =
        static_cast<uint16_t>(std::min(65535.0, std::floor(thr_.oat_timer_remaining_s(t_s_) / kGroOatTimerLsbS)));
    m.act_last_mask = thr_.act_last_fired_mask();
    push(out, GRO_ICD_HW_STATUS_FRAME_ID, m, gro_icd_hw_status_pack);
    hw_changed_ = false;
  }
  // bus order = arbitration order (lowest id first)
  std::stable_sort(out.begin() + static_cast<std::ptrdiff_t>(n0), out.end(),
                   [](const CanFrame& a, const CanFrame& b) { return a.id < b.id; });
}

// ------------------------------------------------------------------------------------------ truth

std::vector<std::string> GroSim::truth_columns() const {
  return {"qw", "qx", "qy", "qz",                              // q_ib (body -> inertial)
          "wx", "wy", "wz",                                    // body rate, rad/s
          "h_x", "h_y", "h_z",                                 // total angular momentum, GCI, N m s
          "ws1", "ws2", "ws3", "ws4",                          // wheel speed relative to the body, rad/s
          "hw1", "hw2", "hw3", "hw4",                          // wheel momentum L_mw along w_i, N m s
          "r_x", "r_y", "r_z",                                 // position, GCI (J2000), m
          "v_x", "v_y", "v_z",                                 // velocity, GCI, m/s
          "sun_bx", "sun_by", "sun_bz",                        // apparent S/C -> Sun unit vector, body
          "esun_x", "esun_y", "esun_z",                        // Earth -> Sun unit vector, GCI
          "moon_bx", "moon_by", "moon_bz",                     // S/C -> Moon unit vector, body
          "bx", "by", "bz",                                    // geomagnetic field, body, T
          "tgg_x", "tgg_y", "tgg_z",                           // gravity gradient, body, N m
          "taero_x", "taero_y", "taero_z",                     // aerodynamic
          "tsrp_x", "tsrp_y", "tsrp_z",                        // solar radiation pressure
          "tmag_x", "tmag_y", "tmag_z",                        // torquers m x B
          "tres_x", "tres_y", "tres_z",                        // residual dipole
          "tthr_x", "tthr_y", "tthr_z",                        // thrusters (mean over the last tick)
          "twhl_x", "twhl_y", "twhl_z",                        // wheel reaction on the body, -sum N_mw w_i
          "shadow", "sunlit",                                  // 1 = umbra; sunlit fraction
          "mta_m1", "mta_m2", "mta_m3",                        // torquer coil dipoles, A m2 (torquer axes)
          "fhst1_hr", "fhst2_hr",                              // BSC number of the tracked star, 0 = none
          "sa1_rad", "sa2_rad",                                // solar-array angles
          "hga_az_rad", "hga_el_rad",                          // HGA gimbal angles (resolver steps * 2^-13 rad)
          "cm_x", "cm_y", "cm_z",                              // centre of mass, S/C coordinates, m
          "lint_x", "lint_y", "lint_z",                        // L_SA + L_HGA (+ scanners), body, N m s
          "ixx", "iyy", "izz", "ixy", "ixz", "iyz",            // I_T about the CM, body, kg m2
          "tdrse_x", "tdrse_y", "tdrse_z",                     // TDRS-East position, GCI (J2000), m
          "tdrsw_x", "tdrsw_y", "tdrsw_z",                     // TDRS-West position, GCI (J2000), m
          "amb_steps", "amb_halvings", "amb_doublings", "amb_restarts", "amb_rebases", "amb_evaluations",
          "amb_halvings_refused", "amb_k",
          "iru_b1", "iru_b2", "iru_b3", "iru_b4", "iru_b5", "iru_b6"};  // IRU channel drift at the last sample, rad/s
}

void GroSim::truth_row(std::vector<double>& row) const {
  const Kinematics k = kin();
  const Eigen::Quaterniond q_bi = k.q_ib.conjugate();
  const Eigen::Vector3d H = momentum_inertial();
  const Eigen::Vector4d ws = k.L_mw / dyn_.wheels().inertia_kgm2 - dyn_.wheel_matrix().transpose() * k.omega_b;
  const Eigen::Vector3d sun_b = q_bi * env_.sun_app;
  const Eigen::Vector3d esun = env_.sun_pos.normalized();
  const Eigen::Vector3d moon_b = q_bi * (env_.moon_pos - env_.r).normalized();
  const Eigen::Vector3d B = q_bi * env_.b_gci;
  const Torques tq = torques_now();
  const Eigen::Vector3d m = coil_dipoles();
  auto hr = [&](int u) {
    const int i = fhst_[static_cast<std::size_t>(u)]->tracked_index();
    return i < 0 ? 0.0 : double(catalog_.star(static_cast<std::size_t>(i)).hr);
  };
  const AmbCounters c = integrator_counters();
  row.clear();
  row.reserve(104);
  auto v3 = [&](const Eigen::Vector3d& v) { row.insert(row.end(), {v.x(), v.y(), v.z()}); };
  auto v4 = [&](const Eigen::Vector4d& v) { row.insert(row.end(), {v[0], v[1], v[2], v[3]}); };
  row.insert(row.end(), {k.q_ib.w(), k.q_ib.x(), k.q_ib.y(), k.q_ib.z()});
  v3(k.omega_b);
  v3(H);
  v4(ws);
  v4(k.L_mw);
  v3(env_.r);
  v3(env_.v);
  v3(sun_b);
  v3(esun);
  v3(moon_b);
  v3(B);
  v3(tq.gg);
  v3(tq.aero);
  v3(tq.srp);
  v3(tq.mag);
  v3(tq.res);
  v3(tq.thr);
  v3(tq.wheels);
  row.push_back(env_.sunlit < 0.5 ? 1.0 : 0.0);
  row.push_back(env_.sunlit);
  v3(m);
  row.push_back(hr(0));
  row.push_back(hr(1));
  row.push_back(sa_[0].pos * kGroSaStepRad);
  row.push_back(sa_[1].pos * kGroSaStepRad);
  row.push_back(hga_steps_[0] * kGroHgaStepRad);
  row.push_back(hga_steps_[1] * kGroHgaStepRad);
  v3(cm_sc());
  v3(internal_momentum_b());
  {
    const Eigen::Matrix3d I = inertia_b();
    row.insert(row.end(), {I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)});
  }
  v3(tdrs_gci(TdrsId::kEast));
  v3(tdrs_gci(TdrsId::kWest));
  row.insert(row.end(), {double(c.steps), double(c.halvings), double(c.doublings), double(c.restarts),
                         double(c.rebases), double(c.evaluations), double(c.halvings_refused),
                         amb_ ? double(amb_->k()) : 0.0});
  row.insert(row.end(), iru_bias_last_.begin(), iru_bias_last_.end());
}

}  // namespace sim
