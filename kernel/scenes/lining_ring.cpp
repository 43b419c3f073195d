#include "kernel/scenes/lining_ring.hpp"

#include "kernel/contact/models.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace demcal {

RingLayout ring_layout(const RingSpec& spec) {
  RingLayout out;
  const double t = spec.wall_thickness;
  out.mean_radius = 0.5 * spec.outer_diameter - 0.5 * t;
  if (!(t > 0.0) || !(out.mean_radius > 0.0))
    throw std::invalid_argument("ring wall thickness " + std::to_string(t) + " m must be in (0, outer diameter)");
  if (!(spec.disc_diameter >= t) || spec.disc_diameter > out.mean_radius)
    throw std::invalid_argument("ring disc diameter must be in [wall thickness, mean radius]");
  // Smallest N whose chord 2 R sin(pi/N) is at most the requested disc diameter.
  int n = std::max(8, int(std::ceil(std::numbers::pi / std::asin(std::min(1.0, 0.5 * spec.disc_diameter / out.mean_radius)))));
  while (2.0 * out.mean_radius * std::sin(std::numbers::pi / n) > spec.disc_diameter) ++n;
  n = 12 * ((n + 11) / 12);  // a multiple of 12: a disc under each of the 12 markers (every 30 degrees)
  out.discs = n;
  out.chord = 2.0 * out.mean_radius * std::sin(std::numbers::pi / n);
  out.disc_radius = 0.5 * out.chord;
  const double s = out.chord;
  out.disc_density = spec.density * spec.density_scale * t * s / (std::numbers::pi * 0.25 * s * s);
  out.bond_radius_ratio = t / s;
  out.bending_stiffness = spec.young * t * t * t / 12.0;
  out.bond_normal_stiffness = spec.young / s;
  out.bond_shear_stiffness = spec.contact_poisson * out.bond_normal_stiffness;
  out.bond_strength = spec.tensile_strength;
  out.axial_stiffness = spec.young * t / s;
  return out;
}

Interaction ring_bond_interaction(const RingLayout& layout, Interaction in, double bond_time) {
  using namespace contact::param;
  in.set(bond_normal_stiffness, layout.bond_normal_stiffness);
  in.set(bond_shear_stiffness, layout.bond_shear_stiffness);
  in.set(bond_normal_strength, layout.bond_strength);
  // Shear stress |F_t| / A never governs a thin ring's failure; the same strength keeps the check honest.
  in.set(bond_shear_strength, layout.bond_strength);
  in.set(bond_radius_ratio, layout.bond_radius_ratio);
  in.set(bond_gap, 0.01 * layout.disc_radius);
  in.set(contact::param::bond_time, bond_time);
  // Ring discs that are not neighbours touch only if the ring folds; they then press like the wall
  // itself, E t over a segment, not like two solid discs (seed 002's E A / d would be E / 2 per metre).
  in.set(normal_stiffness, layout.axial_stiffness);
  return in;
}

std::vector<int> add_ring(System& s, const RingSpec& spec, const RingLayout& layout, int material, bool fixed) {
  std::vector<int> ids;
  ids.reserve(layout.discs);
  for (int k = 0; k < layout.discs; ++k) {
    const double a = 0.5 * std::numbers::pi - 2.0 * std::numbers::pi * k / layout.discs;
    const Vec3 x = spec.centre + layout.mean_radius * Vec3(std::cos(a), std::sin(a), 0.0);
    const int i = s.particles.add_disc(x, Vec3::Zero(), Vec3::Zero(), layout.disc_radius, layout.disc_density, material, fixed);
    ids.push_back(s.particles.id[i]);
  }
  return ids;
}

}  // namespace demcal
