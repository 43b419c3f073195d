#pragma once
// An open furrow beside the draft_force tool: the soil a body ahead of it has already turned out.
//
// Seed 001 measured the middle body of a three-body plow: the front body, one working width to the
// right and ahead, has cut its slice and thrown it further right, so the middle body's slice turns
// into an open furrow instead of pushing against undisturbed soil, as a lone body's must. A furrow
// stands in for that front body: after the bed has settled (or come from the cache), the spheres
// whose centres lie in the furrow (the whole bin length, `width` to the right of the tool's cut, from
// the surface down to `depth`) are removed, and the bed settles again, so that the furrow wall takes
// the slope the soil holds. What it leaves out: the front body's thrown slice beyond the furrow, and
// the front body's passage disturbing the soil beside its cut.
//
// Scene key: "furrow": true, or {"width": w, "depth": h} [m]; the width defaults to the tool's throw
// (a plow body's working width), the depth to the scene's.
#include <cstdint>

#include "kernel/scenes/bed.hpp"

namespace demcal {

struct DraftFurrow {
  bool enabled = false;
  double width = 0.0, depth = 0.0;  // [m]
  double y_lo = 0.0, y_hi = 0.0;    // the furrow's y range in the scene frame [m]
};

struct FurrowCut {
  int removed = 0;             // spheres taken out
  double settle_time = 0.0;    // [s] simulated while the furrow wall came to rest
  std::int64_t settle_steps = 0;
  bool settled = false;        // the settling criterion was met within its max_time
  RunStatus status;            // an unstable settling ends the scene
};

// Cuts the furrow into `bed` (its system is replaced by the bed with the furrow, at rest, clock at 0)
// with the bed's own settling criteria. Spheres only: a bed with clumps throws std::logic_error.
FurrowCut cut_furrow(Bed& bed, const DraftFurrow& furrow, const SettleCriteria& criteria, double floor_z);

}  // namespace demcal
