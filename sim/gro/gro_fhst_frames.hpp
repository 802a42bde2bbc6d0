#pragma once
// FHST bus encoding (fsw/icd/gro.dbc through the generated gro_icd pack/unpack): declared beside its definitions in
// the simulator's bus I/O (gro_sim_bus_out.cpp, gro_sim_bus_in.cpp), the only simulator files that include the
// generated ICD; the device model (sim/devices/gro_fhst.hpp) knows nothing of frames.
#include "core/sim_model.hpp"
#include "devices/gro_fhst.hpp"

namespace sim::fhst {

/// FHSTn frame (unit 1 -> 0x110, 2 -> 0x111). Throws std::invalid_argument for another unit.
CanFrame encode_fhst_frame(int unit, const FhstSample& s);
/// Decodes OBC_FHST1_CMD (0x046) or OBC_FHST2_CMD (0x047); returns false (cmd untouched) for another id or a
/// short frame. `unit` receives 1 or 2.
bool decode_fhst_command(const CanFrame& f, FhstCommand& cmd, int& unit);

}  // namespace sim::fhst
