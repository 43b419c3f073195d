#pragma once

#include "doe/design.hpp"

#include <cstdint>

namespace demcal::doe {

// Maximin Latin hypercube of n points in d dimensions.  Every dimension is
// cut into n equal strata and each stratum holds exactly one point, at its
// centre (i + 0.5) / n, so the optimised spacing is exactly the one delivered.
//
// Starting from independent random permutations per column, the design is
// improved by maximin_iterations proposed exchanges of two entries within a
// column (the exchange keeps the Latin property), each accepted only when it
// lowers the Morris-Mitchell phi_p criterion with p = 50, a smooth surrogate
// of maximising the smallest pairwise distance (Morris & Mitchell 1995, J.
// Stat. Plann. Inference 43; exchange scheme after Ye, Li & Sudjianto 2000).
// maximin_iterations = 0 yields a plain random Latin hypercube.
// Deterministic in seed.  Throws std::invalid_argument unless n > 0, d > 0
// and maximin_iterations >= 0.
Design latin_hypercube(int n, int d, std::uint64_t seed,
                       int maximin_iterations = 2000);

// Smallest Euclidean distance between two rows; +infinity for fewer than two
// rows.  Exposed because it is the quantity maximin designs are judged by.
double min_pairwise_distance(const Design& design);

}  // namespace demcal::doe
