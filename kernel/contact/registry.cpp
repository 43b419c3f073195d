#include "kernel/contact/registry.hpp"

#include <charconv>
#include <stdexcept>

#include "kernel/contact/models.hpp"

namespace demcal::contact {

namespace {

template <class M>
ModelInfo info_of() {
  return {M::kSlot,
          choice_of<M>().index,
          M::kName,
          M::kSummary,
          M::kHistory,
          M::kVectorLaw,
          M::kHertzian,
          M::kNeedsHertz,
          M::kValidIn2d,
          M::kActsBeyondContact,
          M::kNeedsHertzBecause,
          M::kNot2dBecause,
          std::vector<const ModelParameter*>(M::kParameters.begin(), M::kParameters.end())};
}

template <Slot S>
void add_slot(std::vector<ModelInfo>& rows) {
  for_each_model<S>([&]<class M>() { rows.push_back(info_of<M>()); });
}

// "a", "a or b", "a, b or c"
std::string join_or(const std::vector<std::string_view>& names) {
  std::string out;
  for (size_t k = 0; k < names.size(); ++k) {
    if (k > 0) out += k + 1 == names.size() ? " or " : ", ";
    out += names[k];
  }
  return out;
}

std::string hertzian_normals() {
  std::vector<std::string> quoted;
  for (const auto& row : model_registry())
    if (row.slot == Slot::Normal && row.hertzian) {
      std::string q(1, '\'');
      q += row.name;
      q += '\'';
      quoted.push_back(q);
    }
  return join_or({quoted.begin(), quoted.end()});
}

const ModelInfo& chosen(const ModelChoice& m, Slot s) {
  switch (s) {
    case Slot::Normal: return model_info(m.normal);
    case Slot::Tangential: return model_info(m.tangential);
    case Slot::Adhesion: return model_info(m.adhesion);
    case Slot::Rolling: return model_info(m.rolling);
  }
  throw std::logic_error("unknown slot");
}

}  // namespace

const std::vector<ModelInfo>& model_registry() {
  static const std::vector<ModelInfo> rows = [] {
    std::vector<ModelInfo> out;
    add_slot<Slot::Normal>(out);
    add_slot<Slot::Tangential>(out);
    add_slot<Slot::Adhesion>(out);
    add_slot<Slot::Rolling>(out);
    return out;
  }();
  return rows;
}

const std::array<Slot, 4>& all_slots() {
  static const std::array<Slot, 4> slots{Slot::Normal, Slot::Tangential, Slot::Adhesion, Slot::Rolling};
  return slots;
}

std::string_view slot_name(Slot slot) {
  switch (slot) {
    case Slot::Normal: return "normal";
    case Slot::Tangential: return "tangential";
    case Slot::Adhesion: return "adhesion";
    case Slot::Rolling: return "rolling";
  }
  return "?";
}

const std::vector<std::string>& slot_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (Slot s : all_slots()) out.emplace_back(slot_name(s));
    return out;
  }();
  return names;
}

const ModelInfo* find_model(Slot slot, std::string_view name) {
  for (const auto& row : model_registry())
    if (row.slot == slot && row.name == name) return &row;
  return nullptr;
}

const ModelInfo& model_info(Slot slot, int index) {
  for (const auto& row : model_registry())
    if (row.slot == slot && row.index == index) return row;
  throw std::out_of_range("no " + std::string(slot_name(slot)) + " model at index " + std::to_string(index));
}

void set_model(ModelChoice& choice, Slot slot, int index) {
  switch (slot) {
    case Slot::Normal: choice.normal.index = index; break;
    case Slot::Tangential: choice.tangential.index = index; break;
    case Slot::Adhesion: choice.adhesion.index = index; break;
    case Slot::Rolling: choice.rolling.index = index; break;
  }
}

std::string known_models(Slot slot) {
  std::string out;
  for (const auto& row : model_registry()) {
    if (row.slot != slot) continue;
    if (!out.empty()) out += ", ";
    out += row.name;
  }
  return out;
}

std::string describe(const ModelChoice& m) {
  std::string out;
  for (Slot s : all_slots()) {
    if (!out.empty()) out += ' ';
    out += chosen(m, s).name;
  }
  return out;
}

std::string invalid_combination_reason(const ModelChoice& m) {
  const ModelInfo& normal = chosen(m, Slot::Normal);
  if (normal.hertzian) return "";
  for (Slot s : all_slots()) {
    const ModelInfo& model = chosen(m, s);
    if (!model.needs_hertz) continue;
    return std::string(slot_name(s)) + " '" + std::string(model.name) + "' " + std::string(model.needs_hertz_because) +
           ": use normal " + hertzian_normals() + ", not '" + std::string(normal.name) + "'";
  }
  return "";
}

std::string invalid_in_2d_reason(const ModelChoice& m) {
  for (Slot s : all_slots()) {
    const ModelInfo& model = chosen(m, s);
    if (model.valid_in_2d) continue;
    // What 2D takes, slot by slot: "linear_spring_dashpot or hysteretic_linear_spring, ..., and any rolling model".
    std::string takes;
    const auto& slots = all_slots();
    for (size_t k = 0; k < slots.size(); ++k) {
      std::vector<std::string_view> ok;
      bool all = true;
      for (const auto& row : model_registry()) {
        if (row.slot != slots[k]) continue;
        if (row.valid_in_2d) ok.push_back(row.name);
        else all = false;
      }
      if (k > 0) takes += k + 1 == slots.size() ? ", and " : ", ";
      takes += all ? "any " + std::string(slot_name(slots[k])) + " model" : join_or(ok);
    }
    return std::string(slot_name(s)) + " model '" + std::string(model.name) +
           "' is 3D-only (" + std::string(model.not_2d_because) + "); 2D discs take " + takes;
  }
  return "";
}

std::vector<ModelChoice> valid_combinations() {
  std::vector<ModelChoice> out;
  for_each_model<Slot::Normal>([&]<class N>() {
    for_each_model<Slot::Tangential>([&]<class T>() {
      for_each_model<Slot::Adhesion>([&]<class A>() {
        for_each_model<Slot::Rolling>([&]<class R>() {
          if constexpr (valid_combination<N, T, A, R>()) out.push_back(combination<N, T, A, R>());
        });
      });
    });
  });
  return out;
}

const std::vector<const ModelParameter*>& interaction_parameters() {
  static const std::vector<const ModelParameter*> params = [] {
    std::vector<const ModelParameter*> out;
    for (const auto& row : model_registry())
      for (const ModelParameter* p : row.parameters) {
        bool seen = false;
        for (const ModelParameter* q : out) seen = seen || q->key == p->key;
        if (!seen) out.push_back(p);
      }
    return out;
  }();
  return params;
}

const std::vector<ModelParameter>& material_parameters() {
  static const std::vector<ModelParameter> params{
      {"density", "kg/m^3", std::nullopt, "required", positive(), "particle (or wall) material density"},
      {"young", "Pa", std::nullopt, "required", positive(), "Young's modulus E"},
      {"poisson", "-", std::nullopt, "required", {-1.0, 0.5, true, true, false}, "Poisson's ratio nu, in (-1, 0.5)"},
  };
  return params;
}

std::string default_text(const ModelParameter& p) {
  if (!p.fallback) return std::string(p.when_absent);
  char buf[32];
  const auto end = std::to_chars(buf, buf + sizeof buf, *p.fallback).ptr;
  return std::string(buf, end);
}

}  // namespace demcal::contact
