#include "kernel/sim/time_step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "kernel/contact/normal/linear_spring_dashpot.hpp"

namespace demcal {

double rayleigh_time(double radius, double density, double shear_modulus, double poisson) {
  return std::numbers::pi * radius * std::sqrt(density / shear_modulus) / (0.1631 * poisson + 0.8766);
}

namespace {
// Smallest and largest radius, and smallest mass, of the particles of each material.
struct MaterialExtremes {
  double r_min = std::numeric_limits<double>::infinity();
  double r_max = 0.0;
  double m_min = std::numeric_limits<double>::infinity();
  bool used = false;
};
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
  double best = std::numeric_limits<double>::infinity();
  // Parallel bonds add a spring S A; their rotational mode (shear spring on a lever r against
  // I = 0.4 m r^2 per sphere) is sqrt(5/2) faster than the translational one of the pair, so
  // dt_c = sqrt(m_min / (5 max(S_n, S_t) A)). 2D discs (I = m r^2 / 2, A = 2 R_B per unit thickness):
  // the same mode has omega^2 = 4 S A / m, dt_c = sqrt(m_min / (4 max(S_n, S_t) A)). Pairs that never
  // bond (bond_radius_ratio 0) add nothing.
  auto bond_step = [](const System& sys, const std::vector<MaterialExtremes>& e) {
    double out = std::numeric_limits<double>::infinity();
    if (sys.model.adhesion != contact::AdhesionKind::Bonded) return out;
    const bool discs = sys.settings.dimension == 2;
    for (int a = 0; a < sys.materials.size(); ++a)
      for (int b = a; b < sys.materials.size(); ++b) {
        if (!e[a].used || !e[b].used || !sys.materials.has_interaction(a, b)) continue;
        const Interaction& in = sys.materials.interaction(a, b);
        if (in.bond_radius_ratio <= 0.0) continue;
        const double r_b = in.bond_radius_ratio * std::min(e[a].r_max, e[b].r_max);
        const double area = discs ? 2.0 * r_b : std::numbers::pi * r_b * r_b;
        const double k = std::max(in.bond_normal_stiffness, in.bond_shear_stiffness) * area;
        out = std::min(out, std::sqrt(std::min(e[a].m_min, e[b].m_min) / ((discs ? 4.0 : 5.0) * k)));
      }
    return out;
  };
  if (s.model.normal == contact::NormalKind::Hertz) {
    for (int a = 0; a < s.materials.size(); ++a) {
      if (!ext[a].used) continue;
      const Material& m = s.materials.material(a);
      best = std::min(best, rayleigh_time(ext[a].r_min, m.density, m.shear_modulus(), m.poisson));
    }
    const double bond = bond_step(s, ext);
    return bond < best ? CriticalStep{bond, "bond_spring", best, bond} : CriticalStep{best, "rayleigh", best, bond};
  }
  // Linear springs: every pair of used particle materials, and each used material against every wall,
  // with the normal model's own stiffness rule. 3D: sqrt(m* / k). 2D (seed 002 eq. 16):
  // dt_c = (2 / omega) (sqrt(1 + eta^2) - eta), omega = sqrt(k / m*), eta the damping ratio.
  const bool plane = s.settings.dimension == 2;
  double own = std::numeric_limits<double>::infinity();  // the substep material's own contacts
  auto consider = [&](int a, int b, double m_eff, double r_a, double r_b, bool wall) {
    double& limit = !wall && a == b && a == s.settings.substep_material ? own : best;
    if (!s.materials.has_interaction(a, b)) return;
    const Interaction& in = s.materials.interaction(a, b);
    const auto params = contact::normal::LinearSpringDashpot::resolve(
        make_pair_properties(s.materials.material(a), s.materials.material(b), in, s.settings.dimension));
    const double k = contact::normal::LinearSpringDashpot::stiffness(params, r_a, r_b);
    // Walton-Braun unloads with the stiffer k2 = k1 / e^2.
    const double stiffest = s.model.normal == contact::NormalKind::HystereticLinearSpring
                                ? k / (in.restitution * in.restitution) : k;
    if (plane) {
      const double eta = params.damping_ratio, omega = std::sqrt(stiffest / m_eff);
      limit = std::min(limit, 2.0 / omega * (std::sqrt(1.0 + eta * eta) - eta));
    } else {
      limit = std::min(limit, std::sqrt(m_eff / stiffest));
    }
  };
  for (int a = 0; a < s.materials.size(); ++a) {
    if (!ext[a].used) continue;
    for (int b = a; b < s.materials.size(); ++b)
      if (ext[b].used) consider(a, b, ext[a].m_min * ext[b].m_min / (ext[a].m_min + ext[b].m_min), ext[a].r_max, ext[b].r_max, false);
    for (const WallState& w : s.walls) consider(a, w.wall.material, ext[a].m_min, ext[a].r_max, ext[a].r_max, true);
  }
  const double bond = std::min(bond_step(s, ext), own);
  if (plane) {
    return bond < best ? CriticalStep{bond, "bond_spring", best, bond} : CriticalStep{best, "seed002_damped_linear", best, bond};
  }
  return {std::min(best, bond), bond < best ? "bond_spring" : "linear_spring", best, bond};
}

}  // namespace demcal
