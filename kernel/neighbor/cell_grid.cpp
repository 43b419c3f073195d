#include "kernel/neighbor/cell_grid.hpp"

#include <algorithm>
#include <cmath>

namespace demcal {

namespace {

// Cells along an edge of length `extent` [m], in double: a box of 1e19 m over millimetre cells has
// more cells than any integer type holds, and converting such a count to one is undefined.
double cells_along(double extent, double cell) { return std::floor(extent / cell) + 1.0; }

// Cell index of offset `d` (in cells) clamped to [0, n - 1]; NaN goes to 0. Clamped as a double first,
// because converting an out-of-range double to int is undefined.
int clamp_cell(double d, int n) {
  if (!(d >= 0.0)) return 0;
  if (d >= double(n - 1)) return n - 1;
  return int(d);
}

}  // namespace

void CellGrid::build(const Eigen::Matrix3Xd& x, double min_cell, std::int64_t max_cells) {
  const int n = static_cast<int>(x.cols());
  Vec3 lo = Vec3::Constant(0.0), hi = Vec3::Constant(0.0);
  if (n > 0) {
    lo = x.rowwise().minCoeff();
    hi = x.rowwise().maxCoeff();
  }
  // A non-finite bound (a particle the watchdog has not stopped yet) spans no cells: every particle
  // then falls in the clamped edge cells, which is slow but neither crashes nor allocates.
  Vec3 extent = (hi - lo).cwiseMax(0.0);
  for (int d = 0; d < 3; ++d)
    if (!std::isfinite(extent[d]) || !std::isfinite(lo[d])) {
      extent[d] = 0.0;
      lo[d] = std::isfinite(lo[d]) ? lo[d] : 0.0;
    }
  cell_ = std::isfinite(min_cell) && min_cell > 0.0 ? min_cell : 1.0;
  auto count = [&](double c) { return cells_along(extent.x(), c) * cells_along(extent.y(), c) * cells_along(extent.z(), c); };
  const double limit = double(std::max<std::int64_t>(max_cells, 1));
  while (count(cell_) > limit) cell_ *= 1.5;
  origin_ = lo;
  nx_ = int(cells_along(extent.x(), cell_));
  ny_ = int(cells_along(extent.y(), cell_));
  nz_ = int(cells_along(extent.z(), cell_));
  const int cells = nx_ * ny_ * nz_;
  start_.assign(cells + 1, 0);
  particle_cell_.resize(n);
  for (int i = 0; i < n; ++i) {
    const int c = cell_of(x.col(i));
    particle_cell_[i] = c;
    ++start_[c + 1];
  }
  for (int c = 0; c < cells; ++c) start_[c + 1] += start_[c];
  sorted_.resize(n);
  std::vector<int> fill(start_.begin(), start_.end() - 1);
  for (int i = 0; i < n; ++i) sorted_[fill[particle_cell_[i]]++] = i;
}

void CellGrid::cell_coords(const Vec3& p, int& cx, int& cy, int& cz) const {
  cx = clamp_cell((p.x() - origin_.x()) / cell_, nx_);
  cy = clamp_cell((p.y() - origin_.y()) / cell_, ny_);
  cz = clamp_cell((p.z() - origin_.z()) / cell_, nz_);
}

int CellGrid::cell_of(const Vec3& p) const {
  int cx, cy, cz;
  cell_coords(p, cx, cy, cz);
  return linear(cx, cy, cz);
}

}  // namespace demcal
