// scenario_schema.hpp - a scenario checked against its JSON Schema (hil/scenarios/schema/<spacecraft>.schema.json,
// draft-07, $refs into common.schema.json) with valijson, before the runner reads it. ./pil checks the user's file
// with the Python jsonschema package first (tools/pil/scenario_schema.py); the runners check the resolved copy they
// are given, so that a scenario run directly fails the same way: the key's path, what is wrong, the allowed range
// and the unit, e.g. "orbit.altitude_km = -50 km is out of range [100, 100000] km". Both word every message alike.
#pragma once

#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace hil {

/// The schema folder: $PIL_SCHEMA_DIR if set, else the source tree's hil/scenarios/schema (compiled in).
std::string scenario_schema_dir();

class ScenarioSchema {
 public:
  /// Loads <dir>/<spacecraft>.schema.json and the files it refers to; throws std::runtime_error when it cannot.
  ScenarioSchema(const std::string& dir, const std::string& spacecraft);
  ~ScenarioSchema();
  ScenarioSchema(const ScenarioSchema&) = delete;
  ScenarioSchema& operator=(const ScenarioSchema&) = delete;

  /// Every problem of `sc`, one message each, in path order; empty when it validates.
  std::vector<std::string> problems(const nlohmann::json& sc) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// What is wrong with `value` directly at `path` (rendered, e.g. "orbit.altitude_km") under its subschema
/// `schema`: the messages ./pil would give (empty when nothing is wrong at this node itself).
std::vector<std::string> describe_schema_problem(const nlohmann::json& schema, const nlohmann::json& value,
                                                 const std::string& path);

/// A number as Python's repr writes it (1, 1.5, 1e-05, 1e+16), for messages both sides word alike.
std::string py_number(const nlohmann::json& v);

/// Checks the scenario the runner `prog` was given (path for messages) against the schema of its spacecraft
/// (`spacecraft`, e.g. "gro"). Returns -1 when it validates, else 2 after one line per problem on stderr:
/// "<prog>: scenario <file>: <problem>".
int check_scenario_schema(const char* prog, const std::string& path, const nlohmann::json& sc,
                          const std::string& spacecraft);

}  // namespace hil
