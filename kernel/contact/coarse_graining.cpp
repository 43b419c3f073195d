#include "kernel/contact/coarse_graining.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace demcal::contact {

// Under the similarity of coarse_graining.hpp (lengths x s, stress x 1, forces x s^2, times x s).
const std::vector<CoarseGrainingRule>& coarse_graining_rules() {
  static const std::vector<CoarseGrainingRule> rules{
      // Materials.
      {"density", 0, "kept: the bulk density and the gravity stress at a depth stay the same (Feng & Owen 2014)"},
      {"young", 0,
       "kept: hertz is then scale-invariant, F / a^2 a function of delta / R alone (Bierwisch et al. 2009); the "
       "linear models' stiffness derived from E (E pi r / 2) grows as s by itself"},
      {"poisson", 0, "kept (dimensionless)"},
      // Normal models and their damping.
      {"normal_stiffness", 1,
       "x s: a given linear stiffness k_n (and hysteretic_linear_spring's k1, so its k2 = k1 / e^2) keeps "
       "k_n delta / R^2 at the same strain (Thakur et al. 2016: normal and tangential stiffness linear in the "
       "particle size; Feng & Owen 2014's exact scaling of a linear law)"},
      {"restitution", 0,
       "kept: every normal model's restitution depends on e alone, not on size or impact speed, so the dashpots "
       "(hertz's c_e, the linear damping ratio) follow with the stiffness and mass (Radl et al. 2011's parcels keep "
       "the particles' restitution)"},
      {"damping_ratio", 0, "kept: zeta of the linear dashpot is dimensionless, 2 zeta sqrt(m* k) scales as s^2"},
      // Tangential models.
      {"friction", 0, "kept: the Coulomb cap mu F_n scales with F_n (Feng & Owen 2014)"},
      {"tangential_stiffness_ratio", 0,
       "kept: k_t = ratio x k_n follows k_n (linear_spring_coulomb); mindlin and mindlin_deresiewicz take "
       "8 G* a from the kept moduli and the contact radius, which grows as s"},
      // Rolling resistance (LIGGGHTS lists it as inconsistent under its coarse graining; derived here).
      {"rolling_friction", 0,
       "kept (derived): constant_torque's mu_r R* F_n and epsd's limit epsilon r F_n scale as s^3, so the torque "
       "over F_n R, the rolling resistance a bulk feels, stays mu_r"},
      {"rolling_stiffness_factor", 0,
       "kept (derived): epsd's k_theta = beta k_s r_i r_j grows as s^3 with k_s x s, the torque at the same "
       "relative rotation as s^3"},
      {"rolling_damping_ratio", 0,
       "kept (derived): epsd's 2 eta sqrt(I k_theta) grows as s^4 and the spin rate as 1 / s, so the damping "
       "torque scales as s^3 like the spring's"},
      {"rolling_stiffness_cap", 0, "kept: c I / dt^2 with I x s^5 and dt x s grows as s^3 like k_theta"},
      // Adhesion (cohesion: inconsistent in LIGGGHTS' coarse graining; derived where unpublished).
      {"adhesion_force", 2,
       "x s^2: constant's F_c per contact area stays, and with it the bulk cohesion F_c / d^2 (Thakur et al. "
       "2016: the adhesive force scales with the square of the particle size)"},
      {"cohesion_energy_density", 0,
       "kept (derived): linear_cohesion's k_coh pi R* delta is a stress times an area that grows as s^2 at the "
       "same strain"},
      {"surface_energy", 1,
       "x s (derived): jkr's pull-off 1.5 pi gamma R* must grow as s^2; with E* kept the whole JKR curve is then "
       "self-similar: a_c and delta_c x s"},
      // Capillary bridges.
      {"surface_tension", 1,
       "x s (derived): capillary's pull 2 pi R gamma cos(theta) F*(V / R^3, S sqrt(R / V)) must grow as s^2; with "
       "V x s^3 (moisture kept) the force curve is then self-similar, the rupture distance x s"},
      {"contact_angle", 0, "kept (dimensionless)"},
      {"moisture_content", 0, "kept: the liquid per particle grows as its volume, s^3, so V / R^3 stays"},
      {"bridged_fraction", 0, "kept (dimensionless)"},
      {"bridges_per_particle", 0, "kept: a particle's coordination does not change with its size"},
      {"liquid_density", 0, "kept: with the solid density kept, the liquid's volume fraction stays"},
      // Parallel bonds.
      {"bond_normal_stiffness", -1,
       "x 1 / s (derived): S_n [N/m^3] times the bond area (x s^2) times the stretch (x s) gives a bond force "
       "x s^2, stress kept (Potyondy & Cundall 2004's bond is a stress-strain law over the bond length)"},
      {"bond_shear_stiffness", -1, "x 1 / s (derived), as bond_normal_stiffness"},
      {"bond_normal_strength", 0, "kept: a strength is a stress on the bond section"},
      {"bond_shear_strength", 0, "kept: a strength is a stress on the bond section"},
      {"bond_radius_ratio", 0, "kept: the bond radius is a fraction of the particle radius, which grows as s"},
      {"bond_gap", 1, "x s: a length, the surface gap bridged at formation"},
      {"bond_time", 0,
       "kept: the formation time is part of the scene's schedule, which coarse graining does not change (the "
       "tool speeds, the ramps and gravity are the lab's)"},
  };
  return rules;
}

const CoarseGrainingRule* find_coarse_graining_rule(std::string_view key) {
  for (const CoarseGrainingRule& r : coarse_graining_rules())
    if (r.key == key) return &r;
  return nullptr;
}

double coarse_grained_value(std::string_view key, double value, double factor) {
  const CoarseGrainingRule* rule = find_coarse_graining_rule(key);
  if (!rule) throw std::logic_error("no coarse-graining rule for parameter '" + std::string(key) + "'");
  // std::pow(s, 0) and std::pow(1, n) are exactly 1: factor 1 changes nothing, bit for bit.
  return value * std::pow(factor, rule->exponent);
}

}  // namespace demcal::contact
