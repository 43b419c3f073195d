#pragma once
// Pendular liquid bridges: the capillary cohesion of moist grains.
//
// Force. Between two spheres whose surfaces are S >= 0 apart, Willett et al. (2000)'s closed form, a
// fit to numerical Young-Laplace bridges of a perfectly wetting liquid (theta = 0), scaled by cos theta:
//   F = 2 pi R gamma cos(theta) exp(f1 - f2 exp(f3 ln S+ + f4 ln^2 S+)),   S+ = (S / 2) sqrt(R / V),
//   R = 2 R* (the sphere's own radius for two equal spheres, twice it against a wall),
//   f1..f4 polynomials in x = ln(V / R^3) (kWillett below).
// Pressed together (S <= 0) the bridge pulls with its S = 0 value, 2 pi R gamma cos(theta) exp(f1).
// Against Young-Laplace bridges solved numerically (tests/kernel/contact/test_capillary.cpp), for
// V / R^3 = 0.001-0.1: within 2 % at theta = 0 up to 0.6 S_c (S_c below); at theta = 30 deg within
// 9 % up to half the rupture distance and up to 17 % low at three quarters of it; at 50 deg 24 %
// low at half of it and up to 26 % high at contact. cos theta is the small-bridge limit of the
// contact angle's effect: the law is meant for wetting liquids, theta up to about 30 deg.
//
// Life of a bridge. It forms when the surfaces touch (not on approach: two wet grains brought together
// attract only from contact) and ruptures at Lian et al. (1993)'s distance
//   S_c = (1 + theta / 2) V^(1/3)      (theta in rad).
// A bridge stretched to rupture thus takes the work of its force over 0..S_c out of the motion, once.
//
// Volume. From the gravimetric moisture content w (kg of liquid per kg of solid) of the pair's
// materials: a particle of radius r and solid density rho_s carries the liquid volume
//   V_p = b w (rho_s / rho_l) (4/3) pi r^3,
// of which b (bridged_fraction) sits in bridges between particles (a DEM sphere standing for a soil
// aggregate keeps most of a soil's water in its own pores); it is spread evenly over k =
// bridges_per_particle bridges, and a bridge holds half of each partner's share: V = (V_i + V_j) / (2 k).
// A wall holds no liquid: a sphere's bridge to a wall holds V_i / (2 k).
//
// Range of validity: pendular bridges, V / R^3 <= kMaxVolumeRatio (0.1, the upper end of Willett's fit
// and of the test above; beyond it neighbouring bridges merge into the funicular regime). A pair of
// equal spheres of one material has V / R^3 = b w (rho_s / rho_l) (4/3) pi / k whatever their size;
// a scene whose interaction of a material with itself exceeds the limit is refused (out_of_range()).
// Spheres of different sizes pass more liquid per R^3 (R is the smaller's scale), and the law
// extrapolates the fit for those contacts.
//
// Walls. The wall contacts do not reach across a gap, so a sphere's bridge to a wall acts while it
// touches the wall, with the S = 0 force, and ruptures as the surfaces part.
// Friction is capped by the repulsive contact force alone; while the surfaces are apart the normal model
// adds nothing (ContactLoop). No viscous force of the liquid is modelled. 3D only.
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <string_view>

#include "kernel/common/format.hpp"
#include "kernel/contact/contact_geometry.hpp"
#include "kernel/contact/sub_model.hpp"

namespace demcal::contact {
namespace param {
inline constexpr ModelParameter surface_tension{"surface_tension", "N/m", 0.072, "", positive(),
                                                "gamma of the liquid (water at 25 C: 0.072)"};
inline constexpr ModelParameter contact_angle{"contact_angle", "rad", 0.0, "", at_least_zero(std::numbers::pi / 2),
                                              "theta of the liquid on the solid, in [0, pi/2)"};
inline constexpr ModelParameter moisture_content{"moisture_content", "kg/kg", 0.0, "", at_least_zero(1.0),
                                                 "gravimetric w: mass of liquid per mass of solid"};
inline constexpr ModelParameter bridged_fraction{"bridged_fraction", "-", 1.0, "", {0.0, 1.0, true, false, false},
                                                 "share of the liquid in bridges between particles, in (0, 1]"};
inline constexpr ModelParameter bridges_per_particle{"bridges_per_particle", "-", 6.0, "", positive(),
                                                     "k: a particle's liquid is spread over k bridges"};
inline constexpr ModelParameter liquid_density{"liquid_density", "kg/m^3", 1000.0, "", positive(), "rho_l"};
}  // namespace param

namespace adhesion {

struct Capillary : SubModel<Slot::Adhesion> {
  static constexpr std::string_view kName = "capillary";
  static constexpr std::string_view kSummary =
      "pendular liquid bridges (Willett et al. 2000 force, Lian et al. 1993 rupture): formed at contact, acting "
      "across the gap to rupture; volume from moisture_content; friction capped by the repulsive part; 3D only";
  static constexpr std::array kParameters{&param::surface_tension,  &param::contact_angle,
                                          &param::moisture_content, &param::bridged_fraction,
                                          &param::bridges_per_particle, &param::liquid_density};
  static constexpr bool kValidIn2d = false;
  static constexpr std::string_view kNot2dBecause = "a liquid bridge between spheres; no plane law is derived";
  static constexpr bool kActsBeyondContact = true;
  static constexpr double kMaxVolumeRatio = 0.1;  // V / R^3 of pendular bridges (see above)

