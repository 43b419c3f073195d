#include "bench/dense_bed.hpp"

#include <chrono>
#include <ctime>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <random>
#include <sstream>

#include <omp.h>

#include "kernel/particles/clump.hpp"
#include "kernel/scenes/bed.hpp"
#include "kernel/sim/simulation.hpp"
#include "kernel/sim/time_step.hpp"
#include "kernel/contact/models.hpp"

namespace demcal::bench {

namespace fs = std::filesystem;

nlohmann::json BenchResult::to_json() const {
  return {{"n", n},
          {"threads", threads},
          {"steps", steps},
          {"wall_seconds", wall_seconds},
          {"particle_steps_per_second", particle_steps_per_second},
          {"cpu_seconds", cpu_seconds},
          {"particle_steps_per_cpu_second", particle_steps_per_cpu_second},
          {"peak_rss_bytes", peak_rss_bytes},
          {"team", team},
          {"team_switches", team_switches},
          {"time_split_seconds", {{"neighbor", neighbor_seconds}, {"forces", force_seconds}, {"integration", integration_seconds}}},
          {"energy_balance_seconds", energy_balance_seconds},
          {"neighbor_rebuilds", rebuilds},
          {"contacts_per_particle", contacts_per_particle},
          {"pairs_per_particle", pairs_per_particle}};
}

namespace {

// Side of the square footprint so that the lattice is about half as tall as it is wide.
double box_side(const BedSpec& spec, double spacing) {
  return std::cbrt(2.0 * spec.n) * spacing;
}

System empty_system(const BedSpec& spec, double side) {
  System s;
  Material soil{"soil", spec.density, spec.young, spec.poisson};
  const int m = s.materials.add_material(soil);
  Interaction in;
  in.set(contact::param::restitution, spec.restitution);
  in.set(contact::param::friction, spec.friction);
  in.set(contact::param::rolling_friction, spec.rolling_friction);
  s.materials.set_interaction(m, m, in);
  s.model = contact::combination<contact::normal::Hertz, contact::tangential::Mindlin, contact::adhesion::None,
                                 contact::rolling::ConstantTorque>();
  auto plane = [&](const char* name, Vec3 p, Vec3 n) {
    WallState w;
    w.wall.name = name;
    w.wall.kind = WallKind::Plane;
    w.wall.material = m;
    w.wall.point = p;
    w.wall.normal = n;
    s.walls.push_back(w);
  };
  plane("floor", Vec3::Zero(), Vec3::UnitZ());
  plane("x_low", Vec3::Zero(), Vec3::UnitX());
  plane("x_high", Vec3(side, 0, 0), -Vec3::UnitX());
  plane("y_low", Vec3::Zero(), Vec3::UnitY());
  plane("y_high", Vec3(0, side, 0), -Vec3::UnitY());
  return s;
}

std::string cache_name(const BedSpec& spec) {
  std::ostringstream o;
  o << "bed_n" << spec.n << "_d" << spec.diameter << "_E" << spec.young << "_seed" << spec.seed << ".txt";
  return o.str();
}

}  // namespace

System settled_bed(const BedSpec& spec, const std::string& cache_dir, bool verbose) {
  const double spacing = 1.05 * spec.diameter;
  const double side = box_side(spec, spacing);
  System s = empty_system(spec, side);
  const double r = 0.5 * spec.diameter;
  const fs::path cache = fs::path(cache_dir) / cache_name(spec);
  if (std::ifstream in(cache); in) {
    int n = 0;
    in >> n;
    for (int k = 0; k < n; ++k) {
      Vec3 x;
      in >> x.x() >> x.y() >> x.z();
      s.particles.add_sphere(x, Vec3::Zero(), Vec3::Zero(), r, spec.density, 0, false);
    }
    if (in && n == spec.n) {
      s.settings.time_step = spec.step_factor * critical_time_step(s).seconds;
      return s;
    }
    s.particles = ParticleStore{};
  }
  // Jittered cubic lattice, filled layer by layer.
  std::mt19937_64 rng(spec.seed);
  std::uniform_real_distribution<double> jitter(-0.02 * spec.diameter, 0.02 * spec.diameter);
  const int per_row = std::max(1, int((side - spec.diameter) / spacing) + 1);
  for (int k = 0; k < spec.n; ++k) {
    const int ix = k % per_row, iy = (k / per_row) % per_row, iz = k / (per_row * per_row);
    const Vec3 x(r + 0.01 * spec.diameter + ix * spacing + jitter(rng), r + 0.01 * spec.diameter + iy * spacing + jitter(rng),
                 r + 0.02 * spec.diameter + iz * spacing);
    s.particles.add_sphere(x, Vec3::Zero(), Vec3::Zero(), r, spec.density, 0, false);
  }
  s.settings.time_step = spec.step_factor * critical_time_step(s).seconds;
  Simulation sim(std::move(s));
  const auto t0 = std::chrono::steady_clock::now();
  double mean_speed = 1.0;
  while (sim.system().time < 2.0) {
    sim.run(200);
    if (!sim.status().stable) throw std::runtime_error("bench bed settling went unstable: " + sim.status().reason);
    const auto& P = sim.system().particles;
    mean_speed = P.velocity.colwise().norm().mean();
    if (sim.system().time > 0.1 && mean_speed < 1e-3) break;
  }
  if (verbose)
    std::cerr << "settled bed of " << spec.n << " spheres: " << sim.system().time << " s simulated in "
              << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s wall, mean speed "
              << mean_speed << " m/s\n";
  System settled = empty_system(spec, side);
  const auto& P = sim.system().particles;
  std::vector<Vec3> by_id(P.size());
  for (int k = 0; k < P.size(); ++k) by_id[P.id[k]] = P.position.col(k);
  for (const Vec3& x : by_id) settled.particles.add_sphere(x, Vec3::Zero(), Vec3::Zero(), r, spec.density, 0, false);
  fs::create_directories(cache_dir);
  std::ofstream out(cache);
  out.precision(17);
  out << by_id.size() << '\n';
  for (const Vec3& x : by_id) out << x.x() << ' ' << x.y() << ' ' << x.z() << '\n';
  settled.settings.time_step = spec.step_factor * critical_time_step(settled).seconds;
  return settled;
}

System settled_clump_bed(const BedSpec& spec, const std::string& shape, const std::string& cache_dir) {
  const double side = box_side(spec, 1.05 * spec.diameter);
  System base = empty_system(spec, side);
  const double r = 0.5 * spec.diameter;
  System probe = base;  // the critical step of the members' spheres
  probe.particles.add_sphere(Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), r, spec.density, 0, false);
  base.settings.time_step = spec.step_factor * critical_time_step(probe).seconds;
  demcal::BedSpec bed;
  bed.particles.material = 0;
  bed.particles.r_lo = bed.particles.r_hi = r;
  bed.particles.shapes = {{shape, 1.0}};
  bed.particles.count = std::max(1, spec.n / int(clump_template(shape, r).centres.size()));
  bed.region.lo = Vec3::Zero();
  bed.region.hi = Vec3(side, side, 1e3);
  bed.seed = spec.seed;
  bed.cache_dir = (fs::path(cache_dir) / "beds").string();
  Bed settled = prepare_bed(base, bed);
  if (!settled.status.stable) throw std::runtime_error("bench clump bed settling went unstable: " + settled.status.reason);
  return std::move(settled.system);
}

