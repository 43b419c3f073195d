#include "kernel/materials/material.hpp"

#include <stdexcept>

namespace demcal {

PairProperties make_pair_properties(const Material& a, const Material& b, const Interaction& i, int dimension) {
  PairProperties p{a, b, i};
  p.dimension = dimension;
  p.e_star = 1.0 / ((1.0 - a.poisson * a.poisson) / a.young + (1.0 - b.poisson * b.poisson) / b.young);
  // Mindlin's effective shear modulus for two different elastic bodies.
  p.g_star = 1.0 / (2.0 * (2.0 - a.poisson) * (1.0 + a.poisson) / a.young +
                    2.0 * (2.0 - b.poisson) * (1.0 + b.poisson) / b.young);
  return p;
}

int MaterialTable::add_material(const Material& m) {
  materials_.push_back(m);
  grow();
  return size() - 1;
}

int MaterialTable::find(const std::string& name) const {
  for (int k = 0; k < size(); ++k)
    if (materials_[k].name == name) return k;
  return -1;
}

void MaterialTable::grow() {
  const int n = size();
  std::vector<std::optional<Interaction>> out(static_cast<size_t>(n) * n);
  const int old = n - 1;
  for (int a = 0; a < old; ++a)
    for (int b = 0; b < old; ++b) out[a * n + b] = interactions_[a * old + b];
  interactions_.swap(out);
}

void MaterialTable::set_interaction(int a, int b, const Interaction& i) {
  interactions_[a * size() + b] = i;
  interactions_[b * size() + a] = i;
}

bool MaterialTable::has_interaction(int a, int b) const {
  return interactions_[a * size() + b].has_value();
}

const Interaction& MaterialTable::interaction(int a, int b) const {
  const auto& i = interactions_[a * size() + b];
  if (!i) throw std::logic_error("no interaction between " + materials_[a].name + " and " + materials_[b].name);
  return *i;
}

std::vector<std::string> MaterialTable::names() const {
  std::vector<std::string> out;
  for (const auto& m : materials_) out.push_back(m.name);
  return out;
}

}  // namespace demcal
