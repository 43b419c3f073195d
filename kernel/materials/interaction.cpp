#include "kernel/materials/interaction.hpp"

#include <stdexcept>
#include <string>

namespace demcal {

double Interaction::operator[](const ModelParameter& p) const {
  if (const auto v = given(p)) return *v;
  if (!p.fallback) throw std::logic_error("interaction parameter '" + std::string(p.key) + "' has no default");
  return *p.fallback;
}

std::optional<double> Interaction::given(const ModelParameter& p) const {
  for (const auto& [key, value] : values_)
    if (key == p.key) return value;
  return std::nullopt;
}

Interaction& Interaction::set(const ModelParameter& p, double value) {
  for (auto& [key, v] : values_)
    if (key == p.key) {
      v = value;
      return *this;
    }
  values_.emplace_back(p.key, value);
  return *this;
}

}  // namespace demcal
