#pragma once
// Walls: infinite planes, finite cylinders (contact on the inside surface) and triangle meshes, each
// with a material and a prescribed rigid motion (translation at constant velocity plus rotation at
// constant angular speed about an axis through a pivot that translates with the wall).
// Geometry is stored in the wall's body frame (its pose at t = 0); particles are mapped into it.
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

struct WallMotion {
  Vec3 velocity = Vec3::Zero();      // [m/s]
  Vec3 axis = Vec3::UnitZ();         // rotation axis (unit), fixed in space
  double angular_speed = 0.0;        // [rad/s], right-handed about `axis`
  Vec3 pivot = Vec3::Zero();         // a point of the axis at t = 0 [m]; torque is reported about it
};

// Where the wall is at time t: x_world = centre + rotation (x_body - pivot).
struct WallPose {
  Vec3 centre = Vec3::Zero();
  Mat3 rotation = Mat3::Identity();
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
    return motion.velocity + motion.angular_speed * motion.axis.cross(p - pose.centre);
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
// `triangles` are the mesh candidates of this sphere (ignored for other kinds). Appends to `out`.
void wall_contacts(const Wall& w, const WallPose& pose, const Vec3& centre, double radius,
                   const int* triangles, int n_triangles,
                   std::vector<geometry::MeshContact>& scratch, std::vector<WallContactPoint>& out);

// Mesh candidates of a sphere: triangles whose box comes within radius + reach of its centre.
void mesh_candidates(const Wall& w, const WallPose& pose, const Vec3& centre, double radius, double reach,
                     std::vector<int>& out);

}  // namespace demcal
