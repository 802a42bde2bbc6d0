// gro_sim_bus_in.cpp - GRO simulator frames in: every frame a node sends is kept (on_frame), then latched at
// the start of propagate: ACE_AUTH source selection (digest I sec 3.2), the actuator and hardware commands decoded
// with the generated gro_icd functions (see gro_sim.hpp). With gro_sim_bus_out.cpp the only GroSim files that
// include the generated ICD.
#include "gro/gro_sim.hpp"

#include <algorithm>

#include "gro/gro_sim_detail.hpp"
#include "gro/gro_fhst_frames.hpp"
#include "gro_icd.h"

namespace sim {

using gro_sim_detail::AddElapsed;

// FHST command decoding (declared in gro/gro_fhst_frames.hpp; defined here, with the generated ICD)

namespace fhst {

bool decode_fhst_command(const CanFrame& f, FhstCommand& cmd, int& unit) {
  if (f.dlc < 8) return false;
  gro_icd_obc_fhst1_cmd_t m{};  // OBC_FHST2_CMD has the same layout
  if (f.id == GRO_ICD_OBC_FHST1_CMD_FRAME_ID) {
    if (gro_icd_obc_fhst1_cmd_unpack(&m, f.data, f.dlc) != 0) return false;
    unit = 1;
  } else if (f.id == GRO_ICD_OBC_FHST2_CMD_FRAME_ID) {
    gro_icd_obc_fhst2_cmd_t m2{};
    if (gro_icd_obc_fhst2_cmd_unpack(&m2, f.data, f.dlc) != 0) return false;
    m.fhst_seq = m2.fhst_seq;
    m.break_track = m2.break_track;
    m.offset_mode = m2.offset_mode;
    m.shutter_open = m2.shutter_open;
    m.fhst_power = m2.fhst_power;
    m.scthres = m2.scthres;
    m.rfov_h = m2.rfov_h;
    m.rfov_v = m2.rfov_v;
    unit = 2;
  } else {
    return false;
  }
  cmd.seq = m.fhst_seq;
  cmd.break_track = m.break_track != 0;
  cmd.offset_mode = m.offset_mode != 0;
  cmd.shutter_open = m.shutter_open != 0;
  cmd.power = m.fhst_power != 0;
  cmd.threshold = static_cast<std::uint8_t>(m.scthres & 3u);
  cmd.rfov_h = m.rfov_h;
  cmd.rfov_v = m.rfov_v;
  return true;
}

}  // namespace fhst

namespace {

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

// Every field inside its gro.dbc range (the generated _is_in_range checks; the ACE frames have the OBC layout and
// ranges). A frame that fails is counted as rejected and never applied (issue 14: RW and MTA counts beyond the
// 12-bit +-2047 fit the int16 field but not the register).
bool in_range(const gro_icd_obc_rw_t& m) {
  return gro_icd_obc_rw_rw1_cmd_is_in_range(m.rw1_cmd) && gro_icd_obc_rw_rw2_cmd_is_in_range(m.rw2_cmd) &&
         gro_icd_obc_rw_rw3_cmd_is_in_range(m.rw3_cmd) && gro_icd_obc_rw_rw4_cmd_is_in_range(m.rw4_cmd);
}
bool in_range(const gro_icd_obc_mta_t& m) {
  return gro_icd_obc_mta_mtorq1_is_in_range(m.mtorq1) && gro_icd_obc_mta_mtorq2_is_in_range(m.mtorq2) &&
         gro_icd_obc_mta_mtorq3_is_in_range(m.mtorq3) && gro_icd_obc_mta_mta_tde_side_is_in_range(m.mta_tde_side) &&
         gro_icd_obc_mta_mta_zero_cmd_is_in_range(m.mta_zero_cmd) && gro_icd_obc_mta_mta_seq_is_in_range(m.mta_seq);
}
bool in_range(const gro_icd_obc_act_t& m) {
  return gro_icd_obc_act_valve_mask_is_in_range(m.valve_mask) && gro_icd_obc_act_on_time_is_in_range(m.on_time) &&
         gro_icd_obc_act_act_seq_is_in_range(m.act_seq) && gro_icd_obc_act_llt_en_is_in_range(m.llt_en) &&
         gro_icd_obc_act_roll_dis_is_in_range(m.roll_dis) && gro_icd_obc_act_pitch_dis_is_in_range(m.pitch_dis) &&
         gro_icd_obc_act_yaw_dis_is_in_range(m.yaw_dis) && gro_icd_obc_act_inhibit_is_in_range(m.inhibit) &&
         gro_icd_obc_act_b_side_set_is_in_range(m.b_side_set) && gro_icd_obc_act_axis_code_is_in_range(m.axis_code);
}
bool in_range(const gro_icd_obc_oat_t& m) {
  return gro_icd_obc_oat_icntl_is_in_range(m.icntl) && gro_icd_obc_oat_arm_is_in_range(m.arm) &&
         gro_icd_obc_oat_bank1_is_in_range(m.bank1) && gro_icd_obc_oat_bank2_is_in_range(m.bank2) &&
         gro_icd_obc_oat_oat_inhibit_is_in_range(m.oat_inhibit) && gro_icd_obc_oat_chl_is_in_range(m.chl) &&
         gro_icd_obc_oat_timer_load_is_in_range(m.timer_load) && gro_icd_obc_oat_oat_seq_is_in_range(m.oat_seq);
}
bool in_range(const gro_icd_obc_sa_t& m) {
  return gro_icd_obc_sa_sa1_mode_is_in_range(m.sa1_mode) && gro_icd_obc_sa_sa1_dir_neg_is_in_range(m.sa1_dir_neg) &&
         gro_icd_obc_sa_sa1_per_code_is_in_range(m.sa1_per_code) && gro_icd_obc_sa_sa1_on_is_in_range(m.sa1_on) &&
         gro_icd_obc_sa_sa2_mode_is_in_range(m.sa2_mode) && gro_icd_obc_sa_sa2_dir_neg_is_in_range(m.sa2_dir_neg) &&
         gro_icd_obc_sa_sa2_per_code_is_in_range(m.sa2_per_code) && gro_icd_obc_sa_sa2_on_is_in_range(m.sa2_on) &&
         gro_icd_obc_sa_sa1_target_is_in_range(m.sa1_target) && gro_icd_obc_sa_sa2_target_is_in_range(m.sa2_target) &&
         gro_icd_obc_sa_sa_seq_is_in_range(m.sa_seq);
}
bool in_range(const gro_icd_obc_hga_t& m) {
  return gro_icd_obc_hga_anaz_is_in_range(m.anaz) && gro_icd_obc_hga_anel_is_in_range(m.anel) &&
         gro_icd_obc_hga_cmdant_is_in_range(m.cmdant) && gro_icd_obc_hga_hga_seq_is_in_range(m.hga_seq);
}

}  // namespace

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
        if (i == 0) {
          if (hga_.powered() != v) hw_changed_ = true;
          hga_.set_power(v);
        }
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
    for (auto& d : sa_) d.stop();
  if (ns.pe_act != sources_.pe_act || ns.pe_oat != sources_.pe_oat) thr_.abort_all(t0);
  sources_ = ns;
  hga_.command(0, 0, false);  // ANTCON: steps of this tick only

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
        if (!in_range(m)) {
          ++frames_.rejected;
          continue;
        }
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
        if (!in_range(m)) {
          ++frames_.rejected;
          continue;
        }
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
        if (!in_range(m)) {
          ++frames_.rejected;
          continue;
        }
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
        if (!in_range(m)) {
          ++frames_.rejected;
          continue;
        }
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
        if (!in_range(m)) {
          ++frames_.rejected;
          continue;
        }
        const unsigned modes[2] = {m.sa1_mode, m.sa2_mode};
        const bool neg[2] = {m.sa1_dir_neg != 0, m.sa2_dir_neg != 0};
        const unsigned per[2] = {m.sa1_per_code, m.sa2_per_code};
        const bool on[2] = {m.sa1_on != 0, m.sa2_on != 0};
        const int tgt[2] = {m.sa1_target, m.sa2_target};
        for (std::size_t a = 0; a < 2; ++a) {
          if (sa_[a].on() != on[a]) hw_changed_ = true;
          GroSaDriveCommand c;
          c.mode = modes[a];
          c.dir_neg = neg[a];
          c.per_code = per[a];
          c.on = on[a];
          c.target_steps = tgt[a];  // clamped to the travel by the drive
          sa_[a].command(c);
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
        if (!in_range(m)) {
          ++frames_.rejected;
          continue;
        }
        const bool cmdant = m.cmdant != 0;
        hga_.command(cmdant ? m.anaz : 0, cmdant ? m.anel : 0, cmdant);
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

}  // namespace sim
