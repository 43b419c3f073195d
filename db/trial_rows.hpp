#pragma once
// Reading trials rows into TrialRecord, shared by the claim path and the queries so both return
// the same fields in the same way.
#include "db/records.hpp"
#include "db/sqlite_handle.hpp"

namespace demcal::db {

// The column list read_trial_row() expects, in order, for "SELECT <kTrialColumns> FROM trials".
inline constexpr const char* kTrialColumns =
    "id, point_id, replicate, fidelity, status, reason, seed, hash, wall_seconds, particles, "
    "steps, worker, lease_until, started_at, finished_at, resolved_parameters, scene, attempts, "
    "demcal_version, demcal_commit, results_key";

// Reads columns first .. first+20 of the current row.
TrialRecord read_trial_row(const Statement& statement, int first = 0);

}  // namespace demcal::db
