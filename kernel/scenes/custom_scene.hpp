#pragma once
// The `custom` scene: explicit particles and walls from JSON, run for a duration, reporting particle
// states, contact episodes, wall forces and cost. It is also the harness of the kernel's validation
// tests (Hertz impact, restitution, friction), so it exposes the parsed System before it runs.
#include <string>

#include <nlohmann/json.hpp>

#include "kernel/scenes/scene_common.hpp"
#include "kernel/sim/system.hpp"

namespace demcal {

struct OutputSpec {
  std::string vtk_dir;   // empty: no VTK
  int vtk_every = 100;   // steps between frames
  std::string csv_path;  // empty: no CSV time series
  int csv_every = 100;
  bool contacts = true;  // record contact episodes
};

struct CustomScene {
  std::string file;
  System system;
  TimeStepSpec time_step;
  double duration = 0.0;  // [s]
  int threads = 0;
  OutputSpec output;
};

// Parses and validates; throws InputError listing every mistake (file, JSON path, expected, found).
// Relative STL paths are resolved against the scene file's folder; output paths against the working
// directory.
CustomScene read_custom_scene(const nlohmann::json& root, const std::string& file);

// Runs the scene and returns the result object printed by `demcal simulate`.
nlohmann::json run_custom_scene(CustomScene scene);

}  // namespace demcal
