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

double best_round_trip_ns(int a, int b, int rounds, int bounces) {
  double best = round_trip_ns(a, b, bounces);
  for (int r = 1; r < rounds; ++r) best = std::min(best, round_trip_ns(a, b, bounces));
  return best;
}

}  // namespace

std::vector<CoreRoundTrip> core_round_trips(int rounds, int bounces) {
  const std::vector<int> cpus = allowed_cpus();
  std::vector<CoreRoundTrip> out;
  for (size_t i = 0; i < cpus.size(); ++i)
    for (size_t j = i + 1; j < cpus.size(); ++j)
      out.push_back({cpus[i], cpus[j], best_round_trip_ns(cpus[i], cpus[j], rounds, bounces)});
  return out;
}

double first_pair_round_trip_ns(int bounces) {
  const std::vector<int> cpus = allowed_cpus();
  return cpus.size() < 2 ? -1.0 : best_round_trip_ns(cpus[0], cpus[1], 3, bounces);
}

}  // namespace demcal::bench
