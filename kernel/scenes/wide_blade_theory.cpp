#include "kernel/scenes/wide_blade_theory.hpp"

#include <algorithm>
#include <cmath>

namespace demcal {

namespace {
double rad(double deg) { return deg * M_PI / 180.0; }
double cot(double a) { return 1.0 / std::tan(a); }
}  // namespace

WideBladeForce wide_blade_at(const WideBladeInput& in, double beta_deg) {
  const double a = rad(in.rake_deg), d = rad(in.delta_deg), b = rad(beta_deg), f = rad(in.phi_deg);
  WideBladeForce out;
  out.beta_deg = beta_deg;
  const double den = std::cos(a + d) + std::sin(a + d) * cot(b + f);
  out.N_gamma = (cot(a) + cot(b)) / (2.0 * den);
  out.N_c = (1.0 + cot(b) * cot(b + f)) / den;
  out.N_q = (cot(a) + cot(b)) / den;
  out.N_ca = (1.0 - cot(a) * cot(b + f)) / den;
  out.P = in.width * (in.unit_weight * in.depth * in.depth * out.N_gamma + in.cohesion * in.depth * out.N_c +
                      in.surcharge * in.depth * out.N_q + in.adhesion * in.depth * out.N_ca);
  out.H = out.P * std::sin(a + d);
  out.V = out.P * std::cos(a + d);
  return out;
}

WideBladeForce wide_blade_force(const WideBladeInput& in) {
  // den > 0 (a wedge that can fail) for beta + phi < 180 - alpha - delta; N_gamma grows without bound
  // as beta -> 0 (cot beta) and as den -> 0, and has one minimum between, which golden-section search
  // finds to 1e-10 degrees. The rupture plane cannot be steeper than vertical, hence the 90.
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double lo = 1e-6, hi = std::min(90.0, 180.0 - in.rake_deg - in.delta_deg - in.phi_deg) - 1e-6;
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double f1 = wide_blade_at(in, x1).N_gamma, f2 = wide_blade_at(in, x2).N_gamma;
  while (hi - lo > 1e-10) {
    if (f1 < f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - g * (hi - lo);
      f1 = wide_blade_at(in, x1).N_gamma;
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + g * (hi - lo);
      f2 = wide_blade_at(in, x2).N_gamma;
    }
  }
  return wide_blade_at(in, 0.5 * (lo + hi));
}

}  // namespace demcal
