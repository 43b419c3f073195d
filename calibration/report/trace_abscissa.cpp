#include "calibration/report/trace_abscissa.hpp"

#include <algorithm>
#include <array>
#include <string_view>

namespace demcal::calibration {

int trace_abscissa(const std::vector<std::string>& keys) {
  // The abscissae the scenes write: draft (travel), shear box (displacement), cone (base_depth),
  // confined compression (stress), lining (surcharge_per_metre, load_fraction), and time.
  constexpr std::array<std::string_view, 7> kAbscissae{"travel",        "displacement", "base_depth",
                                                        "stress",        "surcharge_per_metre",
                                                        "load_fraction", "time"};
  for (std::string_view name : kAbscissae) {
    const auto it = std::find(keys.begin(), keys.end(), name);
    if (it != keys.end()) return int(it - keys.begin());
  }
  return 0;
}

}  // namespace demcal::calibration
