// Stiff particles (E = 70 GPa: quartz, aluminium) with the automatic step: 16^3 spheres of 2 mm thrown
// at the floor at 1 m/s. The step (20 % of Rayleigh) is 0.4 us; a step chosen for soil (E = 30 MPa)
// would be 50 times too long. Dissipative contacts (e = 0.5, mu = 0.5): the total energy may never
// rise; 1 % covers the estimate of the elastic energy stored in damped contacts.
#include "bench/stress_cases.hpp"
#include "bench/stress_support.hpp"
#include "kernel/contact/models.hpp"

namespace demcal::bench {

StressResult stress_stiff_particles(const StressOptions&) {
  const double r = 0.002, density = 2700.0;
  const Material rock{"rock", density, 70e9, 0.25};
  Interaction in;
  in.set(contact::param::restitution, 0.5);
  in.set(contact::param::friction, 0.5);
  constexpr int kSide = 16;
  const double pitch = 2.2 * r;
  System s = one_material(rock, in, {contact::choice_of<contact::normal::Hertz>(), contact::choice_of<contact::tangential::Mindlin>(),
                                     contact::choice_of<contact::adhesion::None>(), contact::choice_of<contact::rolling::None>()},
                          Vec3(0, 0, -9.81));
  add_box_walls(s, kSide * pitch + 0.2 * r, kSide * pitch + 0.2 * r);
  add_lattice(s, kSide, kSide, kSide, pitch, r, Vec3::Constant(1.2 * r), Vec3(0, 0, -1.0), density);
  set_step_factor(s, 0.2);
  Simulation sim(std::move(s));
  EnergyTrack e;
  bool finite = true;
  double peak_overlap = 0.0;  // largest overlap / smaller radius over the sampled steps
  const std::int64_t done = run_tracking_energy(sim, 20000, 200, e, finite, [&](const Simulation& at) {
    peak_overlap = std::max(peak_overlap, at.system().max_overlap_fraction_seen);
  });
  StressResult out;
  record_run(sim, done, out);
  out.energy_figure = e.relative_rise();
  out.energy_measure = "(E_peak - E_0) / E_0";
  out.detail = "step " + format_number(sim.system().settings.time_step) + " s, E_end / E_0 = " +
               format_number(e.end / e.start) + ", largest sampled overlap " +
               format_number(100.0 * peak_overlap) + " % of r";
  out.pass = sim.status().stable && finite && out.energy_figure <= 0.01 && e.end < e.start;
  return out;
}

}  // namespace demcal::bench
