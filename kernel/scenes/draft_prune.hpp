#pragma once
// The draft_force scene's saving of choice: spheres the tool has left far behind are removed, so the
// rest of the travel no longer pays for them. A sphere more than `behind` [m] behind the tool's rear
// (x below it) cannot reach the tool again: the furrow it lies in is what the tool has already made.
//
// Removal rebuilds the System from the kept spheres with their contact history (pair springs and the
// tool and wall slots), so the soil near the tool does not notice: Simulation's constructor carries
// that history as it does after a re-sort. The constructor places walls where their motion puts them
// at the system time; the moving tool is re-based all the same (its mesh moved to where it is now, the
// clock restarted at 0, the caller keeping the time offset), which leaves the pose the same. Clumps are not handled (their members would need removing
// together): prune_behind refuses a System that has any.
#include <cstdint>
#include <memory>
#include <vector>

#include "kernel/sim/simulation.hpp"

namespace demcal {

// A copy of `s` with only the particles whose `keep` entry is 1, histories remapped. Throws
// std::logic_error for a system with clumps.
System subset_with_history(const System& s, const std::vector<std::uint8_t>& keep);

// Moves wall `w`'s (pure translation) motion to time 0: the mesh is translated to its pose at
// `s.time`, the pivot with it, and s.time is set to 0. Returns the time that was removed.
double rebase_clock(System& s, int moving_wall);

}  // namespace demcal
