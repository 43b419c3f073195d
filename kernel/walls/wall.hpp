#pragma once
// Walls: infinite planes, finite cylinders (thin shells: contact on the inner and outer faces and on
// the rims of the open ends) and triangle meshes, each with a material and a prescribed rigid motion
// (translation at a velocity plus rotation at an angular speed about an axis through a pivot that
// translates with the wall, both scaled by one speed factor that may start late and ramp up).
// Geometry is stored in the wall's body frame (its pose before the motion starts); particles are
// mapped into it.
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "kernel/common/vec.hpp"
#include "kernel/geometry/mesh_contacts.hpp"
#include "kernel/geometry/triangle_grid.hpp"
#include "kernel/geometry/triangle_mesh.hpp"

namespace demcal {

enum class WallKind { Plane, Cylinder, Mesh };

// The motion is a function of the system time t alone, so a run started at any time (a restart, a
// later phase of a scene) finds the wall where its motion puts it. With tau = t - start_time and
// T = ramp_time the speed factor is
//   s(t) = 0 for tau <= 0,  sin^2(pi tau / (2 T)) for 0 < tau < T,  1 for tau >= T (or T = 0),
// a ramp whose acceleration is zero at both of its ends (no jolt to the particles), and the wall has
// travelled the full-speed distances times
//   S(t) = 0,  tau / 2 - T / (2 pi) sin(pi tau / T),  tau - T / 2   (the integral of s) [s].
struct WallMotion {
  Vec3 velocity = Vec3::Zero();      // at full speed [m/s]
  Vec3 axis = Vec3::UnitZ();         // rotation axis (unit), fixed in space
  double angular_speed = 0.0;        // at full speed [rad/s], right-handed about `axis`
  Vec3 pivot = Vec3::Zero();         // a point of the axis before the motion starts [m]; torque is reported about it
  double start_time = 0.0;           // system time at which the motion starts [s]
  double ramp_time = 0.0;            // from rest to full speed [s]; 0: full speed at once

  double speed_factor(double t) const;  // s(t) [-]
  double travel_time(double t) const;   // S(t) [s]
};

// Where the wall is at time t, x_world = centre + rotation (x_body - pivot), and how fast it moves.
struct WallPose {
  Vec3 centre = Vec3::Zero();
  Mat3 rotation = Mat3::Identity();
  Vec3 velocity = Vec3::Zero();          // of the pivot [m/s]
  Vec3 angular_velocity = Vec3::Zero();  // [rad/s]
};

// One contact point between a sphere and a wall, in world coordinates.
struct WallContactPoint {
  int feature = 0;          // which face/edge/vertex of a mesh (encoded); 0 for planes and cylinders
  Vec3 point;               // on the wall surface [m]
  Vec3 normal;              // unit, from the wall towards the sphere centre
  double distance = 0.0;    // |centre - point| [m]
};

struct Wall {
  std::string name;
  WallKind kind = WallKind::Plane;
  int material = 0;
  WallMotion motion;

  // Plane: the side the normal points to is the particles' side.
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();
  // Cylinder: axis from `point` along `axis_dir` for `length`; particles inside radius `cyl_radius`.
  Vec3 axis_dir = Vec3::UnitZ();
  double cyl_radius = 0.0;  // [m]
  double length = 0.0;      // [m]
  // Mesh.
  std::shared_ptr<const geometry::TriangleMesh> mesh;
  std::shared_ptr<const geometry::TriangleGrid> grid;
  std::string stl_path;

  WallPose pose_at(double t) const;
  // Velocity of the wall material at world point p when the wall is at `pose`.
  Vec3 velocity_at(const WallPose& pose, const Vec3& p) const {
    return pose.velocity + pose.angular_velocity.cross(p - pose.centre);
  }
  bool moves() const { return motion.velocity.squaredNorm() > 0.0 || motion.angular_speed != 0.0; }
  // Largest distance of any wall point that matters from the pivot, for bounding how far a rotation
  // moves the surface; infinite walls use `domain_extent`.
  double extent(double domain_extent) const;
};

// True when a sphere at `centre` (world) could touch the wall within `reach` beyond its radius:
// a cheap broad-phase test used when the candidate lists are rebuilt.
bool wall_within_reach(const Wall& w, const WallPose& pose, const Vec3& centre, double radius, double reach);

// Contacts of a sphere with the wall (at most one for planes and cylinders, de-duplicated for meshes).
// A cylinder's open ends are circles: a sphere whose centre is past an end touches its rim, along the
// line from the closest point of the rim circle to the centre.
// `triangles` are the mesh candidates of this sphere (ignored for other kinds). Appends to `out`.
void wall_contacts(const Wall& w, const WallPose& pose, const Vec3& centre, double radius,
                   const int* triangles, int n_triangles,
                   std::vector<geometry::MeshContact>& scratch, std::vector<WallContactPoint>& out);

// Mesh candidates of a sphere: triangles whose box comes within radius + reach of its centre.
void mesh_candidates(const Wall& w, const WallPose& pose, const Vec3& centre, double radius, double reach,
                     std::vector<int>& out);

}  // namespace demcal
