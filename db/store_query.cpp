// Read-only queries: ranking, per-point detail, counts and the accessors analysis needs.
#include <algorithm>
#include <cmath>
#include <string>

#include "db/store.hpp"
#include "db/transaction.hpp"
#include "db/trial_rows.hpp"
#include "db/value_binding.hpp"

namespace demcal::db {

namespace {

std::vector<RankingRow> ranking_rows(Statement& select) {
  std::vector<RankingRow> rows;
  while (select.step()) {
    RankingRow row;
    row.rank = select.column_int64(0);
    row.point_id = select.column_int64(1);
    row.normal = select.column_text(2);
    row.tangential = select.column_text(3);
    row.adhesion = select.column_text(4);
    row.rolling = select.column_text(5);
    row.parameters = column_json(select, 6);
    row.criteria_passed = static_cast<int>(select.column_int64(7));
    row.criteria_total = static_cast<int>(select.column_int64(8));
    row.objective = select.column_optional_double(9);
    row.replicates = static_cast<int>(select.column_int64(10));
    row.wall_seconds = select.column_double(11);
    row.fidelity_level = static_cast<int>(select.column_int64(12));
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace

std::vector<RankingRow> Store::ranking(int top) const {
  auto select = connection_.cached(
      "SELECT rank, point_id, normal, tangential, adhesion, rolling, parameters, "
      "criteria_passed, criteria_total, objective, replicates, wall_seconds, fidelity_level "
      "FROM ranking ORDER BY rank LIMIT ?");
  select->bind_int64(1, top < 0 ? -1 : top);  // LIMIT -1 is SQLite for "no limit"
  return ranking_rows(*select);
}

std::vector<RankingRow> Store::study_ranking(const std::string& study_hash, int top) const {
  auto select = connection_.cached(
      "SELECT r.rank, r.point_id, r.normal, r.tangential, r.adhesion, r.rolling, r.parameters, "
      "r.criteria_passed, r.criteria_total, r.objective, r.replicates, r.wall_seconds, r.fidelity_level "
      "FROM ranking AS r JOIN points AS p ON p.id = r.point_id JOIN study AS s ON s.id = p.study_id "
      "WHERE s.hash = ? ORDER BY r.rank LIMIT ?");
  select->bind_text(1, study_hash);
  select->bind_int64(2, top < 0 ? -1 : top);
  return ranking_rows(*select);
}

std::optional<RankingRow> Store::point_ranking_row(std::int64_t point_id) const {
  auto select = connection_.cached(
      "SELECT 0, p.id, p.normal, p.tangential, p.adhesion, p.rolling, p.parameters, "
      "s.criteria_passed, s.criteria_total, s.objective, s.replicates, s.wall_seconds, p.fidelity_level "
      "FROM point_scores AS s JOIN points AS p ON p.id = s.point_id WHERE s.point_id = ?");
  select->bind_int64(1, point_id);
  std::vector<RankingRow> rows = ranking_rows(*select);
  return rows.empty() ? std::nullopt : std::optional<RankingRow>(std::move(rows[0]));
}

bool Store::ranks_before(std::int64_t a, std::int64_t b) const {
  // The ranking view's order (schema.cpp, CREATE VIEW ranking), on the two points alone; the test
  // BestPointWatch.FollowsTheRankingsFirstPoint checks the two agree.
  auto select = connection_.cached(
      "SELECT point_id FROM point_scores AS s WHERE point_id IN (?, ?) "
      "ORDER BY s.criteria_passed DESC, s.objective ASC NULLS LAST, s.point_id ASC LIMIT 1");
  select->bind_int64(1, a);
  select->bind_int64(2, b);
  return select->step() && select->column_int64(0) == a;
}

PointDetail Store::show_point(std::int64_t point_id) const {
  ReadTransaction snapshot(connection_);
  PointDetail detail;
  {
    auto point = connection_.cached(
        "SELECT id, study_id, hash, normal, tangential, adhesion, rolling, parameters, "
        "fidelity_level, created_at FROM points WHERE id = ?");
    point->bind_int64(1, point_id);
    if (!point->step()) {
      throw DbError(path(), "point " + std::to_string(point_id) + " does not exist");
    }
    PointRow& row = detail.point;
    row.id = point->column_int64(0);
    row.study_id = point->column_int64(1);
    row.record.hash = point->column_text(2);
    row.record.normal = point->column_text(3);
    row.record.tangential = point->column_text(4);
    row.record.adhesion = point->column_text(5);
    row.record.rolling = point->column_text(6);
    row.record.parameters = column_json(*point, 7);
    row.record.fidelity_level = static_cast<int>(point->column_int64(8));
    row.created_at = point->column_double(9);
  }
  {
    auto trials = connection_.cached(std::string("SELECT ") + kTrialColumns +
                                     " FROM trials WHERE point_id = ? ORDER BY id");
    trials->bind_int64(1, point_id);
    while (trials->step()) detail.trials.push_back({read_trial_row(*trials), {}});
  }
  {
    // Both lists are ordered by trial id, so one merge pass attaches measurements to trials.
    auto measurements = connection_.cached(
        "SELECT m.trial_id, m.name, m.value FROM measurements AS m "
        "JOIN trials AS t ON t.id = m.trial_id WHERE t.point_id = ? ORDER BY m.trial_id, m.name");
    measurements->bind_int64(1, point_id);
    std::size_t index = 0;
    while (measurements->step()) {
      const std::int64_t trial_id = measurements->column_int64(0);
      while (index < detail.trials.size() && detail.trials[index].trial.id < trial_id) ++index;
      if (index == detail.trials.size()) break;
      detail.trials[index].measurements.push_back(
          {measurements->column_text(1), measurements->column_optional_double(2)});
    }
  }
  {
    auto scores = connection_.cached(
        "SELECT name, value, passed, low, high FROM scores WHERE point_id = ? ORDER BY name");
    scores->bind_int64(1, point_id);
    while (scores->step()) {
      detail.scores.push_back({scores->column_text(0), scores->column_optional_double(1),
                               scores->column_int64(2) != 0, scores->column_optional_double(3),
                               scores->column_optional_double(4)});
    }
  }
  {
    auto summary = connection_.cached(
        "SELECT criteria_passed, criteria_total, objective, replicates, wall_seconds "
        "FROM point_scores WHERE point_id = ?");
    summary->bind_int64(1, point_id);
    if (summary->step()) {
      detail.summary = PointSummary{static_cast<int>(summary->column_int64(0)),
                                    static_cast<int>(summary->column_int64(1)),
                                    summary->column_optional_double(2),
                                    static_cast<int>(summary->column_int64(3)),
                                    summary->column_double(4)};
    }
  }
  return detail;
}

std::optional<TrialRecord> Store::trial(std::int64_t trial_id) const {
  auto select =
      connection_.cached(std::string("SELECT ") + kTrialColumns + " FROM trials WHERE id = ?");
  select->bind_int64(1, trial_id);
  if (!select->step()) return std::nullopt;
  return read_trial_row(*select);
}

std::vector<RankingRow> Store::ranking_of_studies(const std::vector<std::int64_t>& studies, int top) const {
  std::vector<RankingRow> out;
  Statement q = connection_.prepare("SELECT study_id FROM points WHERE id = ?");
  for (const RankingRow& row : ranking(-1)) {
    q.reset();
    q.bind_int64(1, row.point_id);
    if (!q.step() || std::find(studies.begin(), studies.end(), q.column_int64(0)) == studies.end()) continue;
    out.push_back(row);
    out.back().rank = std::int64_t(out.size());
    if (top >= 1 && int(out.size()) >= top) break;
  }
  return out;
}

std::int64_t Store::finished_trials(std::int64_t study_id) const {
  auto select = connection_.cached(
      "SELECT count(*) FROM trials AS t JOIN points AS p ON p.id = t.point_id "
      "WHERE p.study_id = ? AND t.status IN ('complete', 'failed', 'unstable')");
  select->bind_int64(1, study_id);
  return select->step() ? select->column_int64(0) : 0;
}

TrialCounts Store::trial_counts() const {
  auto select = connection_.cached("SELECT status, count(*) FROM trials GROUP BY status");
  TrialCounts counts;
  while (select->step()) {
    const std::int64_t n = select->column_int64(1);
    switch (parse_trial_status(select->column_text(0))) {
      case TrialStatus::pending: counts.pending = n; break;
      case TrialStatus::running: counts.running = n; break;
      case TrialStatus::complete: counts.complete = n; break;
      case TrialStatus::failed: counts.failed = n; break;
      case TrialStatus::unstable: counts.unstable = n; break;
    }
  }
  return counts;
}

std::vector<double> Store::measurements_of(const std::string& name) const {
  auto select = connection_.cached(
      "SELECT m.value FROM measurements AS m JOIN trials AS t ON t.id = m.trial_id "
      "WHERE m.name = ? AND t.status = 'complete' AND m.value IS NOT NULL ORDER BY m.trial_id");
  select->bind_text(1, name);
  std::vector<double> values;
  while (select->step()) values.push_back(select->column_double(0));
  return values;
}

std::vector<PointMeasurements> Store::point_measurement_means() const {
  ReadTransaction snapshot(connection_);
  std::vector<PointMeasurements> points;
  {
    auto select = connection_.cached(
        "SELECT p.id, p.parameters, p.fidelity_level, c.n, p.study_id, p.normal, p.tangential, p.adhesion, "
        "p.rolling FROM points AS p "
        "JOIN (SELECT point_id, count(*) AS n FROM trials WHERE status = 'complete' "
        "GROUP BY point_id) AS c ON c.point_id = p.id ORDER BY p.id");
    while (select->step()) {
      PointMeasurements point;
      point.point_id = select->column_int64(0);
      point.parameters = column_json(*select, 1);
      point.fidelity_level = static_cast<int>(select->column_int64(2));
      point.complete_trials = static_cast<int>(select->column_int64(3));
      point.study_id = select->column_int64(4);
      point.normal = select->column_text(5);
      point.tangential = select->column_text(6);
      point.adhesion = select->column_text(7);
      point.rolling = select->column_text(8);
      points.push_back(std::move(point));
    }
  }
  // The measurement_means view's rows, with the mean square for the standard deviation (the
  // values are forces, angles and times, far from where the one-pass formula loses digits).
  auto means = connection_.cached(
      "SELECT t.point_id, m.name, AVG(m.value), COUNT(m.value), AVG(m.value * m.value) "
      "FROM measurements AS m JOIN trials AS t ON t.id = m.trial_id "
      "WHERE t.status = 'complete' AND m.value IS NOT NULL GROUP BY t.point_id, m.name "
      "ORDER BY t.point_id, m.name");
  std::size_t index = 0;
  while (means->step()) {
    const std::int64_t point_id = means->column_int64(0);
    while (index < points.size() && points[index].point_id < point_id) ++index;
    if (index == points.size()) break;
    const std::string name = means->column_text(1);
    const double mean = means->column_double(2);
    const std::int64_t n = means->column_int64(3);
    points[index].means[name] = mean;
    points[index].counts[name] = n;
    if (n >= 2) {
      const double variance = (means->column_double(4) - mean * mean) * double(n) / double(n - 1);
      points[index].standard_deviations[name] = std::sqrt(std::max(0.0, variance));
    }
  }
  return points;
}

std::vector<SeriesRecord> Store::series_of(std::int64_t trial_id) const {
  auto select =
      connection_.cached("SELECT name, json FROM series WHERE trial_id = ? ORDER BY name");
  select->bind_int64(1, trial_id);
  std::vector<SeriesRecord> series;
  while (select->step()) series.push_back({select->column_text(0), column_json(*select, 1)});
  return series;
}

std::vector<BuildRow> Store::builds() const {
  auto select = connection_.cached(
      "SELECT results_key, demcal_version, demcal_commit, trials, first_trial_id, last_trial_id "
      "FROM builds");
  std::vector<BuildRow> rows;
  while (select->step()) {
    BuildRow row;
    row.build = {select->column_text(1), select->column_text(2), select->column_text(0)};
    row.trials = select->column_int64(3);
    row.first_trial_id = select->column_int64(4);
    row.last_trial_id = select->column_int64(5);
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace demcal::db
