#include "kernel/sim/time_step.hpp"

#include <algorithm>
#include <limits>

#include "kernel/contact/models.hpp"

namespace demcal {

double rayleigh_time(double radius, double density, double shear_modulus, double poisson) {
  return contact::normal::rayleigh_time(radius, density, shear_modulus, poisson);
}

namespace {
// Smallest and largest radius, and smallest mass, of the particles of each material.
struct MaterialExtremes {
  double r_min = std::numeric_limits<double>::infinity();
  double r_max = 0.0;
  double m_min = std::numeric_limits<double>::infinity();
  bool used = false;
};

// The chosen normal model's limit for a pair.
contact::StepLimit normal_limit(const contact::ModelChoice& m, const contact::StepPair& p) {
  return contact::visit_model(m.normal, [&]<class N>() { return N::critical_step(p); });
}

// The step limit of springs other than the contact's (a bond's): the smallest any chosen non-normal
// model declares for the pair.
double extra_limit(const contact::ModelChoice& m, const contact::StepPair& p) {
  double out = std::numeric_limits<double>::infinity();
  auto of = [&]<class M>() {
    if constexpr (requires { M::critical_step(p); }) out = std::min(out, M::critical_step(p).seconds);
    return 0;
  };
  contact::visit_model(m.tangential, of);
  contact::visit_model(m.adhesion, of);
  contact::visit_model(m.rolling, of);
  return out;
}
}  // namespace

CriticalStep critical_time_step(const System& s) {
  const auto& P = s.particles;
  std::vector<MaterialExtremes> ext(s.materials.size());
  for (int i = 0; i < P.size(); ++i) {
    auto& e = ext[P.material[i]];
    e.used = true;
    e.r_min = std::min(e.r_min, P.radius[i]);
    e.r_max = std::max(e.r_max, P.radius[i]);
    e.m_min = std::min(e.m_min, P.mass[i]);
  }
  // Every pair of used particle materials and each used material against every wall. With multi-rate
  // integration the substep material's own contacts count with the bonds: they run in the inner steps.
  double contacts = std::numeric_limits<double>::infinity(), bonds = contacts;
  std::string_view rule = "none";
  auto consider = [&](int a, int b, bool wall) {
    const MaterialExtremes& ea = ext[a];
    const MaterialExtremes& eb = wall ? ext[a] : ext[b];
    const contact::StepPair pair{s.materials.material(a),
                                 s.materials.material(b),
                                 s.materials.has_interaction(a, b) ? &s.materials.interaction(a, b) : nullptr,
                                 wall,
                                 s.settings.dimension,
                                 ea.m_min, eb.m_min, ea.r_min, eb.r_min, ea.r_max, eb.r_max};
    const contact::StepLimit n = normal_limit(s.model, pair);
    const bool inner = !wall && a == b && a == s.settings.substep_material;
    if (inner) {
      bonds = std::min(bonds, n.seconds);
    } else if (n.seconds < contacts) {
      contacts = n.seconds;
      rule = n.rule;
    }
    if (!wall) bonds = std::min(bonds, extra_limit(s.model, pair));
  };
  for (int a = 0; a < s.materials.size(); ++a) {
    if (!ext[a].used) continue;
    for (int b = a; b < s.materials.size(); ++b)
      if (ext[b].used) consider(a, b, false);
    for (const WallState& w : s.walls) consider(a, w.wall.material, true);
  }
  return {std::min(contacts, bonds), bonds < contacts ? "bond_spring" : std::string(rule), contacts, bonds};
}

}  // namespace demcal
