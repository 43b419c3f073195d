#pragma once

#include "doe/design.hpp"

namespace demcal::doe {

// Box-Behnken three-level designs (Box & Behnken 1960, Technometrics 2), in
// coded levels -1, 0, +1.  Each run takes a block of factors through a 2^k
// factorial at +-1 while the other factors stay at 0:
//   d = 3, 4, 5: every pair of factors (k = 2), 12, 24, 40 runs;
//   d = 6: the six 3-factor blocks of Box & Behnken's partially balanced
//          incomplete block design, 48 runs;
//   d = 7: the seven 3-factor blocks of the balanced incomplete block design
//          with lambda = 1 (the Fano plane), 56 runs;
// followed by center_points runs at the origin.  A non-centre run therefore
// has d - 2 zeros for d <= 5 and d - 3 zeros for d = 6, 7.
// Throws std::invalid_argument unless 3 <= d <= 7 and center_points >= 0.
Eigen::MatrixXd box_behnken_coded(int d, int center_points);

// The coded design mapped to the unit cube (-1 -> 0, 0 -> 0.5, +1 -> 1).
Design box_behnken(int d, int center_points);

}  // namespace demcal::doe
