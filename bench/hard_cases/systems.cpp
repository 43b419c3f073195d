#include "bench/hard_cases/systems.hpp"

#include <utility>

#include "kernel/contact/models.hpp"
#include "kernel/scenes/scene_parts.hpp"
#include "kernel/sim/time_step.hpp"

namespace demcal::hard_cases {

System one_material(const Material& m, const Interaction& in, const contact::ModelChoice& model, const Vec3& gravity) {
  System s;
  const int k = s.materials.add_material(m);
  s.materials.set_interaction(k, k, in);
  s.model = model;
  s.settings.gravity = gravity;
  return s;
}

System soil_system() {
  const Material soil{"soil", 2600.0, 30e6, 0.3};
  Interaction in;
  in.set(contact::param::restitution, 0.3);
  in.set(contact::param::friction, 0.5);
  in.set(contact::param::rolling_friction, 0.1);
  return one_material(soil, in,
                      contact::combination<contact::normal::Hertz, contact::tangential::Mindlin,
                                           contact::adhesion::None, contact::rolling::ConstantTorque>(),
                      Vec3(0, 0, -9.81));
}

void add_box_walls(System& s, double side_x, double side_y) {
  s.walls.push_back(plane_wall("floor", Vec3::Zero(), Vec3::UnitZ(), 0));
  s.walls.push_back(plane_wall("x_low", Vec3::Zero(), Vec3::UnitX(), 0));
  s.walls.push_back(plane_wall("x_high", Vec3(side_x, 0, 0), -Vec3::UnitX(), 0));
  s.walls.push_back(plane_wall("y_low", Vec3::Zero(), Vec3::UnitY(), 0));
  s.walls.push_back(plane_wall("y_high", Vec3(0, side_y, 0), -Vec3::UnitY(), 0));
}

void add_lattice(System& s, int nx, int ny, int nz, double pitch, double r, const Vec3& first, const Vec3& v,
                 double density, double radius_spread) {
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        s.particles.add_sphere(first + pitch * Vec3(i, j, k), v, Vec3::Zero(),
                               r * (1.0 - radius_spread * ((i + j + k) % 3)), density, 0, false);
}

void set_step_factor(System& s, double factor) { s.settings.time_step = factor * critical_time_step(s).seconds; }

std::vector<std::array<Vec3, 3>> box_soup(const Vec3& lo, const Vec3& hi, int n) {
  std::vector<std::array<Vec3, 3>> soup;
  const Vec3 centre = 0.5 * (lo + hi);
  // Grid line i of n along axis a: the ends exactly lo and hi.
  auto at = [&](int a, int i) { return i == 0 ? lo[a] : i == n ? hi[a] : lo[a] + (hi[a] - lo[a]) * i / n; };
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      auto corner = [&](int i, int j) {
        Vec3 p = lo;
        p[axis] = side ? hi[axis] : lo[axis];
        p[u] = at(u, i);
        p[v] = at(v, j);
        return p;
      };
      auto add = [&](const Vec3& a, Vec3 b, Vec3 c) {
        if ((b - a).cross(c - a).dot(a - centre) < 0.0) std::swap(b, c);
        soup.push_back({a, b, c});
      };
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          add(corner(i, j), corner(i + 1, j), corner(i + 1, j + 1));
          add(corner(i, j), corner(i + 1, j + 1), corner(i, j + 1));
        }
    }
  return soup;
}

}  // namespace demcal::hard_cases
