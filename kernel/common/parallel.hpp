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

// body(i) for every i in [0, n), statically split over threads_for(n) threads. With one thread the
// loop runs here, outside OpenMP: entering a region costs ~3 us even for a team of one (measured),
// which is most of a step of a 64-sphere scene. Same order of i as a one-thread region: bit-identical.
template <class Body>
inline void parallel_for(int n, Body&& body) {
  const int threads = threads_for(n);
  if (threads == 1) {
    for (int i = 0; i < n; ++i) body(i);
    return;
  }
#pragma omp parallel for schedule(static) num_threads(threads)
  for (int i = 0; i < n; ++i) body(i);
}

}  // namespace demcal
