#include "kernel/scenes/shear_curve.hpp"

#include <algorithm>
#include <cmath>

namespace demcal {

ShearCurveResult analyse_shear_curve(const std::vector<ShearSample>& c, int smooth, double residual_from,
                                     double slope_span) {
  ShearCurveResult r;
  const int n = int(c.size());
  if (n == 0) return r;
  const int half = std::max(0, smooth / 2);
  int peak = -1;
  double best = 0.0;
  for (int i = 0; i < n; ++i) {
    const int lo = std::max(0, i - half), hi = std::min(n - 1, i + half);
    double tau = 0.0, sigma = 0.0;
    for (int k = lo; k <= hi; ++k) {
      tau += c[k].tau;
      sigma += c[k].sigma;
    }
    tau /= hi - lo + 1;
    sigma /= hi - lo + 1;
    if (peak < 0 || tau > best) {
      best = tau;
      peak = i;
      r.sigma_peak = sigma;
    }
  }
  r.tau_peak = best;
  r.displacement_at_peak = c[peak].displacement;
  for (const ShearSample& s : c)
    if (s.displacement >= residual_from) {
      r.tau_residual += s.tau;
      r.sigma_residual += s.sigma;
      ++r.residual_samples;
    }
  if (r.residual_samples == 0) return r;
  r.tau_residual /= r.residual_samples;
  r.sigma_residual /= r.residual_samples;
  const double z0 = c.front().lid_height;
  r.dilation_at_peak = c[peak].lid_height - z0;
  r.dilation_final = c.back().lid_height - z0;
  double su = 0.0, sz = 0.0, m = 0.0;
  for (const ShearSample& s : c)
    if (std::abs(s.displacement - r.displacement_at_peak) <= 0.5 * slope_span) {
      su += s.displacement;
      sz += s.lid_height;
      ++m;
    }
  if (m >= 2) {
    su /= m;
    sz /= m;
    double suu = 0.0, suz = 0.0;
    for (const ShearSample& s : c)
      if (std::abs(s.displacement - r.displacement_at_peak) <= 0.5 * slope_span) {
        suu += (s.displacement - su) * (s.displacement - su);
        suz += (s.displacement - su) * (s.lid_height - sz);
      }
    if (suu > 0.0) r.dilation_angle_at_peak_deg = std::atan(suz / suu) * 180.0 / M_PI;
  }
  r.valid = true;
  return r;
}

}  // namespace demcal
