// gro_sim_bus_out.cpp - GRO simulator frames out: the sensor registers sampled at t_k with the truth state at t_k
// and packed with the generated gro_icd functions, in arbitration order (digest I sec 2.2 frame plan, see
// gro_sim.hpp). With gro_sim_bus_in.cpp the only GroSim files that include the generated ICD.
#include "gro/gro_sim.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "gro/gro_sim_detail.hpp"
#include "gro/gro_fhst_frames.hpp"
#include "gro_icd.h"
#include "gro_icd_scales.h"

namespace sim {

using gro_sim_detail::AddElapsed;

// FHST frame encoding (declared in gro/gro_fhst_frames.hpp; defined here, with the generated ICD)

namespace fhst {

CanFrame encode_fhst_frame(int unit, const FhstSample& s) {
  CanFrame f;
  f.dlc = 8;
  if (unit == 1) {
    gro_icd_fhst1_t m{};
    m.fhst1_h = s.h;
    m.fhst1_v = s.v;
    m.fhst1_mag = s.mag;
    m.fhst1_star = s.star_present ? 1 : 0;
    m.fhst1_track = s.track ? 1 : 0;
    m.fhst1_offset = s.offset ? 1 : 0;
    m.fhst1_shutter = s.shutter_open ? 1 : 0;
    m.fhst1_power = s.power ? 1 : 0;
    m.fhst1_occ = s.occulted ? 1 : 0;
    m.fhst1_thresh = static_cast<std::uint8_t>(s.threshold & 3u);
    m.fhst1_temp = s.temperature_C;
    f.id = GRO_ICD_FHST1_FRAME_ID;
    gro_icd_fhst1_pack(f.data, &m, sizeof f.data);
  } else if (unit == 2) {
    gro_icd_fhst2_t m{};
    m.fhst2_h = s.h;
    m.fhst2_v = s.v;
    m.fhst2_mag = s.mag;
    m.fhst2_star = s.star_present ? 1 : 0;
    m.fhst2_track = s.track ? 1 : 0;
    m.fhst2_offset = s.offset ? 1 : 0;
    m.fhst2_shutter = s.shutter_open ? 1 : 0;
    m.fhst2_power = s.power ? 1 : 0;
    m.fhst2_occ = s.occulted ? 1 : 0;
    m.fhst2_thresh = static_cast<std::uint8_t>(s.threshold & 3u);
    m.fhst2_temp = s.temperature_C;
    f.id = GRO_ICD_FHST2_FRAME_ID;
    gro_icd_fhst2_pack(f.data, &m, sizeof f.data);
  } else {
    throw std::invalid_argument("encode_fhst_frame: unit must be 1 or 2");
  }
  return f;
}

}  // namespace fhst

namespace {

// HGA_POS AZRES/ELRES and SA_POS SAn_POS: signed fields of 16 bits (gro.dbc); the steps saturate at their range.
static_assert(GRO_ICD_HGA_POS_AZRES_BITS == 16 && GRO_ICD_HGA_POS_AZRES_SIGNED == 1 &&
                  GRO_ICD_HGA_POS_ELRES_BITS == 16 && GRO_ICD_HGA_POS_ELRES_SIGNED == 1 &&
                  GRO_ICD_SA_POS_SA1_POS_BITS == 16 && GRO_ICD_SA_POS_SA1_POS_SIGNED == 1 &&
                  GRO_ICD_SA_POS_SA2_POS_BITS == 16 && GRO_ICD_SA_POS_SA2_POS_SIGNED == 1,
              "the step positions are packed from int16");
int16_t sat16(long v) {
  constexpr long kMin = -(1L << (GRO_ICD_HGA_POS_AZRES_BITS - 1)), kMax = (1L << (GRO_ICD_HGA_POS_AZRES_BITS - 1)) - 1;
  return static_cast<int16_t>(std::clamp<long>(v, kMin, kMax));
}

// SCLK_FRAC: 2^-GRO_ICD_SCLK_SCLK_FRAC_BITS s per count. The DBC factor 1.525878906e-05 is 2^-16 rounded to 10
// digits; the counter is binary, so the fraction is scaled by ldexp with the bit count (exact), as the flight side
// (gro_obc_rx.c) reads it.
constexpr double kSclkFracMaxCount = static_cast<double>((1UL << GRO_ICD_SCLK_SCLK_FRAC_BITS) - 1);
// HW_STATUS OAT_TIMER: unsigned 16-bit count of GRO_ICD_HW_STATUS_OAT_TIMER_SCALE s
constexpr double kOatTimerMaxCount = static_cast<double>((1UL << GRO_ICD_HW_STATUS_OAT_TIMER_BITS) - 1);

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

}  // namespace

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
    m.azres = sat16(hga_.az_steps());
    m.elres = sat16(hga_.el_steps());
    m.hga_on = hga_.powered() ? 1 : 0;
    m.az_pstop = hga_.az_pos_stop();
    m.az_nstop = hga_.az_neg_stop();
    m.el_pstop = hga_.el_pos_stop();
    m.el_nstop = hga_.el_neg_stop();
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
    m.sclk_frac = static_cast<uint16_t>(
        std::min(kSclkFracMaxCount, std::floor(std::ldexp(frac, static_cast<int>(GRO_ICD_SCLK_SCLK_FRAC_BITS)))));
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
        css_.sample(sun_b, shadow, std::array<double, 2>{sa_[0].angle_rad(), sa_[1].angle_rad()});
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
    m.sa1_pos = sat16(sa_[0].position_steps());
    m.sa2_pos = sat16(sa_[1].position_steps());
    m.sa1_on_st = sa_[0].on();
    m.sa1_indexed = sa_[0].indexed();
    m.sa1_moving = sa_[0].moving();
    m.sa1_limit = sa_[0].at_limit();
    m.sa2_on_st = sa_[1].on();
    m.sa2_indexed = sa_[1].indexed();
    m.sa2_moving = sa_[1].moving();
    m.sa2_limit = sa_[1].at_limit();
    push(out, GRO_ICD_SA_POS_FRAME_ID, m, gro_icd_sa_pos_pack);
  }
}

