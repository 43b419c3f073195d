#include "calibration/trial_runner.hpp"

#include <chrono>
#include <exception>

#include "calibration/measurements.hpp"
#include "calibration/scene_patch.hpp"
#include "calibration/scene_runner.hpp"

namespace demcal::calibration {

db::TrialStatus trial_status_of_scene(const std::string& scene_status) {
  if (scene_status == "complete" || scene_status == "not_converged") return db::TrialStatus::complete;
  return scene_status == "unstable" ? db::TrialStatus::unstable : db::TrialStatus::failed;
}

TrialOutcome run_trial(const Study& study, const PlannedPoint& point, int threads, std::int64_t seed) {
  TrialOutcome out;
  const auto start = std::chrono::steady_clock::now();
  for (const TestSpec& t : study.tests) {
    const std::string label = t.name.empty() ? std::string() : t.name + ": ";
    try {
      const nlohmann::json result =
          run_scene(patched_scene(t.scene, point.models, study.parameters, point.values, threads, seed), t.file);
      for (const auto& [name, v] : scene_measurements(result))
        out.measurements[t.name.empty() ? name : t.name + "." + name] = v;
      for (db::SeriesRecord& s : scene_series(result, t.name.empty() ? std::string() : t.name + "."))
        out.series.push_back(std::move(s));
      if (const auto cost = result.find("cost"); cost != result.end()) {
        out.particles += cost->value("particles", std::int64_t{0});
        out.steps += cost->value("steps", std::int64_t{0});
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
  return out;
}

}  // namespace demcal::calibration
