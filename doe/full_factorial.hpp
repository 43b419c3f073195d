#pragma once

#include "doe/design.hpp"

#include <vector>

namespace demcal::doe {

// Every combination of the given number of levels per dimension.  A dimension
// with k >= 2 levels takes the values i / (k - 1), i = 0..k-1; a 1-level
// dimension sits at the centre 0.5.  Rows are in odometer order: the last
// dimension varies fastest.  Throws std::invalid_argument for an empty level
// list, a level count below 1, or more than 2^27 points.
Design full_factorial(const std::vector<int>& levels);

}  // namespace demcal::doe
