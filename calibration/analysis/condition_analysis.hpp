#pragma once
// `demcal analyze` for a study with conditions (a soil at several moistures): one calibrated value
// per condition, and the relation across them.
//
// For each model combination and condition, the best of the study's points by that condition's
// targets alone (the sum of their squared relative errors, scoring.hpp) is the condition's own
// calibration: over the same trials, a design calibrates every condition at once. The value it gives
// every parameter that reaches the scenes (a plain parameter's value; a relation's value at that
// condition, from the point's coefficients) is then fitted against each condition value x by
// relation_fit.hpp's forms: linear, quadratic (4 or more conditions), power (positive values),
// each with its 95 % band. For a parameter with a relation the study also calibrated the relation
// itself, jointly over all conditions: its coefficients at the best point by all targets are given
// beside the fits.
#include <cstdint>
#include <iosfwd>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "calibration/analysis/relation_fit.hpp"

namespace demcal::db {
class Store;
}

namespace demcal::calibration {

struct ConditionBest {
  std::string condition;
  double x = 0;                // the condition value the fits are against
  double value = 0;            // the parameter there, at the condition's best point
  double objective = 0;        // of that point over the condition's targets
  std::int64_t point_id = 0;
};

struct ConditionRelation {
  std::string study, combination, parameter, of;
  std::vector<ConditionBest> best;  // by condition, in the study's order
  std::vector<RelationFit> fits;    // linear, then quadratic and power where they apply
  // A parameter with a relation: the study's form and its coefficients at the best point by all
  // targets (empty otherwise).
  std::string joint_form;
  std::map<std::string, double> joint_coefficients;
  std::string note;  // why a condition has no best point
};

std::vector<ConditionRelation> analyze_conditions(const db::Store& store);

nlohmann::json to_json(const std::vector<ConditionRelation>& relations);
void print_condition_relations(std::ostream& out, const std::vector<ConditionRelation>& relations);

}  // namespace demcal::calibration
