#pragma once
// What every contact sub-model sees of a contact, in one place.
// Conventions (SI): body i is the particle, body j the other particle or the wall.
//   n        unit normal pointing from j towards i
//   overlap  delta = r_i + r_j - |x_i - x_j| (> 0 when the surfaces interpenetrate) [m]
//   v_rel    velocity of i's contact point minus j's [m/s]; v_n = v_rel . n < 0 while approaching
//   forces   returned as the force ON i; j receives the opposite
// Vectors are PlainVec3 (plain_vec3.hpp), and the laws that ContactLoop runs over a batch of contacts
// choose with selects (a ? b : c on values) rather than branches or early returns, so that the batch
// loop vectorises; a law that branches still works, one contact at a time.
#include <cmath>

#include "kernel/contact/plain_vec3.hpp"

// Force laws run once per contact per step: they must inline into the contact loop.
#define DEMCAL_FORCE_INLINE [[gnu::always_inline]] inline

namespace demcal::contact {

struct NormalInput {
  double overlap;   // [m]
  double v_n;       // normal relative velocity [m/s]
  double r_i, r_j;  // radii [m] (a wall: r_j = r_i, see linear_spring_dashpot)
  double r_eff;     // R* = r_i r_j / (r_i + r_j), or r_i for a wall [m]
  double m_eff;     // m* = m_i m_j / (m_i + m_j), or m_i for a wall [kg]
};

struct NormalResult {
  double force;           // along n, > 0 repulsive [N]
  double elastic_force;   // the spring part alone [N]
  double stiffness;       // tangent stiffness dF/d(delta) of the spring [N/m]
  double contact_radius;  // a [m]: sqrt(R* delta) for Hertz-type laws, so tangential laws need not recompute it
};

struct TangentialInput {
  PlainVec3 v_t;           // tangential relative velocity at the contact point [m/s]
  PlainVec3 n;             // contact normal
  double overlap;     // [m]
  double r_eff;       // [m]
  double m_eff;       // [kg]
  double normal_force;      // repulsive normal force that friction is capped by (>= 0) [N]
  double normal_stiffness;  // tangent normal stiffness from the normal model [N/m]
  double contact_radius;    // sqrt(R* delta) [m]
  double dt;          // [s]
  // c of a tangential dashpot -c sqrt(m* k_t) v_t in the normal model's form, for a spring whose stiffness
  // follows the normal model's (the normal model's tangential_damping()) [-]
  double damping_coefficient;
};

struct AdhesionInput {
  double overlap;        // signed: < 0 for a touching pair pulled beyond contact [m]
  double r_eff;          // [m]
  double elastic_force;  // the normal model's spring force at max(overlap, 0) [N]
  double repulsive;      // the normal model's total force clamped at >= 0 [N]
  double r_i, r_j;       // radii [m]; a wall: r_j = 0 (a law that needs the pair's own radii, capillary)
};

struct AdhesionResult {
  double force;          // added to the normal force along n; < 0 attracts [N]
  double friction_load;  // normal load that caps friction (>= 0) [N]
};

struct RollingInput {
  PlainVec3 w_rel;          // omega_i - omega_j [rad/s]
  double r_i, r_j;     // radii [m] (a wall: r_j = r_i)
  double tangential_stiffness;  // k_t from the tangential model [N/m]; 0 unless the rolling model asks
  PlainVec3 n;              // contact normal
  double normal_force; // repulsive normal force (>= 0) [N]
  double r_eff;        // [m]
  double inertia_eff;  // I_i I_j / (I_i + I_j), or I_i for a wall [kg m^2]
  double dt;           // [s]
};

// Removes the component of a stored tangential vector along the current normal and restores its length:
// contact history must follow the contact plane as the pair rotates (objectivity). A zero vector stays
// as it is.
DEMCAL_FORCE_INLINE void rotate_onto_plane(PlainVec3& h, const PlainVec3& n) {
  const double before2 = h.squaredNorm();
  const PlainVec3 in_plane = h - h.dot(n) * n;
  const double after2 = in_plane.squaredNorm();
  const double scale = after2 > 0.0 ? std::sqrt(before2 / after2) : 1.0;
  h = select(before2 == 0.0, h, in_plane * scale);
}

}  // namespace demcal::contact
