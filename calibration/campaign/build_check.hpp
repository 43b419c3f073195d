#pragma once
// Resuming a campaign with another demcal: the store says which build ran each finished trial (its
// results key, version and commit, schema version 4). Trials of builds whose results could differ
// must not be ranked together without the user saying so.
#include <iosfwd>
#include <string>
#include <vector>

#include "db/records.hpp"
#include "db/store.hpp"

namespace demcal::calibration {

// One line per build that stored finished trials: "results key K (demcal V, commit C): N trial(s),
// ids A..B", with "(unknown build: stored before demcal recorded builds)" for trials without a key.
std::vector<std::string> describe_builds(const std::vector<db::BuildRow>& builds);

// Throws InputError naming the store, this build and every stored build when a finished trial was
// stored by a build of another results key (or of none: stored before builds were recorded), unless
// `allow_change`; then it only writes the same lines to `log` (when set). `current.results_key` empty
// means the caller does not know its build (a library user, not `demcal run`): nothing is checked.
void check_resume_build(const db::Store& store, const db::BuildStamp& current, bool allow_change,
                        std::ostream* log);

}  // namespace demcal::calibration
