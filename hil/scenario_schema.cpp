// scenario_schema.cpp - see scenario_schema.hpp. valijson (Debian libvalijson-dev, header-only, fetched by ./pil into
// .cache/valijson) decides validity and where it fails; describe_schema_problem() words each failing node as
// tools/pil/scenario_schema.py's describe() does (keep the two in step).
#include "scenario_schema.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <set>
#include <stdexcept>

#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validation_results.hpp>
#include <valijson/validator.hpp>

#ifndef PIL_SCHEMA_DIR
#error "PIL_SCHEMA_DIR (the source tree's hil/scenarios/schema) must be defined by the build"
#endif

namespace hil {

namespace {

using nlohmann::json;

json load_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read schema " + path);
  try {
    return json::parse(in);
  } catch (const std::exception& e) {
    throw std::runtime_error("schema " + path + ": " + e.what());
  }
}

/// One instance path step: a key, or an array index.
struct Step {
  bool index = false;
  std::string key;
  std::size_t i = 0;
};

std::string render_path(const std::vector<Step>& path) {
  std::string out;
  for (const auto& s : path) {
    if (s.index) out += "[" + std::to_string(s.i) + "]";
    else out += (out.empty() ? "" : ".") + s.key;
  }
  return out;
}

std::string unit_of(const json& schema) {
  const std::string u = schema.contains("x-unit") && schema["x-unit"].is_string() ? schema["x-unit"].get<std::string>() : "";
  return u == "1" ? "" : u;
}

std::string with_unit(const std::string& text, const std::string& unit) { return unit.empty() ? text : text + " " + unit; }

bool has_range(const json& s) {
  return s.contains("minimum") || s.contains("exclusiveMinimum") || s.contains("maximum") || s.contains("exclusiveMaximum");
}

std::string range_of(const json& s) {
  std::string lo, hi;
  if (s.contains("exclusiveMinimum")) lo = "(" + py_number(s["exclusiveMinimum"]);
  else if (s.contains("minimum")) lo = "[" + py_number(s["minimum"]);
  else lo = "(-inf";
  if (s.contains("exclusiveMaximum")) hi = py_number(s["exclusiveMaximum"]) + ")";
  else if (s.contains("maximum")) hi = py_number(s["maximum"]) + "]";
  else hi = "inf)";
  return lo + ", " + hi;
}

std::string type_word(const std::string& t) {
  if (t == "number") return "a number";
  if (t == "integer") return "an integer";
  if (t == "boolean") return "true or false";
  if (t == "string") return "a string";
  if (t == "array") return "a list";
  if (t == "object") return "an object";
  return t;
}

bool is_type(const json& v, const std::string& t) {
  if (t == "boolean") return v.is_boolean();
  if (t == "integer") return v.is_number_integer();
  if (t == "number") return v.is_number();
  if (t == "string") return v.is_string();
  if (t == "array") return v.is_array();
  if (t == "object") return v.is_object();
  return v.is_null();
}

std::vector<std::string> types_of(const json& s) {
  std::vector<std::string> out;
  if (!s.contains("type")) return out;
  if (s["type"].is_string()) out.push_back(s["type"].get<std::string>());
  else
    for (const auto& t : s["type"]) out.push_back(t.get<std::string>());
  return out;
}

/// A value as Python's json.dumps(ensure_ascii=False, separators=(", ", ": ")) writes it, numbers as repr.
std::string fmt_value(const json& v) {
  if (v.is_number()) return py_number(v);
  if (v.is_array()) {
    std::string out = "[";
    for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + fmt_value(v[i]);
    return out + "]";
  }
  if (v.is_object()) {
    std::string out = "{";
    bool first = true;
    for (auto it = v.begin(); it != v.end(); ++it) {
      out += (first ? "" : ", ") + json(it.key()).dump(-1, ' ', false) + ": " + fmt_value(it.value());
      first = false;
    }
    return out + "}";
  }
  return v.dump(-1, ' ', false);
}

std::string alternative(const json& alt) {
  if (alt.contains("required")) {
    std::string out;
    for (const auto& k : alt["required"]) out += (out.empty() ? "" : " + ") + k.get<std::string>();
    return out;
  }
  if (alt.contains("type") && alt["type"].is_string()) return type_word(alt["type"].get<std::string>());
  return "?";
}

bool only_required_or_type(const json& alt) {
  if (!alt.is_object()) return false;
  for (auto it = alt.begin(); it != alt.end(); ++it)
    if (it.key() != "required" && it.key() != "type") return false;
  return true;
}

}  // namespace

