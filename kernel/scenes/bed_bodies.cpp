#include "kernel/scenes/bed_bodies.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <unordered_map>

#include "kernel/geometry/mesh_contacts.hpp"

#include "kernel/common/input_error.hpp"
#include "kernel/scenes/particle_budget.hpp"

namespace demcal {

namespace {

// Mean of r^3 for r uniform in [lo, hi].
double mean_r3(double lo, double hi) {
  return hi > lo ? (std::pow(hi, 4) - std::pow(lo, 4)) / (4.0 * (hi - lo)) : lo * lo * lo;
}

// Number probabilities of the size fractions: mass fraction / mean body volume, normalised. The shape
// mix is drawn independently of size, so its mean unit volume cancels.
std::vector<double> size_probabilities(const BedParticles& p) {
  std::vector<double> w;
  double sum = 0.0;
  for (const SizeFraction& f : p.size_list()) {
    w.push_back(f.mass_fraction / mean_r3(f.r_lo, f.r_hi));
    sum += w.back();
  }
  for (double& x : w) x /= sum;
  return w;
}

std::vector<double> shape_probabilities(const BedParticles& p) {
  std::vector<double> w;
  double sum = 0.0;
  for (const ShapeFraction& f : p.shape_list()) sum += f.fraction;
  for (const ShapeFraction& f : p.shape_list()) w.push_back(f.fraction / sum);
  return w;
}

// Index drawn from cumulative probabilities with one uniform number.
int pick(const std::vector<double>& probabilities, double u) {
  double acc = 0.0;
  for (size_t k = 0; k + 1 < probabilities.size(); ++k) {
    acc += probabilities[k];
    if (u < acc) return int(k);
  }
  return int(probabilities.size()) - 1;
}

ClumpShape scaled(const ClumpShape& unit, double r) {
  ClumpShape s = unit;
  for (Vec3& c : s.centres) c *= r;
  for (double& x : s.radii) x *= r;
  return s;
}

MassProperties scaled(const MassProperties& unit, double r) {
  MassProperties m = unit;
  m.volume *= r * r * r;
  m.centroid *= r;
  m.inertia *= std::pow(r, 5);
  return m;
}

}  // namespace

std::vector<BodyTemplate> body_templates(const BedParticles& p) {
  std::vector<BodyTemplate> out;
  for (const ShapeFraction& f : p.shape_list()) {
    BodyTemplate t;
    if (f.shape != "sphere") {
      t.sphere = false;
      t.unit = clump_template(f.shape, 1.0);
      t.unit_mass = mass_properties(t.unit);
      t.axes = principal_axes(t.unit_mass);
      t.unit_volume = t.unit_mass.volume;
      t.unit_bounding_radius = 0.0;
      for (size_t m = 0; m < t.unit.centres.size(); ++m)
        t.unit_bounding_radius =
            std::max(t.unit_bounding_radius, (t.unit.centres[m] - t.unit_mass.centroid).norm() + t.unit.radii[m]);
    }
    out.push_back(std::move(t));
  }
  return out;
}

double mean_body_volume(const BedParticles& p, const std::vector<BodyTemplate>& templates) {
  const std::vector<double> ps = size_probabilities(p), pt = shape_probabilities(p);
  double r3 = 0.0, unit = 0.0;
  const std::vector<SizeFraction> sizes = p.size_list();
  for (size_t k = 0; k < sizes.size(); ++k) r3 += ps[k] * mean_r3(sizes[k].r_lo, sizes[k].r_hi);
  for (size_t k = 0; k < templates.size(); ++k) unit += pt[k] * templates[k].unit_volume;
  return unit * r3;
}

namespace {

// True when a sphere of radius `extent` at `c` overlaps any of `walls` at their t = 0 pose.
bool touches_a_wall(const std::vector<WallState>& walls, const Vec3& c, double extent) {
  std::vector<int> triangles;
  std::vector<geometry::MeshContact> scratch;
  std::vector<WallContactPoint> contacts;
  for (const WallState& ws : walls) {
    const WallPose pose = ws.wall.pose_at(0.0);
    if (!wall_within_reach(ws.wall, pose, c, extent, 0.0)) continue;
    triangles.clear();
    if (ws.wall.kind == WallKind::Mesh) mesh_candidates(ws.wall, pose, c, extent, 0.0, triangles);
    contacts.clear();
    wall_contacts(ws.wall, pose, c, extent, triangles.data(), int(triangles.size()), scratch, contacts);
    if (!contacts.empty()) return true;
  }
  return false;
}

}  // namespace

std::vector<BedBody> insert_bodies(const BedSpec& spec, const std::vector<BodyTemplate>& templates,
                                   const std::vector<WallState>& obstacles) {
  const BedParticles& p = spec.particles;
  const BedRegion& g = spec.region;
  int n = p.count;
  double spheres_per_body = 1.0;
  for (const BodyTemplate& t : templates) spheres_per_body = std::max(spheres_per_body, double(t.unit.radii.size()));
  if (n <= 0) {
    constexpr double packing = 0.6;  // random packing of settled frictional spheres, for sizing only
    const double bodies = packing * g.footprint_area() * p.fill_height / mean_body_volume(p, templates);
    n = int(std::max<std::int64_t>(1, spheres_within_budget(bodies * spheres_per_body, spec.source_file, "/particles") /
                                          std::int64_t(spheres_per_body)));
  } else {
    spheres_within_budget(double(n) * spheres_per_body, spec.source_file, "/particles/count");
  }
  double bounding = 0.0;
  for (const BodyTemplate& t : templates) bounding = std::max(bounding, t.unit_bounding_radius);
  bounding *= p.r_hi;
  const double cell = 2.0 * bounding * 1.05;
  const int nx = int((g.hi.x() - g.lo.x()) / cell), ny = int((g.hi.y() - g.lo.y()) / cell);
  if (nx < 1 || ny < 1) throw InputError("bed region is narrower than one particle cell (" + std::to_string(cell) + " m)");
  const double x0 = g.lo.x() + 0.5 * (g.hi.x() - g.lo.x() - nx * cell);
  const double y0 = g.lo.y() + 0.5 * (g.hi.y() - g.lo.y() - ny * cell);
  const std::vector<double> ps = size_probabilities(p), pt = shape_probabilities(p);
  const std::vector<SizeFraction> sizes = p.size_list();
  std::mt19937_64 rng(spec.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  // Cells are used in lattice order. A body at most half the cell's size does not take a cell of its
  // own: it goes into the next free sub-cell of a cell split k x k x k for bodies of its size, so a
  // 1:5 mix is poured as densely as either size alone (and so from a low height) while small and
  // large bodies stay mixed at the scale of one cell.
  constexpr int kMaxSplit = 6;
  int next_cell = 0;
  std::vector<int> open_cell(kMaxSplit + 1, -1), open_used(kMaxSplit + 1, 0);
  const auto cell_corner = [&](int c) {
    return Vec3(x0 + (c % nx) * cell, y0 + ((c / nx) % ny) * cell, g.lo.z() + (c / (nx * ny)) * cell);
  };
  // Draw order per body: [fraction], radius, [shape], [orientation], centre jitter. The optional draws
  // are made only for mixes and clumps, so a plain sphere bed is the same for a given seed as ever.
  std::vector<BedBody> out;
  std::int64_t misses = 0;
  const std::int64_t max_misses = 3LL * nx * ny * kMaxSplit * kMaxSplit * kMaxSplit + 1000;
  while (int(out.size()) < n) {
    const SizeFraction& f = sizes[sizes.size() > 1 ? pick(ps, unit(rng)) : 0];
    BedBody b;
    b.radius = f.r_lo + (f.r_hi - f.r_lo) * unit(rng);
    const int shape = templates.size() > 1 ? pick(pt, unit(rng)) : 0;
    const BodyTemplate& t = templates[shape];
    if (!t.sphere) {
      b.shape = shape;
      // Uniform random rotation (Shoemake 1992).
      const double u1 = unit(rng), u2 = 2.0 * M_PI * unit(rng), u3 = 2.0 * M_PI * unit(rng);
      b.orientation = Eigen::Quaterniond(std::sqrt(u1) * std::cos(u3), std::sqrt(1.0 - u1) * std::sin(u2),
                                         std::sqrt(1.0 - u1) * std::cos(u2), std::sqrt(u1) * std::sin(u3));
    }
    const double extent = t.unit_bounding_radius * b.radius;
    const int k = std::clamp(int(cell / (2.0 * 1.05 * extent)), 1, kMaxSplit);
    Vec3 slot_centre;
    double slot = cell;
    if (k == 1) {
      slot_centre = cell_corner(next_cell++) + Vec3::Constant(0.5 * cell);
    } else {
      if (open_cell[k] < 0 || open_used[k] == k * k * k) {
        open_cell[k] = next_cell++;
        open_used[k] = 0;
      }
      const int u = open_used[k]++;
      slot = cell / k;
      slot_centre = cell_corner(open_cell[k]) + slot * Vec3(u % k + 0.5, (u / k) % k + 0.5, u / (k * k) + 0.5);
    }
    const double play = 0.5 * slot - extent;  // the centre may move this far within its slot
    b.position = slot_centre + play * Vec3(2.0 * unit(rng) - 1.0, 2.0 * unit(rng) - 1.0, 2.0 * unit(rng) - 1.0);
    const bool outside_clip = g.clip_radius > 0.0 && std::hypot(b.position.x() - g.clip_axis.x(),
                                                                b.position.y() - g.clip_axis.y()) > g.clip_radius - 1.02 * extent;
    if (outside_clip || touches_a_wall(obstacles, b.position, extent)) {
      if (++misses > max_misses) throw InputError("bed region holds no particle cell clear of the walls");
      continue;
    }
    misses = 0;
    out.push_back(b);
  }
  return out;
}

double body_top(const BedBody& b, const std::vector<BodyTemplate>& templates) {
  const double extent = b.shape < 0 ? b.radius : templates[b.shape].unit_bounding_radius * b.radius;
  return b.position.z() + extent;
}

System with_bodies(const System& base, const BedSpec& spec, const std::vector<BodyTemplate>& templates,
                   const std::vector<BedBody>& bodies) {
  System s = base;
  const int mat = spec.particles.material;
  const double density = s.materials.material(mat).density;
  for (const BedBody& b : bodies) {
    if (b.shape < 0) {
      s.particles.add_sphere(b.position, Vec3::Zero(), Vec3::Zero(), b.radius, density, mat, false);
      continue;
    }
    const BodyTemplate& t = templates[b.shape];
    add_clump(s.clumps, s.particles, scaled(t.unit, b.radius), scaled(t.unit_mass, b.radius), t.axes, b.position,
              b.orientation, Vec3::Zero(), Vec3::Zero(), density, mat);
  }
  return s;
}

void read_back_bodies(const System& s, int first_mobile, int first_clump, const std::vector<BodyTemplate>& templates,
                      std::vector<BedBody>& bodies) {
  const ParticleStore& P = s.particles;
  std::unordered_map<int, int> index_of_id;
  for (int k = 0; k < P.size(); ++k)
    if (P.id[k] >= first_mobile) index_of_id[P.id[k]] = k;
  int id = first_mobile, clump = first_clump;
  for (BedBody& b : bodies) {
    if (b.shape < 0) {
      const int k = index_of_id.at(id++);
      b.position = P.position.col(k);
      continue;
    }
    // add_clump stores orientation * axes as the principal orientation; undo the axes.
    b.position = s.clumps.position[clump];
    b.orientation = (s.clumps.orientation[clump] * Eigen::Quaterniond(templates[b.shape].axes).conjugate()).normalized();
    id += int(templates[b.shape].unit.centres.size());
    ++clump;
  }
}

}  // namespace demcal
