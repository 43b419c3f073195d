#include "db/records.hpp"

#include <chrono>
#include <stdexcept>

namespace demcal::db {

std::string_view to_string(TrialStatus status) {
  switch (status) {
    case TrialStatus::pending: return "pending";
    case TrialStatus::running: return "running";
    case TrialStatus::complete: return "complete";
    case TrialStatus::failed: return "failed";
    case TrialStatus::unstable: return "unstable";
  }
  throw std::invalid_argument("invalid TrialStatus value");
}

TrialStatus parse_trial_status(std::string_view text) {
  for (TrialStatus status : {TrialStatus::pending, TrialStatus::running, TrialStatus::complete,
                             TrialStatus::failed, TrialStatus::unstable}) {
    if (text == to_string(status)) return status;
  }
  throw std::invalid_argument("unknown trial status \"" + std::string(text) + "\"");
}

double unix_now() {
  using namespace std::chrono;
  return duration<double>(system_clock::now().time_since_epoch()).count();
}

}  // namespace demcal::db
