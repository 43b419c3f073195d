#include "kernel/sim/thread_governor.hpp"

#include <algorithm>

#include "kernel/common/parallel.hpp"

namespace demcal {

namespace {
thread_local int remembered_team = 0;  // the last team chosen on this thread; 0 = none yet
}  // namespace

ThreadGovernor::ThreadGovernor(int most, bool enabled) : most_(std::max(most, 1)), enabled_(enabled), team_(most_) {
  if (!enabled_ || most_ == 1) {
    governed_team_limit = 0;
    return;
  }
  use(remembered_team > 0 ? std::min(remembered_team, most_) : most_);
}

void ThreadGovernor::use(int team) {
  team_ = team;
  // A probe's team is remembered only once it has won (end_window).
  if (probe_from_ == 0) remembered_team = team;
  // The limit only ever lowers a loop's team; the configured count is its ceiling anyway.
  governed_team_limit = team < most_ ? team : 0;
}

void ThreadGovernor::after_step(double seconds, bool parallel) {
  if (!enabled_ || most_ <= 1 || !parallel) return;
  window_seconds_ += seconds;
  ++window_steps_;
  if (window_seconds_ >= (probe_from_ > 0 ? kProbeSeconds : kWindowSeconds)) end_window();
}

void ThreadGovernor::end_window() {
  const double rate = double(window_steps_) / window_seconds_;
  window_seconds_ = 0.0;
  window_steps_ = 0;
  if (probe_from_ > 0) {
    if (rate > kGainToSwitch * rate_) {
      // The probe's team is faster: keep it, and look again soon in the same direction.
      ++switches_;
      rate_ = rate;
      probe_interval_ = 1;
      remembered_team = team_;
    } else {
      const int back = probe_from_;
      probe_from_ = 0;
      use(back);
      probe_interval_ = std::min(2 * probe_interval_, kLongestProbeInterval);
      probe_down_ = !probe_down_;
    }
    probe_from_ = 0;
    windows_until_probe_ = probe_interval_;
    return;
  }
  // A sudden drop (another process started): look at the other teams now, not in 64 windows.
  if (rate_ > 0.0 && rate < 0.75 * rate_) {
    probe_interval_ = 1;
    windows_until_probe_ = 0;
  }
  rate_ = rate;
  if (--windows_until_probe_ > 0) return;
  const int down = std::max(1, team_ / 2), up = std::min(most_, 2 * team_);
  if (down == team_) probe_down_ = false;
  if (up == team_) probe_down_ = true;
  const int next = probe_down_ ? down : up;
  if (next == team_) return;
  probe_from_ = team_;
  use(next);  // probe_from_ set: not remembered
}

}  // namespace demcal
