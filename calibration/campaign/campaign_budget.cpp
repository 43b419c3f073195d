#include "calibration/campaign/campaign_budget.hpp"
#include "kernel/common/format.hpp"

#include <ctime>
#include <iomanip>
#include <sstream>

namespace demcal::calibration {

namespace {

// Seconds from now until the next local HH:MM.
double seconds_until(int minute_of_day) {
  const std::time_t now = std::time(nullptr);
  std::tm local = *std::localtime(&now);
  const int now_s = local.tm_hour * 3600 + local.tm_min * 60 + local.tm_sec;
  int wait = minute_of_day * 60 - now_s;
  if (wait <= 0) wait += 24 * 3600;
  return wait;
}

}  // namespace

BudgetClock::BudgetClock(const Study& study) : max_trials_(study.budget.max_trials) {
  if (study.budget.max_hours) {
    deadline_ = *study.budget.max_hours * 3600.0;
    deadline_reason_ = "max_hours " + format_significant(*study.budget.max_hours, 6);
  }
  if (study.budget.stop_at_minute) {
    const double until = seconds_until(*study.budget.stop_at_minute);
    if (!deadline_ || until < *deadline_) {
      deadline_ = until;
      deadline_reason_ = "stop_at " + study.json["budget"]["stop_at"].get<std::string>();
    }
  }
}

std::string BudgetClock::exhausted(std::int64_t finished_or_running) const {
  if (max_trials_ && finished_or_running >= *max_trials_) return "max_trials " + std::to_string(*max_trials_);
  if (deadline_ && elapsed() >= *deadline_) return deadline_reason_;
  return {};
}

double BudgetClock::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

}  // namespace demcal::calibration
