#include <iostream>

#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "kernel/common/input_error.hpp"
#include "kernel/contact/registry.hpp"

namespace demcal::app {

int models(const Args& args) {
  bool as_json = false;
  for (const auto& a : args) {
    if (a == "--json") as_json = true;
    else throw InputError("demcal models: unknown option '" + a + "'; known: --json");
  }
  const auto& rows = contact::model_registry();
  if (as_json) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& slot : contact::slot_names()) out[slot] = nlohmann::json::array();
    for (const auto& m : rows) {
      nlohmann::json params = nlohmann::json::array();
      for (const auto& p : m.parameters)
        params.push_back({{"key", p.key}, {"unit", p.unit}, {"default", p.default_value}, {"description", p.description}});
      out[m.slot].push_back({{"name", m.name}, {"summary", m.summary}, {"history_doubles", m.history_doubles}, {"parameters", params}});
    }
    nlohmann::json mat = nlohmann::json::array();
    for (const auto& p : contact::material_parameters())
      mat.push_back({{"key", p.key}, {"unit", p.unit}, {"default", p.default_value}, {"description", p.description}});
    out["material"] = mat;
    std::cout << out.dump(2) << '\n';
    return 0;
  }
  std::cout << "Contact sub-models (JSON \"model\": {slot: name}); parameters live on each interaction.\n";
  for (const auto& slot : contact::slot_names()) {
    std::cout << '\n' << slot << ":\n";
    for (const auto& m : rows) {
      if (m.slot != slot) continue;
      std::cout << "  " << m.name << "\n      " << m.summary << '\n';
      for (const auto& p : m.parameters)
        std::cout << "      " << p.key << " [" << p.unit << "] default " << p.default_value << ": " << p.description << '\n';
    }
  }
  std::cout << "\nmaterial keys:\n";
  for (const auto& p : contact::material_parameters())
    std::cout << "  " << p.key << " [" << p.unit << "] " << p.default_value << ": " << p.description << '\n';
  return 0;
}

}  // namespace demcal::app
