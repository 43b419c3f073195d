#include <iostream>

#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "kernel/common/input_error.hpp"
#include "kernel/contact/registry.hpp"

namespace demcal::app {

namespace {

nlohmann::json parameter_json(const ModelParameter& p) {
  return {{"key", p.key}, {"unit", p.unit}, {"default", contact::default_text(p)}, {"description", p.description}};
}

// "mindlin, mindlin_deresiewicz and jkr"
std::string hertz_only_models() {
  std::vector<std::string> names;
  for (const auto& m : contact::model_registry())
    if (m.needs_hertz) names.emplace_back(m.name);
  std::string out;
  for (size_t k = 0; k < names.size(); ++k) out += (k == 0 ? "" : k + 1 == names.size() ? " and " : ", ") + names[k];
  return out;
}

// The valid normal x tangential x adhesion x rolling combinations and the rule that removed the others.
int print_combinations(bool as_json) {
  const auto valid = contact::valid_combinations();
  auto names = [](const contact::ModelChoice& c) {
    return nlohmann::json{{"normal", contact::model_name(c.normal)},
                          {"tangential", contact::model_name(c.tangential)},
                          {"adhesion", contact::model_name(c.adhesion)},
                          {"rolling", contact::model_name(c.rolling)}};
  };
  if (as_json) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& c : valid) list.push_back(names(c));
    std::cout << nlohmann::json{{"count", valid.size()}, {"combinations", list}}.dump(2) << '\n';
    return 0;
  }
  std::cout << valid.size() << " valid combinations (normal tangential adhesion rolling); refused: " << hertz_only_models()
            << " with a non-Hertz normal model\n";
  for (const auto& c : valid) std::cout << "  " << contact::describe(c) << '\n';
  return 0;
}
}  // namespace

int models(const Args& args) {
  bool as_json = false, combinations = false;
  for (const auto& a : args) {
    if (a == "--json") as_json = true;
    else if (a == "--combinations") combinations = true;
    else throw InputError("demcal models: unknown option '" + a + "'; known: --json, --combinations");
  }
  if (combinations) return print_combinations(as_json);
  const auto& rows = contact::model_registry();
  if (as_json) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& slot : contact::slot_names()) out[slot] = nlohmann::json::array();
    for (const auto& m : rows) {
      nlohmann::json params = nlohmann::json::array();
      for (const ModelParameter* p : m.parameters) params.push_back(parameter_json(*p));
      out[std::string(contact::slot_name(m.slot))].push_back({{"name", m.name},
                                                              {"summary", m.summary},
                                                              {"history_doubles", m.history_doubles},
                                                              {"vectorised", m.vector_law},
                                                              {"needs_hertz", m.needs_hertz},
                                                              {"valid_in_2d", m.valid_in_2d},
                                                              {"acts_beyond_contact", m.acts_beyond_contact},
                                                              {"parameters", params}});
    }
    nlohmann::json mat = nlohmann::json::array();
    for (const auto& p : contact::material_parameters()) mat.push_back(parameter_json(p));
    out["material"] = mat;
    std::cout << out.dump(2) << '\n';
    return 0;
  }
  std::cout << "Contact sub-models (JSON \"model\": {slot: name}); parameters live on each interaction.\n";
  for (contact::Slot slot : contact::all_slots()) {
    std::cout << '\n' << contact::slot_name(slot) << ":\n";
    for (const auto& m : rows) {
      if (m.slot != slot) continue;
      std::cout << "  " << m.name << (m.valid_in_2d ? "" : " (3D only)") << "\n      " << m.summary << '\n';
      for (const ModelParameter* p : m.parameters)
        std::cout << "      " << p->key << " [" << p->unit << "] default " << contact::default_text(*p) << ": "
                  << p->description << '\n';
    }
  }
  std::cout << "\nmaterial keys:\n";
  for (const auto& p : contact::material_parameters())
    std::cout << "  " << p.key << " [" << p.unit << "] " << contact::default_text(p) << ": " << p.description << '\n';
  return 0;
}

}  // namespace demcal::app
