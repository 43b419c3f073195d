#pragma once
// The per-contact loop, compiled once per sub-model combination. Geometry first, then normal force,
// then friction capped by the repulsive normal force, then rolling resistance (LAMMPS GRANULAR order).
// Particle pairs go through in batches (see Batch): gather the touching pairs' inputs, run the contact
// laws over the batch in one loop that the compiler vectorises, then add the results to the particles.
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
      for (const auto& a : adhesion_) reach_ = std::max(reach_, largest_reach(a, r_max));
    }
  }

  // How far beyond contact a touching pair of radii r_i, r_j holds: reach(params, r_i, r_j) for a law
  // that depends on each radius (capillary), reach(params, R*) otherwise.
  DEMCAL_FORCE_INLINE static double pair_reach(const typename Adhesion::Params& a, double r_i, double r_j) {
    if constexpr (requires { Adhesion::reach(a, r_i, r_j); }) return Adhesion::reach(a, r_i, r_j);
    else return Adhesion::reach(a, r_i * r_j / (r_i + r_j));
  }
  // An upper bound of the reach over the scene's spheres (largest radius r_max), for the neighbour search.
  static double largest_reach(const typename Adhesion::Params& a, double r_max) {
    if constexpr (requires { Adhesion::reach(a, r_max, r_max); }) return Adhesion::reach(a, r_max, r_max);
    else return Adhesion::reach(a, r_max);
  }

  int history_stride() const override { return kStride; }
  double interaction_reach() const override { return reach_; }

  void add_contacts(System& s) override {
    time_ = s.time;
    record_ = s.record_pair_forces;
    s.deepest_pair = compute_pairs(s);
    double worst = s.deepest_pair.fraction;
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
    PlainVec3 force, torque_i, torque_j;
    double normal_force;
    bool broke = false;  // a bond broke this step
  };

  // The sub-models' constants for one material pair.
  struct PairConstants {
    const typename Normal::Params& normal;
    const typename Tangential::Params& tangential;
    const typename Adhesion::Params& adhesion;
    const typename Rolling::Params& rolling;
  };

  // r_ci, r_cj: lever arms from the centres to the contact point [m]. `time`: of the step (bond formation).
  DEMCAL_FORCE_INLINE static Outcome contact(const PairConstants& k, double time, double overlap, const PlainVec3& n,
                                             double r_i, double r_j, double r_ci, double r_cj, double r_eff,
                                             double m_eff, double inv_inertia_sum, const PlainVec3& v_rel,
                                             const PlainVec3& w_rel, double dt, double* history) {
    if constexpr (Adhesion::kBond) {
      double* bond = history + kAdhesionAt;
      Adhesion::maybe_form(k.adhesion, bond, time, dt, overlap);
      if (Adhesion::formed(bond)) {
        const auto b = Adhesion::bond(k.adhesion, bond, n, r_i, r_j, r_ci, r_cj, v_rel, w_rel, dt);
        if (!b.broke) return {b.force, b.torque_i, b.torque_j, b.normal_force, false};
        if (overlap <= 0.0) return {PlainVec3::Zero(), PlainVec3::Zero(), PlainVec3::Zero(), 0.0, true};
        // Broken while pressed together: the contact law takes over from this step on.
        Outcome o = contact_law(k, std::max(overlap, 0.0), overlap, n, r_i, r_j, r_ci, r_cj, r_eff, m_eff,
                                inv_inertia_sum, v_rel, w_rel, dt, history);
        o.broke = true;
        return o;
      }
      if (overlap <= 0.0) return {PlainVec3::Zero(), PlainVec3::Zero(), PlainVec3::Zero(), 0.0, false};
    }
    const double pressed = Adhesion::kActsBeyondContact ? std::max(overlap, 0.0) : overlap;
    return contact_law(k, pressed, overlap, n, r_i, r_j, r_ci, r_cj, r_eff, m_eff, inv_inertia_sum, v_rel, w_rel, dt,
                       history);
  }

  // Normal, adhesion, friction and rolling of an unbonded contact. `pressed` is the overlap the normal
  // laws see (>= 0 when adhesion acts beyond contact), `overlap` the signed one.
  DEMCAL_FORCE_INLINE static Outcome contact_law(const PairConstants& k, double pressed, double overlap,
                                                 const PlainVec3& n, double r_i, double r_j, double r_ci, double r_cj,
                                                 double r_eff, double m_eff, double inv_inertia_sum,
                                                 const PlainVec3& v_rel, const PlainVec3& w_rel, double dt,
                                                 double* history, bool wall = false) {
    const double v_n = v_rel.dot(n);
    const PlainVec3 v_t = v_rel - v_n * n;
    // Adhesion beyond contact can hand the loop a negative overlap; the normal laws see only >= 0.
    NormalResult nr = Normal::force(k.normal, {pressed, v_n, r_i, r_j, r_eff, m_eff}, history);
    if constexpr (Adhesion::kActsBeyondContact) {
      // Surfaces apart: no contact force (a linear dashpot would still act at zero overlap).
      const bool apart = overlap < 0.0;
      nr.force = apart ? 0.0 : nr.force;
      nr.elastic_force = apart ? 0.0 : nr.elastic_force;
      nr.stiffness = apart ? 0.0 : nr.stiffness;
    }
    double normal_force = nr.force;
    double load = std::max(nr.force, 0.0);
    if constexpr (Adhesion::kActive) {
      const AdhesionResult ar = Adhesion::force(
          k.adhesion, {overlap, r_eff, nr.elastic_force, load, r_i, wall ? 0.0 : r_j}, history + kAdhesionAt);
      normal_force += ar.force;
      load = ar.friction_load;
    }
    const TangentialInput tin{v_t, n, pressed, r_eff, m_eff, load, nr.stiffness, nr.contact_radius, dt,
                              Normal::tangential_damping(k.normal)};
    const PlainVec3 f_t = Tangential::force(k.tangential, tin, history + kTangentialAt);
    const PlainVec3 lever = n.cross(f_t);
    Outcome out{normal_force * n + f_t, -r_ci * lever, -r_cj * lever, normal_force, false};
    if constexpr (Rolling::kActive) {
      const double inertia_eff = inv_inertia_sum > 0.0 ? 1.0 / inv_inertia_sum : 0.0;
      double k_t = 0.0;
      if constexpr (Rolling::kNeedsTangentialStiffness) k_t = Tangential::stiffness(k.tangential, tin);
      const PlainVec3 m_r = Rolling::torque(k.rolling, {w_rel, r_i, r_j, k_t, n, load, r_eff, inertia_eff, dt},
                                            history + kRollingAt);
      out.torque_i += m_r;
      out.torque_j -= m_r;
    }
    return out;
  }

  // What the candidate test needs of the particle owning a row of the pair list, read once per row.
  struct RowParticle {
    Vec3 x;
    double r, inv_m;
    int row_material;
  };
  static RowParticle row_particle(const ParticleStore& P, int i, int n_materials) {
    return {P.position.col(i), P.radius[i], P.inv_mass[i], P.material[i] * n_materials};
  }

  // Touching pairs go through in batches. gather() copies each touching pair's inputs into the batch's
  // arrays (one array per quantity), run_laws() runs the contact laws over the whole batch in one
  // loop in which no contact reads another's data, so the compiler runs several contacts per vector
  // instruction (the square roots and divisions dominate the cost), and the caller then adds the
  // results up in pair-list order. Each contact's arithmetic is the one-contact-at-a-time arithmetic,
  // operation for operation, so the results do not depend on the batching or the vector width.
  static constexpr int kBatch = 64;  // ~20 KiB of arrays: the batch stays in the L1 cache
  static constexpr int kSlots = kStride > 0 ? kStride : 1;
  struct Batch {
    int count = 0;
    // Where each contact comes from: its pair-list slot, its row particle i and its partner j.
    alignas(64) int slot[kBatch], row[kBatch], other[kBatch], pair[kBatch];
    // Inputs: centre offset x_i - x_j and its squared length, radii, v_i - v_j, spins, summed inverse
    // masses and inertias, and the pair's history.
    alignas(64) double dx[kBatch], dy[kBatch], dz[kBatch], dist2[kBatch], r_i[kBatch], r_j[kBatch];
    alignas(64) double dvx[kBatch], dvy[kBatch], dvz[kBatch];
    alignas(64) double wix[kBatch], wiy[kBatch], wiz[kBatch], wjx[kBatch], wjy[kBatch], wjz[kBatch];
    alignas(64) double inv_m[kBatch], inv_I[kBatch];
    alignas(64) double history[kSlots][kBatch];
    // Outputs: force on i, torques on i and j, normal force, overlap, overlap / smaller radius; the
    // updated history goes back into `history`.
    alignas(64) double fx[kBatch], fy[kBatch], fz[kBatch];
    alignas(64) double tix[kBatch], tiy[kBatch], tiz[kBatch], tjx[kBatch], tjy[kBatch], tjz[kBatch];
    alignas(64) double fn[kBatch], overlap[kBatch], fraction[kBatch];
    alignas(64) unsigned char broke[kBatch];

    PlainVec3 force(int c) const { return {fx[c], fy[c], fz[c]}; }
    PlainVec3 torque_i(int c) const { return {tix[c], tiy[c], tiz[c]}; }
    PlainVec3 torque_j(int c) const { return {tjx[c], tjy[c], tjz[c]}; }
  };

  // Row particle a's pair k with particle j: appended to the batch (pair-list slot, particles, centre
  // offset) when they touch; when they have come apart, the pair's history is cleared. The entry is
  // written either way and the count only moves on when they touch: no branch on touching, which a
  // dense bed makes unpredictable (about a third of the candidates are apart).
  DEMCAL_FORCE_INLINE void gather(const ParticleStore& P, PairList& L, const RowParticle& a, int i, int k, int j,
                                  double dt, Batch& B) const {
    const Vec3 d = a.x - P.position.col(j);
    const double r_j = P.radius[j];
    const double r_sum = a.r + r_j;
    const double dist2 = d.squaredNorm();
    // A touching pair with adhesion acting beyond contact holds until its separation exceeds the reach;
    // at the bond formation step, pairs within the bond gap are considered too.
    double hold = r_sum;
    if constexpr (Adhesion::kActsBeyondContact) {
      const auto& ap = adhesion_[a.row_material + P.material[j]];
      if (L.touching[k]) hold += pair_reach(ap, a.r, r_j);
      else if constexpr (Adhesion::kBond)
        if (time_ >= ap.time && time_ < ap.time + dt) hold += ap.gap;
    }
    const bool apart = (dist2 >= hold * hold) | (a.inv_m + P.inv_mass[j] == 0.0);
    if (apart & (L.touching[k] != 0)) {
      L.touching[k] = 0;
      std::fill_n(&L.history[size_t(k) * kStride], kStride, 0.0);
      L.normal_force[k] = 0.0;
      L.overlap[k] = 0.0;
    }
    const int c = B.count;
    B.slot[c] = k, B.row[c] = i, B.other[c] = j;
    B.dx[c] = d.x(), B.dy[c] = d.y(), B.dz[c] = d.z(), B.dist2[c] = dist2;
    B.count = c + (apart ? 0 : 1);
    // What fill_batch will read of j and the take step will add to, fetched now: by then (up to a
    // batch later) the lines are in cache. In a bed of 200k spheres these are cache misses otherwise
    // (the partners of a row come from nine cell rows spread over the particle arrays).
    __builtin_prefetch(P.velocity.col(j).data());
    __builtin_prefetch(P.angular_velocity.col(j).data());
    __builtin_prefetch(P.force.col(j).data(), 1);
    __builtin_prefetch(P.torque.col(j).data(), 1);
  }

  // The rest of the batch's inputs, read by particle index: only for pairs that touch, and in a loop
  // of its own, which is shorter and schedules better than one that also decides which pairs touch.
  // (Compiled for AVX-512 the loop runs on vector gathers and is slower on the development machine's
  // AMD EPYC: measured 1.47 against 1.63 times the old pair loop. So it has no target_clones.)
  void fill_batch(const ParticleStore& P, const PairList& L, Batch& B) const {
    fill_batch(&B, P.velocity.data(), P.angular_velocity.data(), P.radius.data(), P.inv_mass.data(),
               P.inv_inertia.data(), P.material.data(), L.history.data(), n_materials_);
  }
  static void fill_batch(
      Batch* __restrict batch, const double* __restrict v, const double* __restrict w, const double* __restrict r,
      const double* __restrict inv_m, const double* __restrict inv_I, const int* __restrict material,
      const double* __restrict history, int n_materials) {
    Batch& B = *batch;
    const int m = B.count;
    for (int c = 0; c < m; ++c) {
      const int i = B.row[c], j = B.other[c];
      B.pair[c] = material[i] * n_materials + material[j];
      B.r_i[c] = r[i], B.r_j[c] = r[j];
      B.dvx[c] = v[3 * i] - v[3 * j], B.dvy[c] = v[3 * i + 1] - v[3 * j + 1], B.dvz[c] = v[3 * i + 2] - v[3 * j + 2];
      B.wix[c] = w[3 * i], B.wiy[c] = w[3 * i + 1], B.wiz[c] = w[3 * i + 2];
      B.wjx[c] = w[3 * j], B.wjy[c] = w[3 * j + 1], B.wjz[c] = w[3 * j + 2];
      B.inv_m[c] = inv_m[i] + inv_m[j];
      B.inv_I[c] = inv_I[i] + inv_I[j];
      for (int q = 0; q < kStride; ++q) B.history[q][c] = history[size_t(B.slot[c]) * kStride + q];
    }
  }

  // Whether this combination's laws run vectorised: every sub-model's law, unless it says otherwise
  // (kVectorLaw = false: laws whose branches carry much work, such as a bond's, which in a vector loop
  // would run both sides for every contact: the bonded bed ran at half speed that way).
  static constexpr bool kVectorLaws =
      Normal::kVectorLaw && Tangential::kVectorLaw && Adhesion::kVectorLaw && Rolling::kVectorLaw;

  // The contact law of batch entry c.
  DEMCAL_FORCE_INLINE static void entry_law(Batch& B, int c, const typename Normal::Params* normal,
                                            const typename Tangential::Params* tangential,
                                            const typename Adhesion::Params* adhesion,
                                            const typename Rolling::Params* rolling, double time, double dt) {
    const int p = B.pair[c];
    const PairConstants k{normal[p], tangential[p], adhesion[p], rolling[p]};
    const double dist = std::sqrt(B.dist2[c]);
    const PlainVec3 nrm = PlainVec3(B.dx[c], B.dy[c], B.dz[c]) * (1.0 / dist);
    const double r_i = B.r_i[c], r_j = B.r_j[c];
    const double r_sum = r_i + r_j;
    const double overlap = r_sum - dist;
    const double r_ci = r_i - 0.5 * overlap, r_cj = r_j - 0.5 * overlap;
    const PlainVec3 w_i(B.wix[c], B.wiy[c], B.wiz[c]), w_j(B.wjx[c], B.wjy[c], B.wjz[c]);
    const PlainVec3 spin = r_ci * w_i + r_cj * w_j;
    const PlainVec3 v_rel = PlainVec3(B.dvx[c], B.dvy[c], B.dvz[c]) - spin.cross(nrm);
    const double m_eff = 1.0 / B.inv_m[c];
    double h[kSlots];
    for (int q = 0; q < kStride; ++q) h[q] = B.history[q][c];
    const Outcome o = contact(k, time, overlap, nrm, r_i, r_j, r_ci, r_cj, r_i * r_j / r_sum, m_eff, B.inv_I[c],
                              v_rel, w_i - w_j, dt, h);
    for (int q = 0; q < kStride; ++q) B.history[q][c] = h[q];
    B.fx[c] = o.force.x(), B.fy[c] = o.force.y(), B.fz[c] = o.force.z();
    B.tix[c] = o.torque_i.x(), B.tiy[c] = o.torque_i.y(), B.tiz[c] = o.torque_i.z();
    B.tjx[c] = o.torque_j.x(), B.tjy[c] = o.torque_j.y(), B.tjz[c] = o.torque_j.z();
    B.fn[c] = o.normal_force;
    B.overlap[c] = overlap;
    B.fraction[c] = overlap / std::min(r_i, r_j);
    if constexpr (Adhesion::kBond) B.broke[c] = o.broke ? 1 : 0;
  }

  // The contact laws of entries [0, count) of a batch (pairs or walls). The pointers are restrict so
  // that the vectoriser knows the constants are not written by the loop; target_clones compiles the
  // loop for AVX-512 and AVX2 as well and picks the widest the CPU runs, at load time. The kernel is
  // built with -ffp-contract=off, so the wider clones give bit for bit the same numbers as the default.
  template <class AnyBatch>
  [[gnu::target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")]] static void vector_laws(
      AnyBatch* __restrict batch, const typename Normal::Params* __restrict normal,
      const typename Tangential::Params* __restrict tangential, const typename Adhesion::Params* __restrict adhesion,
      const typename Rolling::Params* __restrict rolling, double time, double dt) {
    const int m = batch->count;
    for (int c = 0; c < m; ++c) entry_law(*batch, c, normal, tangential, adhesion, rolling, time, dt);
  }
  // One entry per call, so that the compiler keeps the laws' branches as branches.
  template <class AnyBatch>
  [[gnu::noinline]] static void scalar_law(AnyBatch& B, int c, const typename Normal::Params* normal,
                                           const typename Tangential::Params* tangential,
                                           const typename Adhesion::Params* adhesion,
                                           const typename Rolling::Params* rolling, double time, double dt) {
    entry_law(B, c, normal, tangential, adhesion, rolling, time, dt);
  }
  template <class AnyBatch>
  void run_laws(AnyBatch& B, double dt) const {
    if constexpr (kVectorLaws) {
      vector_laws(&B, normal_.data(), tangential_.data(), adhesion_.data(), rolling_.data(), time_, dt);
    } else {
      for (int c = 0; c < B.count; ++c)
        scalar_law(B, c, normal_.data(), tangential_.data(), adhesion_.data(), rolling_.data(), time_, dt);
    }
  }

  // The batch's contacts back into the pair list: touching flag and history, and the normal force and
  // overlap on the steps that record them.
  void store_contacts(PairList& L, const Batch& B) const {
    for (int c = 0; c < B.count; ++c) {
      const int k = B.slot[c];
      L.touching[k] = 1;
      for (int q = 0; q < kStride; ++q) L.history[size_t(k) * kStride + q] = B.history[q][c];
    }
    if (record_)
      for (int c = 0; c < B.count; ++c) {
        L.normal_force[B.slot[c]] = B.fn[c];
        L.overlap[B.slot[c]] = B.overlap[c];
      }
  }

  // The batch's contacts against the deepest one so far: a branch that is rarely taken, so predicted.
  static void find_deepest(const Batch& b, int c, DeepestPair& deepest) {
    if (b.fraction[c] > deepest.fraction) deepest = {b.fraction[c], b.slot[c], b.fn[c]};
  }

  // The touching pairs of rows row_of(0), ..., row_of(n_rows - 1) (ascending particles) whose partner
  // j keep(i, j) accepts, a batch at a time: their laws run and `take(B)` adds the batch's results up.
  template <class RowOf, class Keep, class Take>
  void run_batches(const ParticleStore& P, PairList& L, int n_rows, RowOf row_of, Keep keep, double dt, Batch& B,
                   Take take) const {
    auto flush = [&] {
      fill_batch(P, L, B);
      run_laws(B, dt);
      store_contacts(L, B);
      take(B);
      B.count = 0;
    };
    B.count = 0;
    for (int r = 0; r < n_rows; ++r) {
      const int i = row_of(r);
      const RowParticle a = row_particle(P, i, n_materials_);
      for (int k = L.offsets[i]; k < L.offsets[i + 1]; ++k) {
        const int j = L.neighbor[k];
        if (!keep(i, j)) continue;
        gather(P, L, a, i, k, j, dt, B);
        if (B.count == kBatch) flush();
      }
    }
    if (B.count > 0) flush();
  }

  // Rows [begin, end) of the pair list: forces on the rows' particles and on later ones inside the
  // range go straight into P; those on particles past `end` (a later part's) are queued in
  // `foreign[d]`, d the part that owns the particle (parts start at rows first_row[0..]).
  // Contacts are added one by one in pair-list order, so the sums do not depend on the batch
  // boundaries. (Summing a row's own contacts first and adding them once, as the loop did before
  // batches, costs a branch per contact that a dense bed cannot predict: 1.55 against 1.9 times the
  // old pair loop's speed, measured.)
  void pairs_range(ParticleStore& P, PairList& L, int begin, int end, int fast, double dt,
                   std::vector<std::vector<Foreign>>& foreign, const int* first_row, DeepestPair& deepest_t,
                   std::int64_t& broken_t, Batch& B) const {
    int to = 0;  // the destination part of the last foreign contribution: most go to the next part
    auto take = [&](const Batch& b) {
      for (int c = 0; c < b.count; ++c) {
        const int i = b.row[c], j = b.other[c];
        if constexpr (Adhesion::kBond) broken_t += b.broke[c];
        find_deepest(b, c, deepest_t);
        const Vec3 f = b.force(c).eigen(), t_j = b.torque_j(c).eigen();
        P.force.col(i) += f;
        P.torque.col(i) += b.torque_i(c).eigen();
        if (j < end) {
          P.force.col(j) -= f;
          P.torque.col(j) += t_j;
        } else {
          while (j >= first_row[to + 1]) ++to;
          while (j < first_row[to]) --to;
          foreign[to].push_back({j, -f, t_j});
        }
      }
    };
    // Multi-rate: pairs of two substep-material particles belong to compute_fast().
    auto keep = [&](int i, int j) { return !(P.material[i] == fast && P.material[j] == fast); };
    run_batches(P, L, end - begin, [begin](int r) { return begin + r; }, keep, dt, B, take);
  }

  // Returns the deepest pair contact; parts are searched in order, so ties go to the first in the list.
  DeepestPair compute_pairs(System& s) {
    ParticleStore& P = s.particles;
    PairList& L = s.pairs;
    const int n = P.size();
    const double dt = s.settings.time_step;
    const int fast = s.settings.substeps > 1 ? s.settings.substep_material : -1;
    const int parts = partitions_for(n);
    if (parts == 1) {
      // No OpenMP region (see parallel_for) and no foreign contributions: one range holds every row.
      DeepestPair deepest;
      std::int64_t broken_t = 0;
      foreign_.resize(1);
      foreign_[0].assign(1, {});  // stays empty: every partner lies inside the one range
      batches_.resize(1);
      const int rows[2] = {0, n};
      pairs_range(P, L, 0, n, fast, dt, foreign_[0], rows, deepest, broken_t, batches_[0]);
      s.broken_bonds += broken_t;
      return deepest;
    }
    foreign_.resize(parts);
    batches_.resize(parts);
    std::vector<DeepestPair> deepest(parts);
    std::vector<std::int64_t> broken(parts, 0);
    // Part t owns rows [begin, end) and adds directly only to them; what it adds to a later part's rows
    // is kept, by destination part, and added after all parts: each part adds what the earlier parts
    // left for it, in part order, so every particle's sum has the same order whatever the team
    // (parallel.hpp), and the merge runs in parallel too.
    const std::vector<int>& first_row = L.row_parts(parts);
    for_each_part(parts, team_for(n), [&](int t) {
      const int begin = first_row[t], end = first_row[t + 1];
      std::vector<std::vector<Foreign>>& foreign = foreign_[t];
      foreign.resize(parts);
      for (auto& to : foreign) to.clear();
      std::int64_t broken_t = 0;
      pairs_range(P, L, begin, end, fast, dt, foreign, first_row.data(), deepest[t], broken_t, batches_[t]);
      broken[t] = broken_t;
    });
    for (auto b : broken) s.broken_bonds += b;
    for_each_part(parts, team_for(n), [&](int d) {
      for (int t = 0; t < d; ++t)
        for (const Foreign& c : foreign_[t][d]) {
          P.force.col(c.j) += c.f;
          P.torque.col(c.j) += c.t;
        }
    });
    DeepestPair out;
    for (const DeepestPair& d : deepest) out.keep_deeper(d);
    return out;
  }

 public:
  // Serial: the substepped group is small (a lining of ~10^2 discs) and runs ~10^2 times per step.
  DeepestPair compute_fast(System& s, const std::vector<int>& fast, Eigen::Matrix3Xd& force,
                           Eigen::Matrix3Xd& torque, double dt, double time) override {
    time_ = time;
    record_ = true;  // a small group: its stores cost nothing worth saving
    const ParticleStore& P = s.particles;
    PairList& L = s.pairs;
    const int material = s.settings.substep_material;
    for (int i : fast) {
      force.col(i).setZero();
      torque.col(i).setZero();
    }
    DeepestPair deepest;
    batches_.resize(std::max<size_t>(batches_.size(), 1));
    auto take = [&](const Batch& b) {
      for (int c = 0; c < b.count; ++c) {
        const int i = b.row[c], j = b.other[c];
        if constexpr (Adhesion::kBond) s.broken_bonds += b.broke[c];
        find_deepest(b, c, deepest);
        const Vec3 f = b.force(c).eigen();
        force.col(i) += f;
        torque.col(i) += b.torque_i(c).eigen();
        force.col(j) -= f;
        torque.col(j) += b.torque_j(c).eigen();
      }
    };
    auto keep = [&](int, int j) { return P.material[j] == material; };
    run_batches(P, L, int(fast.size()), [&](int r) { return fast[r]; }, keep, dt, batches_[0], take);
    return deepest;
  }

 private:
  // Wall contacts go through batches as pairs do: wall_candidate() finds a candidate's contact points,
  // carries their history over and appends the law's inputs to the batch; flush_wall_batch() runs the
  // contact law over the batch (run_laws(), as for pairs) and adds the results up in candidate order
  // (so the sums are those of one contact at a time).
  struct WallBatch {
    int count = 0;
    alignas(64) int candidate[kBatch], slot[kBatch], particle[kBatch], pair[kBatch];
    // Inputs: normal (wall towards sphere), overlap, radius, lever arm to the contact point, the
    // sphere's mass (as m*), 1 / inertia, velocity of the sphere's contact point against the wall's,
    // spin against the wall's, contact point, history.
    alignas(64) double nx[kBatch], ny[kBatch], nz[kBatch], overlap[kBatch], r[kBatch], r_c[kBatch];
    alignas(64) double m_eff[kBatch], inv_I[kBatch];
    alignas(64) double vx[kBatch], vy[kBatch], vz[kBatch], wx[kBatch], wy[kBatch], wz[kBatch];
    alignas(64) double px[kBatch], py[kBatch], pz[kBatch];
    alignas(64) double history[kSlots][kBatch];
    // Outputs: force and torque on the sphere, normal force; the history goes back into `history`.
    alignas(64) double fx[kBatch], fy[kBatch], fz[kBatch], tx[kBatch], ty[kBatch], tz[kBatch], fn[kBatch];
  };

  // A thread's working buffers and running sums over the candidates it handles in compute_wall.
  struct WallScratch {
    std::vector<WallContactPoint> points;
    std::vector<geometry::MeshContact> scratch;
    WallBatch batch;
    Vec3 f_wall = Vec3::Zero(), t_wall = Vec3::Zero();
    double worst = 0.0;
  };

  // A plane wall where it is this step, in world coordinates: worked out once per step, not per sphere.
  struct PlaneNow {
    Vec3 point, normal;
  };

  // Candidate c of a wall: its contacts appended to the batch, with the history each carries over
  // from the contacts of the last step; the candidate's features, normals and count of live slots
  // rewritten (its history, normal force and overlap follow when the batch is added up).
  void wall_candidate(const ParticleStore& P, WallState& ws, int c, bool is_mesh, const PlaneNow* plane,
                      WallScratch& w) const {
    WallCandidates& C = ws.candidates;
    const Wall& wall = ws.wall;
    int new_feature[kMaxMeshContacts];
    Vec3 new_normal[kMaxMeshContacts];
    const int i = C.particle[c];
    const Vec3 x_i = P.position.col(i);
    const double r_i = P.radius[i];
    w.points.clear();
    if (plane) {
      // As wall_contacts() for a plane (the sphere touches while its centre is within one radius of
      // either side), without mapping every sphere into the wall's body frame and back.
      const double distance = (x_i - plane->point).dot(plane->normal);
      if (distance < r_i && distance > -r_i) w.points.push_back({0, x_i - distance * plane->normal, plane->normal, distance});
    } else {
      const int* tris = is_mesh ? C.triangles.data() + C.tri_offset[c] : nullptr;
      const int n_tris = is_mesh ? C.tri_offset[c + 1] - C.tri_offset[c] : 0;
      wall_contacts(wall, ws.pose, x_i, r_i, tris, n_tris, w.scratch, w.points);
    }
    const int slots = C.slots;
    const int base = c * slots;
    const int live_before = C.active[c];
    const Vec3 w_wall = ws.pose.angular_velocity;
    WallBatch& B = w.batch;
    int live = 0;
    for (const WallContactPoint& cp : w.points) {
      const double overlap = r_i - cp.distance;
      if (overlap <= 0.0 || live == slots) continue;
      const int e = B.count++;
      // History follows the same feature, or failing that a contact with nearly the same normal
      // (a sphere sliding from one triangle of a flat face onto the next keeps its friction spring).
      int match = -1;
      for (int q = 0; q < live_before; ++q)
        if (C.feature[base + q] == cp.feature) match = q;
      if (match < 0)
        for (int q = 0; q < live_before; ++q)
          if (C.normal[base + q].dot(cp.normal) > 0.99) match = q;
      for (int q = 0; q < kStride; ++q)
        B.history[q][e] = match >= 0 ? C.history[size_t(base + match) * kStride + q] : 0.0;
      const Vec3& nrm = cp.normal;
      const double r_c = r_i - 0.5 * overlap;
      const Vec3 contact_point = x_i - r_c * nrm;
      const Vec3 v_wall = wall.velocity_at(ws.pose, contact_point);
      const Vec3 w_i = P.angular_velocity.col(i);
      const Vec3 v_rel = P.velocity.col(i) - v_wall - (r_c * w_i).cross(nrm);
      const Vec3 w_rel = w_i - w_wall;
      B.candidate[e] = c, B.slot[e] = live, B.particle[e] = i, B.pair[e] = P.material[i] * n_materials_ + wall.material;
      B.nx[e] = nrm.x(), B.ny[e] = nrm.y(), B.nz[e] = nrm.z(), B.overlap[e] = overlap, B.r[e] = r_i, B.r_c[e] = r_c;
      B.m_eff[e] = P.inv_mass[i] > 0.0 ? 1.0 / P.inv_mass[i] : P.mass[i];
      B.inv_I[e] = P.inv_inertia[i];
      B.vx[e] = v_rel.x(), B.vy[e] = v_rel.y(), B.vz[e] = v_rel.z();
      B.wx[e] = w_rel.x(), B.wy[e] = w_rel.y(), B.wz[e] = w_rel.z();
      B.px[e] = contact_point.x(), B.py[e] = contact_point.y(), B.pz[e] = contact_point.z();
      new_feature[live] = cp.feature;
      new_normal[live] = nrm;
      ++live;
    }
    for (int q = 0; q < live; ++q) {
      C.feature[base + q] = new_feature[q];
      C.normal[base + q] = new_normal[q];
    }
    C.active[c] = live;
  }

  // The contact law of wall batch entry e. A wall is a body of the particle's radius for the linear
  // series rule, and of infinite radius for Hertz (R* = r_i); see the sub-model headers. Walls are
  // never bonded: they take the contact law directly.
  DEMCAL_FORCE_INLINE static void entry_law(WallBatch& B, int e, const typename Normal::Params* normal,
                                            const typename Tangential::Params* tangential,
                                            const typename Adhesion::Params* adhesion,
                                            const typename Rolling::Params* rolling, double /*time*/, double dt) {
    const int p = B.pair[e];
    const PairConstants k{normal[p], tangential[p], adhesion[p], rolling[p]};
    const double r = B.r[e], r_c = B.r_c[e], overlap = B.overlap[e];
    double h[kSlots];
    for (int q = 0; q < kStride; ++q) h[q] = B.history[q][e];
    const Outcome o = contact_law(k, overlap, overlap, PlainVec3(B.nx[e], B.ny[e], B.nz[e]), r, r, r_c, r_c, r,
                                  B.m_eff[e], B.inv_I[e], PlainVec3(B.vx[e], B.vy[e], B.vz[e]),
                                  PlainVec3(B.wx[e], B.wy[e], B.wz[e]), dt, h, true);
    for (int q = 0; q < kStride; ++q) B.history[q][e] = h[q];
    B.fx[e] = o.force.x(), B.fy[e] = o.force.y(), B.fz[e] = o.force.z();
    B.tx[e] = o.torque_i.x(), B.ty[e] = o.torque_i.y(), B.tz[e] = o.torque_i.z();
    B.fn[e] = o.normal_force;
  }
  // The wall batch's laws, then its results added to the spheres, to the wall's sums (w) and to the
  // candidates' slots, in batch order.
  void flush_wall_batch(ParticleStore& P, WallState& ws, double dt, WallScratch& w) const {
    WallBatch& B = w.batch;
    run_laws(B, dt);
    WallCandidates& C = ws.candidates;
    for (int e = 0; e < B.count; ++e) {
      const int i = B.particle[e];
      const Vec3 force(B.fx[e], B.fy[e], B.fz[e]), contact_point(B.px[e], B.py[e], B.pz[e]);
      P.force.col(i) += force;
      P.torque.col(i) += Vec3(B.tx[e], B.ty[e], B.tz[e]);
      w.f_wall -= force;
      w.t_wall += (contact_point - ws.pose.centre).cross(-force);
      const size_t to = size_t(B.candidate[e]) * C.slots + B.slot[e];
      for (int q = 0; q < kStride; ++q) C.history[to * kStride + q] = B.history[q][e];
      C.normal_force[to] = B.fn[e];
      C.overlap[to] = B.overlap[e];
      w.worst = std::max(w.worst, B.overlap[e] / B.r[e]);
    }
    B.count = 0;
  }

  // Candidates [begin, end) of a wall, through the batch; a batch is run before it could overflow
  // with the next candidate's contacts.
  void wall_candidates(ParticleStore& P, WallState& ws, int begin, int end, bool is_mesh, const PlaneNow* plane,
                       double dt, WallScratch& w) const {
    w.batch.count = 0;
    const int room = kBatch - std::max(ws.candidates.slots, 1);
    for (int c = begin; c < end; ++c) {
      if (w.batch.count > room) flush_wall_batch(P, ws, dt, w);
      wall_candidate(P, ws, c, is_mesh, plane, w);
    }
    if (w.batch.count > 0) flush_wall_batch(P, ws, dt, w);
  }

  void compute_wall(System& s, WallState& ws, double& worst_out) {
    ParticleStore& P = s.particles;
    const int candidates = static_cast<int>(ws.candidates.particle.size());
    const double dt = s.settings.time_step;
    // A wall contact costs several times a sphere's integration: split from kMinWallCandidatesPerPart.
    const int parts = partitions_for(candidates, kMinWallCandidatesPerPart);
    const bool is_mesh = ws.wall.kind == WallKind::Mesh;
    const Wall& wall = ws.wall;
    const PlaneNow plane_now{ws.pose.centre + ws.pose.rotation * (wall.point - wall.motion.pivot),
                             ws.pose.rotation * wall.normal};
    const PlaneNow* plane = wall.kind == WallKind::Plane ? &plane_now : nullptr;
    ws.force.setZero();
    ws.torque.setZero();
    if (parts == 1) {
      // No OpenMP region (see parallel_for); the buffers are kept, so no allocation per step either.
      WallScratch& w = wall_scratch_;
      w.f_wall.setZero();
      w.t_wall.setZero();
      w.worst = 0.0;
      wall_candidates(P, ws, 0, candidates, is_mesh, plane, dt, w);
      ws.force += w.f_wall;
      ws.torque += w.t_wall;
      worst_out = std::max(worst_out, w.worst);
      return;
    }
    // A sphere is one candidate, so parts touch disjoint spheres; the wall's sums are added in part order.
    std::vector<Vec3> force_t(parts, Vec3::Zero()), torque_t(parts, Vec3::Zero());
    std::vector<double> worst(parts, 0.0);
    for_each_part(parts, team_for(candidates, kMinWallCandidatesPerPart), [&](int t) {
      WallScratch w;
      const int begin = int(std::int64_t(candidates) * t / parts), end = int(std::int64_t(candidates) * (t + 1) / parts);
      wall_candidates(P, ws, begin, end, is_mesh, plane, dt, w);
      force_t[t] = w.f_wall;
      torque_t[t] = w.t_wall;
      worst[t] = w.worst;
    });
    for (int t = 0; t < parts; ++t) {
      ws.force += force_t[t];
      ws.torque += torque_t[t];
      worst_out = std::max(worst_out, worst[t]);
    }
  }

  int n_materials_;
  double reach_ = 0.0;
  double time_ = 0.0;  // of the step being computed, for bond formation
  bool record_ = true;  // System::record_pair_forces of the step being computed
  std::vector<typename Normal::Params> normal_;
  std::vector<typename Tangential::Params> tangential_;
  std::vector<typename Adhesion::Params> adhesion_;
  std::vector<typename Rolling::Params> rolling_;
  std::vector<std::vector<std::vector<Foreign>>> foreign_;  // [source part][destination part]
  std::vector<Batch> batches_;  // one per part
  WallScratch wall_scratch_;  // the serial compute_wall's buffers
};

}  // namespace demcal::contact
