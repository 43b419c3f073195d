#include "kernel/scenes/coarse_graining_scene.hpp"

#include <algorithm>
#include <cmath>

#include "kernel/common/input_error.hpp"
#include "kernel/contact/coarse_graining.hpp"
#include "kernel/contact/registry.hpp"
#include "kernel/json/json_reader.hpp"

namespace demcal {

using nlohmann::json;

namespace {

class Scaler {
 public:
  explicit Scaler(double factor) : factor_(factor) {}

  // obj[key] x s^exponent when it is a number; anything else is left for the scene's reader to refuse.
  void scale(json& obj, const std::string& path, const std::string& key, int exponent) {
    if (!obj.is_object() || !obj.contains(key) || !obj[key].is_number()) return;
    const double from = obj[key].get<double>();
    const double to = from * std::pow(factor_, exponent);
    if (to != from) obj[key] = to;  // as written otherwise, an integer staying an integer
    record(path + "/" + key, from, to);
  }
  void scale_each(json& obj, const std::string& path, const std::string& key, int exponent) {
    if (!obj.is_object() || !obj.contains(key) || !obj[key].is_array()) return;
    json& a = obj[key];
    for (std::size_t i = 0; i < a.size(); ++i)
      if (a[i].is_number()) {
        const double from = a[i].get<double>();
        const double to = from * std::pow(factor_, exponent);
        if (to != from) a[i] = to;
        record(path + "/" + key + "/" + std::to_string(i), from, to);
      }
  }
  // The bed keeps its volume: count / s^3 bodies, at least one.
  void count(json& particles) {
    if (!particles.contains("count") || !particles["count"].is_number()) return;
    const double from = particles["count"].get<double>();
    const double to = std::max(1.0, std::round(from / (factor_ * factor_ * factor_)));
    if (to != from) particles["count"] = to;
    record("/particles/count", from, to);
  }
  // Every parameter of a material or an interaction block by its rule.
  void parameters(json& block, const std::string& path) {
    if (!block.is_object()) return;
    for (auto& [key, value] : block.items())
      if (const contact::CoarseGrainingRule* rule = contact::find_coarse_graining_rule(key); rule && value.is_number())
        scale(block, path, key, rule->exponent);
  }
  // Parameters an interaction leaves at a default the rule changes are written in, scaled.
  void defaults(json& block, const std::string& path) {
    if (!block.is_object()) return;
    for (const ModelParameter* p : contact::interaction_parameters()) {
      const std::string key(p->key);
      if (block.contains(key) || !p->fallback) continue;
      const double to = contact::coarse_grained_value(key, *p->fallback, factor_);
      if (to == *p->fallback) continue;
      block[key] = to;
      record(path + "/" + key, *p->fallback, to);
    }
  }
  json take_record() { return std::move(scaled_); }

 private:
  void record(const std::string& path, double from, double to) {
    if (from == to) return;  // a rule that keeps the value (exponent 0), or factor 1
    scaled_.push_back({{"path", path}, {"from", from}, {"to", to}});
  }
  double factor_;
  json scaled_ = json::array();
};

void scale_sizes(Scaler& s, json& particles) {
  s.scale(particles, "/particles", "radius", 1);
  s.scale_each(particles, "/particles", "radius_range", 1);
  s.count(particles);
  if (!particles.contains("fractions") || !particles["fractions"].is_array()) return;
  json& fractions = particles["fractions"];
  for (std::size_t i = 0; i < fractions.size(); ++i) {
    const std::string path = "/particles/fractions/" + std::to_string(i);
    s.scale(fractions[i], path, "radius", 1);
    s.scale_each(fractions[i], path, "radius_range", 1);
  }
}

}  // namespace

CoarseGrainedScene apply_coarse_graining(const json& scene, const std::string& file) {
  CoarseGrainedScene out{scene, json()};
  if (!scene.is_object() || !scene.contains("coarse_graining")) return out;
  out.scene.erase("coarse_graining");
  JsonReader r(file);
  const json& block = scene["coarse_graining"];
  if (!block.is_object()) {
    r.error("/coarse_graining", "expected an object {\"factor\": s} with s > 0, got " + json_type_name(block));
    r.throw_if_errors();
  }
  r.known_keys(block, "/coarse_graining", {"factor"});
  if (!block.contains("factor")) r.error("/coarse_graining", "expected 'factor': the particle size multiplier s > 0");
  const double factor = r.positive(block, "/coarse_graining", "factor", 1.0);
  r.throw_if_errors();
  const auto particles = scene.find("particles");
  if (particles == scene.end() || !particles->is_object()) {
    const std::string test = scene.contains("test") && scene["test"].is_string() ? scene["test"].get<std::string>() : "custom";
    r.error("/coarse_graining",
            "the '" + test + "' test cannot be coarse-grained: only scenes that pour their own bed of spheres "
            "(a \"particles\" object: angle_of_repose, penetration, draft_force, direct_shear, "
            "confined_compression) take it" +
                (test == "lining" ? "; lining is 2D, scale its gravel with soil/diameter_scale" : ""));
    r.throw_if_errors();
  }
  Scaler s(factor);
  scale_sizes(s, out.scene["particles"]);
  if (out.scene.contains("materials") && out.scene["materials"].is_object())
    for (auto& [name, m] : out.scene["materials"].items()) s.parameters(m, "/materials/" + name);
  if (out.scene.contains("interactions") && out.scene["interactions"].is_array()) {
    json& list = out.scene["interactions"];
    for (std::size_t k = 0; k < list.size(); ++k) {
      const std::string path = "/interactions/" + std::to_string(k);
      s.parameters(list[k], path);
      s.defaults(list[k], path);
    }
  }
  out.record = {{"factor", factor}, {"scaled", s.take_record()}};
  return out;
}

}  // namespace demcal
