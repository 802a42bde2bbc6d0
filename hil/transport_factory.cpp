// transport_factory.cpp - see transport_factory.hpp.
#include "transport_factory.hpp"

#include <stdexcept>

namespace hil {

BusSpec parse_bus(const std::string& bus) {
  BusSpec b;
  if (bus == "inproc") return b;
  if (bus.rfind("socketcan:", 0) == 0 && bus.size() > 10) {
    b.inproc = false;
    b.ifname = bus.substr(10);
    return b;
  }
  throw std::invalid_argument("--bus must be inproc or socketcan:<if>, got '" + bus + "'");
}

std::vector<std::string> node_spawn_argv(const RunnerArgs& args, const char* fsw_name, const std::string& bus) {
  return {flight_binary(args, fsw_name), "--bus", bus};
}

std::vector<NodeSpec> node_specs(const BusSpec& bus, const std::string& bus_arg, const RunnerArgs& args,
                                 const std::vector<NodeWanted>& wanted) {
  std::vector<NodeSpec> nodes;
  for (const auto& w : wanted) {
    NodeSpec n;
    n.name = w.name;
    n.done_id = w.done_id;
    n.hello_id = w.hello_id;
    if (bus.inproc) {
      n.ops = w.ops;
      n.node = w.node;
    } else if (args.spawn) {
      n.spawn_argv = node_spawn_argv(args, w.fsw_name, bus_arg);
    }
    nodes.push_back(n);
  }
  return nodes;
}

TransportSetup make_transport(const RunnerArgs& args, uint32_t step_id, const std::vector<NodeWanted>& wanted) {
  const BusSpec bus = parse_bus(args.bus);
  TransportSetup t;
  t.nodes = node_specs(bus, args.bus, args, wanted);
  if (bus.inproc) {
    auto p = std::make_unique<InprocTransport>(t.nodes, step_id);
    t.inproc = p.get();
    t.transport = std::move(p);
    t.name = "inproc";
  } else {
    t.transport = std::make_unique<SocketcanTransport>(bus.ifname, t.nodes, args.out_dir);
    t.name = args.bus;
  }
  return t;
}

}  // namespace hil
