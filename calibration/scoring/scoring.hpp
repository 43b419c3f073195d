#pragma once
// Scoring a design point from its trials: the means over complete replicates of every measurement,
// each target's pass/fail, seed 001's angles and ratios, and one objective to rank by.
//
// Objective: the sum over targets of the squared relative error of the replicate mean,
//   value target:  ((mean - value) / |value|)^2, with |value| replaced by the tolerance (or 1)
//                  when the value is 0;
//   range target:  0 inside [low, high]; outside, (distance to the nearer edge / scale)^2 with
//                  scale = |that edge|, or the range width when the edge is 0.
// Empty (ranked last) when a target's measurement has no finite mean, e.g. every replicate failed.
// The criterion's values count in criteria_passed/total but not in the objective: they are
// pass/fail bands, not measured values.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "calibration/study/study.hpp"
#include "db/records.hpp"

namespace demcal::calibration {

struct TrialMeasurements {
  db::TrialStatus status = db::TrialStatus::complete;
  double wall_seconds = 0;
  std::map<std::string, double> values;  // NaN or absent when not finite
};

struct PointScores {
  std::vector<db::CriterionScore> scores;
  db::PointSummary summary;
};

bool target_passed(const Target& t, double mean);
double relative_error(const Target& t, double mean);

// Means over the complete trials of finite values; names with none are absent.
std::map<std::string, double> replicate_means(const std::vector<TrialMeasurements>& trials);

PointScores score_point(const Study& study, const std::vector<TrialMeasurements>& trials);

}  // namespace demcal::calibration
