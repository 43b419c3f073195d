#pragma once
// A study's budget as a campaign checks it before starting each trial: max_trials (finished
// trials in the store, over every run), max_hours (of this run) and stop_at (local clock time).
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "calibration/study/study.hpp"

namespace demcal::calibration {

class BudgetClock {
 public:
  explicit BudgetClock(const Study& study);
  // Why no further trial may start when `finished_or_running` trials are finished or running;
  // empty while the budget allows one more.
  std::string exhausted(std::int64_t finished_or_running) const;
  double elapsed() const;

 private:
  std::optional<std::int64_t> max_trials_;
  std::optional<double> deadline_;  // seconds after start
  std::string deadline_reason_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace demcal::calibration
