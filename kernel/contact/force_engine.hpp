#pragma once
// Contact forces for the whole system. The combination of sub-models is chosen at run time, but each
// combination has its own compiled loop (ContactLoop<Normal, Tangential, Adhesion, Rolling>), so the
// per-contact code is monomorphic: one virtual call per step, none per contact.
#include <memory>
#include <vector>

#include "kernel/sim/system.hpp"

namespace demcal::contact {

// Force m g and zero torque on particle i: where a step's contact forces start. The one expression
// of it, so that the integrator's kick pass (Simulation::step) and compute() give the same bits.
inline void set_weight_load(ParticleStore& P, int i, const Vec3& g) {
  P.force.col(i) = P.mass[i] * g;
  P.torque.col(i).setZero();
}
// set_weight_load on every particle.
void set_weight_loads(System& s);

class ForceEngine {
 public:
  virtual ~ForceEngine() = default;
  // Sets every particle's force to its weight and its torque to zero (set_weight_loads), then adds
  // every contact (add_contacts).
  void compute(System& s) {
    set_weight_loads(s);
    add_contacts(s);
  }
  // Adds every particle-particle and particle-wall contact to forces and torques that already hold the
  // weights alone: the integrator sets them in its kick pass, which reads the old ones last.
  // Also records System::max_overlap_fraction_seen and deepest_pair, each wall contact's normal force
  // and overlap, and each pair's where System::record_pair_forces asks for them.
  // With multi-rate integration (SimulationSettings::substeps > 1) the pairs of two substep-material
  // particles are left out here; compute_fast() does them.
  virtual void add_contacts(System& s) = 0;
  // Multi-rate: the forces and torques of the pairs among the particles `fast` (all of
  // settings.substep_material) alone, written to `force` and `torque` at those particles' columns, for
  // an inner step `dt` at time `time` (bond formation). Records their pairs' normal forces and
  // overlaps, and returns the deepest of those pairs.
  virtual DeepestPair compute_fast(System& s, const std::vector<int>& fast, Eigen::Matrix3Xd& force,
                                   Eigen::Matrix3Xd& torque, double dt, double time) = 0;
  // History doubles per contact for this combination.
  virtual int history_stride() const = 0;
  // How far beyond contact a touching pair still interacts (JKR), added to the neighbour cutoff [m].
  virtual double interaction_reach() const = 0;
};

// The engine of s.model, with its per-material-pair constants resolved from s.materials.
std::unique_ptr<ForceEngine> make_force_engine(const System& s);

}  // namespace demcal::contact
