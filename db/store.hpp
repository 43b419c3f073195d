#pragma once
// The results store of one calibration campaign: one SQLite file, written by the campaign runner
// alone and read by anyone (sqlite3, exports, analysis). Every write runs in a transaction that
// is rolled back on error, and no operation deletes or overwrites a finished trial's results:
// the only rows ever updated in place are trial bookkeeping (status, lease) and the derived
// scores, which can be recomputed from the measurements at any time.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "db/records.hpp"
#include "db/sqlite_handle.hpp"

namespace demcal::db {

enum class OpenMode {
  create_or_open,  // create a new store or open an existing one for writing
  read_only,       // open an existing store; every write method throws
};

// Not thread-safe: one Store per thread (SQLite connections are cheap; open another).
class Store {
 public:
  // Refuses, with a DbError naming the file and without having written to it, a file that is not
  // SQLite, an SQLite file that is not a demcal store, and a store newer than this build.
  static Store open(const std::string& path, OpenMode mode);

  Store(Store&&) noexcept = default;
  Store& operator=(Store&&) noexcept = default;
  Store(const Store&) = delete;
  Store& operator=(const Store&) = delete;
  ~Store() = default;

  const std::string& path() const noexcept { return connection_.file(); }
  OpenMode mode() const noexcept { return mode_; }

  // Runs `body` in one write transaction; store writes inside it join that transaction (each as
  // its own savepoint, so one that throws and is caught leaves the others intact). Commits when
  // `body` returns, rolls everything back when it throws. Use it to enqueue a whole design
  // atomically and fast.
  void transaction(const std::function<void()>& body);

  // --- campaign set-up; each returns the existing row's id for a known hash, unchanged --------
  std::int64_t ensure_study(const std::string& name, const nlohmann::json& json,
                            const std::string& hash);
  // Throws when the hash is already used by a point with different models or parameters.
  std::int64_t ensure_point(std::int64_t study_id, const PointRecord& point);
  // New trials are 'pending'. Throws when the hash already names another point/replicate/seed.
  std::int64_t ensure_trial(std::int64_t point_id, int replicate, int fidelity, std::int64_t seed,
                            const std::string& hash);

  // --- running trials ---------------------------------------------------------------------------
  // Atomically takes the lowest-id pending trial or, when none is pending, the lowest-id running
  // trial whose lease ended at or before `now` (its runner was killed), and marks it running for
  // `worker` until now + lease_seconds. Pending trials go first so that a trial which kills its
  // runner is not retried before the rest of the campaign has progressed.
  std::optional<TrialRecord> claim_next_trial(const std::string& worker, double lease_seconds,
                                              double now);
  // Marks one given trial running (as claim_next_trial does), for a runner that decides itself
  // which trials come next (an optimiser's batch). Throws unless the trial is pending or running.
  TrialRecord claim_trial(std::int64_t trial_id, const std::string& worker, double lease_seconds,
                          double now);
  // Throws when the trial is not running.
  void renew_lease(std::int64_t trial_id, double until);
  // On resume after a crash: every running trial becomes pending again. Returns how many.
  std::int64_t reset_running_trials();

  // One transaction: status, reason, cost and metadata of the trial, its measurements and its
  // series. The trial must be pending or running; a trial already finished keeps its results and
  // this throws. result.status must be complete, failed or unstable.
  void finish_trial(const TrialResult& result);
  // Replaces the point's derived scores (upsert per criterion) and its summary row.
  void write_point_scores(std::int64_t point_id, const std::vector<CriterionScore>& scores,
                          const PointSummary& summary);
  // finish_trial and write_point_scores for the trial's point, in one transaction.
  void finish_trial_with_scores(const TrialResult& result,
                                const std::vector<CriterionScore>& scores,
                                const PointSummary& summary);

  // Inserts or replaces the optimizer_runs row of (study, combination): derived data, rewritten
  // as the optimiser goes and rebuilt when a campaign is replayed.
  void write_optimizer_run(std::int64_t study_id, const OptimizerRunRecord& run);

  // --- queries ---------------------------------------------------------------------------------
  // The first `top` rows of the ranking view (all rows when top < 0).
  std::vector<RankingRow> ranking(int top) const;
  // The ranking's rows of one study's points (a store of a study of stages holds several), in
  // the ranking's order; `rank` stays the store-wide one.
  std::vector<RankingRow> study_ranking(const std::string& study_hash, int top) const;
  // One point's ranking row, without its rank (0); nullopt while it has no scores.
  std::optional<RankingRow> point_ranking_row(std::int64_t point_id) const;
  // Whether point `a` ranks before point `b` by the ranking's order (both scored).
  bool ranks_before(std::int64_t a, std::int64_t b) const;
  // The ranking's rows of the points of `studies` (a stage's studies), ranked among themselves from
  // 1 as the stage_ranking view counts; at most `top` rows (all when top < 1).
  std::vector<RankingRow> ranking_of_studies(const std::vector<std::int64_t>& studies, int top) const;
  // Throws when the point does not exist.
  PointDetail show_point(std::int64_t point_id) const;
  std::optional<TrialRecord> trial(std::int64_t trial_id) const;
  TrialCounts trial_counts() const;
  // Trials of one study's points that have finished (complete, failed or unstable).
  std::int64_t finished_trials(std::int64_t study_id) const;
  // Finite values of one measurement over all complete trials, by trial id.
  std::vector<double> measurements_of(const std::string& name) const;
  // Per point with complete trials: parameters and measurement means, by point id.
  std::vector<PointMeasurements> point_measurement_means() const;
  std::vector<SeriesRecord> series_of(std::int64_t trial_id) const;
  // The `builds` view: per build (results key, version, commit) the finished trials it stored, in
  // the order the builds first stored one. Trials stored before version 4 form one row of empty build.
  std::vector<BuildRow> builds() const;
  // Every optimizer_runs row, by id.
  std::vector<OptimizerRunRecord> optimizer_runs() const;
  // Writes ranking.csv, study.csv, points.csv, trials.csv, measurements.csv, series.csv,
  // scores.csv, point_scores.csv, optimizer_runs.csv, fidelity_errors.csv (when the store has it:
  // version 3 on) and builds.csv (version 4 on) into `directory` (created if missing), from one snapshot.
  void export_csv(const std::string& directory) const;

  // The underlying connection, for tools and tests that need plain SQL.
  Connection& connection() const noexcept { return connection_; }

 private:
  Store(Connection connection, OpenMode mode);
  void require_writable(const char* operation) const;
  std::int64_t finish_in_transaction(const TrialResult& result);
  void scores_in_transaction(std::int64_t point_id, const std::vector<CriterionScore>& scores,
                             const PointSummary& summary);

  // Queries prepare cached statements, which is bookkeeping rather than observable state.
  mutable Connection connection_;
  OpenMode mode_;
};

}  // namespace demcal::db
