#pragma once
// Verlet pair list (half list: each pair once, j > i) in CSR form, with the contact history of each
// pair stored beside it. Rows are sorted by j so history can be carried over by a merge when the
// list is rebuilt, including after the particles have been re-sorted in memory.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "kernel/neighbor/cell_grid.hpp"

namespace demcal {

struct PairList {
  std::vector<int> offsets;              // size n + 1
  std::vector<int> neighbor;             // j of each pair
  std::vector<double> history;           // stride doubles per pair (tangential spring, rolling spring, ...)
  std::vector<std::uint8_t> touching;    // 1 while the pair is in contact (its history is live)
  // The normal force [N] and overlap [m] of each touching pair at the last step that recorded them
  // (System::record_pair_forces); 0 for a pair not touching.
  std::vector<double> normal_force;
  std::vector<double> overlap;
  int stride = 0;

  int pairs() const { return static_cast<int>(neighbor.size()); }

  // The rows cut into `parts` ranges of about equal pair counts: the first row of each, then n. These
  // are the pair loop's parts, and the particle loops follow them (parallel.hpp: each particle stays
  // with one thread). Worked out on first use; a rebuilt list starts without them.
  const std::vector<int>& row_parts(int parts) const;
  // Drops the parts worked out for the list's previous contents (build_pair_list calls it).
  void forget_parts() { row_parts_.clear(); }

 private:
  mutable std::vector<int> row_parts_;
};

// Builds `out` with every pair i < j closer than r_i + r_j + skin, using `grid` (already built over
// the same positions with a cell >= 2 r_max + skin). Deterministic; parallel over rows. `out` may hold
// an earlier list: its memory is reused and every pair starts untouched, with zero history.
// Members of one clump (equal `body` >= 0) are never paired.
void build_pair_list(const Eigen::Matrix3Xd& x, const Eigen::VectorXd& radius, double skin,
                     const CellGrid& grid, PairList& out, const std::vector<int>* body = nullptr);

// Copies the history of every touching pair of `old` into `fresh`. `old_to_new[k]` is the new index of
// the particle that had index k when `old` was built (identity when nothing was re-sorted).
void carry_history(const PairList& old, const std::vector<int>& old_to_new, PairList& fresh);

}  // namespace demcal