void GroSim::sensor_frames(uint64_t t_us, std::vector<CanFrame>& out) {
  const AddElapsed timer{&cost_.devices_s};
  // The frames are the truth state sampled at its own time: t must be the time the last propagate() ended at (0
  // before any). Moving t_s_ to t here without integrating would report the state of another time and make the next
  // propagate() integrate that state from the wrong time (a silent time jump), so a mismatch is a caller's error.
  // The lockstep harness calls sensor_frames(t_k) after propagate(t_k-1, t_k): exactly equal (the same us -> s
  // conversion).
  const double t = double(t_us) / 1e6;
  if (std::abs(t - t_s_) > 1e-9) {
    char msg[200];
    std::snprintf(msg, sizeof msg,
                  "GroSim::sensor_frames: t = %.6f s is not the state's time %.6f s (propagate() to t first)", t, t_s_);
    throw std::logic_error(msg);
  }
  apply_faults(t_us);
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
    m.hga_pwr = hga_.powered();
    m.pe_llt_en = act_llt_en_;
    m.pe_inhibit = act_inhibit_;
    m.pe_arm = oat_arm_;
    m.pe_bank1 = oat_bank1_;
    m.pe_bank2 = oat_bank2_;
    m.pe_source = static_cast<uint8_t>(sources_.pe_act);
    m.oat_timer =
        static_cast<uint16_t>(std::min(kOatTimerMaxCount,
                                       std::floor(thr_.oat_timer_remaining_s(t_s_) / GRO_ICD_HW_STATUS_OAT_TIMER_SCALE)));
    m.act_last_mask = thr_.act_last_fired_mask();
    push(out, GRO_ICD_HW_STATUS_FRAME_ID, m, gro_icd_hw_status_pack);
    hw_changed_ = false;
  }
  // bus order = arbitration order (lowest id first)
  std::stable_sort(out.begin() + static_cast<std::ptrdiff_t>(n0), out.end(),
                   [](const CanFrame& a, const CanFrame& b) { return a.id < b.id; });
}

}  // namespace sim
