// A step at 0.9 x and at 1.5 x the critical one, on the settled 10k bench bed (dense_bed.hpp), with
// the bench's Hertz model (critical step: Rayleigh) and with linear springs (critical: sqrt(m*/k)).
// Linear springs at 0.9 x sqrt(m*/k) must stay stable with the total energy not rising; every other
// case may stay stable (then with bounded energy) or end `unstable` with a reason, but never NaN.
// The Rayleigh time is a wave-speed estimate, not a bound of the integrator: in a dense bed a sphere
// held by z contacts oscillates at omega ~ sqrt(z k / m), and the Hertz dashpot (e = 0.3, damping
// ratio ~0.36) lowers the leapfrog limit omega dt = 2 further, so 0.9 x Rayleigh is expected to be
// caught by the watchdog within a few steps; that is the behaviour this case checks for.
#include "bench/dense_bed.hpp"
#include "bench/hard_cases/energy.hpp"
#include "bench/hard_cases/systems.hpp"
#include "bench/stress_cases.hpp"
#include "bench/stress_support.hpp"
#include "kernel/sim/time_step.hpp"
#include "kernel/contact/models.hpp"

namespace demcal::bench {

namespace {
StressResult run_at(const StressOptions& options, const contact::ModelChoice& model, double factor, bool must_be_stable) {
  BedSpec spec;
  spec.n = 10000;
  const System settled = settled_bed(spec, options.cache_dir, false);
  System s = with_model(settled, spec, model);
  hard_cases::set_step_factor(s, factor);
  Simulation sim(std::move(s));
  hard_cases::EnergyTrack e;
  bool finite = true;
  const std::int64_t done = hard_cases::run_tracking_energy(sim, 2000, 50, e, finite);
  StressResult out;
  record_run(sim, done, out);
  out.energy_figure = e.relative_rise();
  out.energy_measure = "(E_peak - E_0) / E_0";
  out.detail = "step " + format_number(sim.system().settings.time_step) + " s = " + format_number(factor) + " x " +
               critical_time_step(sim.system()).rule;
  const bool bounded = finite && out.energy_figure <= 1e-3;
  const bool stopped = !sim.status().stable && !sim.status().reason.empty() && finite;
  out.pass = must_be_stable ? sim.status().stable && bounded : (sim.status().stable ? bounded : stopped);
  return out;
}
const contact::ModelChoice kHertz = contact::combination<contact::normal::Hertz, contact::tangential::Mindlin,
                                                         contact::adhesion::None, contact::rolling::ConstantTorque>();
const contact::ModelChoice kLinear = contact::combination<contact::normal::LinearSpringDashpot,
                                                          contact::tangential::LinearSpringCoulomb,
                                                          contact::adhesion::None, contact::rolling::ConstantTorque>();
}  // namespace

StressResult stress_step_0_9_hertz(const StressOptions& o) { return run_at(o, kHertz, 0.9, false); }
StressResult stress_step_1_5_hertz(const StressOptions& o) { return run_at(o, kHertz, 1.5, false); }
StressResult stress_step_0_9_linear(const StressOptions& o) { return run_at(o, kLinear, 0.9, true); }
StressResult stress_step_1_5_linear(const StressOptions& o) { return run_at(o, kLinear, 1.5, false); }

}  // namespace demcal::bench
