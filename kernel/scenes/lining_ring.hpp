#pragma once
// A flexible ring (seed 002's HDPE tunnel lining) built of bonded 2D discs, and the bond constants that
// give it the wall's bending stiffness.
//
// The wall: outer diameter D, thickness t, Young's modulus E; per metre of length (plane strain, unit
// thickness) its bending stiffness is EI = E t^3 / 12 [N m^2 / m] and its mean radius R = D/2 - t/2.
// The model: N discs of diameter s with centres on the circle of radius R, neighbours touching (s is
// the chord 2 R sin(pi/N); N is the smallest multiple of 12 whose chord does not exceed `disc_diameter`,
// so a disc sits under each of 12 markers 30 degrees apart), each neighbour pair joined by a 2D
// parallel bond of the wall's own section: width 2 R_B = t (bond_radius_ratio t / s), so per unit
// thickness A = t and I_b = t^3 / 12 (bonded.hpp).
//
// Derivation of the bond stiffness. A bond turns the relative rotation d(theta) of its two discs into
// the moment M = S_n I_b d(theta). Along the chain d(theta) = kappa s for a curvature kappa, so the
// chain carries M = S_n I_b s kappa; Euler-Bernoulli M = EI kappa with EI = E t^3 / 12 gives
//     S_n = EI / (I_b s) = E / s                                             [N/m^3]
// and then the axial spring S_n A = E t / s is the wall's own hoop stiffness over one segment too, so
// ring compression under the soil's pressure is right as well as ovalisation. The shear stiffness
// follows seed 002's contact rule k_s = nu_c k_n: S_t = nu_c S_n (nu_c = 0.45 for HDPE); shear
// deformation of a ring with R / t = 60 is negligible either way. The bond stresses are the wall's:
// -F_n / t + 6 M / t^2, so the bond strength is the wall material's tensile strength.
// Choices, stated:
//  - discs wider than the wall (s > t) stand (s - t) / 2 proud of the wall's outer surface where the
//    soil touches them; the centre line is the wall's mean radius, so bending is right;
//  - mass: each disc carries the wall's mass of its arc, rho t s x density_scale (seed 002 raised the
//    lining density 1100 -> 10000 kg/m^3 "due to the increased critical step" and saw no major effect),
//    so the disc density is rho t s x scale / (pi s^2 / 4). The bond's critical step is
//    (s / 2) sqrt(rho scale / E) (time_step.cpp): wider discs and a heavier wall both raise it.
#include <vector>

#include "kernel/materials/material.hpp"
#include "kernel/sim/system.hpp"

namespace demcal {

struct RingSpec {
  Vec3 centre = Vec3::Zero();       // [m]
  double outer_diameter = 0.09;     // D [m]
  double wall_thickness = 0.00075;  // t [m]
  double young = 5e8;               // E [Pa]
  double density = 1100.0;          // [kg/m^3]
  double density_scale = 10.0;      // multiplies the density (critical step), seed 002: x 9.1
  double contact_poisson = 0.45;    // nu_c: S_t = nu_c S_n (seed 002)
  double disc_diameter = 0.003;     // largest disc diameter s [m]
  double tensile_strength = 2.5e7;  // the wall's bending (tensile) strength [Pa]
};

struct RingLayout {
  int discs = 0;
  double mean_radius = 0.0;     // R [m]
  double disc_radius = 0.0;     // s / 2 [m]
  double chord = 0.0;           // s [m]
  double disc_density = 0.0;    // [kg/m^3]
  double bond_radius_ratio = 0.0;  // t / s: the bond is as wide as the wall
  double bending_stiffness = 0.0;  // E t^3 / 12 [N m^2 / m]
  double bond_normal_stiffness = 0.0, bond_shear_stiffness = 0.0;  // S_n, S_t [N/m^3]
  double bond_strength = 0.0;   // [Pa]
  double axial_stiffness = 0.0; // E t / s, one segment's hoop spring [N/m per m]
};

// Throws std::invalid_argument when the ring cannot be built (thickness >= radius, disc too large).
RingLayout ring_layout(const RingSpec& spec);

// `base` with the bond constants of the layout (bond width t, formation at `bond_time`, gap 1 %
// of a disc radius so round-off in the disc positions cannot leave a neighbour pair unbonded).
Interaction ring_bond_interaction(const RingLayout& layout, Interaction base, double bond_time);

// Appends the ring's discs (mobile unless `fixed`), disc k at angle 90 deg - 360 deg k / N (clockwise
// from the crown). Returns the particle ids of the discs in that order.
std::vector<int> add_ring(System& s, const RingSpec& spec, const RingLayout& layout, int material, bool fixed);

}  // namespace demcal
