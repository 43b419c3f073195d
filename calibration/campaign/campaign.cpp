#include "calibration/campaign/campaign.hpp"

#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cmath>
#include <ctime>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <thread>

#include "calibration/campaign/optimizer_campaign.hpp"
#include "calibration/campaign/plan_runner.hpp"
#include "calibration/campaign/screen_campaign.hpp"

namespace demcal::calibration {

std::string worker_name() {
  char host[256] = "host";
  gethostname(host, sizeof host - 1);
  return std::string(host) + ":" + std::to_string(getpid());
}

int campaign_cores(int requested) {
  if (requested > 0) return requested;
  if (const char* env = std::getenv("OMP_NUM_THREADS")) {
    char* end = nullptr;
    const long n = std::strtol(env, &end, 10);
    if (end != env && n > 0) return int(std::min<long>(n, 4096));
  }
  return std::max(1, int(std::thread::hardware_concurrency()));
}

CampaignReport run_campaign(const Study& study, const CampaignOptions& opt) {
  if (study.optimizer) return run_optimizer_campaign(study, opt);
  if (study.fidelity && study.fidelity->mode == FidelityMode::screen) return run_screen_campaign(study, opt);
  return run_plan(study, plan_campaign(study), opt);
}

}  // namespace demcal::calibration
