#pragma once
// 2D disc insertion for plane-strain scenes (bed.hpp inserts spheres): a square lattice of cells of side
// 2 r_hi x 1.05 across [x_lo, x_hi], filled row by row from y_lo up; each cell gets one disc with a
// radius uniform in [r_lo, r_hi] and its centre jittered inside the cell, so no two discs overlap
// whatever the draw. Cells the caller blocks (a buried structure, its hollow) are skipped. All draws
// come from one mt19937_64 seeded with `seed`.
#include <cstdint>
#include <functional>
#include <vector>

#include "kernel/common/vec.hpp"

namespace demcal {

struct DiscFill {
  double x_lo = 0.0, x_hi = 0.0, y_lo = 0.0;  // [m]
  double r_lo = 0.0, r_hi = 0.0;              // [m]
  int count = 0;
  std::uint64_t seed = 1;
};

struct FilledDisc {
  Vec3 centre;  // z = 0
  double radius;
};

double disc_fill_cell(const DiscFill& spec);
// `blocked(cell_centre, half_cell)`: true to leave the cell empty (a disc in it stays within
// half_cell of the cell centre in x and y).
std::vector<FilledDisc> fill_discs(const DiscFill& spec, const std::function<bool(const Vec3&, double)>& blocked);

// Mean area of a disc whose radius is uniform in [lo, hi]: pi E[r^2] [m^2].
double mean_disc_area(double r_lo, double r_hi);

}  // namespace demcal
