#pragma once
// What a user states about a pair of materials: the values of the contact sub-models' parameters, by
// JSON key. Each sub-model declares the parameters it reads, with unit, default and allowed range, in
// its own header (kernel/contact/<slot>/<model>.hpp, kParameters); the parameters several models share
// are in kernel/contact/parameters.hpp. Scene readers parse an interaction block generically from those
// declarations, so adding a model adds no field here. SI units.
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

namespace demcal {

// The values a parameter accepts: lo..hi, each end open or closed; or any positive number.
struct Range {
  double lo = 0.0, hi = 0.0;
  bool lo_open = false, hi_open = false;
  bool positive = false;  // > 0 (reported as "must be positive")
};
constexpr Range positive() { return {0.0, 0.0, true, false, true}; }
constexpr Range at_least_zero(double hi = 1e300) { return {0.0, hi, false, true, false}; }  // [0, hi)

// One parameter of the interaction block.
struct ModelParameter {
  std::string_view key;             // JSON key on the interaction
  std::string_view unit;            // SI unit, "-" when dimensionless
  std::optional<double> fallback;   // the value when the key is absent; none: see `when_absent`
  std::string_view when_absent;     // what absence means for a parameter without a fallback
  Range range;
  std::string_view description;
};

class Interaction {
 public:
  // The value given for `p`, or its fallback. Throws std::logic_error for a parameter without a
  // fallback that was not given: read those with given().
  double operator[](const ModelParameter& p) const;
  // The value given for `p`, or nullopt.
  std::optional<double> given(const ModelParameter& p) const;
  Interaction& set(const ModelParameter& p, double value);

 private:
  std::vector<std::pair<std::string_view, double>> values_;  // (key, value), a handful per pair
};

}  // namespace demcal
