#include "kernel/contact/normal/hertz_damping.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <map>
#include <mutex>
#include <stdexcept>

namespace demcal::contact::normal {

double hertz_restitution(double c, bool force_may_pull) {
  // State (s, u = s'). Step 1e-4 of a dimensionless contact lasting ~3.2: error far below 1e-6.
  const double h = 1e-4;
  const double k = c * std::sqrt(1.5);
  auto accel = [k, force_may_pull](double s, double u) {
    const double sp = s > 0.0 ? s : 0.0;
    const double pull = -sp * std::sqrt(sp) - k * std::sqrt(std::sqrt(sp)) * u;
    return force_may_pull ? pull : std::min(pull, 0.0);
  };
  double s = 0.0, u = 1.0;
  for (int step = 0; step < 10'000'000; ++step) {
    const double k1s = u, k1u = accel(s, u);
    const double k2s = u + 0.5 * h * k1u, k2u = accel(s + 0.5 * h * k1s, u + 0.5 * h * k1u);
    const double k3s = u + 0.5 * h * k2u, k3u = accel(s + 0.5 * h * k2s, u + 0.5 * h * k2u);
    const double k4s = u + h * k3u, k4u = accel(s + h * k3s, u + h * k3u);
    const double s_next = s + h / 6.0 * (k1s + 2 * k2s + 2 * k3s + k4s);
    const double u_next = u + h / 6.0 * (k1u + 2 * k2u + 2 * k3u + k4u);
    if (s_next <= 0.0 && step > 0) {
      // Linear interpolation of u to the crossing s = 0.
      const double f = s / (s - s_next);
      return -(u + f * (u_next - u));
    }
    s = s_next;
    u = u_next;
    if (u >= 0.0 && s < 1e-12 && step > 10) return 0.0;  // fully absorbed: never leaves
  }
  return 0.0;
}

double tsuji_damping_coefficient(double e) {
  if (!(e > 0.0 && e <= 1.0)) throw std::invalid_argument("restitution must be in (0, 1]");
  const double l = std::log(e);
  return 2.0 * std::sqrt(5.0 / 6.0) * -l / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
}

double hertz_damping_coefficient(double e) {
  if (!(e > 0.0 && e <= 1.0)) throw std::invalid_argument("restitution must be in (0, 1]");
  if (e == 1.0) return 0.0;
  static std::mutex mutex;
  static std::map<double, double> memo;
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (auto it = memo.find(e); it != memo.end()) return it->second;
  }
  double lo = 0.0, hi = 1.0;
  while (hertz_restitution(hi) > e) hi *= 2.0;
  for (int it = 0; it < 60 && hi - lo > 1e-12 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (hertz_restitution(mid) > e ? lo : hi) = mid;
  }
  const double c = 0.5 * (lo + hi);
  std::lock_guard<std::mutex> lock(mutex);
  memo[e] = c;
  return c;
}

}  // namespace demcal::contact::normal
