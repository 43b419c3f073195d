#include "kernel/scenes/scene_common.hpp"

#include <sstream>

#include "kernel/common/input_error.hpp"
#include "kernel/contact/models.hpp"
#include "kernel/contact/registry.hpp"
#include "kernel/sim/time_step.hpp"

namespace demcal {

using nlohmann::json;

namespace {
// The value of `p` at obj[key], checked against its range; the fallback when absent.
double read_parameter(JsonReader& r, const json& obj, const std::string& path, const ModelParameter& p) {
  const std::string key(p.key);
  if (p.range.positive) return r.positive(obj, path, key, p.fallback);
  return r.in_range(obj, path, key, p.range.lo, p.range.hi, p.range.lo_open, p.range.hi_open, p.fallback);
}
}  // namespace

void read_materials(JsonReader& r, const json& root, MaterialTable& out) {
  const json* mats = r.member(root, "", "materials", json::value_t::object, true);
  if (!mats) return;
  std::vector<std::string> keys;
  for (const ModelParameter& p : contact::material_parameters()) keys.emplace_back(p.key);
  for (const auto& [name, m] : mats->items()) {
    const std::string path = "/materials/" + name;
    if (!m.is_object()) {
      r.error(path, "expected an object with density, young, poisson, got " + json_type_name(m));
      continue;
    }
    r.known_keys(m, path, keys);
    const auto& params = contact::material_parameters();
    Material mat;
    mat.name = name;
    mat.density = read_parameter(r, m, path, params[0]);
    mat.young = read_parameter(r, m, path, params[1]);
    mat.poisson = read_parameter(r, m, path, params[2]);
    out.add_material(mat);
  }
}

namespace {
// Why a material's interaction with itself lies outside the range of validity of a chosen sub-model
// (out_of_range() in the sub-model headers), one reason a model, or none.
std::vector<std::string> out_of_range_reasons(const Material& m, const Interaction& in, const contact::ModelChoice& c) {
  const PairProperties p = make_pair_properties(m, m, in);
  auto check = [&]<class M>() { return M::out_of_range(p); };
  std::vector<std::string> out;
  for (std::string why : {contact::visit_model(c.normal, check), contact::visit_model(c.tangential, check),
                          contact::visit_model(c.adhesion, check), contact::visit_model(c.rolling, check)})
    if (!why.empty()) out.push_back(std::move(why));
  return out;
}
}  // namespace

void read_interactions(JsonReader& r, const json& root, MaterialTable& table, const contact::ModelChoice* model) {
  const json* list = r.member(root, "", "interactions", json::value_t::array, true);
  if (!list) return;
  std::vector<std::string> keys{"between"};
  for (const ModelParameter* p : contact::interaction_parameters()) keys.emplace_back(p->key);
  for (size_t k = 0; k < list->size(); ++k) {
    const json& e = (*list)[k];
    const std::string path = "/interactions/" + std::to_string(k);
    r.known_keys(e, path, keys);
    const json* between = r.member(e, path, "between", json::value_t::array, true);
    int a = -1, b = -1;
    if (between) {
      if (between->size() != 2 || !(*between)[0].is_string() || !(*between)[1].is_string()) {
        r.error(path + "/between", "expected two material names, got " + between->dump());
      } else {
        for (int s = 0; s < 2; ++s) {
          const std::string name = (*between)[s].get<std::string>();
          const int idx = table.find(name);
          if (idx < 0) {
            std::string known;
            for (const auto& n : table.names()) known += (known.empty() ? "" : ", ") + n;
            r.error(path + "/between/" + std::to_string(s), "unknown material '" + name + "'; known: " + known);
          }
          (s == 0 ? a : b) = idx;
        }
      }
    }
    // Every parameter any model declares: a block may carry keys the chosen models do not read (a
    // study that varies the rolling model keeps rolling_friction in every scene).
    Interaction in;
    for (const ModelParameter* p : contact::interaction_parameters())
      if (e.is_object() && e.contains(p->key)) in.set(*p, read_parameter(r, e, path, *p));
    if (a >= 0 && b >= 0) table.set_interaction(a, b, in);
    if (model && a >= 0 && a == b)
      for (const std::string& why : out_of_range_reasons(table.material(a), in, *model)) r.error(path, why);
  }
}

contact::ModelChoice read_model(JsonReader& r, const json& root) {
  contact::ModelChoice choice;
  const json& model = r.object_or_empty(root, "", "model");
  r.known_keys(model, "/model", contact::slot_names());
  for (contact::Slot slot : contact::all_slots()) {
    const std::string key(contact::slot_name(slot));
    // Absent: the slot's default, the first of its list.
    const auto name = r.string(model, "/model", key, std::string(contact::model_info(slot, 0).name));
    if (!name) continue;
    const contact::ModelInfo* row = contact::find_model(slot, *name);
    if (!row) {
      r.error("/model/" + key, "unknown " + key + " model '" + *name + "'; known: " + contact::known_models(slot));
      continue;
    }
    contact::set_model(choice, slot, row->index);
  }
  if (r.ok()) {
    const std::string why = contact::invalid_combination_reason(choice);
    if (!why.empty()) r.error("/model", "invalid combination: " + why);
  }
  return choice;
}

TimeStepSpec read_time_step(JsonReader& r, const json& root) {
  TimeStepSpec spec;
  const json* ts = r.member(root, "", "time_step", json::value_t::object, false);
  if (!ts) {
    spec.factor = 0.2;
    return spec;
  }
  r.known_keys(*ts, "/time_step", {"factor", "value", "allow_above_critical"});
  if (ts->contains("factor") && ts->contains("value"))
    r.error("/time_step", "give either 'factor' (of the critical step) or 'value' (seconds), not both");
  if (ts->contains("value")) spec.value = r.positive(*ts, "/time_step", "value");
  else spec.factor = r.positive(*ts, "/time_step", "factor", 0.2);
  spec.allow_above_critical = r.boolean(*ts, "/time_step", "allow_above_critical", false);
  return spec;
}

SceneCommon read_common(JsonReader& r, const json& root) {
  SceneCommon c;
  read_materials(r, root, c.materials);
  c.model = read_model(r, root);
  read_interactions(r, root, c.materials, &c.model);
  c.time_step = read_time_step(r, root);
  c.gravity = r.vec3(root, "", "gravity", Vec3(0.0, 0.0, -9.81));
  if (const json* w = r.member(root, "", "watchdog", json::value_t::object, false)) {
    r.known_keys(*w, "/watchdog", {"max_overlap_fraction", "max_speed", "max_energy_gain"});
    c.watchdog.max_overlap_fraction =
        r.in_range(*w, "/watchdog", "max_overlap_fraction", 0.0, 1.0, true, false, c.watchdog.max_overlap_fraction);
    if (w->contains("max_speed")) c.watchdog.max_speed = r.positive(*w, "/watchdog", "max_speed");
    // The energy balance's tolerance (kernel/sim/energy_balance.hpp); 0 switches it off.
    c.watchdog.max_energy_gain =
        r.in_range(*w, "/watchdog", "max_energy_gain", 0.0, 1e3, false, false, c.watchdog.max_energy_gain);
  }
  if (root.contains("neighbor_skin")) c.skin = r.positive(root, "", "neighbor_skin");
  if (root.contains("threads")) c.threads = int(r.in_range(root, "", "threads", 1.0, 4096.0, false, false, 1));
  return c;
}

ResolvedStep resolve_time_step(const std::string& file, const TimeStepSpec& spec, System& s) {
  const CriticalStep crit = critical_time_step(s);
  ResolvedStep out{0.0, crit.seconds, crit.rule};
  if (spec.value) {
    if (*spec.value > crit.seconds && !spec.allow_above_critical) {
      std::ostringstream o;
      o << "time step " << *spec.value << " s is above the critical step " << crit.seconds << " s (" << crit.rule
        << " rule); use a smaller value, a 'factor' of the critical step, or set "
           "\"allow_above_critical\": true if you know better";
      throw InputError(input_message(file, "/time_step/value", o.str()));
    }
    out.time_step = *spec.value;
  } else {
    const double factor = spec.factor.value_or(0.2);
    if (factor > 1.0 && !spec.allow_above_critical) {
      std::ostringstream o;
      o << "factor " << factor << " puts the step above the critical step " << crit.seconds << " s (" << crit.rule
        << " rule); use a factor <= 1 or set \"allow_above_critical\": true if you know better";
      throw InputError(input_message(file, "/time_step/factor", o.str()));
    }
    out.time_step = factor * crit.seconds;
  }
  s.settings.time_step = out.time_step;
  return out;
}

}  // namespace demcal
