#pragma once
// Compaction of a settled bed by a flat lid (see bed.hpp): the lid, a plane facing down across the
// whole footprint, starts just above the highest particle and comes down at a constant speed. The bulk
// density under it is the bed's mass over footprint area x (lid height - floor); the lid stops when
// that reaches the target, when the lid's pressure (its vertical force / footprint area) reaches
// max_pressure, or two largest diameters above the floor. Displacement control, because a target
// density is what labs state (seed 001: 1200 kg/m^3); the pressure cap keeps an unreachable target
// (soft or elastic spheres cannot pack much past 0.64) from crushing the bed until the watchdog trips.
#include "kernel/scenes/bed.hpp"
#include "kernel/sim/simulation.hpp"

namespace demcal {

// `settled` holds the bed (particles with ids >= first_mobile) at time 0. Returns the system with the
// lid removed again and its time reset to 0, ready to settle; `status` reports an unstable run.
System compact_bed(const System& settled, const BedSpec& spec, int first_mobile, CompactionResult& result,
                   RunStatus& status);

}  // namespace demcal
