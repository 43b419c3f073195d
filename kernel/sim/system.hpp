#pragma once
// The state of one DEM run: particles, materials, walls, contacts and settings. Plain data, so the
// force engine, the integrator and the output writers each read what they need.
#include <cstdint>
#include <string>
#include <vector>

#include "kernel/common/parallel.hpp"
#include "kernel/contact/model_choice.hpp"
#include "kernel/materials/material.hpp"
#include "kernel/neighbor/cell_grid.hpp"
#include "kernel/neighbor/pair_list.hpp"
#include "kernel/particles/clump.hpp"
#include "kernel/particles/particle_store.hpp"
#include "kernel/walls/wall.hpp"

namespace demcal {

struct WatchdogLimits {
  double max_overlap_fraction = 0.25;  // overlap / smaller radius above which a run is unstable [-]
  double max_speed = 0.0;              // [m/s]; 0: chosen from the scene (see Simulation::prepare)
  // Energy balance (kernel/sim/energy_balance.hpp): the run is unstable when the energy created since
  // the balance's lowest point exceeds this fraction of the largest kinetic + elastic energy seen [-];
  // 0 switches the test off.
  double max_energy_gain = 0.1;
  int energy_check_every = 50;  // steps between two evaluations of the balance
};

struct SimulationSettings {
  Vec3 gravity = Vec3(0.0, 0.0, -9.81);  // [m/s^2]
  double time_step = 0.0;                // [s], resolved before the run (time_step.hpp)
  double skin = 0.0;                     // Verlet skin [m]; 0: 10 % of the smallest diameter
  int sort_every = 20;                   // re-sort particles in memory every this many list rebuilds
  int dimension = 3;                     // 2: discs in the x-y plane, plane strain, unit thickness
  // Let the thread governor (thread_governor.hpp) run fewer of the configured threads while that is
  // faster (another process on the cores). Results are the same either way; benchmarks of scaling
  // switch it off to time a fixed team.
  bool govern_threads = true;
  WatchdogLimits watchdog;
  // Multi-rate integration of one stiff material (r-RESPA: Tuckerman, Berne & Martyna 1992). The forces
  // among particles of `substep_material` (a bonded lining, say, whose bonds need a step 100 times
  // smaller than the soil's contacts) advance in `substeps` inner velocity-Verlet steps of
  // time_step / substeps; every other force (gravity, walls, contacts with other materials) acts as an
  // impulse at the start and end of the outer time_step. Only that material's own pairs pay for the
  // small step. substeps 1 or substep_material -1: one step for everything.
  int substep_material = -1;
  int substeps = 1;
};

// Contact slots of one sphere against one wall, kept from step to step. Planes and cylinders have
// one slot per sphere; meshes up to kMaxMeshContacts (a sphere in a concave corner touches several).
constexpr int kMaxMeshContacts = 4;

struct WallCandidates {
  std::vector<int> particle;         // candidate sphere indices
  std::vector<int> tri_offset;       // mesh only: CSR into `triangles`, size particle.size() + 1
  std::vector<int> triangles;
  // Per candidate c and slot s (index c * slots + s):
  int slots = 1;
  std::vector<int> active;           // number of live slots of candidate c
  std::vector<int> feature;          // feature code of the slot's contact
  std::vector<Vec3> normal;          // its last normal, used to carry history across mesh features
  std::vector<double> history;       // stride doubles per slot
  std::vector<double> normal_force;  // [N]
  std::vector<double> overlap;       // [m]
};

struct WallState {
  Wall wall;
  WallPose pose;
  WallPose pose_at_build;
  Vec3 force = Vec3::Zero();         // on the wall this step [N]
  Vec3 torque = Vec3::Zero();        // about the moving pivot this step [N m]
  Vec3 force_sum = Vec3::Zero();     // sum over steps, for the run average
  Vec3 torque_sum = Vec3::Zero();
  double work = 0.0;                 // done by the wall on the particles so far [J]
  WallCandidates candidates;
};

// The pair contact pressed deepest in a step (largest overlap / smaller radius), which the overlap
// watchdog names: its pair-list slot (-1: no pair touches) and its normal force [N].
struct DeepestPair {
  double fraction = 0.0;
  int slot = -1;
  double normal_force = 0.0;

  // Takes `other` when it is pressed deeper (ties keep this one: the earlier in the list).
  void keep_deeper(const DeepestPair& other) {
    if (other.fraction > fraction) *this = other;
  }
};

struct StepTimers {
  double neighbor = 0.0, forces = 0.0, integration = 0.0;  // [s]
};

struct System {
  ParticleStore particles;
  ClumpStore clumps;  // rigid bodies whose members are particles with body >= 0
  MaterialTable materials;
  std::vector<WallState> walls;
  contact::ModelChoice model;
  SimulationSettings settings;

  PairList pairs;
  CellGrid grid;
  Eigen::Matrix3Xd position_at_build;
  double time = 0.0;       // [s]
  std::int64_t step = 0;
  int rebuilds = 0;
  std::int64_t broken_bonds = 0;  // bonds broken so far (`bonded` adhesion)
  double max_overlap_fraction_seen = 0.0;  // this step
  DeepestPair deepest_pair;                // this step
  // Whether the pair loop stores each touching pair's normal force and overlap in `pairs` this step.
  // Only diagnostics read them (the energy balance, contact episodes); the motion never depends on
  // them, and leaving them out saves the loop two write streams. Simulation turns it on for the steps
  // that read them.
  bool record_pair_forces = true;
  StepTimers timers;
};

// The pair loop's parts of the particles (PairList::row_parts), for the particle loops to follow
// (parallel.hpp); null where the loops run as one part or the pair list is not of these particles.
inline const std::vector<int>* particle_parts(const System& s) {
  const int n = s.particles.size();
  const int parts = partitions_for(n);
  if (parts <= 1 || int(s.pairs.offsets.size()) != n + 1) return nullptr;
  return &s.pairs.row_parts(parts);
}

}  // namespace demcal
