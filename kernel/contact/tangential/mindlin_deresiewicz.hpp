#pragma once
// Mindlin-Deresiewicz micro-slip with load-history dependence, after Thornton & Yin (1991, Powder Technol.
// 65:153) and Thornton et al. (2011, Powder Technol. 210:189), in its constant-normal-load form:
//   k_t = 8 G* a theta,  with theta^3 =
//     1 - T / (mu N)                 virgin loading
//     1 - (T* - T) / (2 mu N)        unloading from the turning point T*
//     1 - (T - T**) / (2 mu N)       reloading from the turning point T**
// T is the tangential force along the direction u fixed at the first loading (signed, so unloading can
// pass through zero to the other side); reloading that reaches the previous T* rejoins virgin loading.
// The tangential stiffness thus softens as |F_t| nears mu N and differs on loading, unloading and
// reloading. Omitted from Thornton's form: the terms in the normal-force increment dN (our contacts'
// N changes slowly against T in the scenes we model); |F_t| <= mu N is enforced directly, which covers
// unloading in N. No tangential dashpot: the micro-slip itself dissipates (the Hertz dashpot stays).
// As for linear_spring_coulomb, the spring starts from zero while the damped Hertz force grows as
// delta^{1/4} at first contact, so a sliding impact sticks at first and gets up to 3 % less than mu
// times the normal impulse (e = 0.5; docs/validation.md).
// History (9 doubles): F_t (3), u (3), the turning force, the virgin peak, and the state.
#include <algorithm>
#include <cmath>
#include <string_view>

#include "kernel/contact/contact_geometry.hpp"
#include "kernel/contact/parameters.hpp"
#include "kernel/contact/sub_model.hpp"

namespace demcal::contact::tangential {

struct MindlinDeresiewicz : SubModel<Slot::Tangential> {
  static constexpr std::string_view kName = "mindlin_deresiewicz";
  static constexpr std::string_view kSummary =
      "Mindlin-Deresiewicz micro-slip (Thornton & Yin 1991, constant-N form): k_t = 8 G* a theta, theta from "
      "the loading, unloading or reloading branch, |F_t| <= mu F_n; hertz normal only";
  static constexpr std::array kParameters{&param::friction};
  static constexpr int kHistory = 9;
  static constexpr bool kNeedsHertz = true;
  static constexpr std::string_view kNeedsHertzBecause = "needs the Hertz contact radius";
  static constexpr bool kValidIn2d = false;
  // Loading / unloading / reloading states with a cube root each: kept as branches (ContactLoop).
  static constexpr bool kVectorLaw = false;
  enum State { kLoading = 0, kUnloading = 1, kReloading = 2 };
  struct Params {
    double g_star;    // [Pa]
    double friction;  // mu [-]
  };
  static Params resolve(const PairProperties& p) { return {p.g_star, p.interaction[param::friction]}; }

  // theta^3 of the state at force t (signed along u), clamped to [0, 1].
  static double theta3(int state, double t, double turn, double mu_n) {
    if (mu_n <= 0.0) return 0.0;
    const double v = state == kLoading ? 1.0 - t / mu_n
                   : state == kUnloading ? 1.0 - (turn - t) / (2.0 * mu_n)
                                         : 1.0 - (t - turn) / (2.0 * mu_n);
    return std::clamp(v, 0.0, 1.0);
  }
  DEMCAL_FORCE_INLINE static double stiffness(const Params& p, const TangentialInput& in) {
    return 8.0 * p.g_star * in.contact_radius;  // the no-slip (theta = 1) value, for rolling models
  }
  DEMCAL_FORCE_INLINE static PlainVec3 force(const Params& p, const TangentialInput& in, double* h) {
    double& turn = h[6];
    double& peak = h[7];
    double& state_d = h[8];
    PlainVec3 f = PlainVec3::load(h), u = PlainVec3::load(h + 3);
    rotate_onto_plane(f, in.n);
    rotate_onto_plane(u, in.n);
    const PlainVec3 d = in.v_t * in.dt;  // relative tangential displacement of i against j this step
    const double mu_n = p.friction * in.normal_force;
    if (u.squaredNorm() == 0.0) {
      // The loading direction is fixed by the first real tangential step: one of the size of rounding
      // (a normal approach seen in a rotated frame) would fix it in an arbitrary direction.
      const double dn = d.norm();
      if (!(dn > 1e-10 * in.contact_radius)) return f;
      u = -d / dn;  // the force opposes the displacement: +u is the direction it grows in
    }
    int state = int(state_d);
    double t = f.dot(u);
    const double along = -d.dot(u);  // > 0 drives the force further along +u
    if (state == kLoading && along < 0.0) {
      state = kUnloading;
      turn = t;
    } else if (state == kUnloading && along > 0.0) {
      state = kReloading;
      turn = t;
    } else if (state == kReloading && along < 0.0) {
      state = kUnloading;
      turn = t;
    }
    if (state == kReloading && t >= peak) state = kLoading;  // back on the virgin curve
    if (state == kUnloading && t <= -peak) {                 // virgin loading the other way
      u = -u;
      t = -t;
      state = kLoading;
    }
    const double k_t = 8.0 * p.g_star * in.contact_radius * std::cbrt(theta3(state, t, turn, mu_n));
    f -= k_t * d;
    const double f2 = f.squaredNorm();
    if (f2 > mu_n * mu_n) f *= mu_n / std::sqrt(f2);
    if (state == kLoading) peak = std::max(peak, f.dot(u));
    f.store(h);
    u.store(h + 3);
    state_d = state;
    return f;
  }
};

}  // namespace demcal::contact::tangential
