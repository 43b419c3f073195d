#pragma once
// Plain data passed in and out of the results store. JSON columns travel as nlohmann::json so a
// stored JSON column is always valid JSON; timestamps are unix seconds (see unix_now()).
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace demcal::db {

enum class TrialStatus { pending, running, complete, failed, unstable };

// The spelling stored in trials.status.
std::string_view to_string(TrialStatus status);
// Throws std::invalid_argument for anything not in the CHECK list of trials.status.
TrialStatus parse_trial_status(std::string_view text);

// Seconds since the unix epoch, from the system clock, as stored in lease_until and friends.
double unix_now();

// One design point: a contact-model combination and its parameter values.
struct PointRecord {
  std::string hash;  // identity: ensure_point returns the existing row for a known hash
  std::string normal;
  std::string tangential;
  std::string adhesion;
  std::string rolling;
  nlohmann::json parameters = nlohmann::json::object();  // must be a JSON object
  int fidelity_level = 0;
};

struct PointRow {
  std::int64_t id = 0;
  std::int64_t study_id = 0;
  PointRecord record;
  double created_at = 0;
};

// Which demcal ran a trial: stored with every finished trial (schema version 4).
struct BuildStamp {
  std::string version;      // "0.1.0"
  std::string commit;       // git commit, "-dirty" with uncommitted changes
  std::string results_key;  // hash of what makes a trial's numbers: equal keys, equal results
};

struct TrialRecord {
  std::int64_t id = 0;
  std::int64_t point_id = 0;
  int replicate = 0;
  int fidelity = 0;
  TrialStatus status = TrialStatus::pending;
  std::string reason;  // empty when NULL
  std::int64_t seed = 0;
  std::string hash;
  std::optional<double> wall_seconds;
  std::optional<std::int64_t> particles;
  std::optional<std::int64_t> steps;
  std::string worker;  // empty when NULL
  std::optional<double> lease_until;
  std::optional<double> started_at;
  std::optional<double> finished_at;
  nlohmann::json resolved_parameters;  // null when NULL
  std::string scene;                   // empty when NULL
  int attempts = 0;                    // how many times the trial was claimed
  BuildStamp build;                    // empty fields when NULL (unfinished, or stored before version 4)
};

struct Measurement {
  std::string name;
  double value = 0;  // NaN and infinities are stored as NULL
};

struct StoredMeasurement {
  std::string name;
  std::optional<double> value;  // empty where a non-finite value was stored as NULL
};

struct SeriesRecord {
  std::string name;
  nlohmann::json json;  // e.g. {"t": [...], "force": [...]}
};

// What a finished DEM virtual test reports. finish_trial writes all of it in one transaction.
struct TrialResult {
  std::int64_t trial_id = 0;
  TrialStatus status = TrialStatus::complete;  // complete, failed or unstable
  std::string reason;                          // why it failed; stored as NULL when empty
  std::optional<double> wall_seconds;
  std::optional<std::int64_t> particles;
  std::optional<std::int64_t> steps;
  std::optional<double> cpu_seconds;           // process CPU time of the trial [s]
  std::optional<std::int64_t> particle_steps;  // particles x steps, summed over the scenes
  std::optional<double> finished_at;   // empty: stamped with unix_now() when written
  nlohmann::json resolved_parameters;  // null: leave the column NULL
  std::string scene;                   // empty: leave the column NULL
  std::vector<Measurement> measurements;
  std::vector<SeriesRecord> series;
  BuildStamp build;  // empty fields are stored as NULL
};

// One criterion of one point: the mean over replicates and whether it lies in [low, high].
struct CriterionScore {
  std::string name;
  std::optional<double> value;  // empty (or non-finite) is stored as NULL
  bool passed = false;
  std::optional<double> low;
  std::optional<double> high;
};

struct PointSummary {
  int criteria_passed = 0;
  int criteria_total = 0;
  std::optional<double> objective;  // lower is better; empty (or non-finite) ranks last
  int replicates = 0;
  double wall_seconds = 0;  // summed over the point's trials; must be finite
};

// A row of the `ranking` view.
struct RankingRow {
  std::int64_t rank = 0;
  std::int64_t point_id = 0;
  std::string normal;
  std::string tangential;
  std::string adhesion;
  std::string rolling;
  nlohmann::json parameters;
  int criteria_passed = 0;
  int criteria_total = 0;
  std::optional<double> objective;
  int replicates = 0;
  double wall_seconds = 0;
  int fidelity_level = 0;
};

struct TrialDetail {
  TrialRecord trial;
  std::vector<StoredMeasurement> measurements;  // by name
};

struct PointDetail {
  PointRow point;
  std::vector<TrialDetail> trials;  // by trial id
  std::vector<CriterionScore> scores;  // by name
  std::optional<PointSummary> summary;  // empty until write_point_scores ran for the point
};

struct TrialCounts {
  std::int64_t pending = 0;
  std::int64_t running = 0;
  std::int64_t complete = 0;
  std::int64_t failed = 0;
  std::int64_t unstable = 0;
  std::int64_t total() const { return pending + running + complete + failed + unstable; }
};

// A row of the `builds` view: the finished trials one build stored.
struct BuildRow {
  BuildStamp build;  // empty fields where NULL (trials stored before version 4)
  std::int64_t trials = 0;
  std::int64_t first_trial_id = 0;
  std::int64_t last_trial_id = 0;
};

// Measurement means over a point's complete trials, as a surrogate model or sensitivity
// analysis wants them: one row per point with at least one complete trial.
struct PointMeasurements {
  std::int64_t point_id = 0;
  std::int64_t study_id = 0;
  std::string normal, tangential, adhesion, rolling;
  nlohmann::json parameters;
  int fidelity_level = 0;
  int complete_trials = 0;
  std::map<std::string, double> means;         // names whose every value was NULL are absent
  std::map<std::string, std::int64_t> counts;  // finite values behind each mean
  // Sample standard deviation over the complete trials, for names with two or more values.
  std::map<std::string, double> standard_deviations;
};

// What an optimiser did on one model combination of an optimizer study (table optimizer_runs).
struct OptimizerRunRecord {
  std::string normal;
  std::string tangential;
  std::string adhesion;
  std::string rolling;
  std::string method;                      // "nlopt:LN_BOBYQA", "ceres"
  std::string status;                      // converged | max_evaluations | stopped | failed
  std::string message;                     // the optimiser's own words; empty: NULL
  int evaluations = 0;                     // distinct design points evaluated
  std::optional<std::int64_t> best_point_id;
  std::optional<double> best_objective;
  nlohmann::json result = nlohmann::json::object();  // history, best parameters, covariance
};

}  // namespace demcal::db
