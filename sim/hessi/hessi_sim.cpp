// hessi_sim.cpp - HESSI simulator glue: truth, devices, frames (see hessi_sim.hpp).
#include "hessi/hessi_sim.hpp"

#include <cstring>

#include "env/gravity_gradient.hpp"
#include "hessi_icd.h"
#include "hessi_icd_scales.h"

namespace sim {

namespace {
// SC_TIME count in microseconds: the 0.125 s scale of hessi.dbc (issue 12: the DBC is the single source of scales).
constexpr uint64_t kScTimeCountUs = uint64_t(HESSI_ICD_SC_TIME_SC_TIME_SCALE * 1e6);
static_assert(double(kScTimeCountUs) == HESSI_ICD_SC_TIME_SC_TIME_SCALE * 1e6, "SC_TIME scale is a whole us");
}  // namespace

HessiSim::HessiSim(const HessiSimConfig& cfg)
    : cfg_(cfg),
      body_(cfg.inertia, cfg.initial),
      orbit_(cfg.orbit),
      field_(cfg.field),
      mag_(cfg.mag),
      rods_(cfg.tqr),
      mag_rng_(Rng::stream(cfg.seed, "hessi.mag")),
      sun_(cfg.sun),
      eclipse_(cfg.eclipse),
      albedo_(cfg.albedo),
      css_(cfg.css),
      fss_(cfg.fss),
      sas_([&] {
          SasConfig c = cfg.sas;
          c.time_epoch_ticks = cfg.sc_time_epoch_ticks;
          return c;
      }()),
      css_rng_(Rng::stream(cfg.seed, "hessi.css")),
      fss_rng_(Rng::stream(cfg.seed, "hessi.fss")),
      sas_rng_(Rng::stream(cfg.seed, "hessi.sas")) {
    // the scenario's initial IAD setting is already in cfg.inertia: take it out once, so that an IAD_CMD
    // position p gives design + delta(p) (sec 6.7, sim/devices/iad.hpp)
    const double a0x = iad_array_angle(cfg.iad_initial_m[0], cfg.iad), a0y = iad_array_angle(cfg.iad_initial_m[1], cfg.iad);
    inertia_design_ = cfg.inertia - iad_inertia_delta(a0x, a0y, cfg.iad);
    for (int k = 0; k < 2; ++k) iad_steps_[k] = int(std::lround(cfg.iad_initial_m[k] / cfg.iad.step_m));
}

double HessiSim::principal_tilt_deg() const { return principal_axis_tilt(body_.inertia()) * 180.0 / M_PI; }

void HessiSim::apply_iad(int steps_x, int steps_y) {
    // The micrometers move slowly against the spinning body: an internal motion, so the angular momentum is
    // conserved and the body rate follows w = I_new^-1 H (the transient of the move itself is not modelled).
    const Eigen::Vector3d h_b = body_.inertia() * body_.state().omega_b;
    const Eigen::Matrix3d I = inertia_design_ + iad_inertia_delta(iad_array_angle(steps_x * cfg_.iad.step_m, cfg_.iad),
                                                                  iad_array_angle(steps_y * cfg_.iad.step_m, cfg_.iad),
                                                                  cfg_.iad);
    body_.set_inertia(I);
    RigidBodyState x = body_.state();
    x.omega_b = body_.inertia_inverse() * h_b;
    body_.set_state(x);
    iad_steps_[0] = steps_x;
    iad_steps_[1] = steps_y;
}

Eigen::Vector3d HessiSim::sun_body(double t_s, const RigidBodyState& x) const {
    return x.q_ib.conjugate() * sun_.direction_from(orbit_.position_eci(t_s), t_s);
}

void HessiSim::schedule_fault(uint64_t t_us, const std::string& device, const std::string& mode) {
    if (device != "FSS" || mode != "dead")
        throw std::invalid_argument("HessiSim: unknown fault " + device + "/" + mode + " (known: FSS/dead)");
    faults_.push_back(Fault{t_us, device, mode});
}

void HessiSim::schedule_disturbance(uint64_t t0_us, uint64_t t1_us, const Eigen::Vector3d& torque, bool inertial) {
    if (!(t1_us > t0_us) || !torque.allFinite())
        throw std::invalid_argument("HessiSim: disturbance needs t1 > t0 and a finite torque");
    disturbances_.push_back(Disturbance{double(t0_us) / 1e6, t1_us == UINT64_MAX ? 1e300 : double(t1_us) / 1e6,
                                        torque, inertial});
}

Eigen::Vector3d HessiSim::disturbance_torque(double t_s, const RigidBodyState& x) const {
    Eigen::Vector3d T = Eigen::Vector3d::Zero();
    for (const auto& d : disturbances_)
        if (t_s >= d.t0_s && t_s < d.t1_s) T += d.inertial ? Eigen::Vector3d(x.q_ib.conjugate() * d.torque) : d.torque;
    return T;
}

Eigen::Vector3d HessiSim::field_body(double t_s, const RigidBodyState& x) const {
    const Eigen::Vector3d r = orbit_.position_eci(t_s);
    return x.q_ib.conjugate() * field_.B_eci(r, t_s);
}

void HessiSim::sensor_frames(uint64_t t_us, std::vector<CanFrame>& out) {
    t_s_ = double(t_us) / 1e6;
    for (const auto& f : faults_)
        if (f.t_us <= t_us && f.device == "FSS" && !fss_.failed()) fss_.set_failed(true);
    {
        // SC_time: spacecraft clock in 1/8-s ticks (P-24)
        hessi_icd_sc_time_t m{};
        m.sc_time = uint32_t(cfg_.sc_time_epoch_ticks + t_us / kScTimeCountUs);
        m.sc_time_seq = sc_seq_++;
        CanFrame f;
        f.id = HESSI_ICD_SC_TIME_FRAME_ID;
        f.dlc = uint8_t(hessi_icd_sc_time_pack(f.data, &m, sizeof(f.data)));
        out.push_back(f);
    }
    {
        // MAG sampled at t_k with the rod currents flowing now (commanded at tick k-1: P-13)
        const Eigen::Vector3d B = field_body(t_s_, body_.state());
        const MagnetometerSample s = mag_.sample(B, rods_.current_A(), mag_rng_);
        hessi_icd_mag_t m{};
        m.mag1 = s.field_counts[0];
        m.mag2 = s.field_counts[1];
        m.mag3 = s.field_counts[2];
        m.mag_temp = s.temperature_counts;
        CanFrame f;
        f.id = HESSI_ICD_MAG_FRAME_ID;
        f.dlc = uint8_t(hessi_icd_mag_pack(f.data, &m, sizeof(f.data)));
        out.push_back(f);
    }
    // Sun sensors, all sampled at t_k
    const Eigen::Vector3d r = orbit_.position_eci(t_s_);
    const Eigen::Vector3d S = sun_body(t_s_, body_.state());
    sunlit_ = eclipse_.sunlit_fraction(r, sun_.position_eci(t_s_));
    {
        const Eigen::Vector3d nadir_b = body_.state().q_ib.conjugate() * (-r.normalized());
        const double earth = albedo_.earth_factor(r, sun_.direction_eci(t_s_));
        const CssSample c = css_.sample(S, sunlit_, nadir_b, earth, css_rng_);
        hessi_icd_css_a_t a{};
        a.css1 = c.counts[0];
        a.css2 = c.counts[1];
        a.css3 = c.counts[2];
        a.css4 = c.counts[3];
        CanFrame fa;
        fa.id = HESSI_ICD_CSS_A_FRAME_ID;
        fa.dlc = uint8_t(hessi_icd_css_a_pack(fa.data, &a, sizeof(fa.data)));
        out.push_back(fa);
        hessi_icd_css_b_t b{};
        b.css5 = c.counts[4];
        b.css6 = c.counts[5];
        b.css7 = c.counts[6];
        b.css8 = c.counts[7];
        CanFrame fb;
        fb.id = HESSI_ICD_CSS_B_FRAME_ID;
        fb.dlc = uint8_t(hessi_icd_css_b_pack(fb.data, &b, sizeof(fb.data)));
        out.push_back(fb);
    }
    {
        const FssSample s = fss_.sample(S, sunlit_, fss_rng_);
        hessi_icd_fss_ana_t a{};
        a.sinx = s.sin_x;
        a.cosx = s.cos_x;
        a.siny = s.sin_y;
        a.cosy = s.cos_y;
        CanFrame fa;
        fa.id = HESSI_ICD_FSS_ANA_FRAME_ID;
        fa.dlc = uint8_t(hessi_icd_fss_ana_pack(fa.data, &a, sizeof(fa.data)));
        out.push_back(fa);
        hessi_icd_fss_dig_t d{};
        d.coarsex = s.coarse_x;
        d.coarsey = s.coarse_y;
        d.fss_spi = s.spi;
        d.fss_seq = fss_seq_++;
        d.fss_soh = s.soh_counts;
        CanFrame fd;
        fd.id = HESSI_ICD_FSS_DIG_FRAME_ID;
        fd.dlc = uint8_t(hessi_icd_fss_dig_pack(fd.data, &d, sizeof(fd.data)));
        out.push_back(fd);
    }
    if (const auto pkt = sas_.tick(t_us, S, sunlit_, sas_rng_)) {
        hessi_icd_sas_x_t x{};
        hessi_icd_sas_y_t y{};
        int8_t* xs[8] = {&x.sasx1, &x.sasx2, &x.sasx3, &x.sasx4, &x.sasx5, &x.sasx6, &x.sasx7, &x.sasx8};
        int8_t* ys[8] = {&y.sasy1, &y.sasy2, &y.sasy3, &y.sasy4, &y.sasy5, &y.sasy6, &y.sasy7, &y.sasy8};
        for (int i = 0; i < 8; ++i) {
            *xs[i] = pkt->x[size_t(i)];
            *ys[i] = pkt->y[size_t(i)];
        }
        CanFrame fx;
        fx.id = HESSI_ICD_SAS_X_FRAME_ID;
        fx.dlc = uint8_t(hessi_icd_sas_x_pack(fx.data, &x, sizeof(fx.data)));
        out.push_back(fx);
        CanFrame fy;
        fy.id = HESSI_ICD_SAS_Y_FRAME_ID;
        fy.dlc = uint8_t(hessi_icd_sas_y_pack(fy.data, &y, sizeof(fy.data)));
        out.push_back(fy);
        hessi_icd_sas_t_t tt{};
        tt.sas_time = pkt->time_ticks;
        tt.sas_pkt_ctr = uint8_t(pkt->counter & 0xFFu);
        CanFrame ft;
        ft.id = HESSI_ICD_SAS_T_FRAME_ID;
        ft.dlc = uint8_t(hessi_icd_sas_t_pack(ft.data, &tt, sizeof(ft.data)));
        out.push_back(ft);
    }
}

void HessiSim::on_frame(const CanFrame& f, uint64_t) {
    if (f.id == HESSI_ICD_IAD_CMD_FRAME_ID) {  // ground -> IAD micrometers (sec 6.7)
        hessi_icd_iad_cmd_t m{};
        if (f.dlc != HESSI_ICD_IAD_CMD_LENGTH || hessi_icd_iad_cmd_unpack(&m, f.data, f.dlc) != 0) {
            ++bad_frames_;
            return;
        }
        if (!hessi_icd_iad_cmd_iad_x_steps_is_in_range(m.iad_x_steps) ||
            !hessi_icd_iad_cmd_iad_y_steps_is_in_range(m.iad_y_steps)) {
            ++iad_refused_;  // beyond the micrometer travel: not applied
            return;
        }
        apply_iad(m.iad_x_steps, m.iad_y_steps);
        ++iad_frames_;
        return;
    }
    if (f.id != HESSI_ICD_TQR_CMD_FRAME_ID) return;  // telemetry and acks are not for the sim
    hessi_icd_tqr_cmd_t m{};
    if (f.dlc != HESSI_ICD_TQR_CMD_LENGTH || hessi_icd_tqr_cmd_unpack(&m, f.data, f.dlc) != 0) {
        ++bad_frames_;
        return;
    }
    rods_.command({m.ix, m.iy, m.iz});  // zero-order hold over the next tick
    ++tqr_frames_;
}

void HessiSim::propagate(uint64_t t0_us, uint64_t t1_us) {
    const double t0 = double(t0_us) / 1e6;
    const double dt = double(t1_us - t0_us) / 1e6;
    const TorqueFunction torque = [this, t0, dt](double t, const RigidBodyState& x) {
        const Eigen::Vector3d B = field_body(t, x);
        Eigen::Vector3d T = rods_.torque_b(B);
        if (cfg_.gravity_gradient)
            T += gravity_gradient_torque(body_.inertia(), x.q_ib, orbit_.position_eci(t));
        // scenario disturbances switch at tick boundaries (the window is tested at the tick's middle,
        // so a torque acts over whole ticks and an RK4 stage never straddles an edge)
        if (!disturbances_.empty()) T += disturbance_torque(t0 + 0.5 * dt, x);
        return T;
    };
    body_.propagate(t0, dt, cfg_.substeps, torque);
    t_s_ = double(t1_us) / 1e6;
    const Eigen::Vector3d B = field_body(t_s_, body_.state());
    last_torque_tqr_ = rods_.torque_b(B);
    last_torque_gg_ = cfg_.gravity_gradient
                          ? gravity_gradient_torque(body_.inertia(), body_.state().q_ib, orbit_.position_eci(t_s_))
                          : Eigen::Vector3d::Zero();
    last_torque_dist_ = disturbance_torque(t0 + 0.5 * dt, body_.state());  // the torque that acted over the tick
}

std::vector<std::string> HessiSim::truth_columns() const {
    return {"qw", "qx", "qy", "qz",                       // q_ib (body -> inertial)
            "wx", "wy", "wz",                             // body rate, rad/s
            "w_transverse",                               // |(wx, wy)|, rad/s
            "h_x", "h_y", "h_z",                          // angular momentum, inertial, N m s
            "spin_axis_to_h_deg",                         // angle between +Z_B and H
            "bx", "by", "bz",                             // true field in body, T
            "mx", "my", "mz",                             // applied rod dipole, A m2
            "ix", "iy", "iz",                             // rod currents, A
            "tq_x", "tq_y", "tq_z",                       // rod torque, N m (body)
            "tgg_x", "tgg_y", "tgg_z",                    // gravity-gradient torque, N m (body)
            "tdist_x", "tdist_y", "tdist_z",              // scenario disturbance torque, N m (body)
            "r_x", "r_y", "r_z",                          // position, ECI, m
            "sun_bx", "sun_by", "sun_bz",                 // Sun direction in body
            "sunlit",                                     // 1 sunlit, 0 umbra (fraction if conical)
            "sun_angle_deg",                              // angle between +Z_B and the Sun (pointing error)
            "h_sun_angle_deg",                            // angle between H and the Sun
            "iad_x_steps", "iad_y_steps",                 // IAD micrometer positions (sec 6.7), steps
            "principal_tilt_deg"};                        // +Z_B to the nearest principal axis, deg
}

void HessiSim::truth_row(std::vector<double>& row) const {
    const RigidBodyState& x = body_.state();
    const Eigen::Vector3d H = body_.angular_momentum_inertial();
    const Eigen::Vector3d z_i = x.q_ib * Eigen::Vector3d::UnitZ();
    const double c = std::max(-1.0, std::min(1.0, z_i.dot(H.normalized())));
    const Eigen::Vector3d B = field_body(t_s_, x);
    const Eigen::Vector3d m = rods_.dipole_b();
    const Eigen::Vector3d I = rods_.current_A();
    const Eigen::Vector3d r = orbit_.position_eci(t_s_);
    const Eigen::Vector3d S = sun_body(t_s_, x);
    const Eigen::Vector3d sun_i = sun_.direction_from(r, t_s_);
    const double ch = std::max(-1.0, std::min(1.0, sun_i.dot(H.normalized())));
    const double lit = eclipse_.sunlit_fraction(r, sun_.position_eci(t_s_));
    row = {x.q_ib.w(), x.q_ib.x(), x.q_ib.y(), x.q_ib.z(),
           x.omega_b.x(), x.omega_b.y(), x.omega_b.z(),
           std::hypot(x.omega_b.x(), x.omega_b.y()),
           H.x(), H.y(), H.z(), std::acos(c) * 180.0 / M_PI,
           B.x(), B.y(), B.z(), m.x(), m.y(), m.z(), I.x(), I.y(), I.z(),
           last_torque_tqr_.x(), last_torque_tqr_.y(), last_torque_tqr_.z(),
           last_torque_gg_.x(), last_torque_gg_.y(), last_torque_gg_.z(),
           last_torque_dist_.x(), last_torque_dist_.y(), last_torque_dist_.z(),
           r.x(), r.y(), r.z(),
           S.x(), S.y(), S.z(), lit, std::acos(std::max(-1.0, std::min(1.0, S.z()))) * 180.0 / M_PI,
           std::acos(ch) * 180.0 / M_PI,
           double(iad_steps_[0]), double(iad_steps_[1]), principal_tilt_deg()};
}

}  // namespace sim
