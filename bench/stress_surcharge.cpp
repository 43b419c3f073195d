// A heavy surcharge: seed 002's lining test as committed (studies/scenes/lining_seed002.json), 2D
// gravel discs over and under an HDPE ring of bonded discs, loaded by a surcharge growing to 1250 N
// on a 0.45 m strip of a 0.143 m long lining (19.4 kPa). The whole scene runs: pour, settle, ramp,
// hold. Expected: `complete`, or `unstable` with a reason (seed 002 drops runs whose lining loses
// stability), and never a NaN among the measurements. The figure is the ring's ovalisation.
#include <cmath>
#include <filesystem>
#include <fstream>

#include "bench/stress_cases.hpp"
#include "bench/stress_support.hpp"
#include "kernel/scenes/scene_table.hpp"

namespace demcal::bench {

namespace {
// True when every number in `j` is finite (nlohmann keeps a NaN as a double until it is dumped).
bool all_numbers_finite(const nlohmann::json& j) {
  if (j.is_number_float()) return std::isfinite(j.get<double>());
  if (j.is_structured())
    for (const auto& v : j)
      if (!all_numbers_finite(v)) return false;
  return !j.is_null();
}
}  // namespace

StressResult stress_heavy_surcharge(const StressOptions& options) {  // the lining scene pours its own bed, uncached
  const std::filesystem::path file = std::filesystem::path(DEMCAL_SOURCE_DIR) / "studies/scenes/lining_seed002.json";
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  nlohmann::json scene = nlohmann::json::parse(in);
  scene.erase("output");  // no marker CSV in the working directory
  scene["threads"] = options.threads;
  const nlohmann::json result = run_scene_file(scene, file.string());
  StressResult out;
  out.status = result.value("status", "");
  out.reason = result.value("reason", "");
  out.steps = result["cost"].value("steps", std::int64_t(0));
  out.particles = result["cost"].value("particles", 0);
  const nlohmann::json& m = result["measurements"];
  const bool finite = all_numbers_finite(m);
  out.energy_figure = m.contains("ovalisation") && m["ovalisation"].is_number() ? m["ovalisation"].get<double>() : 0.0;
  out.energy_measure = "ring ovalisation (the scene's measurement)";
  out.detail = std::to_string(m.size()) + " measurements, " + (finite ? "all finite" : "NON-FINITE values") +
               (m.contains("vertical_diameter_change") ? ", vertical diameter change " +
                                                           format_number(m["vertical_diameter_change"].get<double>()) + " m"
                                                     : std::string());
  out.pass = finite && (out.status == "complete" ? !m.empty() : out.status == "unstable" && !out.reason.empty());
  return out;
}

}  // namespace demcal::bench
