#pragma once
// Uniform cell grid over the particles' bounding box, filled by a counting sort.
// Cell edge >= the largest interaction distance, so a particle's neighbours lie in its 27 cells.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "kernel/common/vec.hpp"

namespace demcal {

class CellGrid {
 public:
  // Bins the columns of `x`. The cell edge is at least `min_cell` [m]; it grows when the box would
  // need more than `max_cells` cells (a few particles flung far away must not exhaust memory).
  void build(const Eigen::Matrix3Xd& x, double min_cell, std::int64_t max_cells);

  int cell_of(const Vec3& p) const;
  void cell_coords(const Vec3& p, int& cx, int& cy, int& cz) const;
  int linear(int cx, int cy, int cz) const { return (cz * ny_ + cy) * nx_ + cx; }
  int nx() const { return nx_; }
  int ny() const { return ny_; }
  int nz() const { return nz_; }
  double cell_size() const { return cell_; }
  // Particles of cell c: sorted_[start_[c] .. start_[c+1]).
  const std::vector<int>& start() const { return start_; }
  const std::vector<int>& sorted() const { return sorted_; }
  const std::vector<int>& particle_cell() const { return particle_cell_; }
  const Vec3& origin() const { return origin_; }

 private:
  Vec3 origin_ = Vec3::Zero();
  double cell_ = 1.0;
  int nx_ = 1, ny_ = 1, nz_ = 1;
  std::vector<int> start_;
  std::vector<int> sorted_;
  std::vector<int> particle_cell_;
};

}  // namespace demcal
