#include "doe/box_behnken.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace demcal::doe {
namespace {

using Blocks = std::vector<std::vector<int>>;

// Factor blocks (0-based) of Box & Behnken (1960), tables for 6 and 7 factors.
const Blocks kSixFactorBlocks = {{0, 1, 3}, {1, 2, 4}, {2, 3, 5},
                                 {0, 3, 4}, {1, 4, 5}, {0, 2, 5}};
const Blocks kSevenFactorBlocks = {{3, 4, 5}, {0, 5, 6}, {1, 4, 6}, {0, 1, 3},
                                   {2, 3, 6}, {0, 2, 4}, {1, 2, 5}};

Blocks all_pairs(int d) {
  Blocks pairs;
  for (int i = 0; i < d; ++i) {
    for (int j = i + 1; j < d; ++j) pairs.push_back({i, j});
  }
  return pairs;
}

Blocks blocks_for(int d) {
  if (d == 6) return kSixFactorBlocks;
  if (d == 7) return kSevenFactorBlocks;
  return all_pairs(d);
}

}  // namespace

Eigen::MatrixXd box_behnken_coded(int d, int center_points) {
  if (d < 3 || d > 7) {
    throw std::invalid_argument("box_behnken: expected 3 <= d <= 7, got " +
                                std::to_string(d));
  }
  if (center_points < 0) {
    throw std::invalid_argument("box_behnken: expected center_points >= 0, got " +
                                std::to_string(center_points));
  }
  const Blocks blocks = blocks_for(d);
  Eigen::Index runs = center_points;
  for (const auto& block : blocks) runs += Eigen::Index{1} << block.size();

  Eigen::MatrixXd coded = Eigen::MatrixXd::Zero(runs, d);
  Eigen::Index row = 0;
  for (const auto& block : blocks) {
    const Eigen::Index corners = Eigen::Index{1} << block.size();
    for (Eigen::Index r = 0; r < corners; ++r, ++row) {
      for (std::size_t k = 0; k < block.size(); ++k) {
        coded(row, block[k]) = ((r >> k) & 1) ? 1.0 : -1.0;
      }
    }
  }
  return coded;
}

Design box_behnken(int d, int center_points) {
  return coded_to_unit(box_behnken_coded(d, center_points), 1.0);
}

}  // namespace demcal::doe
