#pragma once

#include <string>
#include <vector>

namespace demcal::doe {

// Cartesian product of per-slot alternatives, e.g. contact-model choices
// normal x tangential x adhesion x rolling.  Combinations come in
// lexicographic order of the input lists: the first slot varies slowest and
// each slot follows its own list order.  Which combinations are physically
// valid is decided by the caller.  No slots give one empty combination (the
// empty product); a slot with no alternatives gives none.
std::vector<std::vector<std::string>> cross_product(
    const std::vector<std::vector<std::string>>& slots);

}  // namespace demcal::doe
