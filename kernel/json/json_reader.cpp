#include "kernel/json/json_reader.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "kernel/common/input_error.hpp"

namespace demcal {

using nlohmann::json;

std::string json_type_name(const json& j) {
  if (j.is_number()) return "a number (" + j.dump() + ")";
  if (j.is_string()) return "a string (" + j.dump() + ")";
  if (j.is_boolean()) return std::string("a boolean (") + (j.get<bool>() ? "true" : "false") + ")";
  if (j.is_null()) return "null";
  if (j.is_array()) return "an array";
  return "an object";
}

json JsonReader::parse_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open file: " + std::strerror(errno));
  std::stringstream buffer;
  buffer << in.rdbuf();
  try {
    return json::parse(buffer.str());
  } catch (const json::parse_error& e) {
    // nlohmann's message carries the line and column: "syntax error while parsing ... at line 3, column 7".
    throw InputError(path + ": malformed JSON: " + e.what());
  } catch (const json::out_of_range& e) {
    // A number beyond the range of a double (1e400): "number overflow parsing '1e400'".
    throw InputError(path + ": malformed JSON: " + e.what());
  }
}

void JsonReader::error(const std::string& path, const std::string& what) {
  errors_.push_back(input_message(file_, path, what));
}

void JsonReader::throw_if_errors() const {
  if (errors_.empty()) return;
  std::string all;
  for (const auto& e : errors_) {
    if (!all.empty()) all += "\n";
    all += e;
  }
  throw InputError(all);
}

std::optional<double> JsonReader::number(const json& obj, const std::string& path, const std::string& key,
                                         std::optional<double> fallback, bool required) {
  const std::string at = path + "/" + key;
  if (!obj.is_object() || !obj.contains(key)) {
    if (!fallback && required) error(at, "missing; expected a number");
    return fallback;
  }
  const json& v = obj.at(key);
  if (!v.is_number()) {
    error(at, "expected a number, got " + json_type_name(v));
    return fallback;
  }
  // Parsed files cannot hold one, but a scene patched in memory (a study's parameter values) can.
  if (!std::isfinite(v.get<double>())) {
    std::ostringstream o;
    o << "expected a finite number, got " << v.get<double>();
    error(at, o.str());
    return fallback;
  }
  return v.get<double>();
}

double JsonReader::positive(const json& obj, const std::string& path, const std::string& key,
                            std::optional<double> fallback) {
  const auto v = number(obj, path, key, fallback);
  if (!v) return 1.0;
  if (!(*v > 0.0)) {
    std::ostringstream o;
    o << "must be > 0, got " << *v;
    error(path + "/" + key, o.str());
    return fallback.value_or(1.0);
  }
  return *v;
}

double JsonReader::in_range(const json& obj, const std::string& path, const std::string& key, double lo, double hi,
                            bool lo_open, bool hi_open, std::optional<double> fallback) {
  const auto v = number(obj, path, key, fallback);
  if (!v) return lo;
  // An end at or beyond +-kUnbounded is no end: it says "any finite number" (number() refused the rest)
  // and the message gives the one end there is ("must be >= 0"), not the sentinel.
  const bool lo_bound = lo > -kUnbounded, hi_bound = hi < kUnbounded;
  const bool below = lo_bound && (lo_open ? !(*v > lo) : !(*v >= lo));
  const bool above = hi_bound && (hi_open ? !(*v < hi) : !(*v <= hi));
  if (below || above) {
    std::ostringstream o;
    if (lo_bound && hi_bound)
      o << "must be in " << (lo_open ? "(" : "[") << lo << ", " << hi << (hi_open ? ")" : "]");
    else if (lo_bound)
      o << "must be " << (lo_open ? "> " : ">= ") << lo;
    else
      o << "must be " << (hi_open ? "< " : "<= ") << hi;
    o << ", got " << *v;
    error(path + "/" + key, o.str());
    return fallback.value_or(lo);
  }
  return *v;
}

std::optional<std::string> JsonReader::string(const json& obj, const std::string& path, const std::string& key,
                                              std::optional<std::string> fallback) {
  const std::string at = path + "/" + key;
  if (!obj.is_object() || !obj.contains(key)) {
    if (!fallback) error(at, "missing; expected a string");
    return fallback;
  }
  const json& v = obj.at(key);
  if (!v.is_string()) {
    error(at, "expected a string, got " + json_type_name(v));
    return fallback;
  }
  return v.get<std::string>();
}

Vec3 JsonReader::vec3(const json& obj, const std::string& path, const std::string& key, std::optional<Vec3> fallback) {
  const std::string at = path + "/" + key;
  if (!obj.is_object() || !obj.contains(key)) {
    if (!fallback) error(at, "missing; expected [x, y, z]");
    return fallback.value_or(Vec3::Zero());
  }
  const json& v = obj.at(key);
  if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number()) {
    error(at, "expected [x, y, z] (three numbers), got " + (v.is_array() ? v.dump() : json_type_name(v)));
    return fallback.value_or(Vec3::Zero());
  }
  return Vec3(v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
}

bool JsonReader::boolean(const json& obj, const std::string& path, const std::string& key, bool fallback) {
  if (!obj.is_object() || !obj.contains(key)) return fallback;
  const json& v = obj.at(key);
  if (!v.is_boolean()) {
    error(path + "/" + key, "expected true or false, got " + json_type_name(v));
    return fallback;
  }
  return v.get<bool>();
}

const json* JsonReader::member(const json& obj, const std::string& path, const std::string& key, json::value_t type,
                               bool required) {
  const std::string at = path + "/" + key;
  const std::string expected = type == json::value_t::array ? "an array" : "an object";
  if (!obj.is_object() || !obj.contains(key)) {
    if (required) error(at, "missing; expected " + expected);
    return nullptr;
  }
  const json& v = obj.at(key);
  if (v.type() != type) {
    error(at, "expected " + expected + ", got " + json_type_name(v));
    return nullptr;
  }
  return &v;
}

void JsonReader::known_keys(const json& obj, const std::string& path, const std::vector<std::string>& known) {
  if (!obj.is_object()) return;
  for (const auto& [key, value] : obj.items()) {
    if (key.starts_with("_") || key == "comment") continue;  // "_about", "comment": notes for people
    bool found = false;
    for (const auto& k : known) found = found || k == key;
    if (found) continue;
    std::string list;
    for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
    error(path + "/" + key, "unknown key '" + key + "'; known: " + list);
  }
}

const json& JsonReader::object_or_empty(const json& obj, const std::string& path, const std::string& key) {
  static const json empty = json::object();
  const json* found = member(obj, path, key, json::value_t::object, false);
  return found ? *found : empty;
}

}  // namespace demcal
