#pragma once
// `demcal analyze DB --speed-error`: what each fidelity level costs and how far its answer is from
// the reference level's, per measurement.
//
// Per design point (model combination and parameter values, the same at every level) and
// measurement, a level's error is |mean_level - mean_ref| / |mean_ref|, the means over the
// level's and the reference's (level 0's) complete trials. A level's error for a measurement is
// the largest over the design points that ran at both levels: "within 5 %" then holds at every
// point tried, not on average. The reference's noise is its standard error over its replicates,
// relative to |mean_ref|, the largest over the points: an error below about twice it cannot be
// told from replicate scatter; error_interval says so from the replicate counts. Cost is per trial, averaged over the level's complete trials: wall
// seconds, CPU seconds where stored, and particle-steps (particles x steps of each scene).
//
// The Pareto front is the levels that no other level beats on both wall time and error; the
// cheapest level within `max_error` is the one with the least wall time among those whose error is
// at most that (level 0 always qualifies).
#include <iosfwd>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace demcal::db {
class Store;
}

namespace demcal::calibration {

// One complete trial, as the analysis needs it.
struct LevelTrial {
  std::string point;  // the design point it belongs to, the same at every level
  int level = 0;
  double wall_seconds = 0;
  std::optional<double> cpu_seconds;
  double particle_steps = 0;
  std::map<std::string, double> values;  // finite measurements
};

struct LevelRow {
  int level = 0;
  std::string name;
  int trials = 0;
  double wall_seconds = 0;  // mean per trial
  std::optional<double> cpu_seconds;
  double particle_steps = 0;
  std::optional<double> error;            // empty: no point ran at both levels, or mean_ref = 0
  std::optional<double> reference_noise;  // relative standard error of the reference
  // Half-width of the 95 % t-interval of the relative difference at the point that sets `error`
  // (Welch's: both levels need two replicates there; the t quantile, not 1.96, for few replicates).
  // An error below it cannot be told from replicate scatter.
  std::optional<double> error_interval;
  std::optional<double> mean;             // over the points, for a person to see the values
  bool pareto = false;
};

struct MeasurementSpeedError {
  std::string measurement;
  std::vector<LevelRow> levels;        // by level
  std::optional<int> cheapest_within;  // level number
};

struct SpeedErrorAnalysis {
  double max_error = 0.05;
  std::vector<std::string> level_names;
  std::vector<MeasurementSpeedError> measurements;  // by name
  std::string note;                                 // why nothing could be compared
};

// Indices of the non-dominated (cost, error) pairs, cheapest first. A pair is dominated when
// another is no worse on both and better on one; equal pairs are all kept.
std::vector<std::size_t> pareto_front(const std::vector<std::pair<double, double>>& cost_error);

// The index of the cheapest pair whose error is at most max_error, or nullopt.
std::optional<std::size_t> cheapest_within(const std::vector<std::pair<double, double>>& cost_error, double max_error);

// level_names[k]: the name of level k (missing names print as "level k").
SpeedErrorAnalysis speed_error(const std::vector<LevelTrial>& trials, const std::vector<std::string>& level_names,
                               double max_error);

// The names of the stored study's fidelity levels, by level (empty without a fidelity block).
std::vector<std::string> fidelity_level_names(const db::Store& store);

// "level 1 (coarse)", or "level 1" when the level has no name: how analyze and the report label a
// level.
std::string fidelity_level_label(const std::vector<std::string>& level_names, int level);

// The complete trials and level names of a campaign's store.
SpeedErrorAnalysis speed_error_of_store(const db::Store& store, double max_error);

nlohmann::json to_json(const SpeedErrorAnalysis& analysis);
void print_speed_error(std::ostream& out, const SpeedErrorAnalysis& analysis);

}  // namespace demcal::calibration
