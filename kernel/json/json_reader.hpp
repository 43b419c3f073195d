#pragma once
// Reading user JSON with errors that name the file, the JSON pointer, what was expected and what was
// found. Errors are collected, so one run reports every mistake in a file at once.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "kernel/common/vec.hpp"

namespace demcal {

// An end of an in_range() range at or beyond this magnitude is open-ended: ranges declared as [0, 1e300)
// mean "at least 0", and the message says so.
inline constexpr double kUnbounded = 1e300;

class JsonReader {
 public:
  explicit JsonReader(std::string file) : file_(std::move(file)) {}

  // Parses a whole file; throws InputError when it cannot be read or is not JSON.
  static nlohmann::json parse_file(const std::string& path);

  void error(const std::string& path, const std::string& what);
  bool ok() const { return errors_.empty(); }
  // Throws one InputError listing every collected error, one per line.
  void throw_if_errors() const;
  const std::string& file() const { return file_; }

  // Typed getters: `path` is the JSON pointer of `key` inside `obj` ("/particles/3" + "/radius").
  // Missing required keys, wrong types and non-finite numbers are recorded; the fallback is returned so
  // reading goes on.
  std::optional<double> number(const nlohmann::json& obj, const std::string& path, const std::string& key,
                               std::optional<double> fallback = std::nullopt, bool required = true);
  double positive(const nlohmann::json& obj, const std::string& path, const std::string& key,
                  std::optional<double> fallback = std::nullopt);
  double in_range(const nlohmann::json& obj, const std::string& path, const std::string& key, double lo,
                  double hi, bool lo_open, bool hi_open, std::optional<double> fallback = std::nullopt);
  std::optional<std::string> string(const nlohmann::json& obj, const std::string& path, const std::string& key,
                                    std::optional<std::string> fallback = std::nullopt);
  Vec3 vec3(const nlohmann::json& obj, const std::string& path, const std::string& key,
            std::optional<Vec3> fallback = std::nullopt);
  bool boolean(const nlohmann::json& obj, const std::string& path, const std::string& key, bool fallback);
  // An object or array member, or nullptr (recording an error when required or of the wrong type).
  const nlohmann::json* member(const nlohmann::json& obj, const std::string& path, const std::string& key,
                               nlohmann::json::value_t type, bool required);
  // The optional object obj[key] (type-checked as member() does), or an empty object when it is
  // absent or of the wrong type, so its keys can be read with their defaults either way.
  const nlohmann::json& object_or_empty(const nlohmann::json& obj, const std::string& path, const std::string& key);
  // Keys of `obj` not in `known` are errors ("unknown key 'radus'; known: ..."): typos must not pass.
  void known_keys(const nlohmann::json& obj, const std::string& path, const std::vector<std::string>& known);

 private:
  std::string file_;
  std::vector<std::string> errors_;
};

std::string json_type_name(const nlohmann::json& j);

}  // namespace demcal
