#include "kernel/scenes/mohr_coulomb_fit.hpp"

#include <cmath>

namespace demcal {

MohrCoulombLine fit_mohr_coulomb(const std::vector<StressPoint>& points) {
  MohrCoulombLine line;
  line.points = int(points.size());
  if (points.empty()) return line;
  if (points.size() == 1) {
    if (!(points[0].sigma > 0.0)) return line;
    line.valid = true;
    line.phi_deg = std::atan(points[0].tau / points[0].sigma) * 180.0 / M_PI;
    line.r_squared = 1.0;
    return line;
  }
  const double n = double(points.size());
  double ms = 0.0, mt = 0.0;
  for (const StressPoint& p : points) {
    ms += p.sigma;
    mt += p.tau;
  }
  ms /= n;
  mt /= n;
  double sss = 0.0, sst = 0.0, stt = 0.0;
  for (const StressPoint& p : points) {
    sss += (p.sigma - ms) * (p.sigma - ms);
    sst += (p.sigma - ms) * (p.tau - mt);
    stt += (p.tau - mt) * (p.tau - mt);
  }
  // Equal normal stresses leave the slope undefined; relative to their size, not absolute, because
  // stresses are in pascals.
  if (!(sss > 1e-24 * ms * ms)) return line;
  const double slope = sst / sss;
  line.valid = true;
  line.cohesion = mt - slope * ms;
  line.phi_deg = std::atan(slope) * 180.0 / M_PI;
  double residual = 0.0;
  for (const StressPoint& p : points) {
    const double e = p.tau - (line.cohesion + slope * p.sigma);
    residual += e * e;
  }
  line.r_squared = stt > 0.0 ? 1.0 - residual / stt : 1.0;
  return line;
}

}  // namespace demcal
