#pragma once
// Picks how many of the configured threads a simulation's loops use, from the step rate it measures.
//
// On a machine where another process holds a core, a team of two must wait at every barrier of a step
// for a member the OS has descheduled, and OpenMP's spinning waiters take the core from the thread
// that has work: measured, a run went 2.3x slower than on one thread. The governor times the steps in
// windows of about 50 ms, now and then runs a short probe with the next smaller or larger team, and
// keeps whichever is faster. The team never changes the results (kernel/common/parallel.hpp), so it is free
// to follow the machine's load during a run.
//
// Its choice is remembered per calling thread, so a scene's later simulations (the tool after the bed)
// and a campaign's next trials start from it.
#include <cstdint>

namespace demcal {

class ThreadGovernor {
 public:
  // `most`: the configured thread count (omp_get_max_threads() of the calling thread). Disabled, it
  // keeps the whole team and lifts any limit an earlier simulation on this thread left.
  ThreadGovernor(int most, bool enabled);
  // One step of `seconds` wall time with the team now in use; `parallel` whether any of its loops
  // was split into parts at all (split_a_loop, kernel/common/parallel.hpp). May set a new team for
  // the next steps.
  void after_step(double seconds, bool parallel);
  int team() const { return team_; }
  // How often it switched, and windows run with each team size so far (for reports and tests).
  int switches() const { return switches_; }

  static constexpr double kWindowSeconds = 0.05;
  // A probe runs a quarter window: it costs (slowdown - 1) x its length each time it loses, which on a
  // quiet machine is most times.
  static constexpr double kProbeSeconds = 0.0125;
  static constexpr double kGainToSwitch = 1.05;  // a probe must be 5 % faster to take over
  static constexpr int kLongestProbeInterval = 64;  // windows

 private:
  void end_window();
  void use(int team);

  int most_;
  bool enabled_;
  int team_;
  int probe_from_ = 0;  // the team a probe window is compared with; 0 when not probing
  bool probe_down_ = true;
  double window_seconds_ = 0.0;
  std::int64_t window_steps_ = 0;
  double rate_ = 0.0;  // steps per second of the last window with team_ (not a probe)
  int windows_until_probe_ = 1;
  int probe_interval_ = 1;
  int switches_ = 0;
};

}  // namespace demcal
