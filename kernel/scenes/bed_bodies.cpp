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

// Random packing of settled frictional spheres: sizes the count for a fill height.
constexpr double kAssumedPacking = 0.6;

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

namespace {

// Bodies to insert: `count`, or enough for the fill height at the packing fraction assumed for sizing.
// Refused before anything is built when the spheres would not fit the memory budget.
int bodies_to_insert(const BedSpec& spec, const std::vector<BodyTemplate>& templates) {
  const BedParticles& p = spec.particles;
  double spheres_per_body = 1.0;
  for (const BodyTemplate& t : templates) spheres_per_body = std::max(spheres_per_body, double(t.unit.radii.size()));
  if (p.count > 0) {
    spheres_within_budget(double(p.count) * spheres_per_body, spec.source_file, "/particles/count");
    return p.count;
  }
  const double bodies = kAssumedPacking * spec.region.footprint_area() * p.fill_height / mean_body_volume(p, templates);
  spheres_within_budget(bodies * spheres_per_body, spec.source_file, "/particles");
  return std::max(1, int(std::lround(bodies)));
}

// Draws one body's size, shape and orientation. Draw order: [fraction], radius, [shape], [orientation];
// the optional draws are made only for mixes and clumps, so a plain sphere bed is the same for a given
// seed as ever.
class BodyDraw {
 public:
  BodyDraw(const BedParticles& p, const std::vector<BodyTemplate>& templates)
      : templates_(templates), sizes_(p.size_list()), ps_(size_probabilities(p)), pt_(shape_probabilities(p)) {}

  template <class Rng>
  BedBody next(Rng& rng) {
    const SizeFraction& f = sizes_[sizes_.size() > 1 ? pick(ps_, unit_(rng)) : 0];
    BedBody b;
    b.radius = f.r_lo + (f.r_hi - f.r_lo) * unit_(rng);
    const int shape = templates_.size() > 1 ? pick(pt_, unit_(rng)) : 0;
    if (!templates_[shape].sphere) {
      b.shape = shape;
      // Uniform random rotation (Shoemake 1992).
      const double u1 = unit_(rng), u2 = 2.0 * M_PI * unit_(rng), u3 = 2.0 * M_PI * unit_(rng);
      b.orientation = Eigen::Quaterniond(std::sqrt(u1) * std::cos(u3), std::sqrt(1.0 - u1) * std::sin(u2),
                                         std::sqrt(1.0 - u1) * std::cos(u2), std::sqrt(u1) * std::sin(u3));
    }
    return b;
  }
  double extent(const BedBody& b) const {
    return (b.shape < 0 ? 1.0 : templates_[b.shape].unit_bounding_radius) * b.radius;
  }

