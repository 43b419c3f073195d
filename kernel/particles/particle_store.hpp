#pragma once
// Spheres in structure-of-arrays storage: one Eigen 3xN column-major matrix per vector property and
// one vector per scalar, so the force and integration loops stream through memory.
// SI units: m, m/s, rad/s, N, N*m, kg, kg*m^2.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "kernel/common/vec.hpp"

namespace demcal {

struct ParticleStore {
  Eigen::Matrix3Xd position;          // [m]
  Eigen::Matrix3Xd velocity;          // [m/s]
  Eigen::Matrix3Xd angular_velocity;  // [rad/s]
  Eigen::Matrix3Xd force;             // [N], accumulated each step
  Eigen::Matrix3Xd torque;            // [N*m], accumulated each step
  Eigen::VectorXd radius;             // [m]
  Eigen::VectorXd mass;               // [kg]
  Eigen::VectorXd inv_mass;           // [1/kg]; 0 for fixed particles
  Eigen::VectorXd inertia;            // [kg*m^2], solid sphere 2/5 m r^2
  Eigen::VectorXd inv_inertia;        // [1/(kg*m^2)]; 0 for fixed particles
  std::vector<int> material;          // index into the scene's material table
  std::vector<std::uint8_t> fixed;    // 1: velocity and spin held at their given values (0: held in place)
  std::vector<std::int32_t> id;       // the particle's input index; survives spatial re-sorting
  std::vector<int> body;              // the clump this sphere belongs to, -1 for a free particle
  Eigen::Matrix3Xd body_offset;       // clump members: centre in the clump's principal frame [m]

  int size() const { return static_cast<int>(radius.size()); }

  void resize(int n);
  // Appends a solid sphere; returns its index. Caller has validated radius > 0 and density > 0.
  int add_sphere(const Vec3& x, const Vec3& v, const Vec3& w, double radius, double density,
                 int material, bool fixed);
  // Appends a disc of unit thickness (1 m) in the x-y plane: m = rho pi r^2, I = m r^2 / 2.
  int add_disc(const Vec3& x, const Vec3& v, const Vec3& w, double radius, double density, int material,
               bool fixed);
  // Reorders every array by `order` (new index k holds old particle order[k]).
  void permute(const std::vector<int>& order);
};

}  // namespace demcal
