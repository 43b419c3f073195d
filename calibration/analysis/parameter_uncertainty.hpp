#pragma once
// How closely a study pins the parameters it fitted, read from the points it evaluated.
//
// Per model combination, each target's measurement is fitted by least squares as a linear function
// of the study's free (range) parameters over that combination's points (log-scaled parameters in
// ln p). Then, for each parameter with the others held at the best point:
//   value targets (Rx = 612.71 N): the standard error s_p = 1 / sqrt(sum_k (g_k / s_k)^2), with g_k
//     the fitted slope d y_k / d p and s_k the measurement's replicate standard deviation: how far p
//     moves when the packing noise moves the measurement by one standard deviation;
//   range targets (phi in 10..16 deg): the interval of p, within its bounds, over which the fitted
//     measurement stays in the range. A range pins a parameter only to such an interval.
// For a log-scaled parameter s_p = p s_(ln p), to first order.
// The fit is local and first order, and each figure holds the other parameters fixed: correlations
// between parameters are not propagated. With an optimiser's few evaluations near its best point
// (BOBYQA's first 2n + 1 are the best point and a step either way along each parameter) the slopes
// are central differences; from a wide design they are the design's mean slopes.
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "db/store.hpp"

namespace demcal::calibration {

struct FreeParameter {
  std::string name;
  double low = 0, high = 0;
  bool log_scale = false;
};

struct TargetBound {
  std::string measurement;
  std::optional<double> value;      // a value target
  std::optional<double> low, high;  // a range target
};

struct ResponsePoint {
  std::map<std::string, double> parameters;
  std::map<std::string, double> means;  // measurement means over the point's complete trials
};

struct ParameterUncertainty {
  std::string name;
  double value = 0;                             // at the best point
  std::optional<double> standard_error;         // from the value targets and their noise
  std::optional<double> admissible_low, admissible_high;  // from the range targets
  std::vector<std::string> notes;               // why a figure is missing
};

// `best` indexes `points`; `noise` gives each measurement's replicate standard deviation (a
// measurement without one gives no standard error).
std::vector<ParameterUncertainty> parameter_uncertainty(const std::vector<FreeParameter>& free,
                                                        const std::vector<TargetBound>& targets,
                                                        const std::vector<ResponsePoint>& points, std::size_t best,
                                                        const std::map<std::string, double>& noise);

// The fitted parameters of one ranked point, study by study: a study of stages calibrates each
// parameter in the stage that had it free (the row's own study, or an earlier stage it inherited
// from), so each stage of the store holding the row's combination and free parameters contributes
// its own figures. The noise is the row's point's own replicate spread, else the stage's best point's.
struct StageUncertainty {
  std::string study;  // the study's (stage's) name
  std::int64_t best_point_id = 0;
  int points = 0;  // of the combination in that study, with complete trials
  std::vector<ParameterUncertainty> parameters;
};
// One entry per row, in order (the store's studies are read once).
std::vector<std::vector<StageUncertainty>> calibrated_parameters(const db::Store& store,
                                                                 const std::vector<db::RankingRow>& rows,
                                                                 const std::vector<db::PointMeasurements>& means);

}  // namespace demcal::calibration
