#include "calibration/campaign/build_check.hpp"

#include <ostream>

#include "kernel/common/input_error.hpp"

namespace demcal::calibration {

namespace {

std::string build_name(const db::BuildStamp& b) {
  if (b.results_key.empty()) return "unknown build (stored before demcal recorded builds)";
  return "results key " + b.results_key + " (demcal " + (b.version.empty() ? "?" : b.version) + ", commit " +
         (b.commit.empty() ? "?" : b.commit) + ")";
}

}  // namespace

std::vector<std::string> describe_builds(const std::vector<db::BuildRow>& builds) {
  std::vector<std::string> lines;
  for (const db::BuildRow& row : builds)
    lines.push_back(build_name(row.build) + ": " + std::to_string(row.trials) + " trial(s), ids " +
                    std::to_string(row.first_trial_id) + ".." + std::to_string(row.last_trial_id));
  return lines;
}

void check_resume_build(const db::Store& store, const db::BuildStamp& current, bool allow_change, std::ostream* log) {
  if (current.results_key.empty()) return;
  const std::vector<db::BuildRow> builds = store.builds();
  bool other = false;
  for (const db::BuildRow& row : builds) other = other || row.build.results_key != current.results_key;
  if (!other) return;
  std::string list;
  for (const std::string& line : describe_builds(builds)) list += "\n  " + line;
  const std::string head = store.path() + ": finished trials were stored by a build whose results could differ from this one's, " +
                           build_name(current) + ":" + list;
  if (!allow_change)
    throw InputError(head + "\nrun with --allow-version-change to add this build's trials to the same store anyway, "
                            "or give a new --db FILE");
  if (log) *log << "demcal run: " << head << "\ndemcal run: --allow-version-change: adding this build's trials anyway\n";
}

}  // namespace demcal::calibration
