// test_scenario_schema.cpp - hil/scenario_schema.cpp: the runners' valijson check of a scenario against
// hil/scenarios/schema/. The bad files and what their messages must say (written by hand) are the table that
// tools/tests/test_scenario_schema.py checks the Python side against: tools/tests/data/bad_scenarios/expected.json.
#include <gtest/gtest.h>

#include <dirent.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenario_schema.hpp"

namespace {

using nlohmann::json;

const std::string kSchemaDir = std::string(PIL_SOURCE_DIR) + "/hil/scenarios/schema";
const std::string kBadDir = std::string(PIL_SOURCE_DIR) + "/tools/tests/data/bad_scenarios";
const std::string kScenarioDir = std::string(PIL_SOURCE_DIR) + "/hil/scenarios";

json read(const std::string& path) {
  std::ifstream in(path);
  return json::parse(in);
}

std::string joined(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += s + "\n";
  return out;
}

std::vector<std::string> problems(const json& sc) {
  const hil::ScenarioSchema schema(kSchemaDir, sc.value("spacecraft", std::string("hessi")));
  return schema.problems(sc);
}

TEST(ScenarioSchema, EveryCommittedScenarioValidates) {
  DIR* d = opendir(kScenarioDir.c_str());
  ASSERT_NE(d, nullptr);
  int n = 0;
  while (const dirent* e = readdir(d)) {
    const std::string name = e->d_name;
    if (name.size() < 6 || name.substr(name.size() - 5) != ".json") continue;
    ++n;
    EXPECT_EQ(joined(problems(read(kScenarioDir + "/" + name))), "") << name;
  }
  closedir(d);
  EXPECT_GE(n, 20);
}

TEST(ScenarioSchema, BadFilesFailWithPathRangeAndUnit) {
  const json expected = read(kBadDir + "/expected.json");
  int n = 0;
  for (auto it = expected.begin(); it != expected.end(); ++it) {
    if (it.key()[0] == '_') continue;
    ++n;
    const std::string text = joined(problems(read(kBadDir + "/" + it.key())));
    EXPECT_FALSE(text.empty()) << it.key() << " validated";
    for (const auto& want : it.value())
      EXPECT_NE(text.find(want.get<std::string>()), std::string::npos) << it.key() << ": '" << want << "' not in\n" << text;
  }
  EXPECT_GE(n, 10);
}

TEST(ScenarioSchema, TheIssueExamples) {
  EXPECT_EQ(joined(problems(json::parse(R"({"orbit": {"altitude_km": -50}})"))),
            "orbit.altitude_km = -50 km is out of range [100, 100000] km\n");
  EXPECT_EQ(joined(problems(json::parse(R"({"duration_s": "600"})"))),
            "duration_s = \"600\" must be a number in (0, 10000000] s\n");
  EXPECT_EQ(joined(problems(json::parse(R"({"spacecraft": "gro", "orbit": {"inclination_deg": 190.5}})"))),
            "orbit.inclination_deg = 190.5 deg is out of range [0, 180] deg\n");
  EXPECT_EQ(joined(problems(json::parse(R"({"spacecraft": "gro", "dds": {"truth_rate_hz": 0}})"))),
            "dds.truth_rate_hz = 0 Hz is out of range (0, 1000] Hz\n");
  const std::string unknown = joined(problems(json::parse(R"({"orbit": {"altitud_km": 600}})")));
  EXPECT_EQ(unknown, "unknown key 'altitud_km' in orbit (allowed: altitude_km, arg_lat_deg, earth_angle_deg, "
                     "inclination_deg, raan_deg)\n");
}

TEST(ScenarioSchema, SeveralProblemsInPathOrder) {
  const auto p = problems(json::parse(R"({"spacecraft": "gro", "tick_us": 5, "duration_s": 0,
                                          "orbit": {"e": -0.1, "j2": "yes"}})"));
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p[0], "duration_s = 0 s is out of range (0, 10000000] s");
  EXPECT_EQ(p[1], "orbit.e = -0.1 is out of range [0, 1)");
  EXPECT_EQ(p[2], "orbit.j2 = \"yes\" must be true or false");
  EXPECT_EQ(p[3], "tick_us = 5 us is out of range [1000, 1000000] us");
}

TEST(ScenarioSchema, NumbersAsPythonReprs) {
  EXPECT_EQ(hil::py_number(json(-50)), "-50");
  EXPECT_EQ(hil::py_number(json(1.0)), "1.0");
  EXPECT_EQ(hil::py_number(json(0.5)), "0.5");
  EXPECT_EQ(hil::py_number(json(1e-05)), "1e-05");
  EXPECT_EQ(hil::py_number(json(0.0001)), "0.0001");
  EXPECT_EQ(hil::py_number(json(1e16)), "1e+16");
  EXPECT_EQ(hil::py_number(json(123456.75)), "123456.75");
  EXPECT_EQ(hil::py_number(json(6478.137)), "6478.137");
  EXPECT_EQ(hil::py_number(json(-2.5e-7)), "-2.5e-07");
  EXPECT_EQ(hil::py_number(json(1e30)), "1e+30");
}

TEST(ScenarioSchema, MissingSchemaFolderThrows) {
  EXPECT_THROW(hil::ScenarioSchema("/nonexistent", "hessi"), std::runtime_error);
}

}  // namespace
