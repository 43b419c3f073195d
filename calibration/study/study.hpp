#pragma once
// A calibration study: which virtual tests to run, which contact-model combinations and parameter
// values to try, and what the results are scored against. read_study checks the whole file and
// reports every mistake at once ("FILE: /json/path: what was expected, got what"), so a campaign
// meant to run overnight cannot die at 3 a.m. on a typo. The keys are described for users in
// studies/schema.json; this file is what actually enforces them.
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "calibration/study/criterion_range.hpp"
#include "calibration/study/fidelity.hpp"
#include "doe/design.hpp"

namespace demcal::calibration {

// One virtual test a point is scored on.
struct TestSpec {
  std::string name;      // prefix of its measurements ("<name>.walls.tool...") when several tests or
                         // conditions: "CONDITION" or "CONDITION.TEST" under conditions
  std::string base;      // the test's name as the study gives it ("" for a lone test): what a
                         // parameter's and a fidelity patch's "test" name
  std::string file;      // the scene's own file (the study file for inline scenes): paths inside
                         // the scene, such as STL walls, are relative to it
  nlohmann::json scene;  // as written; models and parameters are applied per point
  // The condition this copy of the test runs under (empty without conditions) and its values.
  std::string condition;
  std::map<std::string, double> condition_values;
};

// A state of the material the tests run at (a soil's moisture, say): every test runs once per
// condition, each condition with its own targets, and a parameter may follow a condition's values
// through a relation.
struct Target;
struct Condition {
  std::string name;
  std::map<std::string, double> values;
  std::vector<std::size_t> targets;  // its targets' indices in Study::targets
};

// A parameter written as a function of one condition value x: linear a + b x, quadratic
// a + b x + c x^2, power a x^b. Its coefficients are parameters of their own ("NAME.a", ...), fixed
// or searched like any other.
struct Relation {
  std::string form;  // linear | quadratic | power
  std::string of;    // the condition value x
  // The coefficients a form takes, in order.
  static const std::vector<std::string>& coefficients(const std::string& form);
  double value(const std::map<std::string, double>& coefficients, double x) const;
};

struct ModelCombination {
  std::string normal, tangential, adhesion, rolling;
  nlohmann::json to_json() const;
  std::string text() const;  // "normal tangential adhesion rolling", for messages
  bool operator==(const ModelCombination&) const = default;
};

struct Parameter {
  std::string name;
  std::vector<std::string> paths;  // JSON pointers set in each test scene it patches
  std::optional<double> value;     // a fixed value; otherwise `range` is designed over
  doe::ParameterRange range;
  // The tests whose scenes it is set in ("test": a name or a list); empty: every test. The
  // soil-steel friction of a plow must not reach the frictionless walls of a shear box.
  std::vector<std::string> tests;
  bool patches(const std::string& test) const;
  // Set in each condition from its coefficients (parameters "NAME.a", ...); no value or range of its own.
  std::optional<Relation> relation;
  // The relation's value for `test`'s condition, from a point's values of the coefficients.
  double value_under(const TestSpec& test, const std::map<std::string, double>& values) const;
};

struct DesignSpec {
  std::string type;  // full_factorial | lhs | sobol | ccd | box_behnken | plackett_burman | list
  std::vector<int> levels;  // full_factorial, one per range parameter
  int points = 0;           // lhs, sobol
  std::uint64_t seed = 1;   // lhs, sobol
  int iterations = 2000;    // lhs maximin exchanges
  bool scramble = true;     // sobol
  std::string ccd_kind = "circumscribed";
  int center_points = 1;    // ccd, box_behnken
  std::vector<std::map<std::string, double>> list;  // list: values of the range parameters
};

struct OptimizerSpec {
  std::string method;  // "nlopt:<ALGORITHM>" or "ceres"
  int max_evaluations = 100;
  std::optional<double> xtol_rel, ftol_rel;
  double relative_step = 0.05;  // ceres numeric derivatives: DEM output is noisy
  // Where the search starts, in unit coordinates of range_parameters() (one per range parameter);
  // empty: the centre of every range. From "start": {"NAME": value} (a stage that starts from an
  // earlier stage's best point writes it); a range parameter it does not name starts at its centre.
  std::vector<double> start_unit;
};

// A measured value a point should reproduce: value +- tolerance, or a closed range.
struct Target {
  std::string name;
  std::string measurement;
  std::optional<double> value, tolerance;
  std::optional<double> low, high;
  std::string json_path;  // where the study names the measurement, for messages: "/targets/2/measurement",
                          // or a marker file's "/targets/0/csv"
};

// Seed 001's angles and ratios of three force measurements (see calibration/scoring/angle_ratio_criterion.hpp).
struct CriterionSpec {
  std::array<std::string, 3> forces;  // measurements giving Rx, Ry, Rz
  std::array<double, 3> signs{1.0, 1.0, 1.0};
  std::vector<CriterionRange> ranges;
};

struct Budget {
  std::optional<std::int64_t> max_trials;  // finished trials in the store, over every run
  std::optional<double> max_hours;         // of this run
  std::optional<int> stop_at_minute;       // local clock time, minutes after midnight
};

struct Study {
  std::string file;
  std::string name;
  nlohmann::json json;  // the study as written
  std::string hash;     // over the study (less budget, jobs, ranking) and every scene it names
  std::vector<TestSpec> tests;
  std::vector<ModelCombination> combinations;
  // Cross-product combinations that are not meaningful (e.g. mindlin with a linear normal spring),
  // left out, each as "normal tangential adhesion rolling: why", for the runner to print.
  std::vector<std::string> skipped_combinations;
  std::vector<Parameter> parameters;
  std::optional<DesignSpec> design;
  std::optional<OptimizerSpec> optimizer;
  int replicates = 1;
  // Replicate r gets the same packing seed at every point of a combination (common random numbers),
  // so differences between points are the parameters', not the packings'. Always on for an
  // optimizer (its default); a design's points each draw their own seeds unless it is set.
  bool common_random_numbers = false;
  std::vector<Target> targets;  // a condition's targets included, their measurements "CONDITION.NAME"
  std::vector<Condition> conditions;
  std::optional<CriterionSpec> criterion;
  std::optional<FidelitySpec> fidelity;  // levels of the same tests (fidelity.hpp)
  int ranking_top = 10;
  Budget budget;
  int jobs = 0;  // 0: as many as cores allow
  // The study of stages this study is a stage of (its name and hash, stages.hpp); empty for a study
  // on its own. A stage's points hash with staged_hash, so two stages never share a point, and the
  // store may hold the other stages' studies beside it. A stage that an earlier version of the study
  // of stages started keeps that version's hash, so that its stored trials are found again.
  std::string staged_name;
  std::string staged_hash;

  std::vector<const Parameter*> range_parameters() const;
};

// Throws InputError listing every mistake, one per line.
Study read_study(const nlohmann::json& root, const std::string& file);

// A stored study's conditions and targets, read from its JSON alone (its scenes need not be where
// they were when the campaign ran): what `demcal analyze` ranks each condition by. Empty for a
// study without conditions; throws InputError for one that does not read.
struct StoredConditions {
  std::vector<Condition> conditions;
  std::vector<Target> targets;  // the conditions' targets, prefixed, indexed by Condition::targets
  std::vector<Parameter> parameters;  // as read_study reads them (relations and coefficients included)
};
StoredConditions stored_conditions(const nlohmann::json& study);
Study load_study(const std::string& file);

}  // namespace demcal::calibration
