#include "calibration/analysis/trial_schedule.hpp"

#include <deque>
#include <functional>
#include <queue>
#include <stdexcept>
#include <utility>

namespace demcal::calibration {

namespace {

struct Ready {
  std::size_t chain;
  double seconds;
};

}  // namespace

double phase_wall_seconds(const SchedulePhase& phase, int workers) {
  if (workers < 1) throw std::invalid_argument("phase_wall_seconds: workers must be >= 1");
  const std::size_t n = phase.chains.size();
  const std::size_t limit = phase.at_once == 0 ? n : phase.at_once;
  std::vector<std::size_t> batch(n, 0), left(n, 0);
  std::deque<Ready> ready;  // the runner's claim order
  std::size_t next_chain = 0, active = 0;

  // Queues chain c's batch from batch[c] on, skipping empty ones; false when the chain has ended.
  auto issue = [&](std::size_t c) {
    const auto& batches = phase.chains[c].batches;
    while (batch[c] < batches.size() && batches[batch[c]].empty()) ++batch[c];
    if (batch[c] == batches.size()) return false;
    left[c] = batches[batch[c]].size();
    for (double s : batches[batch[c]]) ready.push_back({c, s});
    return true;
  };
  auto start_chains = [&] {
    while (active < limit && next_chain < n)
      if (issue(next_chain++)) ++active;
  };

  start_chains();
  using Running = std::pair<double, std::size_t>;  // end time, chain
  std::priority_queue<Running, std::vector<Running>, std::greater<>> running;
  double now = 0.0;
  int idle = workers;
  for (;;) {
    while (idle > 0 && !ready.empty()) {
      running.push({now + ready.front().seconds, ready.front().chain});
      ready.pop_front();
      --idle;
    }
    if (running.empty()) break;
    const auto [end, c] = running.top();
    running.pop();
    now = end;
    ++idle;
    if (--left[c] > 0) continue;
    ++batch[c];
    if (!issue(c)) {
      --active;
      start_chains();
    }
  }
  return now;
}

double wall_seconds(const std::vector<SchedulePhase>& phases, int workers) {
  double total = 0.0;
  for (const SchedulePhase& p : phases) total += phase_wall_seconds(p, workers);
  return total;
}

SchedulePhase independent_trials(const std::vector<double>& seconds) {
  SchedulePhase p;
  p.chains.push_back({{seconds}});
  return p;
}

}  // namespace demcal::calibration
