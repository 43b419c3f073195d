#pragma once
// A study of stages: calibrate on one test first, then on the next from where the first ended (seed
// 001: a bulk test first, then the plow's draft). Each stage is a study of its own (its tests,
// models, parameters, design or optimizer, targets, budget); a later stage names an earlier one in
// "from" and takes the best point of that stage, per model combination, for the parameters it
// lists in "fix" (held at that value) or "start" (its optimiser starts there). "from" can list
// several stages that calibrate different combinations (one per adhesion law, each with its own
// adhesion parameter); each combination then takes its point from the first listed stage that holds
// one. Keys at the top level, other than "name" and "stages", are the stages' defaults: a stage's
// own key replaces them.
//
//   {"name": "seed001", "replicates": 3, "models": {...},
//    "stages": [
//      {"name": "bulk", "tests": [...], "parameters": {...}, "optimizer": {...}, "targets": [...]},
//      {"name": "draft", "from": "bulk", "fix": ["rolling_friction"], "start": ["friction"],
//       "tests": [...], "parameters": {...}, "optimizer": {...}, "targets": [...]}]}
//
// read_staged_study checks every stage as read_study checks a study, with every message's JSON path
// pointing into the stage ("/stages/1/targets/0/measurement") or, for a default, to the top level.
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "calibration/study/study.hpp"

namespace demcal::calibration {

struct StageSpec {
  std::string name;
  std::vector<int> from;           // indices of the stages it takes values from, in order; empty: none
  std::vector<std::string> fix;    // parameters held at the `from` stages' best values
  std::vector<std::string> start;  // range parameters whose search starts at them (needs an optimizer)
  nlohmann::json json;             // the stage as a study: the defaults with the stage's keys over them
  Study checked;                   // that study read, fixed parameters at a value from their range
};

struct StagedStudy {
  std::string file;
  std::string name;
  nlohmann::json json;  // as written
  // Over every stage as checked (each stage study's hash) and the stages' names and links. A store
  // keeps the stages an earlier version ran where this version has them unchanged (same name, place
  // and study): adding a stage, or editing one that has not run, goes on in the same store; editing a
  // stage that has run needs a new one (calibration/campaign/stages_store.hpp). A budget is no part
  // of it.
  std::string hash;
  std::vector<StageSpec> stages;
  int ranking_top = 10;
};

// A study file with a "stages" list.
bool is_staged_study(const nlohmann::json& root);

// Throws InputError listing every mistake, one per line.
StagedStudy read_staged_study(const nlohmann::json& root, const std::string& file);
StagedStudy load_staged_study(const std::string& file);

// "stage 'bulk'" or "stages 'a', 'b'": the stages a stage takes its values from, for messages.
std::string from_stages_text(const StagedStudy& staged, const StageSpec& spec);

// What a stage takes from its `from` stages for one model combination: the best point's values.
struct InheritedPoint {
  int stage = -1;  // the stage the point belongs to
  std::int64_t point_id = 0;
  std::map<std::string, double> values;  // every parameter of that point, by name
};

// The study stage `k` runs: without a `from`, the stage as checked; with one, the stage for the one
// combination `combo`, its `fix` parameters held at `inherited`'s values and its optimiser started at
// them for `start`. Its hash (and so its points) follows from those values.
Study stage_study(const StagedStudy& staged, std::size_t k, const ModelCombination& combo,
                  const InheritedPoint& inherited);

// Whether a design stage with a `from` runs its combinations' studies side by side, their trials
// sharing the jobs, rather than one study after another: a plain design (no fidelity screen, whose
// phases follow each other) without a `max_trials` budget (which counts each combination's own).
// Side by side, no job waits while a combination's last replicate runs alone.
inline bool runs_combinations_side_by_side(const Study& stage) {
  return !stage.optimizer && !(stage.fidelity && stage.fidelity->mode == FidelityMode::screen) &&
         !stage.budget.max_trials;
}

}  // namespace demcal::calibration