System with_model(const System& bed, const BedSpec& spec, const contact::ModelChoice& model) {
  System s = bed;
  s.model = model;
  Interaction in = s.materials.interaction(0, 0);
  in.set(contact::param::adhesion_force, 1e-3);
  in.set(contact::param::cohesion_energy_density, 1e3);
  in.set(contact::param::surface_energy, 0.01);
  in.set(contact::param::moisture_content, 0.01);  // capillary: pendular bridges, V/R^3 about 0.02
  s.materials.set_interaction(0, 0, in);
  s.settings.time_step = spec.step_factor * critical_time_step(s).seconds;
  return s;
}

BenchResult run_bench(const System& bed, int threads, std::int64_t steps, bool governed) {
  omp_set_num_threads(threads);
  System start = bed;
  start.settings.govern_threads = governed;
  Simulation sim(std::move(start));
  sim.run(50);  // warm-up: first rebuilds, caches, page faults
  System& s = sim.system();
  s.timers = StepTimers{};
  const int rebuilds_before = s.rebuilds;
  const double balance_before = sim.energy_balance_seconds();
  {
    std::ofstream clear("/proc/self/clear_refs");
    clear << "5";  // resets the peak-RSS mark so each case reports its own
  }
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  sim.run(steps);
  const double cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  BenchResult r;
  r.n = s.particles.size();
  r.threads = threads;
  r.steps = steps;
  r.wall_seconds = wall;
  r.particle_steps_per_second = double(r.n) * double(steps) / wall;
  r.cpu_seconds = cpu;
  r.particle_steps_per_cpu_second = double(r.n) * double(steps) / std::max(cpu, 1e-9);
  r.neighbor_seconds = s.timers.neighbor;
  r.force_seconds = s.timers.forces;
  r.integration_seconds = s.timers.integration;
  r.energy_balance_seconds = sim.energy_balance_seconds() - balance_before;
  r.rebuilds = s.rebuilds - rebuilds_before;
  r.team = sim.governor().team();
  r.team_switches = sim.governor().switches();
  int contacts = 0;
  for (auto t : s.pairs.touching) contacts += t;
  r.contacts_per_particle = 2.0 * contacts / std::max(1, r.n);
  r.pairs_per_particle = 2.0 * s.pairs.pairs() / std::max(1, r.n);
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmHWM:", 0) == 0) r.peak_rss_bytes = std::stoll(line.substr(6)) * 1024;
  if (!sim.status().stable) throw std::runtime_error("benchmark went unstable: " + sim.status().reason);
  return r;
}

