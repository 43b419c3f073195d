#include "calibration/campaign/stages_store.hpp"

#include <algorithm>

#include "kernel/common/input_error.hpp"

namespace demcal::calibration {

namespace {

bool of_an_earlier_version(const db::StoredStudy& s, const StagedStudy& staged) {
  return s.staged_name == staged.name && s.staged_hash != staged.hash;
}

}  // namespace

std::optional<std::string> stages_store_conflict(const std::vector<db::StoredStudy>& stored, const StagedStudy& staged) {
  for (const db::StoredStudy& s : stored) {
    if (s.staged_hash == staged.hash) continue;
    if (s.staged_name != staged.name) return "another study ('" + s.name + "', or an earlier version of this one)";
    const bool has_place = s.position >= 0 && std::size_t(s.position) < staged.stages.size() &&
                           staged.stages[std::size_t(s.position)].name == s.stage;
    if (!has_place)
      return "stage '" + s.stage + "' of an earlier version of this study, which this version does not have at its place (stage " +
             std::to_string(s.position + 1) + ")";
    const StageSpec& now = staged.stages[std::size_t(s.position)];
    if (now.from.empty() && now.checked.hash != s.hash)
      return "stage '" + s.stage + "' as an earlier version of this study ran it, since edited";
  }
  return std::nullopt;
}

void check_earlier_stage_studies(const std::string& path, const std::vector<db::StoredStudy>& stored,
                                 const StagedStudy& staged, std::size_t k, const std::vector<std::string>& hashes) {
  for (const db::StoredStudy& s : stored) {
    if (!of_an_earlier_version(s, staged) || s.position != int(k)) continue;
    if (std::find(hashes.begin(), hashes.end(), s.hash) != hashes.end()) continue;
    throw InputError(path + ": holds the results of stage '" + s.stage + "' ('" + s.name +
                     "') as an earlier version of this study ran it, and this version runs it otherwise (edited, or "
                     "from another point of an earlier stage); give a new --db FILE");
  }
}

}  // namespace demcal::calibration
