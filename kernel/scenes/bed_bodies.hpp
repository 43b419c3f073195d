#pragma once
// The bodies of a bed: drawing them into the insertion lattice (sizes, shapes, orientations), turning
// body records into particles and clumps of a System, and reading the records back from a settled
// System. See bed.hpp for the rules; this file is the mechanics.
#include <vector>

#include "kernel/particles/clump.hpp"
#include "kernel/scenes/bed.hpp"
#include "kernel/sim/system.hpp"

namespace demcal {

// One shape of BedParticles::shapes at unit member radius; scaled per body (volume ~ r^3, inertia ~ r^5,
// principal axes unchanged).
struct BodyTemplate {
  bool sphere = true;
  ClumpShape unit;              // members at radius scale 1
  MassProperties unit_mass;     // per unit density at radius 1
  Mat3 axes = Mat3::Identity(); // principal axes of unit_mass
  double unit_volume = 4.0 / 3.0 * M_PI;
  double unit_bounding_radius = 1.0;  // farthest member surface from the centroid
};

std::vector<BodyTemplate> body_templates(const BedParticles& p);

// Mean body volume over the size and shape mix [m^3], by number.
double mean_body_volume(const BedParticles& p, const std::vector<BodyTemplate>& templates);

// Jittered-lattice insertion; bodies in insertion order. A body that would overlap one of `obstacles`
// (walls standing inside the region, e.g. a tool the bed is poured around) is left out and the next
// slot tried.
std::vector<BedBody> insert_bodies(const BedSpec& spec, const std::vector<BodyTemplate>& templates,
                                   const std::vector<WallState>& obstacles = {});

// Top of a body's bounding sphere above z = 0 [m].
double body_top(const BedBody& b, const std::vector<BodyTemplate>& templates);

// `base` plus the bodies at rest, in record order (spheres as particles, clumps as ClumpStore bodies).
System with_bodies(const System& base, const BedSpec& spec, const std::vector<BodyTemplate>& templates,
                   const std::vector<BedBody>& bodies);

// The records of `bodies` (as built by with_bodies on a base of `first_mobile` particles and
// `first_clump` clumps) updated to their positions and orientations in `s`.
void read_back_bodies(const System& s, int first_mobile, int first_clump, const std::vector<BodyTemplate>& templates,
                      std::vector<BedBody>& bodies);

}  // namespace demcal
