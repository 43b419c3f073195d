// The cell grid over particles far apart or not finite: a scene with one sphere at 9.2e18 m once made
// the cell count overflow an integer (a crash in the first neighbour build). The grid stays within its
// cell budget, keeps every particle in a cell and still separates the near ones.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "kernel/neighbor/cell_grid.hpp"

namespace demcal {
namespace {

TEST(CellGridFar, OneSphereAtNineExametresKeepsTheCellBudget) {
  Eigen::Matrix3Xd x(3, 3);
  x.col(0) << 0.0, 0.0, 0.0;
  x.col(1) << 0.05, 0.0, 0.0;
  x.col(2) << 9.2e18, 0.0, 0.0;
  CellGrid grid;
  const std::int64_t max_cells = 1000;
  grid.build(x, 0.011, max_cells);
  EXPECT_LE(std::int64_t(grid.nx()) * grid.ny() * grid.nz(), max_cells);
  EXPECT_EQ(grid.sorted().size(), 3u);
  // Each cell index is in range, and the particle counts over the cells add up to all particles.
  for (int c : grid.particle_cell()) {
    EXPECT_GE(c, 0);
    EXPECT_LT(c, grid.nx() * grid.ny() * grid.nz());
  }
  EXPECT_EQ(grid.start().back(), 3);
  EXPECT_NE(grid.particle_cell()[2], grid.particle_cell()[0]);  // the far one is in its own cell
}

TEST(CellGridFar, NonFinitePositionsFallInAnEdgeCell) {
  Eigen::Matrix3Xd x(3, 3);
  x.col(0) << 0.0, 0.0, 0.0;
  x.col(1) << 1.0, 1.0, 1.0;
  x.col(2) << std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(), 0.0;
  CellGrid grid;
  grid.build(x, 0.1, 1000);
  EXPECT_LE(std::int64_t(grid.nx()) * grid.ny() * grid.nz(), 1000);
  for (int c : grid.particle_cell()) {
    EXPECT_GE(c, 0);
    EXPECT_LT(c, grid.nx() * grid.ny() * grid.nz());
  }
  EXPECT_EQ(grid.start().back(), 3);
}

}  // namespace
}  // namespace demcal