  // Willett et al. (2000)'s coefficients: f_k = sum_m kWillett[k][m] x^m, x = ln(V / R^3).
  static constexpr std::array<std::array<double, 4>, 4> kWillett{{{-0.44507, -0.1119, -0.012101, -0.0005},
                                                                   {1.9222, -0.0668, -0.0013375, 0.0},
                                                                   {1.268, 0.198, 0.02232, 0.0008585},
                                                                   {-0.010703, 0.03345, 0.0018574, 0.0}}};

  struct Params {
    double tension_cos;      // gamma cos(theta) [N/m]
    double rupture_factor;   // 1 + theta / 2 [-]
    double liquid_i, liquid_j;  // bridge volume per r^3 from each partner's material, V_p / (2 k r^3) [-]
  };
  // V_p / (2 k r^3) of a particle of this material.
  static double liquid_share(const Interaction& in, const Material& m) {
    return in[param::bridged_fraction] * in[param::moisture_content] * (m.density / in[param::liquid_density]) *
           (4.0 / 3.0) * std::numbers::pi / (2.0 * in[param::bridges_per_particle]);
  }
  static Params resolve(const PairProperties& p) {
    const Interaction& in = p.interaction;
    const double theta = in[param::contact_angle];
    return {in[param::surface_tension] * std::cos(theta), 1.0 + 0.5 * theta, liquid_share(in, p.a), liquid_share(in, p.b)};
  }
  // Why a material's own pair lies outside the pendular range, or "".
  static std::string out_of_range(const PairProperties& p) {
    const double ratio = 2.0 * liquid_share(p.interaction, p.a);
    if (ratio <= kMaxVolumeRatio) return "";
    return "capillary bridges of V/R^3 = " + format_g(ratio) + " between equal spheres of '" + p.a.name +
           "' exceed " + format_g(kMaxVolumeRatio) +
           ", the pendular range of the bridge law (beyond it bridges merge): lower moisture_content or "
           "bridged_fraction, or raise bridges_per_particle";
  }

  // Liquid volume of the bridge between spheres of radii r_i and r_j (r_j = 0: a wall) [m^3].
  DEMCAL_FORCE_INLINE static double volume(const Params& p, double r_i, double r_j) {
    return p.liquid_i * r_i * r_i * r_i + p.liquid_j * r_j * r_j * r_j;
  }
  // Rupture distance S_c [m].
  static double rupture_distance(const Params& p, double r_i, double r_j) {
    return p.rupture_factor * std::cbrt(volume(p, r_i, r_j));
  }
  // How far beyond contact a touching pair stays bridged [m].
  static double reach(const Params& p, double r_i, double r_j) { return rupture_distance(p, r_i, r_j); }

  // The bridge's pull at surface separation `gap` (<= 0: pressed together) [N], >= 0.
  DEMCAL_FORCE_INLINE static double pull(const Params& p, double r_eff, double volume, double gap) {
    const double r = 2.0 * r_eff;
    const double x = std::log(volume / (r * r * r));
    double f[4];
    for (int k = 0; k < 4; ++k)
      f[k] = kWillett[k][0] + x * (kWillett[k][1] + x * (kWillett[k][2] + x * kWillett[k][3]));
    const double s = std::max(gap, 0.0);
    const double ln_s = std::log(std::max(0.5 * s * std::sqrt(r / volume), 1e-300));
    const double decay = s > 0.0 ? std::exp(f[2] * ln_s + f[3] * ln_s * ln_s) : 0.0;
    return 2.0 * std::numbers::pi * r * p.tension_cos * std::exp(f[0] - f[1] * decay);
  }
  // The contact loop hands the law only pairs within their reach (rupture_distance), so the law need
  // not test for rupture itself.
  DEMCAL_FORCE_INLINE static AdhesionResult force(const Params& p, const AdhesionInput& in, double*) {
    const double v = volume(p, in.r_i, in.r_j);
    const double pulled = pull(p, in.r_eff, v > 0.0 ? v : 1.0, -in.overlap);
    return {v > 0.0 ? -pulled : 0.0, in.repulsive};
  }
};

}  // namespace adhesion
}  // namespace demcal::contact