std::string py_number(const json& v) {
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_number_unsigned()) return std::to_string(v.get<std::uint64_t>());
  if (v.is_number_integer()) return std::to_string(v.get<std::int64_t>());
  const double x = v.get<double>();
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  // shortest digits that read back as x, then Python's repr layout: fixed for 1e-4 <= |x| < 1e16, else d.ddde+XX
  char buf[64];
  int prec = 1;
  for (; prec <= 17; ++prec) {
    std::snprintf(buf, sizeof buf, "%.*e", prec - 1, x);
    if (std::strtod(buf, nullptr) == x) break;
  }
  std::string s(buf);
  const auto epos = s.find('e');
  std::string mant = s.substr(0, epos);
  const int exp = std::atoi(s.c_str() + epos + 1);
  const bool neg = mant[0] == '-';
  if (neg) mant = mant.substr(1);
  std::string digits;
  for (char c : mant)
    if (c != '.') digits += c;
  while (digits.size() > 1 && digits.back() == '0') digits.pop_back();
  std::string out;
  if (exp >= -4 && exp < 16) {
    if (exp < 0) {
      out = "0." + std::string(std::size_t(-exp - 1), '0') + digits;
    } else if (std::size_t(exp) + 1 >= digits.size()) {
      out = digits + std::string(std::size_t(exp) + 1 - digits.size(), '0') + ".0";
    } else {
      out = digits.substr(0, std::size_t(exp) + 1) + "." + digits.substr(std::size_t(exp) + 1);
    }
  } else {
    out = digits.substr(0, 1) + (digits.size() > 1 ? "." + digits.substr(1) : "");
    char e[16];
    std::snprintf(e, sizeof e, "e%c%02d", exp < 0 ? '-' : '+', std::abs(exp));
    out += e;
  }
  return (neg ? "-" : "") + out;
}

