#pragma once
// Enumerating a design study into the design points and trials the store holds. Identities are
// content hashes, so the same study enumerated again (a resumed campaign) finds the same rows.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "calibration/study.hpp"

namespace demcal::calibration {

struct PlannedPoint {
  ModelCombination models;
  std::map<std::string, double> values;  // every parameter, fixed ones included
  std::string hash;  // combination, values and the test scenes as written
  nlohmann::json parameters_json() const;
};

struct PlannedTrial {
  std::size_t point = 0;  // index into Plan::points
  int replicate = 1;      // 1-based
  std::int64_t seed = 0;  // derived from the point hash and the replicate
  std::string hash;       // point hash, replicate, fidelity and seed
};

struct Plan {
  std::vector<PlannedPoint> points;  // combination-major: every design row of the first
                                     // combination, then of the second, ...
  std::vector<PlannedTrial> trials;  // point-major, replicates in order
};

// Design rows (physical values) of the study's range parameters, in range_parameters() order.
// One row with no columns when no parameter has a range. Throws std::invalid_argument when the
// design cannot be built for this many parameters (e.g. Box-Behnken needs 3 to 7).
Eigen::MatrixXd design_values(const Study& study);

// Throws std::invalid_argument for an optimizer study, whose points are not known in advance.
Plan plan_campaign(const Study& study);

}  // namespace demcal::calibration
