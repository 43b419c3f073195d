#pragma once
// Rigid multi-sphere clumps (seed 000's soil clods: 1 sphere, 3 on an isosceles triangle, 4 in a chain).
// Each member is an ordinary particle for contact detection (pairs inside one clump are never listed);
// the clump integrates the summed force and torque as a rigid body: velocity Verlet for translation,
// angular momentum in the world frame and a unit quaternion for orientation, members placed from it.
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "kernel/common/vec.hpp"
#include "kernel/particles/particle_store.hpp"

namespace demcal {

struct ClumpShape {
  std::vector<Vec3> centres;   // [m], any frame
  std::vector<double> radii;   // [m]
};

// Templates with member radius r: `single`; `triangle3`: base spheres at (+-0.75 r, 0, 0) and apex at
// (0, 1.2 r, 0) (an isosceles triangle with overlapping members); `chain4`: four in a row 1.5 r apart.
// Throws std::invalid_argument naming the known templates.
ClumpShape clump_template(const std::string& name, double radius);
const std::vector<std::string>& clump_template_names();

struct MassProperties {
  double volume = 0.0;       // union of the spheres, overlaps counted once [m^3]
  Vec3 centroid = Vec3::Zero();
  Mat3 inertia = Mat3::Zero();  // about the centroid, per unit density [m^5]
};

// Midpoint rule on a cells^3 grid over the bounding box, each cell counted once if inside any sphere.
// Relative error ~ 1 / cells on the volume (surface cells); 160 cells: ~0.3 %.
MassProperties mass_properties(const ClumpShape& shape, int cells = 160);

struct ClumpStore {
  std::vector<Vec3> position;          // centroid [m]
  std::vector<Vec3> velocity;          // [m/s]
  std::vector<Vec3> angular_momentum;  // world frame, about the centroid [kg m^2/s]
  std::vector<Eigen::Quaterniond> orientation;  // principal frame -> world
  std::vector<double> mass;            // [kg]
  std::vector<Vec3> inertia;           // principal moments [kg m^2]
  std::vector<Vec3> force, torque;     // summed from the members this step
  int size() const { return static_cast<int>(mass.size()); }
  Vec3 angular_velocity(int c) const;
  // Rotational kinetic energy 1/2 L . omega [J].
  double rotational_energy(int c) const { return 0.5 * angular_momentum[c].dot(angular_velocity(c)); }
};

// Adds a clump whose shape frame is rotated by `orientation` and whose centroid is at `position`.
// Members become particles of `particles` with body = the clump's index. Returns that index.
int add_clump(ClumpStore& clumps, ParticleStore& particles, const ClumpShape& shape, const Vec3& position,
              const Eigen::Quaterniond& orientation, const Vec3& velocity, const Vec3& angular_velocity,
              double density, int material);

// The principal axes of `mp` as the columns of a proper rotation (shape frame -> principal frame).
Mat3 principal_axes(const MassProperties& mp);

// As above with the mass properties and principal axes already known: beds add thousands of clumps of
// a few templates, and mass_properties costs a 160^3 grid walk per call.
int add_clump(ClumpStore& clumps, ParticleStore& particles, const ClumpShape& shape, const MassProperties& mp,
              const Mat3& axes, const Vec3& position, const Eigen::Quaterniond& orientation, const Vec3& velocity,
              const Vec3& angular_velocity, double density, int material);

// Members' positions, velocities and spins from their clumps' state.
void place_members(const ClumpStore& clumps, ParticleStore& particles);
// Sums the members' forces and torques (about the centroid) into their clumps.
void gather_member_loads(ClumpStore& clumps, const ParticleStore& particles);
// Half kick of translation and angular momentum: v += dt/2 F/m, L += dt/2 T.
void kick_clumps(ClumpStore& clumps, double half_dt);
// Drift: x += dt v and the orientation turned by omega dt (omega at the half-turned orientation).
void drift_clumps(ClumpStore& clumps, double dt);

}  // namespace demcal
