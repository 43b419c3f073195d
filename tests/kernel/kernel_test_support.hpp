#pragma once
// Small scenes built in code for the kernel's physics tests.
#include "bench/hard_cases/systems.hpp"
#include "kernel/contact/models.hpp"
#include "kernel/sim/simulation.hpp"
#include "kernel/sim/time_step.hpp"

namespace demcal::testing {

// One material interacting with itself (the hard-case library's builder; no gravity by default).
inline System one_material_system(const Material& m, const Interaction& in, contact::ModelChoice model,
                                  Vec3 gravity = Vec3::Zero()) {
  return hard_cases::one_material(m, in, model, gravity);
}

inline void add_plane(System& s, const Vec3& point, const Vec3& normal, const std::string& name = "floor") {
  WallState w;
  w.wall.name = name;
  w.wall.kind = WallKind::Plane;
  w.wall.material = 0;
  w.wall.point = point;
  w.wall.normal = normal.normalized();
  s.walls.push_back(w);
}

// Step = factor x critical.
inline void set_step(System& s, double factor) { s.settings.time_step = factor * critical_time_step(s).seconds; }

inline const Material kGlass{"glass", 2500.0, 4.8e10, 0.2};

}  // namespace demcal::testing
