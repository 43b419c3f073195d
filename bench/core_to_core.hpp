#pragma once
// How long a cache line takes to go from one core to another and back, for every pair of cores this
// process may run on. Two threads of one run share lines (the particles at a part boundary, the
// foreign forces, every barrier), so this latency decides how well its threads scale: about 50-100 ns
// between cores that share a last-level cache, several hundred between cores on different chips.
// A virtual machine's cores may be either, and the host may move them.
#include <vector>

namespace demcal::bench {

struct CoreRoundTrip {
  int core_a, core_b;  // CPU numbers as the operating system counts them
  double nanoseconds;  // one round trip of a line, best of the rounds
};

// Pairs of the CPUs in this process's affinity set, in ascending order; `bounces` round trips per
// measurement, best of `rounds`. Empty when the process may run on one CPU only.
std::vector<CoreRoundTrip> core_round_trips(int rounds, int bounces = 100000);

// The first two allowed CPUs only (those a two-thread run uses first), best of 3 rounds of `bounces`:
// a few milliseconds, cheap enough to print beside every multi-thread benchmark. Negative when the
// process may run on one CPU only.
double first_pair_round_trip_ns(int bounces = 20000);

}  // namespace demcal::bench
