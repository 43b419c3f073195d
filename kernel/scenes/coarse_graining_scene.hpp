#pragma once
// A scene's "coarse_graining": {"factor": s}: the scene run with particles s times larger and every
// contact parameter scaled by its rule (kernel/contact/coarse_graining.hpp), so that the bulk keeps
// its response while the bed holds about 1 / s^3 as many particles.
//
// It is applied to the scene as written (after a study's parameters and fidelity patches), before the
// scene is read:
//   particles: "radius", each end of "radius_range", and the same of every "fractions" entry x s;
//              "count" / s^3 (rounded, at least 1), so the bed keeps its volume; "fill_height" stays.
//   materials and interactions: every parameter given x s^n of its rule; a parameter left out whose
//              default the rule changes (bond stiffnesses) is written in, scaled.
// The test's geometry (containers, tools, speeds, depths, gravity) is the lab's and stays. A size
// multiplier already in a scene (a fidelity level's `/particles/radius` patch) scales the particles
// alone; coarse graining composes with it: the sizes it scales are the patched ones.
// Only scenes that pour their own bed of spheres ("particles" an object) take it: the custom scene lists
// its particles and walls one by one, and lining is 2D, where forces are per unit thickness and the
// similarity differs (lining's own soil/diameter_scale is a size multiplier without rules).
#include <string>

#include <nlohmann/json.hpp>

namespace demcal {

struct CoarseGrainedScene {
  nlohmann::json scene;   // without "coarse_graining", scaled when a factor was given
  nlohmann::json record;  // null without a block; else {"factor": s, "scaled": [{"path", "from", "to"}, ...]}
};

// Throws InputError (file, JSON path, what was expected) for a bad block or a scene that cannot take one.
CoarseGrainedScene apply_coarse_graining(const nlohmann::json& scene, const std::string& file);

}  // namespace demcal
