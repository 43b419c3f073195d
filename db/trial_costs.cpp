#include "db/trial_costs.hpp"

#include "db/transaction.hpp"

namespace demcal::db {

namespace {

// The stages table came with schema version 5; a version-4 store opened read-only has none.
bool has_stages(const Store& store) {
  Statement q = store.connection().prepare("SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = 'stages'");
  return q.step();
}

// `stage`: the SQL of a trial's stage name (NULL without a stages table).
std::vector<TrialCost> finished_trials(const Store& store, const std::string& stage);

}  // namespace

StoredCosts stored_costs(const Store& store) {
  ReadTransaction snapshot(store.connection());
  const std::string stage = has_stages(store) ? "(SELECT st.stage FROM stages AS st WHERE st.study_id = s.id)" : "NULL";
  StoredCosts out;
  out.trials = finished_trials(store, stage);
  Statement q = store.connection().prepare(
      "SELECT " + stage + ", r.normal, r.tangential, r.adhesion, r.rolling FROM optimizer_runs AS r "
      "JOIN study AS s ON s.id = r.study_id WHERE r.status <> 'stopped' ORDER BY r.id");
  while (q.step())
    out.ended_searches.push_back({q.column_is_null(0) ? std::string() : q.column_text(0), q.column_text(1),
                                  q.column_text(2), q.column_text(3), q.column_text(4)});
  return out;
}

namespace {

std::vector<TrialCost> finished_trials(const Store& store, const std::string& stage) {
  Statement q = store.connection().prepare(
      "SELECT s.name, s.hash, " + stage +
      ", p.normal, p.tangential, p.adhesion, p.rolling, p.fidelity_level, t.status, t.wall_seconds, "
      "t.cpu_seconds, t.particles, t.steps, t.particle_steps "
      "FROM trials AS t JOIN points AS p ON p.id = t.point_id JOIN study AS s ON s.id = p.study_id "
      "WHERE t.status IN ('complete', 'failed', 'unstable') ORDER BY t.id");
  std::vector<TrialCost> out;
  while (q.step()) {
    TrialCost c;
    c.study_name = q.column_text(0);
    c.study_hash = q.column_text(1);
    if (!q.column_is_null(2)) c.stage = q.column_text(2);
    c.normal = q.column_text(3);
    c.tangential = q.column_text(4);
    c.adhesion = q.column_text(5);
    c.rolling = q.column_text(6);
    c.fidelity_level = static_cast<int>(q.column_int64(7));
    c.status = parse_trial_status(q.column_text(8));
    c.wall_seconds = q.column_optional_double(9).value_or(0.0);
    c.cpu_seconds = q.column_optional_double(10);
    c.particles = q.column_optional_int64(11).value_or(0);
    c.steps = q.column_optional_int64(12).value_or(0);
    c.particle_steps = q.column_optional_int64(13);
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace

std::vector<StoredStudy> stored_studies(const Store& store) {
  const std::string sql =
      has_stages(store)
          ? "SELECT s.name, s.hash, st.staged_hash, st.staged_name, st.stage, st.position FROM study AS s "
            "LEFT JOIN stages AS st ON st.study_id = s.id ORDER BY s.id"
          : "SELECT s.name, s.hash, NULL, NULL, NULL, NULL FROM study AS s ORDER BY s.id";
  Statement q = store.connection().prepare(sql);
  auto text = [&](int c) { return q.column_is_null(c) ? std::string() : q.column_text(c); };
  std::vector<StoredStudy> out;
  while (q.step())
    out.push_back({q.column_text(0), q.column_text(1), text(2), text(3), text(4),
                   q.column_is_null(5) ? -1 : int(q.column_int64(5))});
  return out;
}

}  // namespace demcal::db
