#pragma once
// How many OpenMP threads a loop over `n` items should use. Small systems (validation scenes, a few
// spheres) run serially: a parallel region costs microseconds of start-up and barrier, far more
// than the work, and much more when the cores are shared.
#include <omp.h>

namespace demcal {

constexpr int kMinItemsPerThread = 1000;

inline int threads_for(int n) {
  const int most = omp_get_max_threads();
  const int useful = n / kMinItemsPerThread;
  return useful < 1 ? 1 : (useful < most ? useful : most);
}

}  // namespace demcal
