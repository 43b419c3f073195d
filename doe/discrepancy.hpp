#pragma once

#include "doe/design.hpp"

namespace demcal::doe {

// Centered L2 discrepancy of a point set in [0, 1]^d (Hickernell 1998,
// Math. Comp. 67), from its closed form
//   CD^2 = (13/12)^d
//        - (2/n) sum_i prod_k (1 + |z_ik| / 2 - z_ik^2 / 2)
//        + (1/n^2) sum_i sum_j prod_k (1 + |z_ik| / 2 + |z_jk| / 2
//                                        - |x_ik - x_jk| / 2),
// with z = x - 1/2.  Returns CD itself, the square root (scipy.stats.qmc
// reports CD^2).  Lower is more uniform; it is invariant under reflections
// x -> 1 - x of any coordinate, so it does not favour a corner.
// O(n^2 d).  Throws std::invalid_argument for an empty design or values
// outside [0, 1].
double centered_l2_discrepancy(const Design& design);

}  // namespace demcal::doe
