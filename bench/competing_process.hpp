#pragma once
// A process of our own that holds one core busy while a benchmark runs: the shared-workstation case
// (a second study, a build, a browser) made repeatable.
#include <sys/types.h>

namespace demcal::bench {

class CompetingProcess {
 public:
  // Forks a child that spins until this object ends (killed, then reaped). Throws when fork fails.
  CompetingProcess();
  ~CompetingProcess();
  CompetingProcess(const CompetingProcess&) = delete;
  CompetingProcess& operator=(const CompetingProcess&) = delete;

 private:
  pid_t child_ = -1;
};

}  // namespace demcal::bench
