#include "calibration/campaign/trial_runner.hpp"

#include <time.h>

#include <chrono>
#include <exception>

#include "calibration/scoring/measurements.hpp"
#include "calibration/study/fidelity.hpp"
#include "calibration/study/scene_patch.hpp"
#include "calibration/study/scene_runner.hpp"

namespace demcal::calibration {

namespace {

// User and system time [s] of every thread of the process, OpenMP's included, or of the calling
// thread alone.
double cpu_seconds(clockid_t clock) {
  timespec t{};
  clock_gettime(clock, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

}  // namespace

db::TrialStatus trial_status_of_scene(const std::string& scene_status) {
  if (scene_status == "complete" || scene_status == "not_converged") return db::TrialStatus::complete;
  return scene_status == "unstable" ? db::TrialStatus::unstable : db::TrialStatus::failed;
}

TrialRequest trial_request(const Study& study, const PlannedPoint& point, int threads, std::int64_t seed) {
  TrialRequest r;
  r.threads = threads;
  for (const TestSpec& t : study.tests) {
    TrialTest test{t.name, t.file, nullptr, {}};
    try {
      test.scene = patched_scene(t, point.models, study.parameters, point.values, threads, seed);
      // A level's patches go on after the parameters, so a "multiply" scales the point's value.
      if (study.fidelity) test.scene = apply_level(test.scene, study.fidelity->levels.at(std::size_t(point.fidelity_level)), t.base);
    } catch (const std::exception& e) {
      test.scene = nullptr;
      test.error = e.what();
    }
    r.tests.push_back(std::move(test));
  }
  return r;
}

TrialOutcome run_trial_request(const TrialRequest& request) {
  TrialOutcome out;
  const auto start = std::chrono::steady_clock::now();
  // A one-thread trial runs wholly on this thread (its OpenMP teams are of one, run inline), so the
  // thread's clock is the trial's alone, whatever runs beside it; a trial of several threads needs the
  // process's clock, which is its own only when nothing else runs (WorkerPool).
  const clockid_t clock = request.threads <= 1 ? CLOCK_THREAD_CPUTIME_ID : CLOCK_PROCESS_CPUTIME_ID;
  const double cpu_start = cpu_seconds(clock);
  for (const TrialTest& t : request.tests) {
    const std::string label = t.name.empty() ? std::string() : t.name + ": ";
    if (!t.error.empty()) {
      out.status = db::TrialStatus::failed;
      out.reason = label + t.error;
      break;
    }
    try {
      const nlohmann::json result = run_scene(t.scene, t.file);
      for (const auto& [name, v] : scene_measurements(result))
        out.measurements[t.name.empty() ? name : t.name + "." + name] = v;
      for (db::SeriesRecord& s : scene_series(result, t.name.empty() ? std::string() : t.name + "."))
        out.series.push_back(std::move(s));
      if (const auto cost = result.find("cost"); cost != result.end()) {
        const std::int64_t particles = cost->value("particles", std::int64_t{0});
        const std::int64_t steps = cost->value("steps", std::int64_t{0});
        out.particles += particles;
        out.steps += steps;
        out.particle_steps += particles * steps;
      }
      const std::string status = result.value("status", std::string("?"));
      if (trial_status_of_scene(status) != db::TrialStatus::complete) {
        out.status = trial_status_of_scene(status);
        out.reason = label + (status == "unstable" ? "" : status + ": ") + result.value("reason", std::string());
        break;
      }
    } catch (const std::exception& e) {
      out.status = db::TrialStatus::failed;
      out.reason = label + e.what();
      break;
    }
  }
  out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.cpu_seconds = cpu_seconds(clock) - cpu_start;
  return out;
}

TrialOutcome run_trial(const Study& study, const PlannedPoint& point, int threads, std::int64_t seed) {
  return run_trial_request(trial_request(study, point, threads, seed));
}

}  // namespace demcal::calibration
