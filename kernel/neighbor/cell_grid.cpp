#include "kernel/neighbor/cell_grid.hpp"

#include <algorithm>
#include <cmath>

namespace demcal {

void CellGrid::build(const Eigen::Matrix3Xd& x, double min_cell, std::int64_t max_cells) {
  const int n = static_cast<int>(x.cols());
  Vec3 lo = Vec3::Constant(0.0), hi = Vec3::Constant(0.0);
  if (n > 0) {
    lo = x.rowwise().minCoeff();
    hi = x.rowwise().maxCoeff();
  }
  cell_ = min_cell;
  const Vec3 extent = (hi - lo).cwiseMax(0.0);
  auto count = [&](double c) {
    return (std::int64_t(extent.x() / c) + 1) * (std::int64_t(extent.y() / c) + 1) *
           (std::int64_t(extent.z() / c) + 1);
  };
  while (count(cell_) > std::max<std::int64_t>(max_cells, 1)) cell_ *= 1.5;
  origin_ = lo;
  nx_ = int(extent.x() / cell_) + 1;
  ny_ = int(extent.y() / cell_) + 1;
  nz_ = int(extent.z() / cell_) + 1;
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
  cx = std::clamp(int((p.x() - origin_.x()) / cell_), 0, nx_ - 1);
  cy = std::clamp(int((p.y() - origin_.y()) / cell_), 0, ny_ - 1);
  cz = std::clamp(int((p.z() - origin_.z()) / cell_), 0, nz_ - 1);
}

int CellGrid::cell_of(const Vec3& p) const {
  int cx, cy, cz;
  cell_coords(p, cx, cy, cz);
  return linear(cx, cy, cz);
}

}  // namespace demcal
