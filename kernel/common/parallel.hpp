#pragma once
// How the kernel's loops are split over OpenMP threads.
//
// A loop over n items is cut into partitions_for(n) parts: the configured thread count (the scene's
// "threads", OMP_NUM_THREADS, or the cores), fewer for small n. Whatever a loop sums across parts (the
// forces a part adds to particles owned by a later part, a wall's force) is added in part order, so a
// run's results depend on that count and never on how many threads run the parts. That lets the thread
// governor (kernel/sim/thread_governor.hpp) shrink the team while another process holds cores, and
// grow it back, without changing a single bit of the run.
#include <omp.h>

#include <cstdint>
#include <vector>

namespace demcal {

constexpr int kMinItemsPerThread = 1000;
constexpr int kMinWallCandidatesPerPart = 250;

// The team limit the thread governor set for loops started from this thread; 0 = none. Per thread:
// a campaign's worker threads each run their own simulations.
inline thread_local int governed_team_limit = 0;

// Small systems (validation scenes, a few spheres) are one part: a parallel region costs microseconds
// of start-up and barrier, far more than the work, and much more when the cores are shared.
inline int partitions_for(int n, int min_items_per_part = kMinItemsPerThread) {
  const int most = omp_get_max_threads();
  const int useful = n / min_items_per_part;
  return useful < 1 ? 1 : (useful < most ? useful : most);
}

// Whether a loop started from this thread since the flag was last cleared had more than one part:
// the thread governor times only the steps whose team it can change. A step of a few thousand
// spheres may split only its wall loop (from kMinWallCandidatesPerPart candidates), and that loop's
// barriers are what a second process on the cores makes slow.
inline thread_local bool split_a_loop = false;

// How many threads run the parts of a loop over n items now (every split loop asks, once).
inline int team_for(int n, int min_items_per_part = kMinItemsPerThread) {
  const int parts = partitions_for(n, min_items_per_part);
  if (parts > 1) split_a_loop = true;
  const int limit = governed_team_limit;
  return limit > 0 && limit < parts ? limit : parts;
}

// body(part) for every part in [0, parts), over `threads` threads (part p on thread p % threads).
// Parts write only their own outputs, so the team size does not change the results.
template <class Body>
inline void for_each_part(int parts, int threads, Body&& body) {
  if (threads <= 1) {
    for (int p = 0; p < parts; ++p) body(p);
    return;
  }
#pragma omp parallel for schedule(static, 1) num_threads(threads)
  for (int p = 0; p < parts; ++p) body(p);
}

// Loops over particles can follow the pair loop's parts (`cuts`: the first item of each part, then n;
// PairList::row_parts): part p on thread p % team, as for_each_part runs the pair loop, so a particle's
// force, velocity and position lines are written by one thread all step long. On the 2-core machine
// this was measured on, a line that the other core wrote last cost more than one from memory: the
// pair loop's second part ran 20 % slower beside the first than alone while the kick split the
// particles evenly. The items are independent, so the split changes no result. `cuts` that do not
// describe partitions_for(n) parts of [0, n) are ignored (an even split).
inline bool cuts_fit(const std::vector<int>* cuts, int n) {
  return cuts && int(cuts->size()) == partitions_for(n) + 1 && cuts->front() == 0 && cuts->back() == n;
}

// range(begin, end) over the parts of [0, n), their results combined in part order: the parts are
// `cuts` when they fit, else team_for(n) even ranges. With one thread the loop runs here, outside
// OpenMP: entering a region costs ~3 us even for a team of one (measured), which is most of a step of
// a 64-sphere scene.
template <class T, class Range, class Combine>
inline T over_parts(int n, const std::vector<int>* cuts, Range&& range, Combine&& combine) {
  const int threads = team_for(n);
  if (threads == 1) return range(0, n);
  const bool fit = cuts_fit(cuts, n);
  const int parts = fit ? int(cuts->size()) - 1 : threads;
  auto begin_of = [&](int p) { return fit ? (*cuts)[p] : int(std::int64_t(n) * p / parts); };
  std::vector<T> partial(parts);
  for_each_part(parts, threads, [&](int p) { partial[p] = range(begin_of(p), begin_of(p + 1)); });
  T out = partial[0];
  for (int p = 1; p < parts; ++p) out = combine(out, partial[p]);
  return out;
}

// body(i) for every i in [0, n), split over team_for(n) threads. Each i is independent, so the split
// does not change the results.
template <class Body>
inline void parallel_for(int n, Body&& body, const std::vector<int>* cuts = nullptr) {
  over_parts<int>(
      n, cuts,
      [&](int begin, int end) {
        for (int i = begin; i < end; ++i) body(i);
        return 0;
      },
      [](int a, int) { return a; });
}

// The largest f(i) over [0, n) (0 when none is larger), split like parallel_for: a max is exact in
// any order. f may do the loop's work too (the integrator measures each step's displacement this way).
template <class F>
inline double parallel_max(int n, F&& f, const std::vector<int>* cuts = nullptr) {
  return over_parts<double>(
      n, cuts,
      [&](int begin, int end) {
        double most = 0.0;
        for (int i = begin; i < end; ++i) {
          const double v = f(i);
          if (v > most) most = v;
        }
        return most;
      },
      [](double a, double b) { return b > a ? b : a; });
}

// The smallest i in [0, n) with pred(i) true, n when there is none; pred runs for every i (it may
// do the loop's work too), split like parallel_for.
template <class Pred>
inline int parallel_first(int n, Pred&& pred, const std::vector<int>* cuts = nullptr) {
  return over_parts<int>(
      n, cuts,
      [&](int begin, int end) {
        int first = n;
        for (int i = begin; i < end; ++i)
          if (pred(i) && i < first) first = i;
        return first;
      },
      [](int a, int b) { return b < a ? b : a; });
}

// The sum of f(i) over [0, n), starting from `zero`. The parts are `cuts` when they fit, else
// partitions_for(n) even ranges; each part sums in index order and the parts' sums are added in part
// order. Unlike over_parts, a team of one still sums part by part, so the bits depend on the
// configured thread count only, never on the team the governor allows.
template <class T, class F>
inline T parallel_sum(int n, const T& zero, F&& f, const std::vector<int>* cuts = nullptr) {
  const bool fit = cuts_fit(cuts, n);
  const int parts = fit ? int(cuts->size()) - 1 : partitions_for(n);
  auto begin_of = [&](int p) { return fit ? (*cuts)[p] : int(std::int64_t(n) * p / parts); };
  auto range_sum = [&](int begin, int end) {
    T sum = zero;
    for (int i = begin; i < end; ++i) sum += f(i);
    return sum;
  };
  if (parts == 1) return range_sum(0, n);
  std::vector<T> partial(parts, zero);
  for_each_part(parts, team_for(n), [&](int p) { partial[p] = range_sum(begin_of(p), begin_of(p + 1)); });
  T out = partial[0];
  for (int p = 1; p < parts; ++p) out += partial[p];
  return out;
}

}  // namespace demcal
