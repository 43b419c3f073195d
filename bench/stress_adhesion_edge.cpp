// JKR and bonds at the edge of pull-off and breakage: the hard cases jkr_pairs and bond_pairs at full
// size (bench/hard_cases/hard_cases.hpp: 2025 pairs, each a fixed sphere with a free one hanging under
// it, loaded by its own weight W as gravity ramps up over 40 ms and holds for 10 ms; W spans 0.8 to
// 1.2 x the edge load F_edge, the pull-off force or the bond's strength in tension).
// Expected: stable, no NaN, every sphere with W <= 0.97 F_edge still held and every one with
// W >= 1.03 F_edge released (fallen away), i.e. the edge sits where the theory puts it.
#include <algorithm>
#include <string>

#include "bench/hard_cases/hard_cases.hpp"
#include "bench/stress_cases.hpp"
#include "bench/stress_support.hpp"
#include "kernel/contact/models.hpp"

namespace demcal::bench {

namespace {

StressResult run_hanging_pairs(const hard_cases::HangingPairs& c, const std::string& what) {
  const hard_cases::HangingRun run = hard_cases::run_hanging_pairs(c);
  double held_max = 0.0, released_min = 2.0, held_speed = 0.0;
  bool ordered = true;
  for (size_t k = 0; k < c.ratios.size(); ++k) {
    const bool released = run.released[k];
    const double ratio = c.ratios[k];
    if (released) released_min = std::min(released_min, ratio);
    else {
      held_max = std::max(held_max, ratio);
      held_speed = std::max(held_speed, run.speed[k]);
    }
    if ((ratio <= 0.97 && released) || (ratio >= 1.03 && !released)) ordered = false;
  }
  StressResult out;
  out.status = run.status.stable ? "complete" : "unstable";
  out.reason = run.status.reason;
  out.steps = run.steps;
  out.particles = run.particles;
  out.energy_figure = released_min;
  out.energy_measure = "W / F_edge of the lightest released sphere (theory: 1)";
  out.detail = what + ": heaviest held W/F = " + format_number(held_max, 4) + ", lightest released W/F = " +
               format_number(released_min, 4) + ", fastest held sphere " + format_number(held_speed) + " m/s";
  if (c.model.adhesion == contact::choice_of<contact::adhesion::Bonded>())
    out.detail += ", " + std::to_string(run.broken_bonds) + " bonds broken";
  out.pass = run.status.stable && run.finite && ordered;
  return out;
}

}  // namespace

StressResult stress_jkr_pull_off(const StressOptions&) {
  return run_hanging_pairs(hard_cases::jkr_pairs(hard_cases::Size::full), "jkr");
}

StressResult stress_bond_breakage(const StressOptions&) {
  return run_hanging_pairs(hard_cases::bond_pairs(hard_cases::Size::full), "bonded");
}

}  // namespace demcal::bench
