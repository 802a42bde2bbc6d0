// scenario_json.hpp - typed reads of scenario keys that name the key's path when the value is wrong (shared by
// hil/gro_scenario.cpp and hil/hessi_scenario.cpp). Every helper throws std::runtime_error("scenario: <path> ...").
//
// The scenario schema (hil/scenarios/schema/, checked before a run) rejects the same inputs first; these checks
// keep the scenario-to-config functions safe on their own (unit tests call them without the schema).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace hil::scenario {

using json = nlohmann::json;

/// "where.key" (or "key" at the top level, where = "").
inline std::string path(const std::string& where, const std::string& key) {
  return where.empty() ? key : where + "." + key;
}

inline std::string index_path(const std::string& where, std::size_t i) {
  return where + "[" + std::to_string(i) + "]";
}

/// Every key of `obj` must be in `allowed`; `where` names the object ("" = the top level).
inline void check_keys(const json& obj, const std::string& where, const std::set<std::string>& allowed) {
  const std::string name = where.empty() ? "the scenario" : where;
  if (!obj.is_object()) throw std::runtime_error("scenario: " + name + " must be an object");
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    if (!allowed.count(it.key())) {
      std::string known;
      for (const auto& k : allowed) known += (known.empty() ? "" : ", ") + k;
      throw std::runtime_error("scenario: unknown key '" + it.key() + "' in " + name + " (known: " + known + ")");
    }
  }
}

/// An array of exactly n numbers.
inline std::vector<double> vec(const json& j, const std::string& what, std::size_t n) {
  if (!j.is_array() || j.size() != n)
    throw std::runtime_error("scenario: " + what + " must be an array of " + std::to_string(n) + " numbers");
  std::vector<double> v;
  for (const auto& x : j) {
    if (!x.is_number()) throw std::runtime_error("scenario: " + what + " must hold numbers");
    v.push_back(x.get<double>());
  }
  return v;
}

/// obj[key] as a number (dflt when absent).
inline double num(const json& obj, const char* key, double dflt, const std::string& where) {
  if (!obj.contains(key)) return dflt;
  if (!obj[key].is_number()) throw std::runtime_error("scenario: " + path(where, key) + " must be a number");
  return obj[key].get<double>();
}

/// obj[key] converted as nlohmann's value<T>() converts a number (dflt when absent); the key must hold a number.
template <class T>
T number_as(const json& obj, const char* key, T dflt, const std::string& where) {
  if (!obj.contains(key)) return dflt;
  if (!obj[key].is_number()) throw std::runtime_error("scenario: " + path(where, key) + " must be a number");
  return obj[key].get<T>();
}

inline bool flag(const json& obj, const char* key, bool dflt, const std::string& where) {
  if (!obj.contains(key)) return dflt;
  if (!obj[key].is_boolean())
    throw std::runtime_error("scenario: " + path(where, key) + " must be true or false");
  return obj[key].get<bool>();
}

inline std::string str(const json& obj, const char* key, const std::string& dflt, const std::string& where) {
  if (!obj.contains(key)) return dflt;
  if (!obj[key].is_string()) throw std::runtime_error("scenario: " + path(where, key) + " must be a string");
  return obj[key].get<std::string>();
}

/// obj[key] when it is an object (an empty object when absent).
inline json object(const json& obj, const char* key, const std::string& where) {
  if (!obj.contains(key)) return json::object();
  if (!obj[key].is_object()) throw std::runtime_error("scenario: " + path(where, key) + " must be an object");
  return obj[key];
}

/// obj[key] when it is an array (an empty array when absent).
inline json array(const json& obj, const char* key, const std::string& where) {
  if (!obj.contains(key)) return json::array();
  if (!obj[key].is_array()) throw std::runtime_error("scenario: " + path(where, key) + " must be a list");
  return obj[key];
}

/// [w, x, y, z], normalised; a zero quaternion is an error.
inline Eigen::Quaterniond quat(const json& j, const std::string& what) {
  const auto q = vec(j, what + " [w, x, y, z]", 4);
  Eigen::Quaterniond r(q[0], q[1], q[2], q[3]);
  if (!(r.norm() > 1e-9)) throw std::runtime_error("scenario: " + what + " is a zero quaternion");
  return r.normalized();
}

}  // namespace hil::scenario
