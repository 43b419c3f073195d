#include "kernel/scenes/bed.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "kernel/common/input_error.hpp"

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

namespace {

json vec_json(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }

std::string hex16(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

// Mean volume of a sphere whose radius is uniform in [lo, hi]: 4/3 pi E[r^3].
double mean_sphere_volume(double lo, double hi) {
  const double r3 = hi > lo ? (std::pow(hi, 4) - std::pow(lo, 4)) / (4.0 * (hi - lo)) : lo * lo * lo;
  return 4.0 / 3.0 * M_PI * r3;
}

int target_count(const BedSpec& spec) {
  if (spec.particles.count > 0) return spec.particles.count;
  constexpr double packing = 0.6;  // random packing of settled frictional spheres, for sizing only
  const double v = mean_sphere_volume(spec.particles.r_lo, spec.particles.r_hi);
  return std::max(1, int(std::lround(packing * spec.region.footprint_area() * spec.particles.fill_height / v)));
}

// Jittered-lattice insertion (see bed.hpp). Returns centres and radii in insertion order.
void insert_spheres(const BedSpec& spec, std::vector<Vec3>& x, std::vector<double>& r) {
  const BedParticles& p = spec.particles;
  const BedRegion& g = spec.region;
  const int n = target_count(spec);
  const double cell = 2.0 * p.r_hi * 1.05;
  const int nx = int((g.hi.x() - g.lo.x()) / cell), ny = int((g.hi.y() - g.lo.y()) / cell);
  if (nx < 1 || ny < 1) throw InputError("bed region is narrower than one particle cell (" + std::to_string(cell) + " m)");
  const double x0 = g.lo.x() + 0.5 * (g.hi.x() - g.lo.x() - nx * cell);
  const double y0 = g.lo.y() + 0.5 * (g.hi.y() - g.lo.y() - ny * cell);
  std::mt19937_64 rng(spec.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int layers_without_room = 0;
  for (int iz = 0; int(x.size()) < n; ++iz) {
    const size_t before = x.size();
    for (int iy = 0; iy < ny && int(x.size()) < n; ++iy)
      for (int ix = 0; ix < nx && int(x.size()) < n; ++ix) {
        const double rad = p.r_lo + (p.r_hi - p.r_lo) * unit(rng);
        const double play = 0.5 * cell - rad;  // the centre may move this far within its cell
        const Vec3 c(x0 + (ix + 0.5) * cell + play * (2.0 * unit(rng) - 1.0),
                     y0 + (iy + 0.5) * cell + play * (2.0 * unit(rng) - 1.0),
                     g.lo.z() + (iz + 0.5) * cell + play * (2.0 * unit(rng) - 1.0));
        if (g.clip_radius > 0.0 && std::hypot(c.x() - g.clip_axis.x(), c.y() - g.clip_axis.y()) > g.clip_radius - 1.02 * rad)
          continue;
        x.push_back(c);
        r.push_back(rad);
      }
    if (x.size() == before && ++layers_without_room > 2) throw InputError("bed region holds no particle cell");
  }
}

// Potential energy above the floor and kinetic energy of the mobile spheres [J].
void energies(const System& s, int first_mobile, double floor_z, double& ke, double& pe) {
  const ParticleStore& P = s.particles;
  const double g = -s.settings.gravity.z();
  ke = pe = 0.0;
  for (int i = 0; i < P.size(); ++i) {
    if (P.id[i] < first_mobile || P.fixed[i]) continue;
    ke += 0.5 * P.mass[i] * P.velocity.col(i).squaredNorm() + 0.5 * P.inertia[i] * P.angular_velocity.col(i).squaredNorm();
    pe += P.mass[i] * g * (P.position(2, i) - floor_z);
  }
}

System with_spheres(const System& base, const BedSpec& spec, const std::vector<Vec3>& x, const std::vector<double>& r) {
  System s = base;
  const double density = s.materials.material(spec.particles.material).density;
  for (size_t k = 0; k < x.size(); ++k)
    s.particles.add_sphere(x[k], Vec3::Zero(), Vec3::Zero(), r[k], density, spec.particles.material, false);
  return s;
}

bool load_cache(const std::string& file, const std::string& key, std::vector<Vec3>& x, std::vector<double>& r) {
  std::ifstream in(file);
  if (!in) return false;
  std::string magic, version, word, stored_key;
  long n = -1;
  in >> magic >> version >> word >> stored_key >> word >> n;
  if (!in || magic != "demcal-bed" || version != "1" || stored_key != key || n < 0) return false;
  x.resize(n);
  r.resize(n);
  for (long k = 0; k < n; ++k) in >> x[k].x() >> x[k].y() >> x[k].z() >> r[k];
  return bool(in);
}

// Written to a temporary name and renamed, so concurrent trials never read half a file.
void store_cache(const std::string& file, const std::string& key, const std::vector<Vec3>& x, const std::vector<double>& r) {
  std::error_code ec;
  fs::create_directories(fs::path(file).parent_path(), ec);
  const std::string tmp = file + ".tmp" + std::to_string(std::chrono::steady_clock::now().time_since_epoch().count());
  {
    std::ofstream out(tmp);
    if (!out) return;  // a read-only cache folder only costs the reuse
    out.precision(17);
    out << "demcal-bed 1\nkey " << key << "\nparticles " << x.size() << '\n';
    for (size_t k = 0; k < x.size(); ++k) out << x[k].x() << ' ' << x[k].y() << ' ' << x[k].z() << ' ' << r[k] << '\n';
    if (!out) return;
  }
  fs::rename(tmp, file, ec);
  if (ec) fs::remove(tmp, ec);
}

}  // namespace

std::string bed_key(const System& base, const BedSpec& spec) {
  json f;
  f["format"] = 1;
  const MaterialTable& m = base.materials;
  for (int a = 0; a < m.size(); ++a) {
    const Material& mat = m.material(a);
    f["materials"].push_back({mat.name, mat.density, mat.young, mat.poisson});
    for (int b = a; b < m.size(); ++b) {
      if (!m.has_interaction(a, b)) continue;
      const Interaction& in = m.interaction(a, b);
      f["interactions"].push_back({a, b, in.restitution, in.friction, in.rolling_friction,
                                   in.normal_stiffness ? json(*in.normal_stiffness) : json(nullptr),
                                   in.tangential_stiffness_ratio});
    }
  }
  f["model"] = {int(base.model.normal), int(base.model.tangential), int(base.model.adhesion), int(base.model.rolling)};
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
  f["particles"] = {p.material, p.r_lo, p.r_hi, p.count, p.fill_height};
  const BedRegion& g = spec.region;
  f["region"] = {vec_json(g.lo), vec_json(g.hi), g.clip_radius, vec_json(g.clip_axis)};
  f["settle"] = {spec.settle.ke_fraction, spec.settle.max_time, spec.settle.check_every};
  f["seed"] = spec.seed;
  return hex16(fnv1a64(f.dump()));
}

double inserted_height(const BedSpec& spec) {
  std::vector<Vec3> x;
  std::vector<double> r;
  insert_spheres(spec, x, r);
  double top = spec.region.floor_z();
  for (size_t k = 0; k < x.size(); ++k) top = std::max(top, x[k].z() + r[k]);
  return top - spec.region.floor_z();
}

BedMetrics measure_bed(const System& s, int first_mobile, const BedRegion& region) {
  BedMetrics m;
  const ParticleStore& P = s.particles;
  double r_sum = 0.0, volume = 0.0, mass = 0.0;
  for (int i = 0; i < P.size(); ++i) {
    if (P.id[i] < first_mobile) continue;
    ++m.particles;
    r_sum += P.radius[i];
    volume += 4.0 / 3.0 * M_PI * std::pow(P.radius[i], 3);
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
  const auto start = std::chrono::steady_clock::now();
  Bed bed;
  bed.first_mobile = base.particles.size();
  bed.key = bed_key(base, spec);
  if (!spec.cache_dir.empty()) bed.cache_file = (fs::path(spec.cache_dir) / (bed.key + ".bed")).string();
  std::vector<Vec3> x;
  std::vector<double> r;
  if (!bed.cache_file.empty() && load_cache(bed.cache_file, bed.key, x, r)) {
    bed.from_cache = true;
    bed.settled = true;
  } else {
    x.clear();
    r.clear();
    insert_spheres(spec, x, r);
    const double top = [&] {
      double t = spec.region.floor_z();
      for (size_t k = 0; k < x.size(); ++k) t = std::max(t, x[k].z() + r[k]);
      return t;
    }();
    Simulation sim(with_spheres(base, spec, x, r));
    const double dt = sim.system().settings.time_step;
    const double g = std::max(1e-12, -base.settings.gravity.z());
    const double t_fall = std::sqrt(2.0 * (top - spec.region.floor_z()) / g);
    const std::int64_t check = std::max<std::int64_t>(1, std::llround(spec.settle.check_every / dt));
    const std::int64_t max_steps = std::llround(std::ceil(spec.settle.max_time / dt));
    while (sim.system().step < max_steps) {
      sim.run(std::min(check, max_steps - sim.system().step));
      if (!sim.status().stable) break;
      if (sim.system().time < t_fall) continue;
      double ke = 0.0, pe = 0.0;
      energies(sim.system(), bed.first_mobile, spec.region.floor_z(), ke, pe);
      if (ke < spec.settle.ke_fraction * pe) {
        bed.settled = true;
        break;
      }
    }
    bed.status = sim.status();
    bed.settle_time = sim.system().time;
    bed.settle_steps = sim.system().step;
    if (!bed.status.stable) {
      bed.system = base;
      bed.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      return bed;
    }
    const ParticleStore& P = sim.system().particles;
    for (int k = 0; k < P.size(); ++k) {
      const int id = P.id[k];
      if (id < bed.first_mobile) continue;
      x[id - bed.first_mobile] = P.position.col(k);
      r[id - bed.first_mobile] = P.radius[k];
    }
    if (bed.settled && !bed.cache_file.empty()) store_cache(bed.cache_file, bed.key, x, r);
  }
  bed.system = with_spheres(base, spec, x, r);
  bed.metrics = measure_bed(bed.system, bed.first_mobile, spec.region);
  bed.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return bed;
}

BedSpec read_bed_spec(JsonReader& rd, const json& root, const MaterialTable& materials) {
  BedSpec spec;
  if (const json* p = rd.member(root, "", "particles", json::value_t::object, true)) {
    rd.known_keys(*p, "/particles", {"material", "radius", "radius_range", "count", "fill_height"});
    if (!p->contains("material") && materials.size() == 1) {
      spec.particles.material = 0;
    } else if (const auto name = rd.string(*p, "/particles", "material")) {
      spec.particles.material = materials.find(*name);
      if (spec.particles.material < 0) rd.error("/particles/material", "unknown material '" + *name + "'");
    }
    if (p->contains("radius") == p->contains("radius_range")) {
      rd.error("/particles", "give either 'radius' [m] or 'radius_range' [lo, hi] [m]");
    } else if (p->contains("radius")) {
      spec.particles.r_lo = spec.particles.r_hi = rd.positive(*p, "/particles", "radius", 0.001);
    } else {
      const json& rr = (*p)["radius_range"];
      if (!rr.is_array() || rr.size() != 2 || !rr[0].is_number() || !rr[1].is_number() || !(rr[0].get<double>() > 0.0) ||
          rr[1].get<double>() < rr[0].get<double>())
        rd.error("/particles/radius_range", "expected [lo, hi] with 0 < lo <= hi [m], got " + rr.dump());
      else {
        spec.particles.r_lo = rr[0].get<double>();
        spec.particles.r_hi = rr[1].get<double>();
      }
    }
    if (p->contains("count") && p->contains("fill_height"))
      rd.error("/particles", "give either 'count' or 'fill_height' [m], not both");
    if (p->contains("count")) spec.particles.count = int(rd.positive(*p, "/particles", "count", 1));
    if (p->contains("fill_height")) spec.particles.fill_height = rd.positive(*p, "/particles", "fill_height", 0.01);
  }
  spec.seed = std::uint64_t(rd.in_range(root, "", "seed", 0.0, 9.0e15, false, false, 1.0));
  if (const json* s = rd.member(root, "", "settle", json::value_t::object, false)) {
    rd.known_keys(*s, "/settle", {"ke_fraction", "max_time", "check_every"});
    spec.settle.ke_fraction = rd.positive(*s, "/settle", "ke_fraction", spec.settle.ke_fraction);
    spec.settle.max_time = rd.positive(*s, "/settle", "max_time", spec.settle.max_time);
    spec.settle.check_every = rd.positive(*s, "/settle", "check_every", spec.settle.check_every);
  }
  if (root.contains("cache")) {
    const json& c = root["cache"];
    if (c.is_boolean()) {
      if (!c.get<bool>()) spec.cache_dir.clear();
    } else if (c.is_object()) {
      rd.known_keys(c, "/cache", {"dir"});
      spec.cache_dir = rd.string(c, "/cache", "dir", spec.cache_dir).value_or(spec.cache_dir);
    } else {
      rd.error("/cache", "expected false or {\"dir\": path}, got " + c.dump());
    }
  }
  return spec;
}

}  // namespace demcal
