#include "bench/core_to_core.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>

#include <pthread.h>
#include <sched.h>

namespace demcal::bench {

namespace {

std::vector<int> allowed_cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  std::vector<int> cpus;
  if (sched_getaffinity(0, sizeof set, &set) != 0) return cpus;
  for (int c = 0; c < CPU_SETSIZE; ++c)
    if (CPU_ISSET(c, &set)) cpus.push_back(c);
  return cpus;
}

bool pin_to(int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  return pthread_setaffinity_np(pthread_self(), sizeof set, &set) == 0;
}

// One thread on each core hands a counter back and forth: a writes odd values, b answers with the
// next even one, so every handover moves the line to the other core.
double round_trip_ns(int a, int b, int bounces) {
  alignas(64) std::atomic<long> line{0};
  std::thread partner([&] {
    pin_to(b);
    for (long i = 0; i < bounces; ++i) {
      while (line.load(std::memory_order_acquire) != 2 * i + 1) {
      }
      line.store(2 * i + 2, std::memory_order_release);
    }
  });
  cpu_set_t before;
  pthread_getaffinity_np(pthread_self(), sizeof before, &before);
  pin_to(a);
  // The partner may still be starting: the first bounce waits for it, so it is left out of the time.
  line.store(1, std::memory_order_release);
  while (line.load(std::memory_order_acquire) != 2) {
  }
  const auto start = std::chrono::steady_clock::now();
  for (long i = 1; i < bounces; ++i) {
    line.store(2 * i + 1, std::memory_order_release);
    while (line.load(std::memory_order_acquire) != 2 * i + 2) {
    }
  }
  const auto end = std::chrono::steady_clock::now();
  partner.join();
  pthread_setaffinity_np(pthread_self(), sizeof before, &before);
  return std::chrono::duration<double, std::nano>(end - start).count() / double(std::max(bounces - 1, 1));
}

}  // namespace

std::vector<CoreRoundTrip> core_round_trips(int rounds, int bounces) {
  const std::vector<int> cpus = allowed_cpus();
  std::vector<CoreRoundTrip> out;
  for (size_t i = 0; i < cpus.size(); ++i)
    for (size_t j = i + 1; j < cpus.size(); ++j) {
      double best = 0.0;
      for (int r = 0; r < std::max(rounds, 1); ++r) {
        const double t = round_trip_ns(cpus[i], cpus[j], bounces);
        best = r == 0 ? t : std::min(best, t);
      }
      out.push_back({cpus[i], cpus[j], best});
    }
  return out;
}

double first_pair_round_trip_ns(int bounces) {
  const std::vector<int> cpus = allowed_cpus();
  if (cpus.size() < 2) return -1.0;
  double best = round_trip_ns(cpus[0], cpus[1], bounces);
  for (int r = 1; r < 3; ++r) best = std::min(best, round_trip_ns(cpus[0], cpus[1], bounces));
  return best;
}

}  // namespace demcal::bench
