// The lattice cases of hard_cases.hpp: stiff spheres and the linear-spring pile.
#include "bench/hard_cases/hard_cases.hpp"
#include "bench/hard_cases/systems.hpp"
#include "kernel/contact/models.hpp"

namespace demcal::hard_cases {

namespace {

// n^3 spheres of radius r (down to (1 - 2 radius_spread) r) on a lattice of pitch 2.2 r, the first centre
// 1.2 r from the floor and the low walls, in a square box of planes of side `side`, all at `velocity`.
System lattice_in_box(const Material& m, const Interaction& in, const contact::ModelChoice& model, int n, double r,
                      double radius_spread, double side, const Vec3& velocity) {
  System s = one_material(m, in, model, Vec3(0, 0, -9.81));
  add_box_walls(s, side, side);
  add_lattice(s, n, n, n, 2.2 * r, r, Vec3::Constant(1.2 * r), velocity, m.density, radius_spread);
  return s;
}

}  // namespace

TimedCase stiff_spheres(Size size) {
  const double r = 0.002;
  const Material rock{"rock", 2700.0, 70e9, 0.25};
  Interaction in;
  in.set(contact::param::restitution, 0.5);
  in.set(contact::param::friction, 0.5);
  const contact::ModelChoice model = contact::combination<contact::normal::Hertz, contact::tangential::Mindlin,
                                                          contact::adhesion::None, contact::rolling::None>();
  const Vec3 v(0, 0, -1.0);
  TimedCase c;
  if (size == Size::test) {
    c.system = lattice_in_box(rock, in, model, 4, r, 0.02, 10.0 * r, v);
    c.steps = 6000;
    c.sample_every = 100;
  } else {
    constexpr int kSide = 16;
    c.system = lattice_in_box(rock, in, model, kSide, r, 0.0, kSide * (2.2 * r) + 0.2 * r, v);
    c.steps = 20000;
    c.sample_every = 200;
  }
  set_step_factor(c.system, 0.2);
  return c;
}

TimedCase linear_pile(double step_factor) {
  const double r = 0.002;
  const Material glass{"glass", 2500.0, 4.8e10, 0.2};
  Interaction in;
  in.set(contact::param::restitution, 0.5);
  in.set(contact::param::friction, 0.5);
  const contact::ModelChoice linear = contact::combination<contact::normal::LinearSpringDashpot,
                                                           contact::tangential::LinearSpringCoulomb,
                                                           contact::adhesion::None, contact::rolling::None>();
  TimedCase c{lattice_in_box(glass, in, linear, 4, r, 0.02, 10.0 * r, Vec3(0, 0, -0.5)), 4000, 100};
  set_step_factor(c.system, step_factor);
  return c;
}

}  // namespace demcal::hard_cases
