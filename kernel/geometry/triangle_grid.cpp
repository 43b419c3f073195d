#include "kernel/geometry/triangle_grid.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace demcal::geometry {
namespace {

// At most this many cells per triangle (or kMinCells for small meshes): cells beyond that hold
// copies of the same large triangles and only cost memory.
constexpr std::int64_t kCellsPerTriangle = 8;
constexpr std::int64_t kMinCells = 4096;

std::array<std::int64_t, 3> dims_for(const Vec3& size, double cell) {
  std::array<std::int64_t, 3> d{};
  for (int a = 0; a < 3; ++a)
    d[a] = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(size[a] / cell)));
  return d;
}

}  // namespace

TriangleGrid::TriangleGrid(const TriangleMesh& mesh, double cell_size) {
  const std::size_t n = mesh.triangles.size();
  box_min_.resize(n);
  box_max_.resize(n);
  double mean_extent = 0.0;
  for (std::size_t t = 0; t < n; ++t) {
    const auto& tri = mesh.triangles[t];
    box_min_[t] = mesh.vertices[tri[0]].cwiseMin(mesh.vertices[tri[1]]).cwiseMin(mesh.vertices[tri[2]]);
    box_max_[t] = mesh.vertices[tri[0]].cwiseMax(mesh.vertices[tri[1]]).cwiseMax(mesh.vertices[tri[2]]);
    mean_extent += (box_max_[t] - box_min_[t]).maxCoeff();
  }
  if (n == 0) {
    cell_start_.assign(2, 0);
    return;
  }
  mean_extent /= static_cast<double>(n);

  origin_ = box_min_[0];
  extent_max_ = box_max_[0];
  for (std::size_t t = 0; t < n; ++t) {
    origin_ = origin_.cwiseMin(box_min_[t]);
    extent_max_ = extent_max_.cwiseMax(box_max_[t]);
  }
  const Vec3 size = extent_max_ - origin_;

  cell_ = cell_size > 0.0 ? cell_size : mean_extent;
  if (!(cell_ > 0.0)) cell_ = size.maxCoeff();
  const std::int64_t max_cells = std::max(kMinCells, kCellsPerTriangle * static_cast<std::int64_t>(n));
  for (;;) {
    const auto d = dims_for(size, cell_);
    const double cells = static_cast<double>(d[0]) * static_cast<double>(d[1]) * static_cast<double>(d[2]);
    if (cells <= static_cast<double>(max_cells)) {
      for (int a = 0; a < 3; ++a) dims_[a] = static_cast<int>(d[a]);
      break;
    }
    // Rounding each axis up can leave a little too many cells; the loop ends within a few rounds.
    cell_ *= std::max(1.01, std::cbrt(cells / static_cast<double>(max_cells)));
  }

  // Each triangle goes into every cell its box overlaps.
  const std::size_t n_cells = static_cast<std::size_t>(dims_[0]) * dims_[1] * dims_[2];
  first_cell_.resize(n);
  std::vector<std::array<int, 3>> last_cell(n);
  for (std::size_t t = 0; t < n; ++t) {
    first_cell_[t] = cell_of(box_min_[t]);
    last_cell[t] = cell_of(box_max_[t]);
  }
  auto for_each_entry = [&](auto emit) {
    for (std::size_t t = 0; t < n; ++t)
      for (int z = first_cell_[t][2]; z <= last_cell[t][2]; ++z)
        for (int y = first_cell_[t][1]; y <= last_cell[t][1]; ++y)
          for (int x = first_cell_[t][0]; x <= last_cell[t][0]; ++x)
            emit((static_cast<std::size_t>(z) * dims_[1] + y) * dims_[0] + x, static_cast<int>(t));
  };
  cell_start_.assign(n_cells + 1, 0);
  for_each_entry([&](std::size_t cell, int) { ++cell_start_[cell + 1]; });
  for (std::size_t c = 0; c < n_cells; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_triangles_.resize(cell_start_.back());
  std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
  for_each_entry([&](std::size_t cell, int t) { cell_triangles_[fill[cell]++] = t; });
}

std::array<int, 3> TriangleGrid::cell_of(const Vec3& p) const {
  std::array<int, 3> c{};
  for (int a = 0; a < 3; ++a) {
    // Clamp as a double first: a far-away point must not overflow the integer conversion.
    const double f = std::floor((p[a] - origin_[a]) / cell_);
    c[a] = static_cast<int>(std::clamp(f, 0.0, static_cast<double>(dims_[a] - 1)));
  }
  return c;
}

void TriangleGrid::query(const Vec3& centre, double reach, std::vector<int>& out_triangles) const {
  out_triangles.clear();
  if (box_min_.empty()) return;
  // The cell range is found from centre -+ reach, which may round differently from the exact box
  // test below; a small margin keeps every triangle that passes the test inside the range.
  const double margin = 1e-9 * (cell_ + reach + centre.cwiseAbs().maxCoeff());
  const Vec3 lo = (centre.array() - (reach + margin)).matrix();
  const Vec3 hi = (centre.array() + (reach + margin)).matrix();
  for (int a = 0; a < 3; ++a)
    if (hi[a] < origin_[a] || lo[a] > extent_max_[a]) return;  // no triangle box reaches that far
  const std::array<int, 3> qlo = cell_of(lo);
  const std::array<int, 3> qhi = cell_of(hi);

  for (int z = qlo[2]; z <= qhi[2]; ++z)
    for (int y = qlo[1]; y <= qhi[1]; ++y)
      for (int x = qlo[0]; x <= qhi[0]; ++x) {
        const std::size_t cell = (static_cast<std::size_t>(z) * dims_[1] + y) * dims_[0] + x;
        for (int k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
          const int t = cell_triangles_[k];
          // A triangle spanning several cells is reported only from the first cell it shares with
          // the query range, which needs no per-query "seen" marks (and so stays thread-safe).
          const auto& f = first_cell_[t];
          if (x != std::max(f[0], qlo[0]) || y != std::max(f[1], qlo[1]) || z != std::max(f[2], qlo[2]))
            continue;
          const Vec3& bmin = box_min_[t];
          const Vec3& bmax = box_max_[t];
          bool inside = true;
          for (int a = 0; a < 3 && inside; ++a)
            inside = bmin[a] - reach <= centre[a] && centre[a] <= bmax[a] + reach;
          if (inside) out_triangles.push_back(t);
        }
      }
  std::sort(out_triangles.begin(), out_triangles.end());
}

}  // namespace demcal::geometry
