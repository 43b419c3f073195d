#pragma once
// Enumerating a design study into the design points and trials the store holds. Identities are
// content hashes, so the same study enumerated again (a resumed campaign) finds the same rows.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "calibration/study/study.hpp"

namespace demcal::calibration {

struct PlannedPoint {
  ModelCombination models;
  std::map<std::string, double> values;  // every parameter, fixed ones included
  std::string hash;  // combination, values and the test scenes as written (and the level, in a
                     // study with fidelity levels)
  int fidelity_level = 0;  // index into the study's fidelity levels; 0 without any
  std::string seed_hash;   // replicate seeds come from it: the point's hash without its level, so
                           // replicate r packs the same way at every level; empty: `hash`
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

// The study's tests as written: each one's name and scene.
nlohmann::json written_tests(const Study& study);

// The content hash of the study's test scenes as written, part of every point's hash (with, for a
// stage, its study of stages and its name).
std::string tests_hash(const Study& study);

// The design point of `combo` with the range parameters at `range_values` (physical values, in
// range_parameters() order) and the fixed ones at theirs. Design and optimizer studies both make
// their points here, so the same values always give the same hash.
PlannedPoint plan_point(const Study& study, const ModelCombination& combo, const Eigen::VectorXd& range_values,
                        const std::string& tests_hash);

// The key every point of `combo` shares under common random numbers (Study::common_random_numbers).
std::string common_seed_key(const std::string& tests_hash, const ModelCombination& combo);

// The point's replicate trials, each with `point` as its index into a Plan's points. Packing
// seeds come from the point's hash, or from `seed_key` when given: under common random numbers
// every point of a combination has the same key, so replicate r packs the same way at every point
// and differences between points are the parameters', not the packing's.
std::vector<PlannedTrial> plan_trials(const Study& study, const PlannedPoint& p, std::size_t point,
                                      const std::string& seed_key = {});

// The study's design points without a fidelity level: every combination x every design row.
std::vector<PlannedPoint> design_points(const Study& study);

// `base` (a point of design_points) at fidelity level `level` of the study: its hash names the
// level and the level's patches, its seeds stay those of `base`.
PlannedPoint at_level(const Study& study, const PlannedPoint& base, int level);

// Appends the replicate trials of every point of `plan` to plan.trials.
void add_trials(const Study& study, Plan& plan);

// Every design point, at every fidelity level of a ladder study (the levels of a point next to
// each other), at the screen level of a screen study (its first phase), or as it is without
// fidelity levels. Throws std::invalid_argument for an optimizer study, whose points are not
// known in advance.
Plan plan_campaign(const Study& study);

}  // namespace demcal::calibration
