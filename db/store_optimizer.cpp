// The optimizer_runs table: one summary row per study and model combination of an optimizer
// study, plus claiming a given trial for runners that choose their own order.
#include <cmath>
#include <string>

#include "db/store.hpp"
#include "db/transaction.hpp"
#include "db/value_binding.hpp"

namespace demcal::db {

TrialRecord Store::claim_trial(std::int64_t trial_id, const std::string& worker, double lease_seconds,
                               double now) {
  require_writable("claim a trial");
  if (!(lease_seconds > 0) || !std::isfinite(lease_seconds) || !std::isfinite(now)) {
    throw DbError(path(), "claim_trial needs a finite positive lease and a finite time");
  }
  WriteTransaction transaction(connection_);
  {
    auto mark = connection_.cached(
        "UPDATE trials SET status = 'running', worker = ?, lease_until = ?, started_at = ?, "
        "attempts = attempts + 1 WHERE id = ? AND status IN ('pending', 'running')");
    bind_text_or_null(*mark, 1, worker);
    mark->bind_double(2, now + lease_seconds).bind_double(3, now).bind_int64(4, trial_id);
    mark->run();
  }
  if (connection_.changes() != 1) {
    throw DbError(path(), "trial " + std::to_string(trial_id) +
                              " is not pending or running (or does not exist); it cannot be claimed");
  }
  std::optional<TrialRecord> claimed = trial(trial_id);
  transaction.commit();
  return *claimed;
}

void Store::write_optimizer_run(std::int64_t study_id, const OptimizerRunRecord& run) {
  require_writable("write an optimizer run");
  WriteTransaction transaction(connection_);
  auto upsert = connection_.cached(
      "INSERT INTO optimizer_runs (study_id, normal, tangential, adhesion, rolling, method, status, "
      "message, evaluations, best_point_id, best_objective, result) "
      "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?) "
      "ON CONFLICT (study_id, normal, tangential, adhesion, rolling) DO UPDATE SET "
      "method = excluded.method, status = excluded.status, message = excluded.message, "
      "evaluations = excluded.evaluations, best_point_id = excluded.best_point_id, "
      "best_objective = excluded.best_objective, result = excluded.result, "
      "updated_at = ((julianday('now') - 2440587.5) * 86400.0)");
  upsert->bind_int64(1, study_id)
      .bind_text(2, run.normal)
      .bind_text(3, run.tangential)
      .bind_text(4, run.adhesion)
      .bind_text(5, run.rolling)
      .bind_text(6, run.method)
      .bind_text(7, run.status);
  bind_text_or_null(*upsert, 8, run.message);
  upsert->bind_int64(9, run.evaluations).bind_optional_int64(10, run.best_point_id);
  bind_finite_or_null(*upsert, 11, run.best_objective);
  upsert->bind_text(12, run.result.dump());
  upsert->run();
  transaction.commit();
}

std::vector<OptimizerRunRecord> Store::optimizer_runs() const {
  auto select = connection_.cached(
      "SELECT normal, tangential, adhesion, rolling, method, status, message, evaluations, "
      "best_point_id, best_objective, result FROM optimizer_runs ORDER BY id");
  std::vector<OptimizerRunRecord> runs;
  while (select->step()) {
    OptimizerRunRecord r;
    r.normal = select->column_text(0);
    r.tangential = select->column_text(1);
    r.adhesion = select->column_text(2);
    r.rolling = select->column_text(3);
    r.method = select->column_text(4);
    r.status = select->column_text(5);
    r.message = select->column_is_null(6) ? std::string() : select->column_text(6);
    r.evaluations = static_cast<int>(select->column_int64(7));
    r.best_point_id = select->column_optional_int64(8);
    r.best_objective = select->column_optional_double(9);
    r.result = column_json(*select, 10);
    runs.push_back(std::move(r));
  }
  return runs;
}

}  // namespace demcal::db
