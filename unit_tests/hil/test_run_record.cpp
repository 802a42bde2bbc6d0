// test_run_record.cpp - hil/run_record.cpp: run.json's numbers keep the printf rounding the record always had.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "run_record.hpp"

namespace {

TEST(RunRecord, NumbersRoundAsPrintf) {
  EXPECT_EQ(hil::rec_fixed(600.0, 6).dump(), "600.0");
  EXPECT_EQ(hil::rec_fixed(1.23456789, 3).dump(), "1.235");
  EXPECT_EQ(hil::rec_sig(0.0, 10).dump(), "0");          // %g writes 0: an integer, as before
  EXPECT_EQ(hil::rec_sig(2.0, 6).dump(), "2");
  EXPECT_EQ(hil::rec_sig(1.0 / 3.0, 10).dump(), "0.3333333333");
  EXPECT_EQ(hil::rec_sig(-45.0, 12).dump(), "-45");
  EXPECT_EQ(hil::rec_sig(6828.137, 12).dump(), "6828.137");
  EXPECT_EQ(hil::rec_sig(1.5e-7, 10).dump(), "1.5e-07");
  EXPECT_TRUE(hil::rec_sig(std::nan(""), 10).is_null());
  EXPECT_TRUE(hil::rec_fixed(std::numeric_limits<double>::infinity(), 3).is_null());
}

TEST(RunRecord, CommonKeysInOrder) {
  hil::RunConfig c;
  c.scenario = "x";
  c.seed = 3;
  c.tick_us = 125000;
  c.dead_ticks = 8;
  c.bus_log_full_until_us = 2500000;
  hil::RunResult r;
  r.ticks = 80;
  r.sim_seconds = 10.0;
  r.wall_seconds = 0.25;
  hil::NodeResult n;
  n.name = "ACS";
  n.dead = true;
  n.dead_at_tick = 16;
  r.nodes.push_back(n);
  const hil::RunRecord j = hil::run_record(c, r, "inproc");
  std::vector<std::string> keys;
  for (auto it = j.begin(); it != j.end(); ++it) keys.push_back(it.key());
  EXPECT_EQ(keys, (std::vector<std::string>{"scenario", "seed", "transport", "sim_seconds", "wall_seconds", "ticks",
                                            "tick_us", "frames_logged", "speed", "overruns", "bus_log_every_ticks",
                                            "bus_log_full_until_s", "dead_ticks", "handshake_ok", "nodes"}));
  EXPECT_EQ(j["sim_seconds"].get<double>(), 10.0);
  EXPECT_EQ(j["bus_log_full_until_s"].get<double>(), 2.5);
  EXPECT_EQ(j["nodes"][0]["dead_at_s"].get<double>(), 2.0);  // 16 ticks of 125 ms
  EXPECT_EQ(j["nodes"][0]["name"], "ACS");
  EXPECT_TRUE(j["nodes"][0]["dead"].get<bool>());
}

}  // namespace
