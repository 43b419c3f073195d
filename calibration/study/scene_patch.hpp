#pragma once
// Turning a test scene as written into the scene one trial runs: the point's contact models and
// parameter values written in, file outputs removed (parallel trials must not write the same VTK
// directory) and the trial's thread count set.
#include <cstdint>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "calibration/study/study.hpp"

namespace demcal::calibration {

// Empty when `pointer` can be set in `scene` (its parent exists: an object, or an array holding
// that index); otherwise what is wrong, for an error message.
std::string pointer_problem(const nlohmann::json& scene, const std::string& pointer);

// test: the test's scene, name (a parameter limited to other tests leaves its scene alone) and
// condition (a parameter with a relation takes its value there).
// values: parameter name -> value, for every parameter of the study. threads: the worker's share
// of the cores; the scene's own "threads" is kept when lower. threads <= 0 leaves the scene's own.
// seed: the trial's packing seed, written into scenes that build their own bed (all but custom,
// whose particles are explicit), so that replicates differ where the test has randomness.
nlohmann::json patched_scene(const TestSpec& test, const ModelCombination& models,
                             const std::vector<Parameter>& parameters,
                             const std::map<std::string, double>& values, int threads,
                             std::int64_t seed = 0);

}  // namespace demcal::calibration
