// `demcal trial [--trial LABEL]`: runs one trial request read on stdin and writes its outcome on
// stdout (calibration/campaign/trial_process.hpp). Not for people: an MPI worker rank starts one
// per trial, so that a trial that crashes takes only this process down. LABEL only names the trial
// on the command line.
#include <unistd.h>

#include "app/commands.hpp"
#include "calibration/campaign/trial_process.hpp"
#include "kernel/common/input_error.hpp"

namespace demcal::app {

int trial(const Args& args) {
  if (!(args.empty() || (args.size() == 2 && args[0] == "--trial")))
    throw InputError("usage: demcal trial [--trial LABEL] < REQUEST.json (an MPI worker's trial process)");
  // The outcome alone goes to the real stdout; anything else printed goes to stderr.
  const int out = dup(1);
  dup2(2, 1);
  const int code = calibration::serve_one_trial(0, out);
  close(out);
  return code;
}

}  // namespace demcal::app
