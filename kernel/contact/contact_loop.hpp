#pragma once
// The per-contact loop, compiled once per sub-model combination. Geometry first, then normal force,
// then friction capped by the repulsive normal force, then rolling resistance (LAMMPS GRANULAR order).
#include <algorithm>
#include <cmath>
#include <vector>

#include <omp.h>

#include "kernel/common/parallel.hpp"
#include "kernel/contact/contact_geometry.hpp"
#include "kernel/contact/force_engine.hpp"

namespace demcal::contact {

template <class Normal, class Tangential, class Adhesion, class Rolling>
class ContactLoop final : public ForceEngine {
 public:
  // Each sub-model's slice of a contact's history.
  static constexpr int kTangentialAt = Normal::kHistory;
  static constexpr int kAdhesionAt = kTangentialAt + Tangential::kHistory;
  static constexpr int kRollingAt = kAdhesionAt + Adhesion::kHistory;
  static constexpr int kStride = kRollingAt + Rolling::kHistory;

  explicit ContactLoop(const System& s) : n_materials_(s.materials.size()) {
    const int m = n_materials_;
    for (int a = 0; a < m; ++a)
      for (int b = 0; b < m; ++b) {
        // Pairs that never meet have no interaction; they keep default-constructed constants.
        if (!s.materials.has_interaction(a, b)) {
          normal_.emplace_back();
          tangential_.emplace_back();
          adhesion_.emplace_back();
          rolling_.emplace_back();
          continue;
        }
        const PairProperties p =
            make_pair_properties(s.materials.material(a), s.materials.material(b), s.materials.interaction(a, b),
                                 s.settings.dimension);
        normal_.push_back(Normal::resolve(p));
        tangential_.push_back(Tangential::resolve(p));
        adhesion_.push_back(Adhesion::resolve(p));
        rolling_.push_back(Rolling::resolve(p));
      }
    if constexpr (Adhesion::kActsBeyondContact) {
      const double r_max = s.particles.size() > 0 ? s.particles.radius.maxCoeff() : 0.0;
      for (const auto& a : adhesion_) reach_ = std::max(reach_, Adhesion::reach(a, r_max));
    }
  }

  int history_stride() const override { return kStride; }
  double interaction_reach() const override { return reach_; }

  void compute(System& s) override {
    time_ = s.time;
    ParticleStore& P = s.particles;
    const int n = P.size();
    const Vec3 g = s.settings.gravity;
    parallel_for(n, [&](int i) {
      P.force.col(i) = P.mass[i] * g;
      P.torque.col(i).setZero();
    });
    double worst = 0.0;
    compute_pairs(s, worst);
    for (WallState& w : s.walls) compute_wall(s, w, worst);
    s.max_overlap_fraction_seen = worst;
  }

 private:
  struct Foreign {
    int j;
    Vec3 f, t;
  };

  // One contact's force on i and torques on i and j, from the shared geometry.
  struct Outcome {
    Vec3 force, torque_i, torque_j;
    double normal_force;
    bool broke = false;  // a bond broke this step
  };

