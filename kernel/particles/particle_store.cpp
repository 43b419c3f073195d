#include "kernel/particles/particle_store.hpp"

#include <numbers>

namespace demcal {

void ParticleStore::resize(int n) {
  position.conservativeResize(3, n);
  velocity.conservativeResize(3, n);
  angular_velocity.conservativeResize(3, n);
  force.conservativeResize(3, n);
  torque.conservativeResize(3, n);
  radius.conservativeResize(n);
  mass.conservativeResize(n);
  inv_mass.conservativeResize(n);
  inertia.conservativeResize(n);
  inv_inertia.conservativeResize(n);
  material.resize(n);
  fixed.resize(n);
  id.resize(n);
  body.resize(n, -1);
  body_offset.conservativeResize(3, n);
}

int ParticleStore::add_sphere(const Vec3& x, const Vec3& v, const Vec3& w, double r, double density,
                              int material_index, bool is_fixed) {
  const int k = size();
  resize(k + 1);
  const double m = density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  const double inertia_k = 0.4 * m * r * r;
  position.col(k) = x;
  velocity.col(k) = v;  // a fixed particle keeps its given velocity and spin (prescribed motion)
  angular_velocity.col(k) = w;
  force.col(k).setZero();
  torque.col(k).setZero();
  radius[k] = r;
  mass[k] = m;
  inertia[k] = inertia_k;
  inv_mass[k] = is_fixed ? 0.0 : 1.0 / m;
  inv_inertia[k] = is_fixed ? 0.0 : 1.0 / inertia_k;
  material[k] = material_index;
  fixed[k] = is_fixed ? 1 : 0;
  id[k] = k;
  body[k] = -1;
  body_offset.col(k).setZero();
  return k;
}

int ParticleStore::add_disc(const Vec3& x, const Vec3& v, const Vec3& w, double r, double density,
                            int material_index, bool is_fixed) {
  const int k = add_sphere(x, v, w, r, density, material_index, is_fixed);
  const double m = density * std::numbers::pi * r * r;  // per metre of thickness
  mass[k] = m;
  inertia[k] = 0.5 * m * r * r;
  inv_mass[k] = is_fixed ? 0.0 : 1.0 / m;
  inv_inertia[k] = is_fixed ? 0.0 : 1.0 / inertia[k];
  return k;
}

namespace {
template <class Matrix>
void permute_columns(Matrix& m, const std::vector<int>& order) {
  Matrix out(m.rows(), m.cols());
  for (int k = 0; k < static_cast<int>(order.size()); ++k) out.col(k) = m.col(order[k]);
  m.swap(out);
}
template <class Vector>
void permute_entries(Vector& v, const std::vector<int>& order) {
  Vector out(v.size());
  for (int k = 0; k < static_cast<int>(order.size()); ++k) out[k] = v[order[k]];
  std::swap(v, out);
}
}  // namespace

void ParticleStore::permute(const std::vector<int>& order) {
  permute_columns(position, order);
  permute_columns(velocity, order);
  permute_columns(angular_velocity, order);
  permute_columns(force, order);
  permute_columns(torque, order);
  permute_entries(radius, order);
  permute_entries(mass, order);
  permute_entries(inv_mass, order);
  permute_entries(inertia, order);
  permute_entries(inv_inertia, order);
  permute_entries(material, order);
  permute_entries(fixed, order);
  permute_entries(id, order);
  permute_entries(body, order);
  permute_columns(body_offset, order);
}

}  // namespace demcal
