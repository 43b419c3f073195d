#pragma once
// Materials (bulk properties) and interactions (properties of a pair of materials).
// Particle-particle and particle-wall contacts both look up the interaction of their two materials,
// so a soil-steel contact can differ from a soil-soil one. SI units.
#include <optional>
#include <string>
#include <vector>

#include "kernel/materials/interaction.hpp"

namespace demcal {

struct Material {
  std::string name;
  double density = 0.0;  // [kg/m^3]
  double young = 0.0;    // Young's modulus E [Pa]
  double poisson = 0.0;  // Poisson's ratio nu [-]

  double shear_modulus() const { return young / (2.0 * (1.0 + poisson)); }  // G [Pa]
};

// Everything a contact sub-model may derive its constants from, for one ordered pair of materials.
struct PairProperties {
  Material a;             // the particle's material
  Material b;             // the other particle's, or the wall's
  Interaction interaction;
  double e_star = 0.0;    // effective modulus 1/E* = (1-nu_a^2)/E_a + (1-nu_b^2)/E_b [Pa]
  double g_star = 0.0;    // effective shear modulus 1/G* = 2(2-nu_a)(1+nu_a)/E_a + same for b [Pa]
  int dimension = 3;      // 2: plane-strain discs of unit thickness (seed 002)
};

PairProperties make_pair_properties(const Material& a, const Material& b, const Interaction& i, int dimension = 3);

// The scene's materials and the interaction of every pair that can meet.
class MaterialTable {
 public:
  int add_material(const Material& m);  // returns its index
  int find(const std::string& name) const;  // -1 when unknown
  void set_interaction(int a, int b, const Interaction& i);  // symmetric
  bool has_interaction(int a, int b) const;
  const Interaction& interaction(int a, int b) const;
  const Material& material(int k) const { return materials_[k]; }
  int size() const { return static_cast<int>(materials_.size()); }
  std::vector<std::string> names() const;

 private:
  std::vector<Material> materials_;
  std::vector<std::optional<Interaction>> interactions_;  // size()^2, row-major
  void grow();
};

}  // namespace demcal
