#pragma once
// `demcal analyze`: which parameters matter, per measurement, from what a campaign stored. What
// seed 001 calls "multivariate experiments to identify the most significant parameters".
//
// Per model combination and measurement, over the continuous parameters (those the points vary;
// a log-scale range is analysed in log10 of the value, the scale its design was spread on) and
// the complete trials (mean over replicates per point): main effects (doe::main_effects), a full
// quadratic response surface by least squares (doe::fit_quadratic) with R^2, and the first-order
// and total Sobol indices of that surface over the parameters' ranges. With fewer points than a
// quadratic has terms (or a design that cannot separate them, e.g. two levels) the surface is
// linear instead, and the analysis says so. Parameters are ranked by their total index.
//
// Each fidelity level is analysed on its own, never pooled: a coarse level's offset from the
// reference would read as replicate scatter (a ladder runs the same points at every level) or as
// a parameter's effect (a screen runs most points at the coarse level only).
#include <iosfwd>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "db/records.hpp"
#include "doe/design.hpp"

namespace demcal::db {
class Store;
}

namespace demcal::calibration {

struct ParameterSensitivity {
  std::string name;                    // "log10(young)" for a log-scale range
  std::optional<double> main_effect;   // empty when a half of the range holds no point
  double first_order = 0;              // S_i
  double total = 0;                    // S_Ti
};

struct MeasurementSensitivity {
  std::string measurement;
  int points = 0;
  std::string surface;  // "quadratic", "linear" or "none"
  std::string note;     // why not quadratic, or why nothing could be fitted
  double r_squared = 0;
  std::optional<double> adjusted_r_squared;
  double variance = 0;  // of the surface over the ranges
  std::vector<ParameterSensitivity> parameters;  // most important first
};

struct CombinationAnalysis {
  std::string combination;  // "normal tangential adhesion rolling"
  int fidelity_level = 0;   // the level whose points these are
  int points = 0;           // with at least one complete trial
  std::vector<std::string> parameters;
  std::vector<MeasurementSensitivity> measurements;  // by name
  std::vector<std::string> constant;                 // measurements that did not vary
  std::string note;  // why nothing was analysed (e.g. no parameter varies)
};

struct Analysis {
  std::vector<CombinationAnalysis> combinations;  // by combination, then level
  std::vector<std::string> level_names;           // the study's fidelity levels, by level (may be empty)
};

// One point's inputs to the analysis: its model combination, parameters, measurement means and
// fidelity level.
struct AnalysisPoint {
  std::string combination;
  std::map<std::string, double> parameters;
  std::map<std::string, double> means;
  int fidelity_level = 0;
};

// ranges: the study's range parameters (for the Sobol bounds, main-effect midpoints and log
// scales); a varying parameter without one is taken over the span of its values, linearly.
Analysis analyze_points(const std::vector<AnalysisPoint>& points, const std::vector<doe::ParameterRange>& ranges);

// The points and ranges of a campaign's store: complete trials only; ranges from the stored study.
Analysis analyze_store(const db::Store& store);

nlohmann::json to_json(const Analysis& analysis);
void print_analysis(std::ostream& out, const Analysis& analysis);

}  // namespace demcal::calibration
