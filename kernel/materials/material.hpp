#pragma once
// Materials (bulk properties) and interactions (properties of a pair of materials).
// Particle-particle and particle-wall contacts both look up the interaction of their two materials,
// so a soil-steel contact can differ from a soil-soil one. SI units.
#include <optional>
#include <string>
#include <vector>

namespace demcal {

struct Material {
  std::string name;
  double density = 0.0;  // [kg/m^3]
  double young = 0.0;    // Young's modulus E [Pa]
  double poisson = 0.0;  // Poisson's ratio nu [-]

  double shear_modulus() const { return young / (2.0 * (1.0 + poisson)); }  // G [Pa]
};

// What a user states about a pair of materials. JSON keys equal the field names.
struct Interaction {
  double restitution = 0.5;        // normal coefficient of restitution e, (0, 1]
  double friction = 0.5;           // static (sliding) friction coefficient mu [-]
  double rolling_friction = 0.0;   // rolling friction coefficient mu_r [-]: torque = mu_r R* F_n
  std::optional<double> normal_stiffness;  // k_n [N/m] for linear normal models; derived when absent
  double tangential_stiffness_ratio = 2.0 / 7.0;  // k_t / k_n for linear_spring_coulomb [-]
  double adhesion_force = 0.0;           // `constant` adhesion: attraction while in contact [N]
  double cohesion_energy_density = 0.0;  // `linear_cohesion`: F = k_coh * contact area [J/m^3]
  double surface_energy = 0.0;           // `jkr`: work of adhesion gamma of the pair (seed 000 convention) [J/m^2]
  double rolling_stiffness_factor = 50.0;  // `epsd`: beta in k_theta = beta k_s r_i r_j (seed 002) [-]
  double rolling_damping_ratio = 0.3;      // `epsd`: viscous rolling damping, fraction of critical [-]
  // Linear normal dashpot as a fraction of critical, alpha_c (seed 002 eq. 4-5); overrides `restitution`.
  std::optional<double> damping_ratio;
  // `bonded` (seed 000 eq. 14-18): stiffness per area [N/m^3], strengths [Pa], bond radius / smaller
  // particle radius, largest surface gap bonded [m], formation time [s].
  double bond_normal_stiffness = 1e10;
  double bond_shear_stiffness = 1e10;
  double bond_normal_strength = 1e5;
  double bond_shear_strength = 1e5;
  double bond_radius_ratio = 1.0;
  double bond_gap = 0.0;
  double bond_time = 0.0;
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
