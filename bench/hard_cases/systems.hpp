#pragma once
// The pieces the hard cases (hard_cases.hpp) are built from: one-material systems, a box of planes,
// a lattice of spheres, a box-shaped tool.
#include <array>
#include <vector>

#include "kernel/sim/system.hpp"

namespace demcal::hard_cases {

// One material, one interaction with itself, the given model and gravity.
System one_material(const Material& m, const Interaction& in, const contact::ModelChoice& model, const Vec3& gravity);

// The bed-based cases' soil (seed 000's): 2600 kg/m^3, E 30 MPa, nu 0.3, e 0.3, mu 0.5, mu_r 0.1,
// Hertz-Mindlin with constant-torque rolling, gravity -z.
System soil_system();

// Plane floor at z = 0 and four side planes bounding [0, side_x] x [0, side_y], of material 0.
void add_box_walls(System& s, double side_x, double side_y);

// nx x ny x nz spheres on a lattice of pitch `pitch` from `first` (the first centre), all with velocity
// v, of material 0 and the given density [kg/m^3]. Sphere (i, j, k) has radius
// r (1 - radius_spread ((i + j + k) mod 3)): 0 for one size. Ids run along x first, then y, then z.
void add_lattice(System& s, int nx, int ny, int nz, double pitch, double r, const Vec3& first, const Vec3& v,
                 double density, double radius_spread = 0.0);

// The time step `factor` x the kernel's critical step (time_step.hpp) of `s`.
void set_step_factor(System& s, double factor);

// The box [lo, hi] as triangles wound outwards, each face split into n x n quads of two triangles.
std::vector<std::array<Vec3, 3>> box_soup(const Vec3& lo, const Vec3& hi, int n = 1);

}  // namespace demcal::hard_cases
