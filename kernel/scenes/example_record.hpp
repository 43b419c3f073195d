#pragma once
// The measured numbers an example scene file states about itself, kept checkable. An example's
// "comment" ends with one generated sentence,
//   "Measured by `demcal simulate` (1 thread, no cache): repose angle 33.9 deg, 32238 steps."
// and its "_measured" block holds the same numbers with where each comes from in the result:
//   "_measured": {"run": "ci" | "long",
//                 "values": [{"label": "repose angle", "path": "/measurements/repose_angle_deg",
//                             "value": 33.9, "unit": "deg"}, ...]}
// (keys starting with "_" are notes a scene reader skips). A number is stale when a run of the file
// (one thread, no bed cache, no file output: what makes it deterministic) rounds to something else, or
// when the comment's sentence is not the one the block generates. Values are kept to 3 significant
// digits (integers exactly): enough to see a change, not so many that a last-bit difference between
// compilers shows. "ci" examples are checked by the test suite, "long" ones by
// bench/example_comments.py, which also rewrites both (--write).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace demcal {

// The file as it is run for the record: threads 1, "cache": false, no "output".
nlohmann::json example_run_input(const nlohmann::json& scene);

// `value` at 3 significant digits, or exactly when it is an integer.
nlohmann::json example_rounded(const nlohmann::json& value);

// The comment's generated sentence for `record` ("_measured").
std::string example_sentence(const nlohmann::json& record);

// What is stale in `scene` against `result` (a run of example_run_input(scene)): one line per number
// that differs and one if the comment does not end with the generated sentence. Empty: up to date.
std::vector<std::string> example_stale(const nlohmann::json& scene, const nlohmann::json& result);

// `scene` with every recorded value taken from `result` and the comment's sentence regenerated (the
// sentence replaces everything from "Measured by `demcal simulate`" on, or is appended).
nlohmann::json example_regenerated(const nlohmann::json& scene, const nlohmann::json& result);

}  // namespace demcal
