#pragma once
// Coarse graining: how each contact parameter scales when every particle is made s times larger, so
// that the bulk keeps its response.
//
// The similarity kept (Feng & Owen 2014, "Discrete element modelling of large scale particle systems
// I: exact scaling laws", Comp. Part. Mech. 1:159): lengths x s, density x 1 and stress x 1, hence
// forces x s^2, masses x s^3, times x s (sqrt(m / k) with k x s), velocities x 1, energies x s^3.
// A law is scale-invariant under it when, at the same strain (overlap / radius), its force per
// contact area (force / s^2), its restitution and its torque per contact area and lever arm
// (torque / s^3) do not change. Each parameter then scales as s^n with the exponent n below; the
// materials (density, Young's modulus, Poisson's ratio) keep their values (exponent 0), which is
// what makes a Hertz contact scale-invariant (Bierwisch et al. 2009, J. Mech. Phys. Solids 57:10:
// the Hertz law with unchanged E keeps the energy density and the bulk stress).
// Where a law's published rule is missing, or called inconsistent (LIGGGHTS' coarse-graining notes
// on cohesion and rolling friction), the exponent is derived from the same similarity, and
// tests/kernel/contact/test_coarse_graining.cpp checks every rule on a pair of spheres at s = 1, 2, 4.
// Only spheres in 3D: the plane-strain discs of 2D scenes (force per unit thickness) keep a different
// similarity, and no 2D scene takes coarse graining.
#include <string_view>
#include <vector>

namespace demcal::contact {

struct CoarseGrainingRule {
  std::string_view key;     // the parameter's JSON key on a material or an interaction block
  int exponent;             // the value is multiplied by s^exponent
  std::string_view why;     // the rule and where it comes from (docs/contact-models.md has the same table)
};

// One row per parameter any material or contact sub-model declares (a test keeps it complete).
const std::vector<CoarseGrainingRule>& coarse_graining_rules();

// nullptr when no rule names `key`.
const CoarseGrainingRule* find_coarse_graining_rule(std::string_view key);

// value x s^exponent of the rule for `key`; s = 1 returns `value` unchanged, bit for bit.
// Throws std::logic_error for a key without a rule.
double coarse_grained_value(std::string_view key, double value, double factor);

}  // namespace demcal::contact
