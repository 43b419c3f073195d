#pragma once
// Fidelity levels: the same virtual tests run cheaper (larger particles, a longer time step, a
// softer material that keeps its restitution, a smaller bin, a looser early-stop precision) to
// learn how cheap a test may be before its answer moves. Each level is a named list of scene
// patches applied after a point's parameters are written in.
//
// Level 0 is the reference: the finest level, the one every other level's error is measured
// against, and the level a multi-fidelity ("screen") campaign promotes its best points to. Putting
// the reference first means "fidelity_level = 0" in the store is always the trustworthy number,
// whatever the study adds after it.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace demcal {
class JsonReader;
}

namespace demcal::calibration {

struct TestSpec;

// One change a level makes to a test scene. Exactly one of `set` and `multiply`.
struct LevelPatch {
  std::vector<std::string> paths;     // JSON pointers into the scene
  std::optional<nlohmann::json> set;  // write this value (the last key may be new)
  std::optional<double> multiply;     // multiply the number already there by this factor
  std::string test;                   // only the test of this name; empty: every test
};

struct FidelityLevel {
  std::string name;
  std::vector<LevelPatch> patches;
  nlohmann::json json;  // the level as written: part of the hash of its points
};

enum class FidelityMode {
  ladder,  // every design point at every level: how error and cost change down the ladder
  screen,  // every design point at `screen_level`, then the best of them at level 0
};

struct FidelitySpec {
  FidelityMode mode = FidelityMode::ladder;
  std::vector<FidelityLevel> levels;  // [0] is the reference (finest)
  int screen_level = 1;               // screen: the coarse level every point runs at first
  std::optional<int> promote_best;    // screen: re-run the best k at level 0 ...
  bool promote_passing = false;       // ... or those passing every criterion (the best k of them
                                      // when both are given)
};

// Reads root["fidelity"] (absent: nullopt), recording every mistake in `r`.
std::optional<FidelitySpec> read_fidelity(JsonReader& r, const nlohmann::json& root);

// Applies every patch of `level` meant for the test named `test_name` to `scene`. Throws
// std::invalid_argument when a patch cannot be applied (a `multiply` onto something that is not a
// number); read_study has checked that it can for every test.
nlohmann::json apply_level(const nlohmann::json& scene, const FidelityLevel& level, const std::string& test_name);

// What is wrong with applying `patch` path `pointer` to `scene`, or "" when nothing is.
std::string level_patch_problem(const nlohmann::json& scene, const LevelPatch& patch, const std::string& pointer);

}  // namespace demcal::calibration
