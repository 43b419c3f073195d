#include "kernel/scenes/surface_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace demcal {

SurfaceFit fit_heap_surface(const std::vector<Vec3>& points, const SurfaceFitOptions& o) {
  SurfaceFit fit;
  if (points.empty() || !(o.bin_width > 0.0) || o.sectors < 1) return fit;
  double r_max = 0.0;
  for (const Vec3& p : points) r_max = std::max(r_max, std::hypot(p.x() - o.axis_point.x(), p.y() - o.axis_point.y()));
  const int n_r = std::max(1, int(std::floor(r_max / o.bin_width)) + 1);
  const int n_s = o.sectors;
  // Highest point of each (radial, sector) bin; index b = ir * n_s + is.
  const double none = -std::numeric_limits<double>::infinity();
  std::vector<double> top_z(size_t(n_r) * n_s, none), top_r(size_t(n_r) * n_s, 0.0);
  for (const Vec3& p : points) {
    const double dx = p.x() - o.axis_point.x(), dy = p.y() - o.axis_point.y();
    const double r = std::hypot(dx, dy);
    const int ir = std::min(n_r - 1, int(r / o.bin_width));
    double a = std::atan2(dy, dx);
    if (a < 0.0) a += 2.0 * M_PI;
    const int is = std::min(n_s - 1, int(a / (2.0 * M_PI) * n_s));
    const size_t b = size_t(ir) * n_s + is;
    if (p.z() > top_z[b]) {
      top_z[b] = p.z();
      top_r[b] = r;
    }
    fit.heap_height = std::max(fit.heap_height, p.z() - o.base_z);
  }
  // Heap radius from the azimuth-mean profile (empty bins count as bare base).
  for (int ir = 0; ir < n_r; ++ir) {
    double sum = 0.0;
    for (int is = 0; is < n_s; ++is) {
      const double z = top_z[size_t(ir) * n_s + is];
      sum += z == none ? 0.0 : std::max(0.0, z - o.base_z);
    }
    if (sum / n_s > o.toe_height) fit.heap_radius = (ir + 1) * o.bin_width;
  }
  if (fit.heap_radius <= 0.0) return fit;
  const double lo = o.band_lo * fit.heap_radius, hi = o.band_hi * fit.heap_radius;
  for (int is = 0; is < n_s; ++is) {
    double n = 0, sr = 0, sz = 0, srr = 0, srz = 0;
    for (int ir = 0; ir < n_r; ++ir) {
      const size_t b = size_t(ir) * n_s + is;
      if (top_z[b] == none || top_r[b] < lo || top_r[b] > hi) continue;
      n += 1;
      sr += top_r[b];
      sz += top_z[b];
      srr += top_r[b] * top_r[b];
      srz += top_r[b] * top_z[b];
    }
    const double denom = n * srr - sr * sr;
    if (n < o.min_bins_per_sector || denom <= 0.0) continue;
    const double slope = (n * srz - sr * sz) / denom;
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