nlohmann::json WatchdogCost::to_json() const {
  return {{"n", n},           {"threads", threads},         {"steps", steps},
          {"rounds", rounds}, {"cpu_seconds_on", cpu_on},   {"cpu_seconds_off", cpu_off},
          {"cost", cost()},   {"energy_balance_seconds", own_seconds}};
}

WatchdogCost measure_watchdog_cost(const System& bed, int threads, std::int64_t steps, int rounds) {
  System on = bed, off = bed;
  if (on.settings.watchdog.max_energy_gain <= 0.0) on.settings.watchdog.max_energy_gain = WatchdogLimits{}.max_energy_gain;
  off.settings.watchdog.max_energy_gain = 0.0;
  WatchdogCost c;
  c.threads = threads;
  c.steps = steps;
  c.rounds = rounds;
  c.cpu_on = c.cpu_off = std::numeric_limits<double>::infinity();
  auto run = [&](bool with_balance) {
    const BenchResult r = run_bench(with_balance ? on : off, threads, steps);
    c.n = r.n;
    double& best = with_balance ? c.cpu_on : c.cpu_off;
    if (r.cpu_seconds < best) {
      best = r.cpu_seconds;
      if (with_balance) c.own_seconds = r.energy_balance_seconds;
    }
  };
  for (int k = 0; k < rounds; ++k) {
    const bool on_first = k % 2 == 0;
    run(on_first);
    run(!on_first);
  }
  return c;
}

void write_liggghts_input(const System& bed, const BedSpec& spec, const std::string& dir, std::int64_t steps) {
  fs::create_directories(dir);
  const auto& P = bed.particles;
  const double side = bed.walls[2].wall.point.x();
  const double top = P.position.row(2).maxCoeff() + spec.diameter;
  std::ofstream data(fs::path(dir) / "bed.data");
  data.precision(17);
  data << "LIGGGHTS data file: demcal dense bed\n\n" << P.size() << " atoms\n1 atom types\n\n"
       << 0.0 << ' ' << side << " xlo xhi\n" << 0.0 << ' ' << side << " ylo yhi\n" << -0.001 << ' ' << top << " zlo zhi\n\nAtoms\n\n";
  for (int k = 0; k < P.size(); ++k)
    data << k + 1 << " 1 " << 2.0 * P.radius[k] << ' ' << spec.density << ' ' << P.position(0, k) << ' ' << P.position(1, k)
         << ' ' << P.position(2, k) << '\n';
  std::ofstream in(fs::path(dir) / "in.bench");
  in.precision(10);
  in << "# LIGGGHTS 3.8 input equivalent to `demcal bench --n " << P.size() << "`\n"
     << "atom_style granular\natom_modify map array\nboundary f f f\nnewton off\ncommunicate single vel yes\nunits si\n"
     << "read_data bed.data\n"
     << "neighbor " << 0.1 * spec.diameter << " bin\nneigh_modify delay 0\n"
     << "fix m1 all property/global youngsModulus peratomtype " << spec.young << "\n"
     << "fix m2 all property/global poissonsRatio peratomtype " << spec.poisson << "\n"
     << "fix m3 all property/global coefficientRestitution peratomtypepair 1 " << spec.restitution << "\n"
     << "fix m4 all property/global coefficientFriction peratomtypepair 1 " << spec.friction << "\n"
     << "fix m5 all property/global coefficientRollingFriction peratomtypepair 1 " << spec.rolling_friction << "\n"
     << "pair_style gran model hertz tangential history rolling_friction cdt\npair_coeff * *\n"
     << "timestep " << bed.settings.time_step << "\n"
     << "fix gravi all gravity 9.81 vector 0.0 0.0 -1.0\n"
     << "fix zw all wall/gran model hertz tangential history rolling_friction cdt primitive type 1 zplane 0.0\n"
     << "fix xw1 all wall/gran model hertz tangential history rolling_friction cdt primitive type 1 xplane 0.0\n"
     << "fix xw2 all wall/gran model hertz tangential history rolling_friction cdt primitive type 1 xplane " << side << "\n"
     << "fix yw1 all wall/gran model hertz tangential history rolling_friction cdt primitive type 1 yplane 0.0\n"
     << "fix yw2 all wall/gran model hertz tangential history rolling_friction cdt primitive type 1 yplane " << side << "\n"
     << "fix integr all nve/sphere\nthermo 1000\nrun 50\nrun " << steps << "\n";
}

}  // namespace demcal::bench
