// transport_factory.hpp - the one place that turns --bus into a Transport for every runner (pil_hessi, pil_gro):
// "inproc" links the flight nodes into this process; "socketcan:IF" puts the frames on interface IF and starts each
// flight node as its own process (DESIGN.md sec 5).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "lockstep.hpp"
#include "runner_args.hpp"

namespace hil {

/// A parsed --bus value.
struct BusSpec {
  bool inproc = true;
  std::string ifname;  ///< socketcan only
};

/// "inproc" or "socketcan:<if>"; throws std::invalid_argument("--bus must be inproc or socketcan:<if>, got '...'").
BusSpec parse_bus(const std::string& bus);

/// The command line of a flight node process on SocketCAN: {<flight_binary(args, fsw_name)>, "--bus", bus}.
std::vector<std::string> node_spawn_argv(const RunnerArgs& args, const char* fsw_name, const std::string& bus);

/// A flight node the runner wants: its lockstep ids, its linked code (inproc) and its executable (SocketCAN).
struct NodeWanted {
  std::string name;
  uint32_t done_id = 0;
  uint32_t hello_id = 0;
  const fsw_node_ops_t* ops = nullptr;  ///< the linked node (inproc)
  void* node = nullptr;
  const char* fsw_name = nullptr;       ///< build/fsw/<fsw_name> (SocketCAN)
};

struct TransportSetup {
  std::unique_ptr<Transport> transport;
  InprocTransport* inproc = nullptr;  ///< the same object when inproc (cycle-time figures), else null
  std::string name;                   ///< "inproc" or the --bus value, for run.json
  std::vector<NodeSpec> nodes;        ///< what run_lockstep is given
};

/// The NodeSpecs of `wanted` for `bus` (inproc: the linked ops; SocketCAN: the spawn command line unless
/// --no-spawn). Pure.
std::vector<NodeSpec> node_specs(const BusSpec& bus, const std::string& bus_arg, const RunnerArgs& args,
                                 const std::vector<NodeWanted>& wanted);

/// The transport of args.bus with its nodes (SocketCAN: opens the interface and starts the node processes; their
/// logs go to <out_dir>/<name>.log). Throws std::invalid_argument on a bad --bus, std::runtime_error when the
/// interface cannot be opened.
TransportSetup make_transport(const RunnerArgs& args, uint32_t step_id, const std::vector<NodeWanted>& wanted);

}  // namespace hil
