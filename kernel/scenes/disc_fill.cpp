#include "kernel/scenes/disc_fill.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

namespace demcal {

double disc_fill_cell(const DiscFill& spec) { return 2.0 * spec.r_hi * 1.05; }

double mean_disc_area(double lo, double hi) {
  const double r2 = hi > lo ? (hi * hi * hi - lo * lo * lo) / (3.0 * (hi - lo)) : lo * lo;
  return std::numbers::pi * r2;
}

std::vector<FilledDisc> fill_discs(const DiscFill& spec, const std::function<bool(const Vec3&, double)>& blocked) {
  const double cell = disc_fill_cell(spec);
  const int nx = int((spec.x_hi - spec.x_lo) / cell);
  if (nx < 1) throw std::invalid_argument("disc fill region is narrower than one cell (" + std::to_string(cell) + " m)");
  const double x0 = spec.x_lo + 0.5 * (spec.x_hi - spec.x_lo - nx * cell);
  std::mt19937_64 rng(spec.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<FilledDisc> out;
  int rows_without_room = 0;
  for (int iy = 0; int(out.size()) < spec.count; ++iy) {
    const size_t before = out.size();
    for (int ix = 0; ix < nx && int(out.size()) < spec.count; ++ix) {
      const Vec3 c(x0 + (ix + 0.5) * cell, spec.y_lo + (iy + 0.5) * cell, 0.0);
      if (blocked && blocked(c, 0.5 * cell)) continue;
      const double rad = spec.r_lo + (spec.r_hi - spec.r_lo) * unit(rng);
      const double play = 0.5 * cell - rad;
      out.push_back({c + Vec3(play * (2.0 * unit(rng) - 1.0), play * (2.0 * unit(rng) - 1.0), 0.0), rad});
    }
    // A fully blocked row is fine (a wide structure); only a run of many means there is no room at all.
    if (out.size() == before && ++rows_without_room > 100000) throw std::invalid_argument("disc fill region has no free cell");
  }
  return out;
}

}  // namespace demcal
