#pragma once
// The checked-in table of contact sub-models: one row per model, named exactly as in study and scene
// JSON. It drives name parsing ("unknown normal model 'herz'; known: ..."), `demcal models`, and the
// documentation of each model's parameters (which live on the interaction of a pair of materials).
#include <optional>
#include <string>
#include <vector>

#include "kernel/contact/model_choice.hpp"

namespace demcal::contact {

struct ParameterDoc {
  std::string key;          // JSON key on the interaction (or material)
  std::string unit;         // SI unit, "-" when dimensionless
  std::string default_value;  // as JSON text; "derived" when computed from other quantities
  std::string description;
};

struct ModelDoc {
  std::string slot;   // normal | tangential | adhesion | rolling
  std::string name;   // JSON name
  int kind;           // the slot enum's value
  std::string summary;
  int history_doubles;  // per-contact history the model keeps
  std::vector<ParameterDoc> parameters;
};

const std::vector<ModelDoc>& model_registry();
const std::vector<std::string>& slot_names();  // normal, tangential, adhesion, rolling

// The registry row of `name` in `slot`, or nullopt.
std::optional<ModelDoc> find_model(const std::string& slot, const std::string& name);
// "hertz, linear_spring_dashpot"
std::string known_models(const std::string& slot);
// The JSON name of each slot's choice.
std::string model_name(const std::string& slot, int kind);
// Why a combination cannot run on 2D discs (Hertzian laws are 3D), or "".
std::string invalid_in_2d_reason(const ModelChoice& m);
// Every meaningful combination (normal x tangential x adhesion x rolling), in registry order.
std::vector<ModelChoice> valid_combinations();

// Material keys shared by every model.
const std::vector<ParameterDoc>& material_parameters();

}  // namespace demcal::contact
