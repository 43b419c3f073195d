#include "bench/competing_process.hpp"

#include <csignal>
#include <stdexcept>

#include <sys/wait.h>
#include <unistd.h>

namespace demcal::bench {

CompetingProcess::CompetingProcess() {
  child_ = fork();
  if (child_ < 0) throw std::runtime_error("bench --noise: cannot fork the competing process");
  if (child_ == 0) {
    // Only async-signal-safe work after fork in a threaded process: a bare loop, ended by SIGKILL.
    volatile unsigned long spin = 0;
    for (;;) spin = spin + 1;
  }
  usleep(100000);  // let it reach the scheduler before anything is timed
}

CompetingProcess::~CompetingProcess() {
  if (child_ <= 0) return;
  kill(child_, SIGKILL);
  int status = 0;
  waitpid(child_, &status, 0);
}

}  // namespace demcal::bench
