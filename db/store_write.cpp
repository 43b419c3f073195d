// The campaign runner's writes: enqueueing the design, claiming and finishing trials, scores.
#include <cmath>
#include <string>

#include "db/store.hpp"
#include "db/transaction.hpp"
#include "db/trial_rows.hpp"
#include "db/value_binding.hpp"

namespace demcal::db {

namespace {

bool is_finished(TrialStatus status) {
  return status == TrialStatus::complete || status == TrialStatus::failed ||
         status == TrialStatus::unstable;
}

std::optional<std::int64_t> id_by_hash(Connection& connection, const char* table,
                                       const std::string& hash) {
  auto select = connection.cached(std::string("SELECT id FROM ") + table + " WHERE hash = ?");
  select->bind_text(1, hash);
  if (!select->step()) return std::nullopt;
  return select->column_int64(0);
}

}  // namespace

std::int64_t Store::ensure_study(const std::string& name, const nlohmann::json& json,
                                 const std::string& hash) {
  require_writable("add a study");
  WriteTransaction transaction(connection_);
  {
    auto insert = connection_.cached(
        "INSERT INTO study (name, json, hash) VALUES (?, ?, ?) ON CONFLICT (hash) DO NOTHING");
    insert->bind_text(1, name).bind_text(2, json.dump()).bind_text(3, hash);
    insert->run();
  }
  const std::int64_t id = *id_by_hash(connection_, "study", hash);
  transaction.commit();
  return id;
}

std::int64_t Store::ensure_point(std::int64_t study_id, const PointRecord& point) {
  require_writable("add a design point");
  if (!point.parameters.is_object()) {
    throw DbError(path(), "point " + point.hash + ": parameters must be a JSON object");
  }
  const std::string parameters = point.parameters.dump();
  WriteTransaction transaction(connection_);
  {
    auto existing = connection_.cached(
        "SELECT id, normal, tangential, adhesion, rolling, parameters, fidelity_level "
        "FROM points WHERE hash = ?");
    existing->bind_text(1, point.hash);
    if (existing->step()) {
      // Same hash, different content means the caller's hashing is broken; attaching new trials
      // to the old point would silently mix results of two different parameter sets.
      const bool same = existing->column_text(1) == point.normal &&
                        existing->column_text(2) == point.tangential &&
                        existing->column_text(3) == point.adhesion &&
                        existing->column_text(4) == point.rolling &&
                        existing->column_text(5) == parameters &&
                        existing->column_int64(6) == point.fidelity_level;
      if (!same) {
        throw DbError(path(), "point hash " + point.hash +
                                  " is already stored with different models or parameters");
      }
      return existing->column_int64(0);
    }
  }
  auto insert = connection_.cached(
      "INSERT INTO points (study_id, hash, normal, tangential, adhesion, rolling, parameters, "
      "fidelity_level) VALUES (?, ?, ?, ?, ?, ?, ?, ?)");
  insert->bind_int64(1, study_id)
      .bind_text(2, point.hash)
      .bind_text(3, point.normal)
      .bind_text(4, point.tangential)
      .bind_text(5, point.adhesion)
      .bind_text(6, point.rolling)
      .bind_text(7, parameters)
      .bind_int64(8, point.fidelity_level);
  insert->run();
  const std::int64_t id = connection_.last_insert_rowid();
  transaction.commit();
  return id;
}

std::int64_t Store::ensure_trial(std::int64_t point_id, int replicate, int fidelity,
                                 std::int64_t seed, const std::string& hash) {
  require_writable("add a trial");
  WriteTransaction transaction(connection_);
  {
    auto existing = connection_.cached(
        "SELECT id, point_id, replicate, fidelity, seed FROM trials WHERE hash = ?");
    existing->bind_text(1, hash);
    if (existing->step()) {
      const bool same = existing->column_int64(1) == point_id &&
                        existing->column_int64(2) == replicate &&
                        existing->column_int64(3) == fidelity && existing->column_int64(4) == seed;
      if (!same) {
        throw DbError(path(), "trial hash " + hash +
                                  " is already stored for a different point, replicate, "
                                  "fidelity or seed");
      }
      return existing->column_int64(0);
    }
  }
  auto insert = connection_.cached(
      "INSERT INTO trials (point_id, replicate, fidelity, seed, hash, status) "
      "VALUES (?, ?, ?, ?, ?, 'pending')");
  insert->bind_int64(1, point_id)
      .bind_int64(2, replicate)
      .bind_int64(3, fidelity)
      .bind_int64(4, seed)
      .bind_text(5, hash);
  insert->run();
  const std::int64_t id = connection_.last_insert_rowid();
  transaction.commit();
  return id;
}

std::optional<TrialRecord> Store::claim_next_trial(const std::string& worker,
                                                   double lease_seconds, double now) {
  require_writable("claim a trial");
  if (!(lease_seconds > 0) || !std::isfinite(lease_seconds) || !std::isfinite(now)) {
    throw DbError(path(), "claim_next_trial needs a finite positive lease and a finite time");
  }
  // IMMEDIATE: choosing and marking happen under one write lock, so no two claims get one trial.
  WriteTransaction transaction(connection_);
  std::optional<std::int64_t> id;
  {
    auto pending = connection_.cached(
        "SELECT id FROM trials WHERE status = 'pending' ORDER BY id LIMIT 1");
    if (pending->step()) id = pending->column_int64(0);
  }
  if (!id) {
    auto expired = connection_.cached(
        "SELECT id FROM trials WHERE status = 'running' "
        "AND (lease_until IS NULL OR lease_until <= ?) ORDER BY id LIMIT 1");
    expired->bind_double(1, now);
    if (expired->step()) id = expired->column_int64(0);
  }
  if (!id) return std::nullopt;
  {
    auto mark = connection_.cached(
        "UPDATE trials SET status = 'running', worker = ?, lease_until = ?, started_at = ?, "
        "attempts = attempts + 1 WHERE id = ?");
    bind_text_or_null(*mark, 1, worker);
    mark->bind_double(2, now + lease_seconds).bind_double(3, now).bind_int64(4, *id);
    mark->run();
  }
  std::optional<TrialRecord> claimed = trial(*id);
  transaction.commit();
  return claimed;
}

void Store::renew_lease(std::int64_t trial_id, double until) {
  require_writable("renew a lease");
  WriteTransaction transaction(connection_);
  auto renew = connection_.cached(
      "UPDATE trials SET lease_until = ? WHERE id = ? AND status = 'running'");
  renew->bind_double(1, until).bind_int64(2, trial_id);
  renew->run();
  if (connection_.changes() != 1) {
    throw DbError(path(), "trial " + std::to_string(trial_id) +
                              " is not running; its lease cannot be renewed");
  }
  transaction.commit();
}

std::int64_t Store::reset_running_trials() {
  require_writable("reset running trials");
  WriteTransaction transaction(connection_);
  auto reset = connection_.cached(
      "UPDATE trials SET status = 'pending', worker = NULL, lease_until = NULL "
      "WHERE status = 'running'");
  reset->run();
  const std::int64_t count = connection_.changes();
  transaction.commit();
  return count;
}

std::int64_t Store::finish_in_transaction(const TrialResult& result) {
  const std::string trial_name = "trial " + std::to_string(result.trial_id);
  if (!is_finished(result.status)) {
    throw DbError(path(), trial_name + ": a finished trial must be complete, failed or unstable");
  }
  std::int64_t point_id = 0;
  {
    auto current = connection_.cached("SELECT point_id, status FROM trials WHERE id = ?");
    current->bind_int64(1, result.trial_id);
    if (!current->step()) throw DbError(path(), trial_name + " does not exist");
    point_id = current->column_int64(0);
    const TrialStatus status = parse_trial_status(current->column_text(1));
    if (is_finished(status)) {
      throw DbError(path(), trial_name + " is already " + std::string(to_string(status)) +
                                "; its stored results are kept");
    }
  }
  {
    auto update = connection_.cached(
        "UPDATE trials SET status = ?, reason = ?, wall_seconds = ?, particles = ?, steps = ?, "
        "finished_at = ?, resolved_parameters = ?, scene = ?, lease_until = NULL, cpu_seconds = ?, "
        "particle_steps = ?, demcal_version = ?, demcal_commit = ?, results_key = ? WHERE id = ?");
    update->bind_text(1, to_string(result.status));
    bind_text_or_null(*update, 2, result.reason);
    bind_finite_or_null(*update, 3, result.wall_seconds);
    update->bind_optional_int64(4, result.particles).bind_optional_int64(5, result.steps);
    bind_finite_or_null(*update, 6, result.finished_at ? *result.finished_at : unix_now());
    bind_json_or_null(*update, 7, result.resolved_parameters);
    bind_text_or_null(*update, 8, result.scene);
    bind_finite_or_null(*update, 9, result.cpu_seconds);
    update->bind_optional_int64(10, result.particle_steps);
    bind_text_or_null(*update, 11, result.build.version);
    bind_text_or_null(*update, 12, result.build.commit);
    bind_text_or_null(*update, 13, result.build.results_key);
    update->bind_int64(14, result.trial_id);
    update->run();
  }
  for (const Measurement& m : result.measurements) {
    try {
      auto insert =
          connection_.cached("INSERT INTO measurements (trial_id, name, value) VALUES (?, ?, ?)");
      insert->bind_int64(1, result.trial_id).bind_text(2, m.name);
      bind_finite_or_null(*insert, 3, m.value);
      insert->run();
    } catch (const DbError& error) {
      // Say which measurement: "UNIQUE constraint failed" alone does not point at the duplicate.
      throw DbError(path(), trial_name + ": cannot store measurement \"" + m.name + "\"",
                    error.sqlite_message(), error.sqlite_code());
    }
  }
  for (const SeriesRecord& s : result.series) {
    try {
      auto insert =
          connection_.cached("INSERT INTO series (trial_id, name, json) VALUES (?, ?, ?)");
      insert->bind_int64(1, result.trial_id).bind_text(2, s.name).bind_text(3, s.json.dump());
      insert->run();
    } catch (const DbError& error) {
      throw DbError(path(), trial_name + ": cannot store series \"" + s.name + "\"",
                    error.sqlite_message(), error.sqlite_code());
    }
  }
  return point_id;
}

void Store::scores_in_transaction(std::int64_t point_id, const std::vector<CriterionScore>& scores,
                                  const PointSummary& summary) {
  if (!std::isfinite(summary.wall_seconds)) {
    throw DbError(path(), "point " + std::to_string(point_id) + ": wall_seconds must be finite");
  }
  for (const CriterionScore& score : scores) {
    auto upsert = connection_.cached(
        "INSERT INTO scores (point_id, name, value, passed, low, high) VALUES (?, ?, ?, ?, ?, ?) "
        "ON CONFLICT (point_id, name) DO UPDATE SET value = excluded.value, "
        "passed = excluded.passed, low = excluded.low, high = excluded.high");
    upsert->bind_int64(1, point_id).bind_text(2, score.name);
    bind_finite_or_null(*upsert, 3, score.value);
    upsert->bind_int64(4, score.passed ? 1 : 0);
    bind_finite_or_null(*upsert, 5, score.low);
    bind_finite_or_null(*upsert, 6, score.high);
    upsert->run();
  }
  auto upsert = connection_.cached(
      "INSERT INTO point_scores (point_id, criteria_passed, criteria_total, objective, "
      "replicates, wall_seconds) VALUES (?, ?, ?, ?, ?, ?) "
      "ON CONFLICT (point_id) DO UPDATE SET criteria_passed = excluded.criteria_passed, "
      "criteria_total = excluded.criteria_total, objective = excluded.objective, "
      "replicates = excluded.replicates, wall_seconds = excluded.wall_seconds, "
      "updated_at = (julianday('now') - 2440587.5) * 86400.0");
  upsert->bind_int64(1, point_id)
      .bind_int64(2, summary.criteria_passed)
      .bind_int64(3, summary.criteria_total);
  bind_finite_or_null(*upsert, 4, summary.objective);
  upsert->bind_int64(5, summary.replicates);
  upsert->bind_double(6, summary.wall_seconds);
  upsert->run();
}

void Store::finish_trial(const TrialResult& result) {
  require_writable("finish a trial");
  WriteTransaction transaction(connection_);
  finish_in_transaction(result);
  transaction.commit();
}

void Store::write_point_scores(std::int64_t point_id, const std::vector<CriterionScore>& scores,
                               const PointSummary& summary) {
  require_writable("write scores");
  WriteTransaction transaction(connection_);
  scores_in_transaction(point_id, scores, summary);
  transaction.commit();
}

void Store::finish_trial_with_scores(const TrialResult& result,
                                     const std::vector<CriterionScore>& scores,
                                     const PointSummary& summary) {
  require_writable("finish a trial");
  WriteTransaction transaction(connection_);
  const std::int64_t point_id = finish_in_transaction(result);
  scores_in_transaction(point_id, scores, summary);
  transaction.commit();
}

}  // namespace demcal::db
