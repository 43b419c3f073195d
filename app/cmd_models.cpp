#include <iostream>

#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "kernel/common/input_error.hpp"
#include "kernel/contact/registry.hpp"

namespace demcal::app {

namespace {
// The valid normal x tangential x adhesion x rolling combinations and the rule that removed the others.
int print_combinations(bool as_json) {
  const auto valid = contact::valid_combinations();
  auto names = [](const contact::ModelChoice& c) {
    return nlohmann::json{{"normal", contact::model_name("normal", int(c.normal))},
                          {"tangential", contact::model_name("tangential", int(c.tangential))},
                          {"adhesion", contact::model_name("adhesion", int(c.adhesion))},
                          {"rolling", contact::model_name("rolling", int(c.rolling))}};
  };
  if (as_json) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& c : valid) list.push_back(names(c));
    std::cout << nlohmann::json{{"count", valid.size()}, {"combinations", list}}.dump(2) << '\n';
    return 0;
  }
  std::cout << valid.size() << " valid combinations (normal tangential adhesion rolling); refused: mindlin, mindlin_deresiewicz and jkr "
               "with a non-Hertz normal model\n";
  for (const auto& c : valid) {
    const auto n = names(c);
    std::cout << "  " << n["normal"].get<std::string>() << ' ' << n["tangential"].get<std::string>() << ' '
              << n["adhesion"].get<std::string>() << ' ' << n["rolling"].get<std::string>() << '\n';
  }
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
