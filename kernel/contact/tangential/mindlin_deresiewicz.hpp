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
// N changes slowly against T in the scenes we model).
// A dashpot acts beside the spring: F_t = F_s - c_e sqrt(m* k_t0) v_t, with the no-slip stiffness
// k_t0 = 8 G* a and Tsuji's c_e of the restitution, mindlin's dashpot, so that the two models differ
// in the spring alone. Why: the spring starts from zero at first contact while the damped Hertz force
// grows as delta^{1/4}, faster than the spring (delta^{3/2}); a spring alone therefore sticks in an
// impact until it has loaded to mu N, and a sphere that should slide throughout gets up to 2.5 % less
// than mu times the normal impulse (e = 0.5; docs/validation.md). The dashpot grows as the normal one does, so the force
// reaches the cap from the first step where the slip is fast enough to slide. (The micro-slip is a
// statement on the interface and does not change the bulk's viscous damping: hence k_t0, not k_t.)
// |F_t| <= mu N is enforced on the total force, which covers unloading in N; when capped, the spring
// force F_s is set to the capped total, so that the spring alone holds it (as in mindlin.hpp: the
// dashpot then keeps the next trial force at the cap while the contact slides). The load history
// (turning points, virgin peak, state) is that of the spring force F_s: the dashpot is no part of it.
// History (9 doubles): the spring force F_s (3), u (3), the turning force, the virgin peak, and the state.
#include <algorithm>
#include <cmath>
#include <string_view>

#include "kernel/contact/contact_geometry.hpp"
#include "kernel/contact/cube_root.hpp"
#include "kernel/contact/normal/hertz_damping.hpp"
#include "kernel/contact/parameters.hpp"
#include "kernel/contact/sub_model.hpp"

namespace demcal::contact::tangential {

struct MindlinDeresiewicz : SubModel<Slot::Tangential> {
  static constexpr std::string_view kName = "mindlin_deresiewicz";
  static constexpr std::string_view kSummary =
      "Mindlin-Deresiewicz micro-slip (Thornton & Yin 1991, constant-N form): k_t = 8 G* a theta, theta from "
      "the loading, unloading or reloading branch, mindlin's dashpot, |F_t| <= mu F_n; hertz normal only";
  static constexpr std::array kParameters{&param::friction, &param::restitution};
  static constexpr int kHistory = 9;
  static constexpr bool kNeedsHertz = true;
  static constexpr std::string_view kNeedsHertzBecause = "needs the Hertz contact radius";
  static constexpr bool kValidIn2d = false;
  // The branch of the load history, kept in the history as a double.
  static constexpr double kLoading = 0.0, kUnloading = 1.0, kReloading = 2.0;
  struct Params {
    double g_star;               // [Pa]
    double friction;             // mu [-]
    double damping_coefficient;  // c_e [-], Tsuji's formula of the restitution (as mindlin's)
  };
  static Params resolve(const PairProperties& p) {
    return {p.g_star, p.interaction[param::friction],
            normal::tsuji_damping_coefficient(p.interaction[param::restitution])};
  }

  // theta^3 of the state at force t (signed along u), clamped to [0, 1]; 0 without a normal load.
  DEMCAL_FORCE_INLINE static double theta3(double state, double t, double turn, double mu_n) {
    const double mu = mu_n > 0.0 ? mu_n : 1.0;
    const double v = state == kLoading ? 1.0 - t / mu
                   : state == kUnloading ? 1.0 - (turn - t) / (2.0 * mu)
                                         : 1.0 - (t - turn) / (2.0 * mu);
    return mu_n > 0.0 ? std::min(std::max(v, 0.0), 1.0) : 0.0;
  }
  DEMCAL_FORCE_INLINE static double stiffness(const Params& p, const TangentialInput& in) {
    return 8.0 * p.g_star * in.contact_radius;  // the no-slip (theta = 1) value, for rolling models
  }
  // The state machine is arithmetic on 0/1 flags (exact: small integers), and every select is on
  // one comparison: nested selects, which GCC folds into flags joined by & and |, keep it from
  // vectorising the batch loop.
  DEMCAL_FORCE_INLINE static double flag(bool b) { return b ? 1.0 : 0.0; }
  DEMCAL_FORCE_INLINE static PlainVec3 force(const Params& p, const TangentialInput& in, double* h) {
    PlainVec3 f = PlainVec3::load(h), u = PlainVec3::load(h + 3);
    rotate_onto_plane(f, in.n);
    rotate_onto_plane(u, in.n);
    const PlainVec3 d = in.v_t * in.dt;  // relative tangential displacement of i against j this step
    const double mu_n = p.friction * in.normal_force;
    // The loading direction is fixed by the first real tangential step: one of the size of rounding
    // (a normal approach seen in a rotated frame) would fix it in an arbitrary direction. Until
    // then the contact keeps its history as it is and carries no tangential force.
    const double dn = d.norm();
    const bool no_direction = u.squaredNorm() == 0.0;
    const double waits = flag(no_direction) * flag(!(dn > 1e-10 * in.contact_radius));
    u = select(no_direction, -d / (dn > 0.0 ? dn : 1.0), u);  // opposes the displacement
    double t = f.dot(u);
    const double along = -d.dot(u);  // > 0 drives the force further along +u
    // Turning points: loading or reloading turns to unloading as the drive reverses, unloading to
    // reloading.
    const double unloading = flag(h[8] == kUnloading), drives = flag(along > 0.0), eases = flag(along < 0.0);
    const double turns = unloading * drives + (1.0 - unloading) * eases;
    const double turn = turns > 0.5 ? t : h[6];
    double state = unloading * (drives * kReloading + (1.0 - drives) * kUnloading) +
                   (1.0 - unloading) * (eases * kUnloading + (1.0 - eases) * h[8]);
    const double peak_before = h[7];
    state -= flag(state == kReloading) * flag(t >= peak_before) * (kReloading - kLoading);  // back on the virgin curve
    // Unloading past the virgin peak on the other side: virgin loading the other way.
    const double reverses = flag(state == kUnloading) * flag(t <= -peak_before);
    const double sign = 1.0 - 2.0 * reverses;
    u = u * sign;
    t = t * sign;
    state -= reverses * (kUnloading - kLoading);
    const double k_t0 = 8.0 * p.g_star * in.contact_radius;
    PlainVec3 spring = f - k_t0 * cube_root(theta3(state, t, turn, mu_n)) * d;
    PlainVec3 total = spring - p.damping_coefficient * std::sqrt(in.m_eff * k_t0) * in.v_t;
    const double f2 = total.squaredNorm();
    total *= f2 > mu_n * mu_n ? mu_n / std::sqrt(f2) : 1.0;
    spring = select(f2 > mu_n * mu_n, total, spring);  // the spring alone holds the capped force
    const double peak = state == kLoading ? std::max(peak_before, spring.dot(u)) : peak_before;
    const bool kept = waits > 0.5;
    select(kept, PlainVec3::load(h), spring).store(h);
    select(kept, PlainVec3::load(h + 3), u).store(h + 3);
    h[6] = kept ? h[6] : turn;
    h[7] = kept ? h[7] : peak;
    h[8] = kept ? h[8] : state;
    return select(kept, f, total);
  }
};

}  // namespace demcal::contact::tangential