  // r_ci, r_cj: lever arms from the centres to the contact point [m].
  DEMCAL_FORCE_INLINE Outcome contact(int pair, double overlap, const Vec3& n, double r_i, double r_j, double r_ci,
                                      double r_cj, double r_eff, double m_eff, double inv_inertia_sum,
                                      const Vec3& v_rel, const Vec3& w_rel, double dt, double* history) const {
    if constexpr (Adhesion::kBond) {
      double* bond = history + kAdhesionAt;
      Adhesion::maybe_form(adhesion_[pair], bond, time_, dt, overlap);
      if (Adhesion::formed(bond)) {
        const auto b = Adhesion::bond(adhesion_[pair], bond, n, r_i, r_j, r_ci, r_cj, v_rel, w_rel, dt);
        if (!b.broke) return {b.force, b.torque_i, b.torque_j, b.normal_force, false};
        if (overlap <= 0.0) return {Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), 0.0, true};
        // Broken while pressed together: the contact law takes over from this step on.
        Outcome o = contact_law(pair, std::max(overlap, 0.0), overlap, n, r_i, r_j, r_ci, r_cj, r_eff, m_eff,
                                inv_inertia_sum, v_rel, w_rel, dt, history);
        o.broke = true;
        return o;
      }
      if (overlap <= 0.0) return {Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), 0.0, false};
    }
    const double pressed = Adhesion::kActsBeyondContact ? std::max(overlap, 0.0) : overlap;
    return contact_law(pair, pressed, overlap, n, r_i, r_j, r_ci, r_cj, r_eff, m_eff, inv_inertia_sum, v_rel, w_rel, dt,
                       history);
  }

  // Normal, adhesion, friction and rolling of an unbonded contact. `pressed` is the overlap the normal
  // laws see (>= 0 when adhesion acts beyond contact), `overlap` the signed one.
  DEMCAL_FORCE_INLINE Outcome contact_law(int pair, double pressed, double overlap, const Vec3& n, double r_i,
                                          double r_j, double r_ci, double r_cj, double r_eff, double m_eff,
                                          double inv_inertia_sum, const Vec3& v_rel, const Vec3& w_rel, double dt,
                                          double* history) const {
    const double v_n = v_rel.dot(n);
    const Vec3 v_t = v_rel - v_n * n;
    // Adhesion beyond contact can hand the loop a negative overlap; the normal laws see only >= 0.
    const NormalResult nr = Normal::force(normal_[pair], {pressed, v_n, r_i, r_j, r_eff, m_eff}, history);
    double normal_force = nr.force;
    double load = std::max(nr.force, 0.0);
    if constexpr (Adhesion::kActive) {
      const AdhesionResult ar = Adhesion::force(adhesion_[pair], {overlap, r_eff, nr.elastic_force, load}, history + kAdhesionAt);
      normal_force += ar.force;
      load = ar.friction_load;
    }
    const TangentialInput tin{v_t, n, pressed, r_eff, m_eff, load, nr.stiffness, nr.contact_radius, dt};
    const Vec3 f_t = Tangential::force(tangential_[pair], tin, history + kTangentialAt);
    Outcome out{normal_force * n + f_t, -r_ci * n.cross(f_t), -r_cj * n.cross(f_t), normal_force, false};
    if constexpr (Rolling::kActive) {
      const double inertia_eff = inv_inertia_sum > 0.0 ? 1.0 / inv_inertia_sum : 0.0;
      double k_t = 0.0;
      if constexpr (Rolling::kNeedsTangentialStiffness) k_t = Tangential::stiffness(tangential_[pair], tin);
      const Vec3 m_r = Rolling::torque(rolling_[pair], {w_rel, r_i, r_j, k_t, n, load, r_eff, inertia_eff, dt},
                                       history + kRollingAt);
      out.torque_i += m_r;
      out.torque_j -= m_r;
    }
    return out;
  }

  // The particle owning a row of the pair list, read once per row.
  struct RowParticle {
    Vec3 x, v, w;
    double r, inv_m, inv_I;
    int row_material;
  };
  static RowParticle row_particle(const ParticleStore& P, int i, int n_materials) {
    return {P.position.col(i), P.velocity.col(i), P.angular_velocity.col(i), P.radius[i], P.inv_mass[i],
            P.inv_inertia[i], P.material[i] * n_materials};
  }

  // Row particle a's pair k with particle j: false (and the pair's history cleared) when they are
  // apart, else the contact's outcome in `o` and its overlap / smaller radius in `overlap_fraction`.
  DEMCAL_FORCE_INLINE bool pair_outcome(const ParticleStore& P, PairList& L, const RowParticle& a, int k, int j,
                                        double dt, Outcome& o, double& overlap_fraction) const {
    const Vec3 d = a.x - P.position.col(j);
    const double r_j = P.radius[j];
    const double r_sum = a.r + r_j;
    const double dist2 = d.squaredNorm();
    // A touching pair with adhesion acting beyond contact holds until its separation exceeds the reach;
    // at the bond formation step, pairs within the bond gap are considered too.
    double hold = r_sum;
    if constexpr (Adhesion::kActsBeyondContact) {
      const auto& ap = adhesion_[a.row_material + P.material[j]];
      if (L.touching[k]) hold += Adhesion::reach(ap, a.r * r_j / r_sum);
      else if constexpr (Adhesion::kBond)
        if (time_ >= ap.time && time_ < ap.time + dt) hold += ap.gap;
    }
    if (dist2 >= hold * hold || a.inv_m + P.inv_mass[j] == 0.0) {
      if (L.touching[k]) {
        L.touching[k] = 0;
        std::fill_n(&L.history[size_t(k) * kStride], kStride, 0.0);
        L.normal_force[k] = 0.0;
        L.overlap[k] = 0.0;
      }
      return false;
    }
    const double dist = std::sqrt(dist2);
    const Vec3 nrm = d * (1.0 / dist);
    const double overlap = r_sum - dist;
    const double r_ci = a.r - 0.5 * overlap, r_cj = r_j - 0.5 * overlap;
    const Vec3 w_j = P.angular_velocity.col(j);
    // Named, not an expression temporary: GCC stops inlining Eigen's cross() of a sum here.
    const Vec3 spin = r_ci * a.w + r_cj * w_j;
    const Vec3 v_rel = a.v - P.velocity.col(j) - spin.cross(nrm);
    const double m_eff = 1.0 / (a.inv_m + P.inv_mass[j]);
    o = contact(a.row_material + P.material[j], overlap, nrm, a.r, r_j, r_ci, r_cj, a.r * r_j / r_sum, m_eff,
                a.inv_I + P.inv_inertia[j], v_rel, a.w - w_j, dt, &L.history[size_t(k) * kStride]);
    L.touching[k] = 1;
    L.normal_force[k] = o.normal_force;
    L.overlap[k] = overlap;
    overlap_fraction = overlap / std::min(a.r, r_j);
    return true;
  }

  // Rows [begin, end) of the pair list: forces on the rows' particles and on later ones inside the
  // range go straight into P; those on particles past `end` (a later thread's) are queued in `foreign`.
  void pairs_range(ParticleStore& P, PairList& L, int begin, int end, int fast, double dt,
                   std::vector<Foreign>& foreign, double& worst_t, std::int64_t& broken_t) const {
    for (int i = begin; i < end; ++i) {
      const RowParticle a = row_particle(P, i, n_materials_);
      const bool row_fast = P.material[i] == fast;
      Vec3 f_i = Vec3::Zero(), t_i = Vec3::Zero();
      for (int k = L.offsets[i]; k < L.offsets[i + 1]; ++k) {
        const int j = L.neighbor[k];
        if (row_fast && P.material[j] == fast) continue;
        Outcome o;
        double fraction;
        if (!pair_outcome(P, L, a, k, j, dt, o, fraction)) continue;
        if constexpr (Adhesion::kBond) broken_t += o.broke ? 1 : 0;
        worst_t = std::max(worst_t, fraction);
        f_i += o.force;
        t_i += o.torque_i;
        if (j < end) {
          P.force.col(j) -= o.force;
          P.torque.col(j) += o.torque_j;
        } else {
          foreign.push_back({j, -o.force, o.torque_j});
        }
      }
      P.force.col(i) += f_i;
      P.torque.col(i) += t_i;
    }
  }

  void compute_pairs(System& s, double& worst_out) {
    ParticleStore& P = s.particles;
    PairList& L = s.pairs;
    const int n = P.size();
    const double dt = s.settings.time_step;
    // Multi-rate: pairs of two substep-material particles belong to compute_fast().
    const int fast = s.settings.substeps > 1 ? s.settings.substep_material : -1;
    const int threads = threads_for(n);
    if (threads == 1) {
      // No OpenMP region (see parallel_for) and no foreign contributions: one range holds every row.
      double worst_t = 0.0;
      std::int64_t broken_t = 0;
      foreign_.resize(1);
      foreign_[0].clear();
      pairs_range(P, L, 0, n, fast, dt, foreign_[0], worst_t, broken_t);
      s.broken_bonds += broken_t;
      worst_out = std::max(worst_out, worst_t);
      return;
    }
    foreign_.resize(threads);
    std::vector<double> worst(threads, 0.0);
    std::vector<std::int64_t> broken(threads, 0);
#pragma omp parallel num_threads(threads)
    {
      const int t = omp_get_thread_num();
      const int begin = int(std::int64_t(n) * t / threads), end = int(std::int64_t(n) * (t + 1) / threads);
      std::vector<Foreign>& foreign = foreign_[t];
      foreign.clear();
      double worst_t = 0.0;
      std::int64_t broken_t = 0;
      pairs_range(P, L, begin, end, fast, dt, foreign, worst_t, broken_t);
      worst[t] = worst_t;
      broken[t] = broken_t;
    }
    for (auto b : broken) s.broken_bonds += b;
    // Contributions to particles owned by a later thread, added in thread order: deterministic.
    for (const auto& list : foreign_)
      for (const Foreign& c : list) {
        P.force.col(c.j) += c.f;
        P.torque.col(c.j) += c.t;
      }
    for (double w : worst) worst_out = std::max(worst_out, w);
  }

 public:
  // Serial: the substepped group is small (a lining of ~10^2 discs) and runs ~10^2 times per step.
  double compute_fast(System& s, const std::vector<int>& fast, Eigen::Matrix3Xd& force, Eigen::Matrix3Xd& torque,
                      double dt, double time) override {
    time_ = time;
    const ParticleStore& P = s.particles;
    PairList& L = s.pairs;
    const int material = s.settings.substep_material;
    for (int i : fast) {
      force.col(i).setZero();
      torque.col(i).setZero();
    }
    double worst = 0.0;
    for (int i : fast) {
      const RowParticle a = row_particle(P, i, n_materials_);
      for (int k = L.offsets[i]; k < L.offsets[i + 1]; ++k) {
        const int j = L.neighbor[k];
        if (P.material[j] != material) continue;
        Outcome o;
        double fraction;
        if (!pair_outcome(P, L, a, k, j, dt, o, fraction)) continue;
        if constexpr (Adhesion::kBond) s.broken_bonds += o.broke ? 1 : 0;
        worst = std::max(worst, fraction);
        force.col(i) += o.force;
        torque.col(i) += o.torque_i;
        force.col(j) -= o.force;
        torque.col(j) += o.torque_j;
      }
    }
    return worst;
  }

 private:
  // A thread's working buffers and running sums over the candidates it handles in compute_wall.
  struct WallScratch {
    std::vector<WallContactPoint> points;
    std::vector<geometry::MeshContact> scratch;
    Vec3 f_wall = Vec3::Zero(), t_wall = Vec3::Zero();
    double worst = 0.0;
  };

  // Candidate c of a wall: its contacts' forces on the particle (into P) and on the wall (into w), and
  // the candidate's history slots rewritten for the contacts that are live now.
  void wall_candidate(ParticleStore& P, WallState& ws, int c, bool is_mesh, double dt, WallScratch& w) const {
    WallCandidates& C = ws.candidates;
    const Wall& wall = ws.wall;
    double new_history[kMaxMeshContacts * (kStride > 0 ? kStride : 1)];
    int new_feature[kMaxMeshContacts];
    Vec3 new_normal[kMaxMeshContacts];
    double new_fn[kMaxMeshContacts], new_overlap[kMaxMeshContacts];
    const int i = C.particle[c];
    const Vec3 x_i = P.position.col(i);
    const double r_i = P.radius[i];
    w.points.clear();
    const int* tris = is_mesh ? C.triangles.data() + C.tri_offset[c] : nullptr;
    const int n_tris = is_mesh ? C.tri_offset[c + 1] - C.tri_offset[c] : 0;
    wall_contacts(wall, ws.pose, x_i, r_i, tris, n_tris, w.scratch, w.points);
    const int slots = C.slots;
    const int base = c * slots;
    const int live_before = C.active[c];
    int live = 0;
    for (const WallContactPoint& cp : w.points) {
      const double overlap = r_i - cp.distance;
      if (overlap <= 0.0 || live == slots) continue;
      double* h = &new_history[live * kStride];
      std::fill_n(h, kStride, 0.0);
      // History follows the same feature, or failing that a contact with nearly the same normal
      // (a sphere sliding from one triangle of a flat face onto the next keeps its friction spring).
      int match = -1;
      for (int q = 0; q < live_before; ++q)
        if (C.feature[base + q] == cp.feature) match = q;
      if (match < 0)
        for (int q = 0; q < live_before; ++q)
          if (C.normal[base + q].dot(cp.normal) > 0.99) match = q;
      if (match >= 0) std::copy_n(&C.history[size_t(base + match) * kStride], kStride, h);
      const Vec3& nrm = cp.normal;
      const double r_c = r_i - 0.5 * overlap;
      const Vec3 contact_point = x_i - r_c * nrm;
      const Vec3 v_wall = wall.velocity_at(ws.pose, contact_point);
      const Vec3 w_i = P.angular_velocity.col(i);
      const Vec3 v_rel = P.velocity.col(i) - v_wall - (r_c * w_i).cross(nrm);
      const Vec3 w_wall = wall.motion.angular_speed * wall.motion.axis;
      const int pair = P.material[i] * n_materials_ + wall.material;
      const double m_eff = P.inv_mass[i] > 0.0 ? 1.0 / P.inv_mass[i] : P.mass[i];
      // A wall is a body of the particle's radius for the linear series rule, and of infinite
      // radius for Hertz (R* = r_i); see the sub-model headers.
      // Walls are never bonded: they take the contact law directly.
      const Outcome o =
          contact_law(pair, overlap, overlap, nrm, r_i, r_i, r_c, r_c, r_i, m_eff, P.inv_inertia[i], v_rel, w_i - w_wall, dt, h);
      P.force.col(i) += o.force;
      P.torque.col(i) += o.torque_i;
      w.f_wall -= o.force;
      w.t_wall += (contact_point - ws.pose.centre).cross(-o.force);
      new_feature[live] = cp.feature;
      new_normal[live] = nrm;
      new_fn[live] = o.normal_force;
      new_overlap[live] = overlap;
      w.worst = std::max(w.worst, overlap / r_i);
      ++live;
    }
    for (int q = 0; q < live; ++q) {
      std::copy_n(&new_history[q * kStride], kStride, &C.history[size_t(base + q) * kStride]);
      C.feature[base + q] = new_feature[q];
      C.normal[base + q] = new_normal[q];
      C.normal_force[base + q] = new_fn[q];
      C.overlap[base + q] = new_overlap[q];
    }
    C.active[c] = live;
  }

  void compute_wall(System& s, WallState& ws, double& worst_out) {
    ParticleStore& P = s.particles;
    const int candidates = static_cast<int>(ws.candidates.particle.size());
    const double dt = s.settings.time_step;
    const int threads = threads_for(candidates);
    const bool is_mesh = ws.wall.kind == WallKind::Mesh;
    ws.force.setZero();
    ws.torque.setZero();
    if (threads == 1) {
      // No OpenMP region (see parallel_for); the buffers are kept, so no allocation per step either.
      WallScratch& w = wall_scratch_;
      w.f_wall.setZero();
      w.t_wall.setZero();
      w.worst = 0.0;
      for (int c = 0; c < candidates; ++c) wall_candidate(P, ws, c, is_mesh, dt, w);
      ws.force += w.f_wall;
      ws.torque += w.t_wall;
      worst_out = std::max(worst_out, w.worst);
      return;
    }
    std::vector<Vec3> force_t(threads, Vec3::Zero()), torque_t(threads, Vec3::Zero());
    std::vector<double> worst(threads, 0.0);
#pragma omp parallel num_threads(threads)
    {
      const int t = omp_get_thread_num();
      WallScratch w;
#pragma omp for schedule(static)
      for (int c = 0; c < candidates; ++c) wall_candidate(P, ws, c, is_mesh, dt, w);
      force_t[t] = w.f_wall;
      torque_t[t] = w.t_wall;
      worst[t] = w.worst;
    }
    for (int t = 0; t < threads; ++t) {
      ws.force += force_t[t];
      ws.torque += torque_t[t];
      worst_out = std::max(worst_out, worst[t]);
    }
  }

  int n_materials_;
  double reach_ = 0.0;
  double time_ = 0.0;  // of the step being computed, for bond formation
  std::vector<typename Normal::Params> normal_;
  std::vector<typename Tangential::Params> tangential_;
  std::vector<typename Adhesion::Params> adhesion_;
  std::vector<typename Rolling::Params> rolling_;
  std::vector<std::vector<Foreign>> foreign_;
  WallScratch wall_scratch_;  // the serial compute_wall's buffers
};

}  // namespace demcal::contact
