// test_transport_factory.cpp - hil/transport_factory.cpp: --bus parsing and the node specs of each transport.
#include <gtest/gtest.h>

#include <stdexcept>

#include "transport_factory.hpp"

namespace {

TEST(TransportFactory, ParsesBus) {
  EXPECT_TRUE(hil::parse_bus("inproc").inproc);
  const hil::BusSpec b = hil::parse_bus("socketcan:vcan0");
  EXPECT_FALSE(b.inproc);
  EXPECT_EQ(b.ifname, "vcan0");
  EXPECT_THROW(hil::parse_bus("socketcan:"), std::invalid_argument);
  EXPECT_THROW(hil::parse_bus("vcan0"), std::invalid_argument);
  EXPECT_THROW(hil::parse_bus(""), std::invalid_argument);
  try {
    hil::parse_bus("tcp:1");
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "--bus must be inproc or socketcan:<if>, got 'tcp:1'");
  }
}

TEST(TransportFactory, NodeSpecsPerTransport) {
  static const fsw_node_ops_t ops{};
  int state = 0;
  hil::NodeWanted w;
  w.name = "OBC";
  w.done_id = 0x7E1;
  w.hello_id = 0x7E9;
  w.ops = &ops;
  w.node = &state;
  w.fsw_name = "gro_obc_fsw";
  hil::RunnerArgs a;
  a.fsw_path = "/opt/x/gro_obc_fsw";
  const auto in = hil::node_specs(hil::parse_bus("inproc"), "inproc", a, {w});
  ASSERT_EQ(in.size(), 1u);
  EXPECT_EQ(in[0].name, "OBC");
  EXPECT_EQ(in[0].done_id, 0x7E1u);
  EXPECT_EQ(in[0].hello_id, 0x7E9u);
  EXPECT_EQ(in[0].ops, &ops);
  EXPECT_EQ(in[0].node, &state);
  EXPECT_TRUE(in[0].spawn_argv.empty());
  const auto sc = hil::node_specs(hil::parse_bus("socketcan:vcan0"), "socketcan:vcan0", a, {w});
  EXPECT_EQ(sc[0].ops, nullptr);
  EXPECT_EQ(sc[0].spawn_argv, (std::vector<std::string>{"/opt/x/gro_obc_fsw", "--bus", "socketcan:vcan0"}));
  a.spawn = false;
  EXPECT_TRUE(hil::node_specs(hil::parse_bus("socketcan:vcan0"), "socketcan:vcan0", a, {w})[0].spawn_argv.empty());
}

TEST(TransportFactory, FlightBinaryDefaultsToTheBuildsFswFolder) {
  hil::RunnerArgs a;
  const std::string p = hil::flight_binary(a, "hessi_fsw");  // <build>/fsw/hessi_fsw, <build> two above this binary
  EXPECT_EQ(p.substr(p.size() - 14), "/fsw/hessi_fsw");
}

TEST(TransportFactory, MakesAnInprocTransport) {
  hil::RunnerArgs a;
  const hil::TransportSetup t = hil::make_transport(a, 0x010, {});
  ASSERT_NE(t.transport, nullptr);
  EXPECT_EQ(t.inproc, t.transport.get());
  EXPECT_EQ(t.name, "inproc");
  EXPECT_TRUE(t.transport->is_inproc());
  a.bus = "can0";
  EXPECT_THROW(hil::make_transport(a, 0x010, {}), std::invalid_argument);
}

}  // namespace
