#pragma once
// Which array of a stored series is its abscissa. A scene writes its series abscissa first (the plow's
// travel, the shear box's displacement, ...), but the store keeps a series as a JSON object, whose
// keys come back sorted: the plow's trace would be drawn against Rx. So the abscissa is found by its
// name, the first of the names the scenes use; a series with none of them keeps its first array.
#include <string>
#include <vector>

namespace demcal::calibration {

// The index in `keys` (a series' array names) of its abscissa; 0 when none is a known one.
int trace_abscissa(const std::vector<std::string>& keys);

}  // namespace demcal::calibration
