#pragma once
// One DEM run: velocity Verlet integration of translation and rotation under gravity, contact forces
// from the chosen model, neighbour lists rebuilt when something has moved more than half the skin,
// and a watchdog that ends the run with a reason instead of producing NaN (non-finite state, speed,
// overlap) or running on while the integration creates energy (energy_balance.hpp).
#include <memory>
#include <string>
#include <vector>

#include "kernel/contact/force_engine.hpp"
#include "kernel/sim/energy_balance.hpp"
#include "kernel/sim/system.hpp"
#include "kernel/sim/thread_governor.hpp"

namespace demcal {

struct RunStatus {
  bool stable = true;
  std::string reason;  // why the run was stopped, naming the particle, the step and the quantity
};

class Simulation {
 public:
  // `system.settings.time_step` must already be resolved (resolve_time_step in the scene layer).
  explicit Simulation(System system);

  // Advances one step; false once the watchdog has stopped the run (see status()).
  bool step();
  // Advances up to `steps` steps, stopping early when unstable. Returns the number taken.
  std::int64_t run(std::int64_t steps);

  const RunStatus& status() const { return status_; }
  System& system() { return s_; }
  const System& system() const { return s_; }

  double kinetic_energy() const;  // translational + rotational [J]
  // The watchdog's energy balance at its last check (see energy_balance.hpp).
  const EnergyBalance& energy_balance() const { return balance_; }
  // CPU-thread seconds spent in the energy balance so far (its share of the watchdog's cost) [s].
  double energy_balance_seconds() const { return balance_seconds_; }
  // The team of threads the loops use now, of the configured omp_get_max_threads().
  const ThreadGovernor& governor() const { return governor_; }
  // Index of the particle whose input id is `id` (particles are re-sorted in memory).
  int index_of(int id) const;
  // Record every pair's normal force and overlap at every step (System::record_pair_forces), for an
  // observer that reads them after each step (contact episodes). Off: only on the energy balance's steps.
  void keep_pair_forces(bool keep) { keep_pair_forces_ = keep; }

 private:
  void rebuild(bool sort);
  void rebuild_wall_candidates();
  // measured_max2: the largest squared displacement since the last build, when the step measured it
  // already; negative: measure it here.
  bool needs_rebuild(double measured_max2) const;
  void move_walls();
  void constrain_to_plane();
  // Multi-rate: the substepped pairs' deepest contact into the step's (System::deepest_pair).
  void add_fast_deepest();
  // first_bad: the first runaway or non-finite particle when the step looked already (n: none);
  // negative: look here.
  bool check_state(int first_bad = -1);
  bool is_bad(int i) const;
  bool check_energy();
  void stop(std::string reason);
  bool multirate() const { return s_.settings.substeps > 1 && !fast_.empty(); }
  void find_fast_particles();
  void substep_fast(double dt_outer);

  System s_;
  std::unique_ptr<contact::ForceEngine> engine_;
  RunStatus status_;
  double max_speed_ = 0.0;    // watchdog limit [m/s]
  double wall_extent_ = 0.0;  // bound on distances from wall pivots to the particles [m]
  // Multi-rate integration (settings.substeps > 1): the substep material's particles, in index order,
  // and the forces and torques among them alone (the rest of their load is in particles.force/torque).
  std::vector<int> fast_;
  Eigen::Matrix3Xd fast_force_, fast_torque_;
  Eigen::Matrix3Xd fast_at_;  // their positions at the start of a step
  DeepestPair fast_deepest_;  // over the last step's substeps
  EnergyBalance balance_;
  double balance_seconds_ = 0.0;
  ThreadGovernor governor_;
  bool keep_pair_forces_ = false;
  // The pair list before the current one, kept for its memory: the next rebuild builds into it.
  PairList spare_pairs_;
};

}  // namespace demcal