std::vector<std::string> describe_schema_problem(const json& schema, const json& value, const std::string& p) {
  std::vector<std::string> out;
  const std::string where_in = p.empty() ? "at the top level" : "in " + p;
  const std::vector<std::string> types = types_of(schema);
  const std::string unit = unit_of(schema);
  const bool ranged = has_range(schema);
  const std::string rng = ranged ? range_of(schema) : "";
  if (!types.empty() && std::none_of(types.begin(), types.end(), [&](const std::string& t) { return is_type(value, t); })) {
    std::string what;
    if (schema.contains("x-allowed")) {
      what = schema["x-allowed"].get<std::string>();
    } else {
      for (std::size_t i = 0; i < types.size(); ++i) what += (i ? " or " : "") + type_word(types[i]);
      const bool numeric = std::any_of(types.begin(), types.end(),
                                       [](const std::string& t) { return t == "number" || t == "integer"; });
      if (ranged && numeric) what = with_unit(what + " in " + rng, unit);
      else if (!unit.empty()) what += " (" + unit + ")";
    }
    out.push_back(p + " = " + fmt_value(value) + " must be " + what);
    return out;
  }
  if (schema.contains("enum") && std::find(schema["enum"].begin(), schema["enum"].end(), value) == schema["enum"].end()) {
    const json& allowed = schema["enum"];
    std::string what;
    if (allowed.size() == 1) {
      what = fmt_value(allowed[0]);
    } else {
      what = "one of ";
      for (std::size_t i = 0; i < allowed.size(); ++i) what += (i ? ", " : "") + fmt_value(allowed[i]);
    }
    out.push_back(p + " = " + fmt_value(value) + " must be " + what);
  }
  if (value.is_string() && schema.contains("pattern")) {
    const std::string pat = schema["pattern"].get<std::string>();
    if (!std::regex_search(value.get<std::string>(), std::regex(pat, std::regex::ECMAScript)))
      out.push_back(p + " = " + fmt_value(value) + " must be " +
                    (schema.contains("x-allowed") ? schema["x-allowed"].get<std::string>()
                                                  : "a string matching /" + pat + "/"));
  }
  if (value.is_number() && ranged) {
    const double x = value.get<double>();
    const bool bad = (schema.contains("minimum") && x < schema["minimum"].get<double>()) ||
                     (schema.contains("exclusiveMinimum") && x <= schema["exclusiveMinimum"].get<double>()) ||
                     (schema.contains("maximum") && x > schema["maximum"].get<double>()) ||
                     (schema.contains("exclusiveMaximum") && x >= schema["exclusiveMaximum"].get<double>());
    if (bad) out.push_back(with_unit(p + " = " + fmt_value(value), unit) + " is out of range " + with_unit(rng, unit));
  }
  if (value.is_array()) {
    const bool has_lo = schema.contains("minItems"), has_hi = schema.contains("maxItems");
    const std::size_t lo = has_lo ? schema["minItems"].get<std::size_t>() : 0;
    const std::size_t hi = has_hi ? schema["maxItems"].get<std::size_t>() : 0;
    if ((has_lo && value.size() < lo) || (has_hi && value.size() > hi)) {
      std::string want;
      if (has_lo && has_hi && lo == hi) want = std::to_string(lo);
      else if (has_lo && has_hi) want = std::to_string(lo) + " to " + std::to_string(hi);
      else if (has_hi) want = "at most " + std::to_string(hi);
      else want = "at least " + std::to_string(lo);
      out.push_back(p + " has " + std::to_string(value.size()) + " entries, must have " + want);
    }
    if (schema.value("uniqueItems", false)) {
      std::set<std::string> seen;
      for (const auto& x : value) seen.insert(x.dump());
      if (seen.size() != value.size()) out.push_back(p + " has repeated entries");
    }
  }
  if (value.is_object()) {
    const json props = schema.value("properties", json::object());
    if (schema.contains("additionalProperties") && schema["additionalProperties"].is_boolean() &&
        !schema["additionalProperties"].get<bool>()) {
      std::string allowed;
      for (auto it = props.begin(); it != props.end(); ++it) allowed += (allowed.empty() ? "" : ", ") + it.key();
      for (auto it = value.begin(); it != value.end(); ++it)
        if (!props.contains(it.key()))
          out.push_back("unknown key '" + it.key() + "' " + where_in + " (allowed: " + allowed + ")");
    }
    for (const auto& k : schema.value("required", json::array()))
      if (!value.contains(k.get<std::string>())) out.push_back("missing key '" + k.get<std::string>() + "' " + where_in);
    for (const char* kind : {"anyOf", "oneOf"}) {
      if (!schema.contains(kind)) continue;
      const json& alts = schema[kind];
      if (!std::all_of(alts.begin(), alts.end(), only_required_or_type)) continue;
      const bool exactly = std::string(kind) == "oneOf";
      int n = 0;
      for (const auto& a : alts) {
        bool ok = !a.contains("type") || is_type(value, a["type"].get<std::string>());
        for (const auto& k : a.value("required", json::array())) ok = ok && value.contains(k.get<std::string>());
        n += ok ? 1 : 0;
      }
      if (n == 0 || (exactly && n > 1)) {
        std::string names;
        for (const auto& a : alts)
          if (a.contains("required")) names += (names.empty() ? "" : ", ") + alternative(a);
        out.push_back((p.empty() ? std::string("the scenario") : p) + " needs " + (exactly ? "exactly one" : "one") +
                      " of " + names + (n > 1 ? " (it has " + std::to_string(n) + ")" : ""));
      }
    }
  }
  return out;
}

// ------------------------------------------------------------------------------------------------ ScenarioSchema

struct ScenarioSchema::Impl {
  std::string dir;
  std::map<std::string, json> docs;  ///< file name -> parsed schema (the root and every $ref'd file)
  std::string root_name;
  valijson::Schema schema;

  const json& doc(const std::string& name) {
    auto it = docs.find(name);
    if (it == docs.end()) it = docs.emplace(name, load_json(dir + "/" + name)).first;
    return it->second;
  }

  /// Follows $ref (within `file`, or into another file of the folder); returns the target and updates `file`.
  const json* resolve(const json* node, std::string& file) {
    for (int guard = 0; guard < 32 && node->is_object() && node->contains("$ref"); ++guard) {
      const std::string ref = (*node)["$ref"].get<std::string>();
      const auto hash = ref.find('#');
      const std::string target = hash == std::string::npos ? ref : ref.substr(0, hash);
      const std::string pointer = hash == std::string::npos ? "" : ref.substr(hash + 1);
      if (!target.empty()) file = target;
      node = &doc(file);
      if (!pointer.empty()) node = &node->at(json::json_pointer(pointer));
    }
    return node;
  }

  /// The subschema that governs the instance node at `path` (nullptr when the walk leaves the schema).
  const json* at(const std::vector<Step>& path) {
    std::string file = root_name;
    const json* s = resolve(&doc(file), file);
    for (const auto& step : path) {
      if (!s->is_object()) return nullptr;
      if (step.index) {
        if (!s->contains("items")) return nullptr;
        const json& items = (*s)["items"];
        if (items.is_array()) {
          if (step.i >= items.size()) return nullptr;
          s = &items[step.i];
        } else {
          s = &items;
        }
      } else if (s->contains("properties") && (*s)["properties"].contains(step.key)) {
        s = &(*s)["properties"][step.key];
      } else if (s->contains("additionalProperties") && (*s)["additionalProperties"].is_object()) {
        s = &(*s)["additionalProperties"];
      } else {
        return nullptr;
      }
      s = resolve(s, file);
    }
    return s;
  }
};

