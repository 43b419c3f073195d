#include "kernel/scenes/bed.hpp"

#include <algorithm>
#include <memory>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>

#include "kernel/common/input_error.hpp"
#include "kernel/scenes/bed_bodies.hpp"
#include "kernel/scenes/bed_cache.hpp"
#include "kernel/scenes/bed_compaction.hpp"
#include "kernel/scenes/scene_parts.hpp"
#include "kernel/contact/models.hpp"
#include "kernel/contact/registry.hpp"

namespace demcal {

using nlohmann::json;
namespace fs = std::filesystem;

double BedRegion::footprint_area() const {
  if (clip_radius > 0.0) return M_PI * clip_radius * clip_radius;
  return (hi.x() - lo.x()) * (hi.y() - lo.y());
}

std::uint64_t fnv1a64(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

void bed_energies(const System& s, int first_mobile, int first_clump, double floor_z, double& ke, double& pe) {
  const ParticleStore& P = s.particles;
  const double g = -s.settings.gravity.z();
  ke = pe = 0.0;
  for (int i = 0; i < P.size(); ++i) {
    if (P.id[i] < first_mobile || P.fixed[i] || P.body[i] >= 0) continue;
    ke += 0.5 * P.mass[i] * P.velocity.col(i).squaredNorm() + 0.5 * P.inertia[i] * P.angular_velocity.col(i).squaredNorm();
    pe += P.mass[i] * g * (P.position(2, i) - floor_z);
  }
  const ClumpStore& C = s.clumps;
  for (int c = first_clump; c < C.size(); ++c) {
    ke += 0.5 * C.mass[c] * C.velocity[c].squaredNorm() + C.rotational_energy(c);
    pe += C.mass[c] * g * (C.position[c].z() - floor_z);
  }
}

namespace {

json vec_json(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }

// A bed filled to a height is struck off or topped up until its settled surface is within this many
// mean particle diameters of it, in at most kMaxFillPasses passes (one usually suffices).
constexpr double kFillTolerance = 0.5;
constexpr int kMaxFillPasses = 3;

std::string hex16(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

bool settle(Simulation& sim, const BedSpec& spec, int first_mobile, int first_clump, double wait, double& peak_overlap) {
  return settle_to_rest(sim, spec.settle, wait, peak_overlap, [&](const System& s, double& ke, double& pe) {
    bed_energies(s, first_mobile, first_clump, spec.region.floor_z(), ke, pe);
  });
}

// Free-fall time from the top of the inserted bodies to the floor [s]: settling is not checked
// before it (a column still in the air has little kinetic energy at the start).
double fall_time(const System& base, const BedSpec& spec, const std::vector<BodyTemplate>& templates,
                 const std::vector<BedBody>& bodies) {
  double top = spec.region.floor_z();
  for (const BedBody& b : bodies) top = std::max(top, body_top(b, templates));
  const double g = std::max(1e-12, -base.settings.gravity.z());
  return std::sqrt(2.0 * (top - spec.region.floor_z()) / g);
}

// The bodies whose centres lie at or below the cut height that leaves the bed's surface (BedMetrics)
// closest to the fill height; the surface rises with the cut, so the cut is bisected.
std::vector<BedBody> struck_off(const System& base, const BedSpec& spec, const std::vector<BodyTemplate>& templates,
                                int first_mobile, const std::vector<BedBody>& bodies) {
  const auto below = [&](double cut) {
    std::vector<BedBody> kept;
    for (const BedBody& b : bodies)
      if (b.position.z() <= cut) kept.push_back(b);
    return kept;
  };
  const auto surface = [&](const std::vector<BedBody>& kept) {
    return measure_bed(with_bodies(base, spec, templates, kept), first_mobile, spec.region).surface_height -
           spec.region.floor_z();
  };
  double lo = spec.region.floor_z(), hi = lo;
  for (const BedBody& b : bodies) hi = std::max(hi, b.position.z());
  for (int k = 0; k < 40; ++k) {
    const double mid = 0.5 * (lo + hi);
    (surface(below(mid)) > spec.particles.fill_height ? hi : lo) = mid;
  }
  const std::vector<BedBody> under = below(lo), over = below(hi);
  return spec.particles.fill_height - surface(under) <= surface(over) - spec.particles.fill_height ? under : over;
}

}  // namespace

bool settle_to_rest(Simulation& sim, const SettleCriteria& criteria, double wait, double& peak_overlap,
                    const std::function<void(const System&, double&, double&)>& energies) {
  const double dt = sim.system().settings.time_step;
  const std::int64_t check = std::max<std::int64_t>(1, std::llround(criteria.check_every / dt));
  const std::int64_t max_steps = sim.system().step + std::llround(std::ceil(criteria.max_time / dt));
  while (sim.system().step < max_steps) {
    const std::int64_t end = std::min(sim.system().step + check, max_steps);
    while (sim.system().step < end) {
      const bool ok = sim.step();
      peak_overlap = std::max(peak_overlap, sim.system().max_overlap_fraction_seen);
      if (!ok) break;
    }
    if (!sim.status().stable) return false;
    if (sim.system().time < wait) continue;
    double ke = 0.0, pe = 0.0;
    energies(sim.system(), ke, pe);
    if (ke < criteria.ke_fraction * pe) return true;
  }
  return false;
}

std::string bed_key(const System& base, const BedSpec& spec) {
  json f;
  f["format"] = 4;
  const MaterialTable& m = base.materials;
  for (int a = 0; a < m.size(); ++a) {
    const Material& mat = m.material(a);
    f["materials"].push_back({mat.name, mat.density, mat.young, mat.poisson});
    for (int b = a; b < m.size(); ++b) {
      if (!m.has_interaction(a, b)) continue;
      const Interaction& in = m.interaction(a, b);
      // Every parameter any model reads, at its effective value: a bed poured with adhesion depends on it.
      json values = json::object();
      for (const ModelParameter* p : contact::interaction_parameters()) {
        const auto v = p->fallback ? std::optional<double>(in[*p]) : in.given(*p);
        values[std::string(p->key)] = v ? json(*v) : json(nullptr);
      }
      f["interactions"].push_back({a, b, values});
    }
  }
  f["model"] = contact::describe(base.model);  // names: stable when a slot list grows or is reordered
  f["gravity"] = vec_json(base.settings.gravity);
  f["time_step"] = base.settings.time_step;
  f["skin"] = base.settings.skin;
  for (const WallState& w : base.walls) {
    const Wall& wall = w.wall;
    json jw = {int(wall.kind), wall.material, vec_json(wall.point), vec_json(wall.normal), vec_json(wall.axis_dir),
               wall.cyl_radius, wall.length, vec_json(wall.motion.velocity), wall.motion.angular_speed};
    if (wall.mesh) {
      std::ostringstream o;
      o.precision(17);
      for (const Vec3& v : wall.mesh->vertices) o << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
      for (const auto& t : wall.mesh->triangles) o << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
      jw.push_back(hex16(fnv1a64(o.str())));
    }
    f["walls"].push_back(jw);
  }
  {
    const ParticleStore& P = base.particles;
    std::ostringstream o;
    o.precision(17);
    for (int i = 0; i < P.size(); ++i)
      o << P.id[i] << ' ' << P.position(0, i) << ' ' << P.position(1, i) << ' ' << P.position(2, i) << ' ' << P.radius[i]
        << ' ' << P.material[i] << ' ' << int(P.fixed[i]) << '\n';
    f["base_particles"] = {P.size(), hex16(fnv1a64(o.str()))};
  }
  const BedParticles& p = spec.particles;
  f["particles"] = {p.material, p.count, p.fill_height};
  for (const SizeFraction& z : p.size_list()) f["sizes"].push_back({z.r_lo, z.r_hi, z.mass_fraction});
  for (const ShapeFraction& z : p.shape_list()) f["shapes"].push_back({z.shape, z.fraction});
  const CompactionSpec& c = spec.compaction;
  if (c.bulk_density > 0.0) f["compaction"] = {c.bulk_density, c.speed, c.max_pressure, c.lid_material};
  const BedRegion& g = spec.region;
  f["region"] = {vec_json(g.lo), vec_json(g.hi), g.clip_radius, vec_json(g.clip_axis)};
  f["settle"] = {spec.settle.ke_fraction, spec.settle.max_time, spec.settle.check_every};
  f["seed"] = spec.seed;
  return hex16(fnv1a64(f.dump()));
}

double inserted_height(const BedSpec& spec) {
  const std::vector<BodyTemplate> templates = body_templates(spec.particles);
  double top = spec.region.floor_z();
  for (const BedBody& b : insert_bodies(spec, templates)) top = std::max(top, body_top(b, templates));
  return top - spec.region.floor_z();
}

BedMetrics measure_bed(const System& s, int first_mobile, const BedRegion& region) {
  BedMetrics m;
  const ParticleStore& P = s.particles;
  double r_sum = 0.0, volume = 0.0, mass = 0.0;
  std::vector<char> clump_seen(size_t(s.clumps.size()), 0);
  for (int i = 0; i < P.size(); ++i) {
    if (P.id[i] < first_mobile) continue;
    ++m.particles;
    if (P.body[i] < 0) ++m.bodies;
    else if (!clump_seen[P.body[i]]) {
      clump_seen[P.body[i]] = 1;
      ++m.bodies;
    }
    r_sum += P.radius[i];
    volume += P.mass[i] / s.materials.material(P.material[i]).density;
    mass += P.mass[i];
  }
  if (m.particles == 0) return m;
  // Surface: highest sphere top in square columns two mean diameters wide; only columns wholly inside
  // the footprint count, so the wall's neighbourhood (lower packing) does not bias the height.
  const double col = 4.0 * r_sum / m.particles;
  const Vec3 lo = region.lo;
  const int nx = std::max(1, int((region.hi.x() - lo.x()) / col)), ny = std::max(1, int((region.hi.y() - lo.y()) / col));
  std::vector<double> top(size_t(nx) * ny, -1e300);
  for (int i = 0; i < P.size(); ++i) {
    if (P.id[i] < first_mobile) continue;
    const int ix = int((P.position(0, i) - lo.x()) / col), iy = int((P.position(1, i) - lo.y()) / col);
    if (ix < 0 || iy < 0 || ix >= nx || iy >= ny) continue;
    double& t = top[size_t(iy) * nx + ix];
    t = std::max(t, P.position(2, i) + P.radius[i]);
  }
  double sum = 0.0;
  int used = 0;
  for (int iy = 0; iy < ny; ++iy)
    for (int ix = 0; ix < nx; ++ix) {
      const double t = top[size_t(iy) * nx + ix];
      if (t < -1e299) continue;
      if (region.clip_radius > 0.0) {
        // The column's farthest corner must lie inside the clip circle.
        const double cx = lo.x() + (ix + 0.5) * col - region.clip_axis.x(), cy = lo.y() + (iy + 0.5) * col - region.clip_axis.y();
        if (std::hypot(std::abs(cx) + 0.5 * col, std::abs(cy) + 0.5 * col) > region.clip_radius) continue;
      }
      sum += t;
      ++used;
    }
  if (used == 0) {
    for (int i = 0; i < P.size(); ++i)
      if (P.id[i] >= first_mobile) m.surface_height = std::max(m.surface_height, P.position(2, i) + P.radius[i]);
  } else {
    m.surface_height = sum / used;
  }
  const double bulk = region.footprint_area() * (m.surface_height - region.floor_z());
  if (bulk > 0.0) {
    m.bulk_density = mass / bulk;
    m.porosity = 1.0 - volume / bulk;
  }
  return m;
}

Bed prepare_bed(const System& base, const BedSpec& spec) {
  const WallClock clock;
  Bed bed;
  bed.first_mobile = base.particles.size();
  const int first_clump = base.clumps.size();
  bed.key = bed_key(base, spec);
  if (!spec.cache_dir.empty()) bed.cache_file = (fs::path(spec.cache_dir) / (bed.key + ".bed")).string();
  const std::vector<BodyTemplate> templates = body_templates(spec.particles);
  std::vector<BedBody> bodies;
  const auto finish = [&] {
    bed.wall_seconds = clock.seconds();
    return bed;
  };
  if (!bed.cache_file.empty() && load_bed_cache(bed.cache_file, bed.key, bodies, bed.compaction)) {
    bed.from_cache = true;
    bed.settled = true;
  } else {
    bodies = insert_bodies(spec, templates, base.walls);
    auto sim = std::make_unique<Simulation>(with_bodies(base, spec, templates, bodies));
    bed.settled = settle(*sim, spec, bed.first_mobile, first_clump, fall_time(base, spec, templates, bodies),
                         bed.peak_overlap_fraction);
    bed.status = sim->status();
    bed.settle_time = sim->system().time;
    bed.settle_steps = sim->system().step;
    // Bring a bed filled to a height to that height: the first pour is sized at an assumed packing
    // fraction, but how densely a bed settles depends on its friction and shapes. A bed that stands
    // too high is struck off level (the bodies whose centres are above the cut that leaves its surface
    // at the fill height are removed); one too low is topped up with what its measured solid fraction
    // says is missing, poured on top. Either way it settles again.
    for (int pass = 1; pass <= kMaxFillPasses && bed.status.stable && spec.particles.count == 0; ++pass) {
      read_back_bodies(sim->system(), bed.first_mobile, first_clump, templates, bodies);
      const BedMetrics m = measure_bed(with_bodies(base, spec, templates, bodies), bed.first_mobile, spec.region);
      const double off = m.surface_height - spec.region.floor_z() - spec.particles.fill_height;
      if (std::abs(off) <= kFillTolerance * spec.particles.mean_diameter()) break;
      double wait = 0.0;  // the struck-off bed is at rest already; a top-up must land first
      if (off > 0.0) {
        bodies = struck_off(base, spec, templates, bed.first_mobile, bodies);
        ++bed.strike_offs;
      } else {
        BedSpec more = spec;
        more.particles.count = std::max(1, int(std::lround((1.0 - m.porosity) * spec.region.footprint_area() * -off /
                                                           mean_body_volume(spec.particles, templates))));
        more.seed = spec.seed + 0x9E3779B97F4A7C15ull * std::uint64_t(pass);  // a stream of its own per pass
        for (const BedBody& b : bodies) more.region.lo.z() = std::max(more.region.lo.z(), body_top(b, templates));
        for (const BedBody& b : insert_bodies(more, templates, base.walls)) bodies.push_back(b);
        wait = fall_time(base, spec, templates, bodies);
        ++bed.top_ups;
      }
      sim = std::make_unique<Simulation>(with_bodies(base, spec, templates, bodies));
      bed.settled = settle(*sim, spec, bed.first_mobile, first_clump, wait, bed.peak_overlap_fraction);
      bed.status = sim->status();
      bed.settle_time += sim->system().time;
      bed.settle_steps += sim->system().step;
    }
    if (bed.status.stable && spec.compaction.bulk_density > 0.0) {
      System released = compact_bed(sim->system(), spec, bed.first_mobile, bed.compaction, bed.status);
      bed.settle_steps += bed.compaction.steps;
      if (bed.status.stable) {
        sim = std::make_unique<Simulation>(std::move(released));
        bed.settled = settle(*sim, spec, bed.first_mobile, first_clump, 0.0, bed.peak_overlap_fraction);
        bed.status = sim->status();
        bed.settle_time += sim->system().time;
        bed.settle_steps += sim->system().step;
      }
    }
    if (!bed.status.stable) {
      bed.system = base;
      return finish();
    }
    read_back_bodies(sim->system(), bed.first_mobile, first_clump, templates, bodies);
    if (bed.settled && !bed.cache_file.empty()) store_bed_cache(bed.cache_file, bed.key, bodies, bed.compaction);
  }
  bed.system = with_bodies(base, spec, templates, bodies);
  bed.metrics = measure_bed(bed.system, bed.first_mobile, spec.region);
  return finish();
}

std::vector<SizeFraction> BedParticles::size_list() const {
  return sizes.empty() ? std::vector<SizeFraction>{{r_lo, r_hi, 1.0}} : sizes;
}

std::vector<ShapeFraction> BedParticles::shape_list() const {
  return shapes.empty() ? std::vector<ShapeFraction>{{"sphere", 1.0}} : shapes;
}

double BedParticles::mean_diameter() const {
  if (sizes.empty()) return r_lo + r_hi;
  // Number probabilities as in the insertion draw: mass fraction / mean r^3.
  double sum_w = 0.0, sum_d = 0.0;
  for (const SizeFraction& f : sizes) {
    const double r3 = f.r_hi > f.r_lo ? (std::pow(f.r_hi, 4) - std::pow(f.r_lo, 4)) / (4.0 * (f.r_hi - f.r_lo)) : std::pow(f.r_lo, 3);
    const double w = f.mass_fraction / r3;
    sum_w += w;
    sum_d += w * (f.r_lo + f.r_hi);
  }
  return sum_d / sum_w;
}

bool BedParticles::has_clumps() const {
  for (const ShapeFraction& f : shapes)
    if (f.shape != "sphere") return true;
  return false;
}

namespace {

SizeFraction read_size(JsonReader& rd, const json& obj, const std::string& path) {
  SizeFraction f;
  if (obj.contains("radius") == obj.contains("radius_range")) {
    rd.error(path, "give either 'radius' [m] or 'radius_range' [lo, hi] [m]");
  } else if (obj.contains("radius")) {
    f.r_lo = f.r_hi = rd.positive(obj, path, "radius", 0.001);
  } else {
    const json& rr = obj["radius_range"];
    if (!rr.is_array() || rr.size() != 2 || !rr[0].is_number() || !rr[1].is_number() || !(rr[0].get<double>() > 0.0) ||
        rr[1].get<double>() < rr[0].get<double>())
      rd.error(path + "/radius_range", "expected [lo, hi] with 0 < lo <= hi [m], got " + rr.dump());
    else {
      f.r_lo = rr[0].get<double>();
      f.r_hi = rr[1].get<double>();
    }
  }
  return f;
}

std::string read_shape(JsonReader& rd, const json& obj, const std::string& path) {
  const std::string name = rd.string(obj, path, "shape").value_or("sphere");
  if (name == "sphere") return name;
  const auto& known = clump_template_names();
  if (std::find(known.begin(), known.end(), name) == known.end()) {
    std::string list = "sphere";
    for (const std::string& k : known) list += ", " + k;
    rd.error(path + "/shape", "unknown shape '" + name + "'; known: " + list);
    return "sphere";
  }
  return name;
}

// "fractions": [{"radius" | "radius_range", "mass_fraction"}, ...], or one size given at `p` itself.
void read_sizes(JsonReader& rd, const json& p, BedParticles& out) {
  const int size_keys = int(p.contains("radius")) + int(p.contains("radius_range")) + int(p.contains("fractions"));
  if (size_keys != 1) {
    rd.error("/particles", "give one of 'radius' [m], 'radius_range' [lo, hi] [m] or 'fractions' [{\"radius\" | "
                           "\"radius_range\", \"mass_fraction\"}, ...]");
  } else if (p.contains("fractions")) {
    const json& list = p["fractions"];
    if (!list.is_array() || list.empty())
      rd.error("/particles/fractions", "expected a non-empty array of size fractions, got " + list.dump());
    else
      for (size_t k = 0; k < list.size(); ++k) {
        const std::string path = "/particles/fractions/" + std::to_string(k);
        if (!list[k].is_object()) {
          rd.error(path, "expected {\"radius\" | \"radius_range\", \"mass_fraction\"}, got " + list[k].dump());
          continue;
        }
        rd.known_keys(list[k], path, {"radius", "radius_range", "mass_fraction"});
        SizeFraction f = read_size(rd, list[k], path);
        f.mass_fraction = rd.positive(list[k], path, "mass_fraction", 1.0);
        out.sizes.push_back(f);
      }
  } else {
    out.sizes.push_back(read_size(rd, p, "/particles"));
  }
}

// "shapes": [{"shape", "fraction"}, ...], or "shape" (spheres without either).
void read_shapes(JsonReader& rd, const json& p, BedParticles& out) {
  if (p.contains("shape") && p.contains("shapes")) rd.error("/particles", "give either 'shape' or 'shapes', not both");
  if (p.contains("shapes")) {
    const json& list = p["shapes"];
    if (!list.is_array() || list.empty())
      rd.error("/particles/shapes", "expected a non-empty array of {\"shape\", \"fraction\"}, got " + list.dump());
    else
      for (size_t k = 0; k < list.size(); ++k) {
        const std::string path = "/particles/shapes/" + std::to_string(k);
        if (!list[k].is_object()) {
          rd.error(path, "expected {\"shape\", \"fraction\"}, got " + list[k].dump());
          continue;
        }
        rd.known_keys(list[k], path, {"shape", "fraction"});
        ShapeFraction f;
        f.shape = read_shape(rd, list[k], path);
        f.fraction = rd.positive(list[k], path, "fraction", 1.0);
        out.shapes.push_back(f);
      }
  } else {
    out.shapes.push_back({p.contains("shape") ? read_shape(rd, p, "/particles") : "sphere", 1.0});
  }
}

// "particles": material, sizes, shapes, and count or fill height.
void read_bed_particles(JsonReader& rd, const json& p, const MaterialTable& materials, BedParticles& out) {
  rd.known_keys(p, "/particles", {"material", "radius", "radius_range", "fractions", "shape", "shapes", "count", "fill_height"});
  if (!p.contains("material") && materials.size() == 1) {
    out.material = 0;
  } else if (const auto name = rd.string(p, "/particles", "material")) {
    out.material = materials.find(*name);
    if (out.material < 0) rd.error("/particles/material", "unknown material '" + *name + "'");
  }
  read_sizes(rd, p, out);
  read_shapes(rd, p, out);
  if (!out.sizes.empty()) {
    out.r_lo = out.sizes[0].r_lo;
    out.r_hi = out.sizes[0].r_hi;
    for (const SizeFraction& f : out.sizes) {
      out.r_lo = std::min(out.r_lo, f.r_lo);
      out.r_hi = std::max(out.r_hi, f.r_hi);
    }
  }
  if (p.contains("count") && p.contains("fill_height")) rd.error("/particles", "give either 'count' or 'fill_height' [m], not both");
  if (p.contains("count")) out.count = int(rd.in_range(p, "/particles", "count", 1.0, 1e9, false, false, 1));
  if (p.contains("fill_height")) out.fill_height = rd.positive(p, "/particles", "fill_height", 0.01);
}

// "compact": {"bulk_density", "speed", "max_pressure", "lid_material"}; `bed_material` is the
// particles' (< 0 when unknown).
void read_compaction(JsonReader& rd, const json& c, const MaterialTable& materials, int bed_material, CompactionSpec& k) {
  rd.known_keys(c, "/compact", {"bulk_density", "speed", "max_pressure", "lid_material"});
  k.bulk_density = rd.positive(c, "/compact", "bulk_density", 0.0);
  k.speed = rd.positive(c, "/compact", "speed", k.speed);
  k.max_pressure = rd.positive(c, "/compact", "max_pressure", k.max_pressure);
  if (const auto name = rd.string(c, "/compact", "lid_material", "")) {
    if (!name->empty()) {
      k.lid_material = materials.find(*name);
      if (k.lid_material < 0) rd.error("/compact/lid_material", "unknown material '" + *name + "'");
    }
  }
  if (!c.contains("bulk_density")) rd.error("/compact", "expected 'bulk_density' [kg/m^3], the target of the lid");
  const int lid = k.lid_material >= 0 ? k.lid_material : bed_material;
  if (k.lid_material >= 0 && bed_material >= 0 && !materials.has_interaction(bed_material, lid))
    rd.error("/compact/lid_material", "no interaction between '" + materials.material(bed_material).name + "' and '" +
                                         materials.material(lid).name + "'; add one to /interactions");
}

// "cache": false, or {"dir": path}.
void read_cache(JsonReader& rd, const json& c, std::string& cache_dir) {
  if (c.is_boolean()) {
    if (!c.get<bool>()) cache_dir.clear();
  } else if (c.is_object()) {
    rd.known_keys(c, "/cache", {"dir"});
    cache_dir = rd.string(c, "/cache", "dir", cache_dir).value_or(cache_dir);
  } else {
    rd.error("/cache", "expected false or {\"dir\": path}, got " + c.dump());
  }
}

}  // namespace

BedSpec read_bed_spec(JsonReader& rd, const json& root, const MaterialTable& materials) {
  BedSpec spec;
  spec.source_file = rd.file();
  if (const json* p = rd.member(root, "", "particles", json::value_t::object, true))
    read_bed_particles(rd, *p, materials, spec.particles);
  spec.seed = std::uint64_t(rd.in_range(root, "", "seed", 0.0, 9.0e15, false, false, 1.0));
  if (const json* s = rd.member(root, "", "settle", json::value_t::object, false)) {
    rd.known_keys(*s, "/settle", {"ke_fraction", "max_time", "check_every"});
    spec.settle.ke_fraction = rd.positive(*s, "/settle", "ke_fraction", spec.settle.ke_fraction);
    spec.settle.max_time = rd.positive(*s, "/settle", "max_time", spec.settle.max_time);
    spec.settle.check_every = rd.positive(*s, "/settle", "check_every", spec.settle.check_every);
  }
  if (const json* c = rd.member(root, "", "compact", json::value_t::object, false))
    read_compaction(rd, *c, materials, spec.particles.material, spec.compaction);
  if (root.contains("cache")) read_cache(rd, root["cache"], spec.cache_dir);
  return spec;
}

}  // namespace demcal
