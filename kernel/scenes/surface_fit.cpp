#include "kernel/scenes/surface_fit.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>

namespace demcal {

namespace {

// Indices of the points no other point stands above by more than `shadow` within a horizontal distance
// `shadow` (half a particle diameter): the ones seen from above. A particle under another within half a
// diameter horizontally is at least 0.87 diameters below it if they touch, while a neighbour on a flank
// of up to 45 degrees that near is at most half a diameter higher: the margin tells buried from surface.
// A 2D hash of cells `shadow` wide, so each point looks at 3 x 3 cells.
std::vector<int> points_seen_from_above(const std::vector<Vec3>& points, double shadow) {
  const auto cell = [&](double x) { return std::int64_t(std::floor(x / shadow)); };
  const auto key = [](std::int64_t ix, std::int64_t iy) { return (ix << 32) ^ (iy & 0xFFFFFFFF); };
  std::unordered_map<std::int64_t, std::vector<int>> grid;
  for (int k = 0; k < int(points.size()); ++k) grid[key(cell(points[k].x()), cell(points[k].y()))].push_back(k);
  std::vector<int> seen;
  const double s2 = shadow * shadow;
  for (int k = 0; k < int(points.size()); ++k) {
    const Vec3& p = points[k];
    const std::int64_t ix = cell(p.x()), iy = cell(p.y());
    bool covered = false;
    for (std::int64_t dy = -1; dy <= 1 && !covered; ++dy)
      for (std::int64_t dx = -1; dx <= 1 && !covered; ++dx) {
        const auto it = grid.find(key(ix + dx, iy + dy));
        if (it == grid.end()) continue;
        for (int q : it->second) {
          const Vec3& o = points[q];
          if (o.z() <= p.z() + shadow) continue;
          const double hx = o.x() - p.x(), hy = o.y() - p.y();
          if (hx * hx + hy * hy < s2) {
            covered = true;
            break;
          }
        }
      }
    if (!covered) seen.push_back(k);
  }
  return seen;
}

}  // namespace

SurfaceFit fit_heap_surface(const std::vector<Vec3>& all_points, const SurfaceFitOptions& o) {
  SurfaceFit fit;
  if (all_points.empty() || !(o.bin_width > 0.0) || o.sectors < 1) return fit;
  std::vector<Vec3> points;
  for (int k : points_seen_from_above(all_points, 0.5 * o.bin_width)) points.push_back(all_points[k]);
  const int n_s = o.sectors;
  std::vector<double> radius(points.size());
  std::vector<int> sector(points.size());
  double r_max = 0.0;
  for (size_t k = 0; k < points.size(); ++k) {
    const double dx = points[k].x() - o.axis_point.x(), dy = points[k].y() - o.axis_point.y();
    radius[k] = std::hypot(dx, dy);
    double a = std::atan2(dy, dx);
    if (a < 0.0) a += 2.0 * M_PI;
    sector[k] = std::min(n_s - 1, int(a / (2.0 * M_PI) * n_s));
    r_max = std::max(r_max, radius[k]);
    fit.heap_height = std::max(fit.heap_height, points[k].z() - o.base_z);
  }
  fit.surface_points = int(points.size());
  // Heap radius from the azimuth-mean profile of the highest surface point per (radial bin, sector),
  // empty bins counting as bare base: the outermost bin above the toe height and the next one out,
  // each at the mean radius of its highest points, interpolated linearly to where the profile crosses
  // the toe height, so the radius moves with the heap rather than in whole bins.
  const int n_r = std::max(1, int(std::floor(r_max / o.bin_width)) + 2);
  const double none = -std::numeric_limits<double>::infinity();
  std::vector<double> top_z(size_t(n_r) * n_s, none), top_r(size_t(n_r) * n_s, 0.0);
  for (size_t k = 0; k < points.size(); ++k) {
    const size_t b = size_t(std::min(n_r - 1, int(radius[k] / o.bin_width))) * n_s + sector[k];
    if (points[k].z() > top_z[b]) {
      top_z[b] = points[k].z();
      top_r[b] = radius[k];
    }
  }
  std::vector<double> mean_h(n_r, 0.0), mean_r(n_r, 0.0);
  for (int ir = 0; ir < n_r; ++ir) {
    int filled = 0;
    for (int is = 0; is < n_s; ++is) {
      const size_t b = size_t(ir) * n_s + is;
      if (top_z[b] == none) continue;
      mean_h[ir] += std::max(0.0, top_z[b] - o.base_z) / n_s;
      mean_r[ir] += top_r[b];
      ++filled;
    }
    mean_r[ir] = filled > 0 ? mean_r[ir] / filled : (ir + 0.5) * o.bin_width;
  }
  int outer = -1;
  for (int ir = 0; ir < n_r; ++ir)
    if (mean_h[ir] > o.toe_height) outer = ir;
  if (outer < 0) return fit;
  if (outer + 1 < n_r) {
    const double h1 = mean_h[outer], h2 = mean_h[outer + 1], r1 = mean_r[outer], r2 = mean_r[outer + 1];
    fit.heap_radius = r1 + (r2 - r1) * (h1 - o.toe_height) / (h1 - h2);
  } else {
    fit.heap_radius = mean_r[outer];
  }
  // One least-squares line z(r) per sector through the surface points in the band.
  const double lo = o.band_lo * fit.heap_radius, hi = o.band_hi * fit.heap_radius;
  std::vector<double> n(n_s, 0), sr(n_s, 0), sz(n_s, 0), srr(n_s, 0), srz(n_s, 0);
  for (size_t k = 0; k < points.size(); ++k) {
    if (radius[k] < lo || radius[k] > hi) continue;
    const int is = sector[k];
    const double r = radius[k] - lo, z = points[k].z() - o.base_z;  // shifted: better conditioned sums
    n[is] += 1;
    sr[is] += r;
    sz[is] += z;
    srr[is] += r * r;
    srz[is] += r * z;
  }
  for (int is = 0; is < n_s; ++is) {
    const double denom = n[is] * srr[is] - sr[is] * sr[is];
    if (n[is] < o.min_points_per_sector || denom <= 0.0) continue;
    const double slope = (n[is] * srz[is] - sr[is] * sz[is]) / denom;
    fit.sector_angles_deg.push_back(std::atan(-slope) * 180.0 / M_PI);
  }
  fit.sectors_fitted = int(fit.sector_angles_deg.size());
  if (fit.sectors_fitted == 0) return fit;
  double mean = 0.0;
  for (double a : fit.sector_angles_deg) mean += a;
  mean /= fit.sectors_fitted;
  double var = 0.0;
  for (double a : fit.sector_angles_deg) var += (a - mean) * (a - mean);
  fit.angle_deg = mean;
  fit.angle_std_deg = fit.sectors_fitted > 1 ? std::sqrt(var / (fit.sectors_fitted - 1)) : 0.0;
  fit.ok = true;
  return fit;
}

}  // namespace demcal
