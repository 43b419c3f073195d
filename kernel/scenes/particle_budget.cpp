#include "kernel/scenes/particle_budget.hpp"

#include <cmath>
#include <sstream>

#include "kernel/common/input_error.hpp"

namespace demcal {

std::int64_t spheres_within_budget(double spheres, const std::string& file, const std::string& json_path) {
  const double bytes = spheres * kBytesPerSphere;
  if (std::isfinite(bytes) && bytes <= kMemoryBudgetBytes) return std::int64_t(std::llround(std::max(spheres, 0.0)));
  std::ostringstream o;
  o.precision(3);
  o << "would need about " << spheres << " spheres, an estimated " << bytes / (1024.0 * 1024 * 1024) << " GiB ("
    << int(kBytesPerSphere) << " bytes per sphere), above the memory budget of "
    << kMemoryBudgetBytes / (1024.0 * 1024 * 1024) << " GiB; use larger particles, a lower fill height or a count";
  throw InputError(input_message(file, json_path, o.str()));
}

}  // namespace demcal
