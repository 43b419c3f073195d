#include "app/plan_output.hpp"
#include "kernel/common/format.hpp"

#include <cmath>
#include <iomanip>
#include <ostream>
#include <sstream>

namespace demcal::app {

namespace {

std::string num(double v, int digits = 3) { return format_significant(v, digits); }

std::string machine_text(const calibration::PlanRequest& r) {
  std::string s = std::to_string(r.workers);
  s += r.workers == 1 ? " worker x " : " workers x ";
  s += std::to_string(r.threads);
  s += r.threads == 1 ? " thread" : " threads";
  return s;
}

// "3.2 to 4.3 h", or one value when the two agree.
std::string range_text(double low, double high) {
  const std::string a = duration_text(low), b = duration_text(high);
  if (a == b) return a;
  // The same unit for both ends: the unit of the larger.
  const std::string unit = b.substr(b.rfind(' '));
  const double scale = unit == " d" ? 86400.0 : unit == " h" ? 3600.0 : unit == " min" ? 60.0 : 1.0;
  return num(low / scale, 2) + " to " + num(high / scale, 2) + unit;
}

std::string kind_line(const calibration::TrialKind& k) {
  std::string s = (k.label.empty() ? std::string("trials") : k.label) + ": " + (k.at_most ? "at most " : "") +
                  std::to_string(k.planned) + " planned, " + std::to_string(k.finished) + " finished, " +
                  (k.at_most ? "at most " : "") + std::to_string(k.to_run) + " to run";
  if (!k.costed()) return s;
  if (k.measured > 0) {
    s += "; " + std::to_string(k.measured) + " finished trial(s) measured";
    if (k.not_complete > 0) s += " (" + std::to_string(k.not_complete) + " failed or unstable)";
  } else {
    s += "; costed as the trials of " + k.costed_as;
  }
  s += ": mean " + num(k.mean_cpu_seconds) + " CPU s (" +
       num(k.min_cpu_seconds) + " to " + num(k.max_cpu_seconds) + "), " + std::to_string(std::llround(k.mean_particles)) + " particles, " +
       std::to_string(std::llround(k.mean_steps)) + " steps";
  if (k.particle_steps_per_cpu_second) s += ", " + num(*k.particle_steps_per_cpu_second / 1e6) + " M particle-steps per CPU s";
  return s;
}

}  // namespace

std::string duration_text(double seconds) {
  // Two significant digits: a value that rounds to 100 or more would print as 1e+02.
  constexpr double kBelow100 = 99.5;
  if (seconds < kBelow100) return num(seconds, 2) + " s";
  if (seconds < kBelow100 * 60.0) return num(seconds / 60.0, 2) + " min";
  if (seconds < 72.0 * 3600.0) return num(seconds / 3600.0, 2) + " h";
  return num(seconds / 86400.0, 2) + " d";
}

void print_plan(std::ostream& out, const calibration::CampaignEstimate& e, const std::string& store) {
  out << "plan on " << machine_text(e.request) << ": " << (e.at_most ? "at most " : "") << e.planned
      << " trial(s) planned, " << e.finished << " finished" << (store.empty() ? "" : " in " + store) << ", "
      << (e.at_most ? "at most " : "") << e.to_run << " to run\n";
  for (const calibration::TrialKind& k : e.kinds)
    if (e.with_store) out << "  " << kind_line(k) << '\n';
  for (const std::string& n : e.notes) out << "  assumed: " << n << '\n';
  out << "expected wall time on " << machine_text(e.request) << ": ";
  if (!e.wall_low_seconds) {
    out << "not estimated: " << e.why << '\n';
    return;
  }
  if (e.to_run == 0) {
    out << "nothing left to run\n";
    return;
  }
  const int cores = e.request.workers * e.request.threads;
  const double low = *e.wall_low_seconds, high = *e.wall_high_seconds;
  out << (e.at_most ? "at most " : "") << range_text(low, high) << " (" << cores << (cores == 1 ? " core" : " cores")
      << " held: " << range_text(low * cores, high * cores) << " of core time";
  out << (store.empty() ? ")" : "; from " + std::to_string(e.finished) + " finished trial(s) in " + store + ")") << '\n';
}

nlohmann::json plan_json(const calibration::CampaignEstimate& e, const std::string& store) {
  nlohmann::json kinds = nlohmann::json::array();
  for (const calibration::TrialKind& k : e.kinds) {
    nlohmann::json j = {{"label", k.label},         {"stage", k.stage},       {"fidelity_level", k.fidelity_level},
                        {"planned", k.planned},     {"finished", k.finished}, {"to_run", k.to_run},
                        {"at_most", k.at_most},     {"measured", k.measured}, {"from_wall", k.from_wall}};
    if (!k.costed_as.empty()) j["costed_as"] = k.costed_as;
    if (k.costed()) {
      j["not_complete"] = k.not_complete;
      j["mean_cpu_seconds"] = k.mean_cpu_seconds;
      j["min_cpu_seconds"] = k.min_cpu_seconds;
      j["max_cpu_seconds"] = k.max_cpu_seconds;
      j["mean_particles"] = k.mean_particles;
      j["mean_steps"] = k.mean_steps;
      j["cpu_per_wall"] = k.cpu_per_wall ? nlohmann::json(*k.cpu_per_wall) : nlohmann::json();
      j["particle_steps_per_cpu_second"] =
          k.particle_steps_per_cpu_second ? nlohmann::json(*k.particle_steps_per_cpu_second) : nlohmann::json();
    }
    kinds.push_back(std::move(j));
  }
  nlohmann::json out = {{"workers", e.request.workers},
                        {"threads", e.request.threads},
                        {"store", store.empty() ? nlohmann::json() : nlohmann::json(store)},
                        {"planned", e.planned},
                        {"finished", e.finished},
                        {"to_run", e.to_run},
                        {"at_most", e.at_most},
                        {"kinds", kinds},
                        {"assumptions", e.notes}};
  if (e.wall_low_seconds) {
    out["wall_seconds"] = {{"low", *e.wall_low_seconds}, {"high", *e.wall_high_seconds}};
  } else {
    out["wall_seconds"] = nullptr;
    out["why"] = e.why;
  }
  return out;
}

}  // namespace demcal::app
