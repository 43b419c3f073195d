// The elastic box of hard_cases.hpp.
#include <random>

#include "bench/hard_cases/hard_cases.hpp"
#include "bench/hard_cases/systems.hpp"
#include "kernel/contact/models.hpp"
#include "kernel/scenes/scene_parts.hpp"

namespace demcal::hard_cases {

System elastic_box(Size size, double step_factor) {
  const bool full = size == Size::full;
  const int n = full ? 4 : 3;  // spheres per side of the starting lattice
  const double r = 0.005, side = full ? 0.1 : 0.06;
  const Material soil{"soil", 2600.0, 30e6, 0.3};
  Interaction in;
  in.set(contact::param::restitution, 1.0);
  in.set(contact::param::friction, 0.0);
  System s = one_material(soil, in,
                          contact::combination<contact::normal::Hertz, contact::tangential::Mindlin,
                                               contact::adhesion::None, contact::rolling::None>(),
                          Vec3(0, 0, -9.81));
  add_box_walls(s, side, side);
  s.walls.push_back(plane_wall("ceiling", Vec3(0, 0, side), -Vec3::UnitZ(), 0));
  std::mt19937_64 rng(full ? 6 : 3);
  std::normal_distribution<double> gauss;
  const double pitch = side / n;
  for (int k = 0; k < n * n * n; ++k) {
    const Vec3 x = Vec3(0.5 + k % n, 0.5 + (k / n) % n, 0.5 + k / (n * n)) * pitch;
    const Vec3 v = 0.5 * Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized();
    s.particles.add_sphere(x, v, Vec3::Zero(), r, soil.density, 0, false);
  }
  set_step_factor(s, step_factor);
  if (full) s.settings.skin = 0.5 * r;
  return s;
}

}  // namespace demcal::hard_cases