ScenarioSchema::ScenarioSchema(const std::string& dir, const std::string& spacecraft) : impl_(std::make_unique<Impl>()) {
  impl_->dir = dir;
  impl_->root_name = spacecraft + ".schema.json";
  const json& root = impl_->doc(impl_->root_name);
  valijson::SchemaParser parser(valijson::SchemaParser::kDraft7);
  valijson::adapters::NlohmannJsonAdapter adapter(root);
  Impl* impl = impl_.get();
  try {
    parser.populateSchema(
        adapter, impl_->schema,
        [impl](const std::string& uri) -> const json* { return new json(impl->doc(uri.substr(0, uri.find('#')))); },
        [](const json* d) { delete d; });
  } catch (const std::exception& e) {
    throw std::runtime_error("schema " + dir + "/" + impl_->root_name + ": " + e.what());
  }
}

ScenarioSchema::~ScenarioSchema() = default;

std::vector<std::string> ScenarioSchema::problems(const json& sc) const {
  valijson::Validator validator(valijson::Validator::kStrongTypes);
  valijson::ValidationResults results;
  valijson::adapters::NlohmannJsonAdapter target(sc);
  if (validator.validate(impl_->schema, target, &results)) return {};
  // every instance path valijson names, in path order (a failing node and the parents it makes fail)
  std::vector<std::vector<Step>> paths;
  std::vector<std::string> fallbacks;
  std::set<std::string> seen_paths;
  for (const auto& err : results) {
    std::vector<Step> path;
    const json* node = &sc;
    for (const auto& c : err.context) {
      if (c == "<root>" || c.size() < 2) continue;
      const std::string key = c.substr(1, c.size() - 2);  // "[orbit]", "[0]"
      Step s;
      if (node && node->is_array() && !key.empty() && key.find_first_not_of("0123456789") == std::string::npos) {
        s.index = true;
        s.i = std::stoul(key);
        node = s.i < node->size() ? &(*node)[s.i] : nullptr;
      } else {
        s.key = key;
        node = node && node->is_object() && node->contains(key) ? &(*node)[key] : nullptr;
      }
      path.push_back(s);
    }
    const std::string rendered = render_path(path);
    if (seen_paths.insert(rendered).second) paths.push_back(path);
    fallbacks.push_back((rendered.empty() ? std::string("the scenario") : rendered) + ": " + err.description);
  }
  std::sort(paths.begin(), paths.end(), [](const std::vector<Step>& a, const std::vector<Step>& b) {
    return render_path(a) < render_path(b);
  });
  std::vector<std::string> out;
  std::set<std::string> seen;
  for (const auto& path : paths) {
    const json* node = &sc;
    for (const auto& s : path) {
      if (!node) break;
      if (s.index) node = node->is_array() && s.i < node->size() ? &(*node)[s.i] : nullptr;
      else node = node->is_object() && node->contains(s.key) ? &(*node)[s.key] : nullptr;
    }
    const json* sub = impl_->at(path);
    if (!node || !sub) continue;
    for (const auto& m : describe_schema_problem(*sub, *node, render_path(path)))
      if (seen.insert(m).second) out.push_back(m);
  }
  if (out.empty()) out = fallbacks;  // a failure the wording does not cover: valijson's own words
  return out;
}

std::string scenario_schema_dir() {
  if (const char* d = std::getenv("PIL_SCHEMA_DIR"); d && *d) return d;
  return PIL_SCHEMA_DIR;
}

int check_scenario_schema(const char* prog, const std::string& path, const json& sc, const std::string& spacecraft) {
  const std::string file = path.substr(path.find_last_of('/') == std::string::npos ? 0 : path.find_last_of('/') + 1);
  std::vector<std::string> probs;
  try {
    const ScenarioSchema schema(scenario_schema_dir(), spacecraft);
    probs = schema.problems(sc);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", prog, e.what());
    return 2;
  }
  for (const auto& m : probs) std::fprintf(stderr, "%s: scenario %s: %s\n", prog, file.c_str(), m.c_str());
  return probs.empty() ? -1 : 2;
}

}  // namespace hil
