#pragma once
// The contact sub-models at run time, generated from the slot lists (models.hpp) and what each header
// declares (sub_model.hpp). It drives name parsing ("unknown normal model 'herz'; known: ..."), the
// combination and 2D rules, the parsing of interaction blocks and `demcal models`.
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "kernel/contact/model_choice.hpp"

namespace demcal::contact {

struct ModelInfo {
  Slot slot;
  int index;  // position in the slot's list
  std::string_view name, summary;
  int history_doubles;
  bool vector_law, hertzian, needs_hertz, valid_in_2d, acts_beyond_contact;
  std::string_view needs_hertz_because;
  std::string_view not_2d_because;  // why a 3D-only model is, for the error message
  std::vector<const ModelParameter*> parameters;
};

// Every sub-model, slot by slot, each slot in list order.
const std::vector<ModelInfo>& model_registry();
const std::array<Slot, 4>& all_slots();     // normal, tangential, adhesion, rolling
std::string_view slot_name(Slot slot);      // the JSON key of the slot in a "model" block
const std::vector<std::string>& slot_names();

const ModelInfo* find_model(Slot slot, std::string_view name);  // nullptr when unknown
const ModelInfo& model_info(Slot slot, int index);
template <Slot S>
const ModelInfo& model_info(SlotChoice<S> c) {
  return model_info(S, c.index);
}
template <Slot S>
std::string_view model_name(SlotChoice<S> c) {
  return model_info(c).name;
}
void set_model(ModelChoice& choice, Slot slot, int index);
// "hertz, linear_spring_dashpot, hysteretic_linear_spring"
std::string known_models(Slot slot);
// "hertz mindlin none none"
std::string describe(const ModelChoice& m);

// Why a combination is not meaningful, or "" when it is (models.hpp has the same rule at compile time).
std::string invalid_combination_reason(const ModelChoice& m);
// Why a combination cannot run on 2D discs, or "".
std::string invalid_in_2d_reason(const ModelChoice& m);
// Every meaningful combination (normal x tangential x adhesion x rolling), in list order.
std::vector<ModelChoice> valid_combinations();

// Every key an interaction block takes: each model's parameters, a shared one once, in registry order.
const std::vector<const ModelParameter*>& interaction_parameters();
// Material keys shared by every model (all required).
const std::vector<ModelParameter>& material_parameters();
// A parameter's default as `demcal models` shows it: "0.5", "derived".
std::string default_text(const ModelParameter& p);

}  // namespace demcal::contact
