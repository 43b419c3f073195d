#pragma once
// The parts of a scene file every scene shares: materials, interactions, the contact model, gravity,
// the time step and the watchdog. Each reader records errors in the JsonReader with their JSON path.
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "kernel/json/json_reader.hpp"
#include "kernel/sim/system.hpp"

namespace demcal {

struct TimeStepSpec {
  std::optional<double> factor;  // of the critical step
  std::optional<double> value;   // [s]
  bool allow_above_critical = false;  // "the scene knows better": accept a value above critical
};

struct SceneCommon {
  MaterialTable materials;
  contact::ModelChoice model;
  TimeStepSpec time_step;
  Vec3 gravity = Vec3(0.0, 0.0, -9.81);
  WatchdogLimits watchdog;
  double skin = 0.0;  // [m]; 0: automatic
  int threads = 0;    // 0: OpenMP's default
};

void read_materials(JsonReader& r, const nlohmann::json& root, MaterialTable& out);
// model: when given, a material's interaction with itself must lie inside every chosen sub-model's
// range of validity (out_of_range() in the sub-model headers).
void read_interactions(JsonReader& r, const nlohmann::json& root, MaterialTable& table,
                       const contact::ModelChoice* model = nullptr);
contact::ModelChoice read_model(JsonReader& r, const nlohmann::json& root);
TimeStepSpec read_time_step(JsonReader& r, const nlohmann::json& root);
SceneCommon read_common(JsonReader& r, const nlohmann::json& root);

// Resolves s.settings.time_step from the spec and the scene's critical step.
// Throws InputError (naming the file and /time_step/value) for a value above critical unless allowed.
struct ResolvedStep {
  double time_step;
  double critical;
  std::string rule;
};
ResolvedStep resolve_time_step(const std::string& file, const TimeStepSpec& spec, System& s);

}  // namespace demcal