 private:
  const std::vector<BodyTemplate>& templates_;
  std::vector<SizeFraction> sizes_;
  std::vector<double> ps_, pt_;
  std::uniform_real_distribution<double> unit_{0.0, 1.0};
};

// Member spheres of a body at its position, in world coordinates.
void members_of(const BedBody& b, const std::vector<BodyTemplate>& templates, std::vector<Vec3>& centres,
                std::vector<double>& radii) {
  centres.clear();
  radii.clear();
  if (b.shape < 0) {
    centres.push_back(b.position);
    radii.push_back(b.radius);
    return;
  }
  const BodyTemplate& t = templates[b.shape];
  const Mat3 rot = b.orientation.toRotationMatrix();
  for (size_t m = 0; m < t.unit.centres.size(); ++m) {
    centres.push_back(b.position + rot * ((t.unit.centres[m] - t.unit_mass.centroid) * b.radius));
    radii.push_back(t.unit.radii[m] * b.radius);
  }
}

// Jittered lattice (sphere beds): see bed.hpp.
std::vector<BedBody> insert_on_lattice(const BedSpec& spec, const std::vector<BodyTemplate>& templates,
                                       const std::vector<WallState>& obstacles, int n) {
  const BedParticles& p = spec.particles;
  const BedRegion& g = spec.region;
  double bounding = 0.0;
  for (const BodyTemplate& t : templates) bounding = std::max(bounding, t.unit_bounding_radius);
  bounding *= p.r_hi;
  const double cell = 2.0 * bounding * 1.05;
  const int nx = int((g.hi.x() - g.lo.x()) / cell), ny = int((g.hi.y() - g.lo.y()) / cell);
  if (nx < 1 || ny < 1) throw InputError("bed region is narrower than one particle cell (" + std::to_string(cell) + " m)");
  const double x0 = g.lo.x() + 0.5 * (g.hi.x() - g.lo.x() - nx * cell);
  const double y0 = g.lo.y() + 0.5 * (g.hi.y() - g.lo.y() - ny * cell);
  std::mt19937_64 rng(spec.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  BodyDraw draw(p, templates);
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
  std::vector<BedBody> out;
  std::int64_t misses = 0;
  const std::int64_t max_misses = 3LL * nx * ny * kMaxSplit * kMaxSplit * kMaxSplit + 1000;
  while (int(out.size()) < n) {
    BedBody b = draw.next(rng);
    const double extent = draw.extent(b);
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

// Random sequential insertion (clump beds): see bed.hpp. Member spheres are kept in a hash grid of
// cells one largest member diameter (plus gap) wide, so a trial looks at 27 cells.
class MemberGrid {
 public:
  explicit MemberGrid(double cell) : cell_(cell) {}
  bool clear(const std::vector<Vec3>& centres, const std::vector<double>& radii, double gap) const {
    for (size_t m = 0; m < centres.size(); ++m) {
      const Vec3& c = centres[m];
      const int ix = index(c.x()), iy = index(c.y()), iz = index(c.z());
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const auto it = cells_.find(key(ix + dx, iy + dy, iz + dz));
            if (it == cells_.end()) continue;
            for (int k : it->second) {
              const double reach = gap * (radii[m] + radius_[k]);
              if ((centre_[k] - c).squaredNorm() < reach * reach) return false;
            }
          }
    }
    return true;
  }
  void add(const std::vector<Vec3>& centres, const std::vector<double>& radii) {
    for (size_t m = 0; m < centres.size(); ++m) {
      cells_[key(index(centres[m].x()), index(centres[m].y()), index(centres[m].z()))].push_back(int(centre_.size()));
      centre_.push_back(centres[m]);
      radius_.push_back(radii[m]);
    }
  }

 private:
  int index(double x) const { return int(std::floor(x / cell_)); }
  static std::int64_t key(int x, int y, int z) {
    return (std::int64_t(x & 0x1FFFFF) << 42) | (std::int64_t(y & 0x1FFFFF) << 21) | std::int64_t(z & 0x1FFFFF);
  }
  double cell_;
  std::unordered_map<std::int64_t, std::vector<int>> cells_;
  std::vector<Vec3> centre_;
  std::vector<double> radius_;
};

std::vector<BedBody> insert_sequentially(const BedSpec& spec, const std::vector<BodyTemplate>& templates,
                                         const std::vector<WallState>& obstacles, int n) {
  const BedParticles& p = spec.particles;
  const BedRegion& g = spec.region;
  constexpr double kGap = 1.05;          // members at least 5 % of their radius sum apart
  constexpr int kTriesPerBand = 40;      // failed trials before the band moves up
  double max_extent = 0.0;
  for (const BodyTemplate& t : templates) max_extent = std::max(max_extent, t.unit_bounding_radius * p.r_hi);
  const double band = 2.0 * kGap * max_extent;
  if (g.hi.x() - g.lo.x() < band || g.hi.y() - g.lo.y() < band)
    throw InputError("bed region is narrower than one particle cell (" + std::to_string(band) + " m)");
  std::mt19937_64 rng(spec.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  BodyDraw draw(p, templates);
  MemberGrid grid(2.0 * kGap * p.r_hi);
  std::vector<Vec3> centres;
  std::vector<double> radii;
  // A member is inside the region when its sphere is within the box's sides (and the clip) and above
  // the floor.
  const auto inside = [&](const Vec3& c, double r) {
    if (c.x() - r < g.lo.x() || c.x() + r > g.hi.x() || c.y() - r < g.lo.y() || c.y() + r > g.hi.y() ||
        c.z() - r < g.lo.z())
      return false;
    return !(g.clip_radius > 0.0 &&
             std::hypot(c.x() - g.clip_axis.x(), c.y() - g.clip_axis.y()) > g.clip_radius - 1.02 * r);
  };
  std::vector<BedBody> out;
  double band_lo = g.lo.z();
  int empty_bands = 0;
  while (int(out.size()) < n) {
    BedBody b = draw.next(rng);
    const double extent = draw.extent(b);
    for (int tries = 0;; ++tries) {
      if (tries == kTriesPerBand) {
        band_lo += 0.5 * band;
        tries = 0;
        if (++empty_bands > 1000) throw InputError("bed region holds no particle cell clear of the walls");
      }
      b.position = Vec3(g.lo.x() + (g.hi.x() - g.lo.x()) * unit(rng), g.lo.y() + (g.hi.y() - g.lo.y()) * unit(rng),
                        band_lo + band * unit(rng));
      members_of(b, templates, centres, radii);
      bool ok = true;
      for (size_t m = 0; m < centres.size() && ok; ++m) ok = inside(centres[m], radii[m]);
      if (!ok || !grid.clear(centres, radii, kGap) || touches_a_wall(obstacles, b.position, extent)) continue;
      grid.add(centres, radii);
      empty_bands = 0;
      break;
    }
    out.push_back(b);
  }
  return out;
}

}  // namespace

std::vector<BedBody> insert_bodies(const BedSpec& spec, const std::vector<BodyTemplate>& templates,
                                   const std::vector<WallState>& obstacles) {
  const int n = bodies_to_insert(spec, templates);
  if (spec.particles.has_clumps()) return insert_sequentially(spec, templates, obstacles, n);
  return insert_on_lattice(spec, templates, obstacles, n);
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
