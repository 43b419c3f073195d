#pragma once
// A small valid study on an inline two-sphere custom scene, for tests to break one key at a time.
#include <string>

#include <nlohmann/json.hpp>

#include "calibration/study/study.hpp"
#include "kernel/common/input_error.hpp"

namespace demcal::calibration::testing {

inline nlohmann::json tiny_scene(double duration = 0.004) {
  nlohmann::json scene = nlohmann::json::parse(R"({"test": "custom", "duration": 0.004, "gravity": [0,0,-9.81],
    "materials": {"glass": {"density": 2500, "young": 5e7, "poisson": 0.25}},
    "interactions": [{"between": ["glass","glass"], "restitution": 0.5, "friction": 0.3}],
    "model": {"normal": "hertz", "tangential": "mindlin", "adhesion": "none", "rolling": "none"},
    "particles": [{"material": "glass", "radius": 0.005, "position": [0,0,0.006], "velocity": [0.2,0,-0.5]},
                  {"material": "glass", "radius": 0.005, "position": [0.02,0,0.006], "velocity": [-0.2,0,-0.5]}],
    "walls": [{"name": "floor", "type": "plane", "point": [0,0,0], "normal": [0,0,1]}],
    "threads": 1})");
  scene["duration"] = duration;
  return scene;
}

inline nlohmann::json tiny_study() {
  nlohmann::json s;
  s["name"] = "tiny";
  s["tests"] = nlohmann::json::array({tiny_scene()});
  s["models"] = {{"normal", {"hertz"}}, {"tangential", {"mindlin", "linear_spring_coulomb"}}};
  s["parameters"] = {{"friction", {{"path", "/interactions/0/friction"}, {"low", 0.2}, {"high", 0.6}}},
                     {"restitution", {{"path", "/interactions/0/restitution"}, {"value", 0.5}}}};
  s["design"] = {{"type", "full_factorial"}, {"levels", 3}};
  s["targets"] = nlohmann::json::array(
      {{{"name", "floor"}, {"measurement", "walls.floor.mean_force.z"}, {"value", -0.1}, {"tolerance", 0.02}}});
  return s;
}

// The InputError message of reading `study`, or "" when it reads.
inline std::string study_errors(const nlohmann::json& study) {
  try {
    read_study(study, "study.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace demcal::calibration::testing
