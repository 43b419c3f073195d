#pragma once
// The critical time step of a scene, from the stiffest contact it can have. Each normal model states
// its limit for a pair of materials (critical_step() in its header: the Rayleigh time of the smallest
// sphere for hertz; sqrt(m* / k) of the lightest pair with the stiffest spring for the linear models, or
// seed 002's damped step (2 / omega) (sqrt(1 + eta^2) - eta) for 2D discs); a model with a spring of its
// own (bonded) adds its limit. This takes the smallest over every pair of materials that can meet and
// every wall. A run uses factor * critical (default factor 0.2, i.e. 20 % of Rayleigh).
#include <string>

#include "kernel/sim/system.hpp"

namespace demcal {

struct CriticalStep {
  double seconds = 0.0;
  std::string rule;  // "rayleigh", "linear_spring", "seed002_damped_linear" (2D) or "bond_spring"
  // The two limits behind `seconds` (its minimum): the contacts' and the parallel bonds' (infinite
  // without bonds). Multi-rate integration (SimulationSettings::substeps) runs at the contacts' step and
  // substeps the bonded material at the bonds'. With settings.substep_material set, that material's own
  // contacts (linear models) count in `bonds`, not `contacts`: they are integrated in the inner steps.
  double contacts = 0.0, bonds = 0.0;
};

double rayleigh_time(double radius, double density, double shear_modulus, double poisson);
CriticalStep critical_time_step(const System& s);

}  // namespace demcal
