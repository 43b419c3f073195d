#include "kernel/sim/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <omp.h>

#include "kernel/common/format.hpp"
#include "kernel/common/parallel.hpp"
#include "kernel/sim/step_cap.hpp"

namespace demcal {

Simulation::Simulation(System system)
    : s_(std::move(system)), governor_(omp_get_max_threads(), s_.settings.govern_threads) {
  ParticleStore& P = s_.particles;
  if (s_.settings.skin <= 0.0) {
    const double r_min = P.size() > 0 ? P.radius.minCoeff() : 1.0;
    s_.settings.skin = 0.2 * r_min;  // 10 % of the smallest diameter
  }
  // Watchdog speed: ten times the fastest thing the scene sets in motion (initial particle speeds,
  // wall surface speeds, free fall over the particles' height range), at least 1 m/s.
  double extent = 0.0, v_ref = 0.0;
  if (P.size() > 0) {
    extent = (P.position.rowwise().maxCoeff() - P.position.rowwise().minCoeff()).norm() + 2.0 * P.radius.maxCoeff();
    v_ref = P.velocity.colwise().norm().maxCoeff();
  }
  wall_extent_ = extent;
  for (WallState& w : s_.walls) {
    // Where the motion puts the wall at the system's time, which need not be 0 (a restart, a later
    // phase of a scene).
    w.pose = w.wall.pose_at(s_.time);
    w.pose_at_build = w.pose;
    wall_extent_ = std::max(wall_extent_, (w.wall.motion.pivot - (P.size() ? Vec3(P.position.col(0)) : Vec3::Zero())).norm() + extent);
    v_ref = std::max(v_ref, w.wall.motion.velocity.norm() + std::abs(w.wall.motion.angular_speed) * w.wall.extent(wall_extent_));
  }
  v_ref = std::max(v_ref, std::sqrt(2.0 * s_.settings.gravity.norm() * extent));
  max_speed_ = s_.settings.watchdog.max_speed > 0.0 ? s_.settings.watchdog.max_speed : std::max(10.0 * v_ref, 1.0);
  s_.settings.watchdog.max_speed = max_speed_;

  place_members(s_.clumps, P);
  engine_ = contact::make_force_engine(s_);
  s_.pairs.stride = engine_->history_stride();
  rebuild(true);
  if (multirate()) {
    fast_force_ = Eigen::Matrix3Xd::Zero(3, P.size());
    fast_torque_ = Eigen::Matrix3Xd::Zero(3, P.size());
    const double h = s_.settings.time_step / s_.settings.substeps;
    fast_deepest_ = engine_->compute_fast(s_, fast_, fast_force_, fast_torque_, h, s_.time);
  }
  s_.record_pair_forces = true;  // the energy balance starts from them
  engine_->compute(s_);
  constrain_to_plane();
  add_fast_deepest();
  gather_member_loads(s_.clumps, s_.particles);
  balance_.start(s_, kinetic_energy());
  check_state();
}

void Simulation::find_fast_particles() {
  fast_.clear();
  if (s_.settings.substeps <= 1 || s_.settings.substep_material < 0) return;
  const ParticleStore& P = s_.particles;
  for (int i = 0; i < P.size(); ++i)
    if (P.material[i] == s_.settings.substep_material && P.body[i] < 0) fast_.push_back(i);
}

// The inner loop of an r-RESPA step: `substeps` velocity-Verlet steps of the substep material under the
// forces among its own particles, while everything else drifts. The outer half kicks (all forces but
// these) are done by step().
void Simulation::substep_fast(double dt_outer) {
  ParticleStore& P = s_.particles;
  const int m = s_.settings.substeps;
  const double h = dt_outer / m;
  const bool plane = s_.settings.dimension == 2;
  for (int sub = 1; sub <= m; ++sub) {
    for (int i : fast_) {
      P.velocity.col(i) += (0.5 * h * P.inv_mass[i]) * fast_force_.col(i);
      P.angular_velocity.col(i) += (0.5 * h * P.inv_inertia[i]) * fast_torque_.col(i);
      P.position.col(i) += h * P.velocity.col(i);
    }
    const DeepestPair deepest = engine_->compute_fast(s_, fast_, fast_force_, fast_torque_, h, s_.time + sub * h);
    if (sub == 1) fast_deepest_ = deepest;
    else fast_deepest_.keep_deeper(deepest);
    for (int i : fast_) {
      if (plane) {
        fast_force_(2, i) = 0.0;
        fast_torque_(0, i) = fast_torque_(1, i) = 0.0;
      }
      P.velocity.col(i) += (0.5 * h * P.inv_mass[i]) * fast_force_.col(i);
      P.angular_velocity.col(i) += (0.5 * h * P.inv_inertia[i]) * fast_torque_.col(i);
    }
  }
}

int Simulation::index_of(int id) const {
  const auto& ids = s_.particles.id;
  for (int k = 0; k < static_cast<int>(ids.size()); ++k)
    if (ids[k] == id) return k;
  return -1;
}

void Simulation::stop(std::string reason) {
  if (!status_.stable) return;
  status_.stable = false;
  status_.reason = std::move(reason);
}

double Simulation::kinetic_energy() const {
  const ParticleStore& P = s_.particles;
  // In the pair loop's parts: each thread reads the lines it wrote (parallel.hpp).
  double e = parallel_sum(P.size(), 0.0, [&](int i) {
    if (P.fixed[i] || P.body[i] >= 0) return 0.0;  // clump members count through their clump
    return 0.5 * P.mass[i] * P.velocity.col(i).squaredNorm() + 0.5 * P.inertia[i] * P.angular_velocity.col(i).squaredNorm();
  }, particle_parts(s_));
  const ClumpStore& C = s_.clumps;
  for (int c = 0; c < C.size(); ++c) e += 0.5 * C.mass[c] * C.velocity[c].squaredNorm() + C.rotational_energy(c);
  return e;
}

void Simulation::add_fast_deepest() {
  if (!multirate()) return;
  s_.max_overlap_fraction_seen = std::max(s_.max_overlap_fraction_seen, fast_deepest_.fraction);
  s_.deepest_pair.keep_deeper(fast_deepest_);
}

void Simulation::constrain_to_plane() {
  if (s_.settings.dimension != 2) return;
  // Plane strain: discs move in x-y and spin about z only.
  s_.particles.force.row(2).setZero();
  s_.particles.torque.row(0).setZero();
  s_.particles.torque.row(1).setZero();
}

void Simulation::move_walls() {
  for (WallState& w : s_.walls) w.pose = w.wall.pose_at(s_.time);
}

bool Simulation::needs_rebuild(double measured_max2) const {
  const ParticleStore& P = s_.particles;
  const int n = P.size();
  // The step's drift measured it already unless clumps or substeps moved particles after the drift.
  const double max2 = measured_max2 >= 0.0 ? measured_max2 : parallel_max(n, [&](int i) {
    return (P.position.col(i) - s_.position_at_build.col(i)).squaredNorm();
  });
  const double half = 0.5 * s_.settings.skin;
  const double moved = std::sqrt(max2);
  if (moved > half) return true;
  for (const WallState& w : s_.walls) {
    if (!w.wall.moves()) continue;
    const Eigen::AngleAxisd turned(w.pose.rotation * w.pose_at_build.rotation.transpose());
    const double wall_moved = (w.pose.centre - w.pose_at_build.centre).norm() + std::abs(turned.angle()) * w.wall.extent(wall_extent_);
    if (moved + wall_moved > s_.settings.skin) return true;
  }
  return false;
}

void Simulation::rebuild(bool sort) {
  ParticleStore& P = s_.particles;
  const int n = P.size();
  const double r_max = n > 0 ? P.radius.maxCoeff() : 0.0;
  // Adhesion acting beyond contact (JKR) widens the cutoff by its reach.
  const double cutoff_skin = s_.settings.skin + engine_->interaction_reach();
  const double cell = 2.0 * r_max + cutoff_skin;
  const std::int64_t max_cells = 8 * std::int64_t(std::max(n, 1)) + 1000;
  std::vector<int> old_to_new(n);
  for (int i = 0; i < n; ++i) old_to_new[i] = i;
  s_.grid.build(P.position, cell, max_cells);
  if (sort) {
    // Cell order (z, then y, then x): neighbours in space become neighbours in memory.
    const std::vector<int> order = s_.grid.sorted();
    P.permute(order);
    for (int k = 0; k < n; ++k) old_to_new[order[k]] = k;
    if (fast_force_.cols() == n) {  // the substep material's own forces follow their particles
      const Eigen::Matrix3Xd f = fast_force_, t = fast_torque_;
      for (int k = 0; k < n; ++k) {
        fast_force_.col(k) = f.col(order[k]);
        fast_torque_.col(k) = t.col(order[k]);
      }
    }
    s_.grid.build(P.position, cell, max_cells);
    // Wall candidates refer to particle indices: remap them so their history can be carried.
    for (WallState& w : s_.walls)
      for (int& i : w.candidates.particle) i = old_to_new[i];
  }
  PairList& fresh = spare_pairs_;
  fresh.stride = s_.pairs.stride;
  build_pair_list(P.position, P.radius, cutoff_skin, s_.grid, fresh, s_.clumps.size() > 0 ? &P.body : nullptr);
  if (!s_.pairs.offsets.empty()) carry_history(s_.pairs, old_to_new, fresh);
  std::swap(s_.pairs, fresh);
  rebuild_wall_candidates();
  s_.position_at_build.resize(3, n);
  parallel_for(n, [&](int i) { s_.position_at_build.col(i) = P.position.col(i); });
  for (WallState& w : s_.walls) w.pose_at_build = w.pose;
  ++s_.rebuilds;
  find_fast_particles();
}

void Simulation::rebuild_wall_candidates() {
  const ParticleStore& P = s_.particles;
  const int n = P.size();
  const int stride = s_.pairs.stride;
  const double skin = s_.settings.skin;
  for (WallState& w : s_.walls) {
    const bool mesh = w.wall.kind == WallKind::Mesh;
    WallCandidates fresh;
    fresh.slots = mesh ? kMaxMeshContacts : 1;
    // Each part of the particles finds its own candidates; the parts' lists are then joined in
    // particle order, so the list is the same whatever the team.
    struct Found {
      std::vector<int> particle, triangles, tri_count;
    };
    const int parts = partitions_for(n);
    std::vector<Found> found(parts);
    for_each_part(parts, team_for(n), [&](int p) {
      Found& mine = found[p];
      std::vector<int> tris;
      for (int i = int(std::int64_t(n) * p / parts); i < int(std::int64_t(n) * (p + 1) / parts); ++i) {
        if (mesh) {
          mesh_candidates(w.wall, w.pose, P.position.col(i), P.radius[i], skin, tris);
          if (tris.empty()) continue;
          mine.triangles.insert(mine.triangles.end(), tris.begin(), tris.end());
          mine.tri_count.push_back(static_cast<int>(tris.size()));
        } else if (!wall_within_reach(w.wall, w.pose, P.position.col(i), P.radius[i], skin)) {
          continue;
        }
        mine.particle.push_back(i);
      }
    });
    fresh.tri_offset.push_back(0);
    for (const Found& f : found) {
      fresh.particle.insert(fresh.particle.end(), f.particle.begin(), f.particle.end());
      fresh.triangles.insert(fresh.triangles.end(), f.triangles.begin(), f.triangles.end());
      for (int c : f.tri_count) fresh.tri_offset.push_back(fresh.tri_offset.back() + c);
    }
    const size_t slots = fresh.particle.size() * fresh.slots;
    fresh.active.assign(fresh.particle.size(), 0);
    fresh.feature.assign(slots, 0);
    fresh.normal.assign(slots, Vec3::Zero());
    fresh.history.assign(slots * stride, 0.0);
    fresh.normal_force.assign(slots, 0.0);
    fresh.overlap.assign(slots, 0.0);
    // Carry live slots over by particle index (already remapped after a re-sort).
    const WallCandidates& old = w.candidates;
    std::vector<int> old_of(n, -1);
    for (int c = 0; c < static_cast<int>(old.particle.size()); ++c)
      if (old.active[c] > 0) old_of[old.particle[c]] = c;
    for (int c = 0; c < static_cast<int>(fresh.particle.size()); ++c) {
      const int o = old_of[fresh.particle[c]];
      if (o < 0) continue;
      const int live = old.active[o];
      fresh.active[c] = live;
      for (int q = 0; q < live; ++q) {
        const size_t from = size_t(o) * old.slots + q, to = size_t(c) * fresh.slots + q;
        fresh.feature[to] = old.feature[from];
        fresh.normal[to] = old.normal[from];
        fresh.normal_force[to] = old.normal_force[from];
        fresh.overlap[to] = old.overlap[from];
        std::copy_n(old.history.begin() + from * stride, stride, fresh.history.begin() + to * stride);
      }
    }
    w.candidates = std::move(fresh);
  }
}

// Runs for every particle every step, so it is one test of one sum instead of six: a NaN or an
// infinity in any component makes the sum non-finite (inf - inf is NaN), and finite components can
// only sum to infinity beyond 1e308 m, which is as bad. A NaN velocity fails the speed test.
[[gnu::always_inline]] inline bool Simulation::is_bad(int i) const {
  const ParticleStore& P = s_.particles;
  const double v2 = P.velocity.col(i).squaredNorm();
  const double sum = P.position.col(i).sum() + P.angular_velocity.col(i).sum();
  return !(v2 <= max_speed_ * max_speed_) || !std::isfinite(sum);
}

bool Simulation::check_state(int first_bad) {
  const ParticleStore& P = s_.particles;
  const int n = P.size();
  // The step's last kick looked for it already unless clumps set their members' velocities after it.
  const int bad = first_bad >= 0 ? first_bad : parallel_first(n, [&](int i) { return is_bad(i); }, particle_parts(s_));
  if (bad == n && s_.max_overlap_fraction_seen <= s_.settings.watchdog.max_overlap_fraction) return true;
  // Only a stopping step formats its message: an ostringstream every step costs as much as a small
  // system's forces.
  const std::string where = " at step " + std::to_string(s_.step) + " (t = " + format_g(s_.time) + " s)";
  if (bad < n) {
    const int id = P.id[bad];
    if (!P.position.col(bad).allFinite() || !P.velocity.col(bad).allFinite() || !P.angular_velocity.col(bad).allFinite()) {
      stop("non-finite state: particle " + std::to_string(id) + where + " has a NaN or infinite position, velocity or angular velocity");
    } else {
      const double v = P.velocity.col(bad).norm();
      stop("runaway kinetic energy: particle " + std::to_string(id) + where + " has speed " + format_g(v) +
           " m/s (kinetic energy " + format_g(0.5 * P.mass[bad] * v * v) + " J), above the watchdog limit " +
           format_g(max_speed_) + " m/s");
    }
    return false;
  }
  const double limit = s_.settings.watchdog.max_overlap_fraction;
  if (s_.max_overlap_fraction_seen > limit) {
    // Name the worst contact: the deepest pair, which the force loop found, then the walls' contacts.
    // Where it is and how hard it is pressed, so a user can tell a jam against a tool from a pour.
    double worst = 0.0, force = 0.0;
    Vec3 at = Vec3::Zero();
    std::string who;
    if (const DeepestPair& d = s_.deepest_pair; d.slot >= 0) {
      const PairList& L = s_.pairs;
      const int i = int(std::upper_bound(L.offsets.begin(), L.offsets.end(), d.slot) - L.offsets.begin()) - 1;
      const int j = L.neighbor[d.slot];
      worst = d.fraction;
      force = d.normal_force;
      at = 0.5 * (P.position.col(i) + P.position.col(j));
      who = "particles " + std::to_string(P.id[i]) + " and " + std::to_string(P.id[j]);
    }
    for (const WallState& w : s_.walls)
      for (int c = 0; c < static_cast<int>(w.candidates.particle.size()); ++c)
        for (int q = 0; q < w.candidates.active[c]; ++q) {
          const int i = w.candidates.particle[c];
          const size_t slot = size_t(c) * w.candidates.slots + q;
          const double f = w.candidates.overlap[slot] / P.radius[i];
          if (f > worst) {
            worst = f;
            force = w.candidates.normal_force[slot];
            at = P.position.col(i);
            who = "particle " + std::to_string(P.id[i]) + " and wall '" + w.wall.name + "'";
          }
        }
    stop("excessive overlap: " + who + where + " overlap by " + format_g(100.0 * worst) +
         " % of the smaller radius, above the watchdog limit " + format_g(100.0 * limit) + " % (normal force " +
         format_g(force) + " N, near (" + format_g(at.x()) + ", " + format_g(at.y()) + ", " + format_g(at.z()) +
         ") m)");
    return false;
  }
  return true;
}

bool Simulation::step() {
  if (!status_.stable) return false;
  if (const std::int64_t cap = step_cap(); cap > 0 && s_.step >= cap) {
    note_step_cap_reached();
    stop("stopped at the step cap of " + std::to_string(cap) + " steps (--max-steps)");
    return false;
  }
  ParticleStore& P = s_.particles;
  const int n = P.size();
  const double dt = s_.settings.time_step;
  double t0 = omp_get_wtime();
  split_a_loop = false;
  // Multi-rate: the substep material drifts in its own inner steps (substep_fast), not here.
  fast_at_.resize(3, Eigen::Index(fast_.size()));
  for (size_t k = 0; k < fast_.size(); ++k) fast_at_.col(k) = P.position.col(fast_[k]);
  // Half kick and drift, measuring how far each particle is from where the neighbour list was built
  // in the same pass (when nothing moves particles after it). Then too nothing reads the old forces
  // after this pass, so it also sets them to the weights the contact forces start from: one pass over
  // the particles fewer than the engine's own compute(), the same bits.
  const bool drift_is_last = s_.clumps.size() == 0 && !multirate();
  const Vec3 g = s_.settings.gravity;
  const double moved2 = parallel_max(n, [&](int i) {
    P.velocity.col(i) += (0.5 * dt * P.inv_mass[i]) * P.force.col(i);
    P.angular_velocity.col(i) += (0.5 * dt * P.inv_inertia[i]) * P.torque.col(i);
    P.position.col(i) += dt * P.velocity.col(i);
    if (!drift_is_last) return 0.0;
    contact::set_weight_load(P, i, g);
    return (P.position.col(i) - s_.position_at_build.col(i)).squaredNorm();
  }, particle_parts(s_));
  if (multirate()) {
    for (size_t k = 0; k < fast_.size(); ++k) P.position.col(fast_[k]) = fast_at_.col(k);
    substep_fast(dt);
  }
  if (s_.clumps.size() > 0) {
    kick_clumps(s_.clumps, 0.5 * dt);
    drift_clumps(s_.clumps, dt);
    place_members(s_.clumps, P);
  }
  s_.time += dt;
  ++s_.step;
  move_walls();
  double t1 = omp_get_wtime();
  s_.timers.integration += t1 - t0;
  if (needs_rebuild(drift_is_last ? moved2 : -1.0)) rebuild(s_.rebuilds % std::max(s_.settings.sort_every, 1) == 0);
  const double t2 = omp_get_wtime();
  s_.timers.neighbor += t2 - t1;
  s_.record_pair_forces = keep_pair_forces_ || balance_.due(s_.step);
  if (drift_is_last) engine_->add_contacts(s_);
  else engine_->compute(s_);
  constrain_to_plane();
  add_fast_deepest();
  for (WallState& w : s_.walls) {
    w.force_sum += w.force;
    w.torque_sum += w.torque;
  }
  const double t3 = omp_get_wtime();
  s_.timers.forces += t3 - t2;
  // The second half kick, looking for a runaway or non-finite particle in the same pass.
  const bool kick_is_last = s_.clumps.size() == 0;
  const int first_bad = parallel_first(n, [&](int i) {
    P.velocity.col(i) += (0.5 * dt * P.inv_mass[i]) * P.force.col(i);
    P.angular_velocity.col(i) += (0.5 * dt * P.inv_inertia[i]) * P.torque.col(i);
    return kick_is_last && is_bad(i);
  }, particle_parts(s_));
  if (s_.clumps.size() > 0) {
    gather_member_loads(s_.clumps, P);
    kick_clumps(s_.clumps, 0.5 * dt);
    place_members(s_.clumps, P);
  }
  bool ok = check_state(kick_is_last ? first_bad : -1);
  const double t4 = omp_get_wtime();
  balance_.account_step(s_, dt);
  ok = ok && check_energy();
  const double t5 = omp_get_wtime();
  balance_seconds_ += t5 - t4;
  s_.timers.integration += t5 - t3;
  governor_.after_step(t5 - t0, split_a_loop);
  return ok;
}

bool Simulation::check_energy() {
  if (!balance_.due(s_.step)) return true;
  std::string why = balance_.check(s_, kinetic_energy());
  if (why.empty()) return true;
  stop(std::move(why));
  return false;
}

std::int64_t Simulation::run(std::int64_t steps) {
  std::int64_t done = 0;
  while (done < steps && step()) ++done;
  return done;
}

}  // namespace demcal
