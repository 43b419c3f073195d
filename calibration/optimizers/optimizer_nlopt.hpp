#pragma once
// NLopt over the unit box: any algorithm by name ("LN_BOBYQA", "GN_DIRECT_L", "LD_MMA", ...).
#include <cstdint>
#include <string>

#include "calibration/optimizers/optimizer.hpp"
#include "calibration/study/study.hpp"

namespace demcal::calibration {

// Minimises from the centre of [0, 1]^dims with the algorithm of spec.method ("nlopt:<NAME>"),
// stopping at spec.max_evaluations distinct points, xtol_rel or ftol_rel. Gradient-based
// algorithms (LD_*, GD_*) get central differences of step spec.relative_step (unit coordinates,
// so a fraction of each range), 2 x dims extra points per gradient. Algorithms that need a local
// optimiser (MLSL, AUGLAG) get LN_BOBYQA with the same tolerances. `seed` seeds NLopt's random
// numbers (stochastic algorithms), so a replayed campaign asks for the same points. A failed
// evaluation is handed to NLopt as failure_penalty() and the optimiser goes on.
OptimizerResult minimise_nlopt(const OptimizerSpec& spec, int dims, Evaluator& evaluator, std::uint64_t seed);

}  // namespace demcal::calibration
