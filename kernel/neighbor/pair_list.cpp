#include "kernel/neighbor/pair_list.hpp"

#include <algorithm>
#include <memory>
#include <omp.h>

#include "kernel/common/parallel.hpp"

namespace demcal {

namespace {

// A cell's spheres in the grid's sorted order, with what the distance test reads of each: the spheres
// of three cells side by side along x are then one contiguous run of memory (their cells have
// consecutive linear indices), so a row's search reads nine short runs instead of 27 cells of
// scattered particle columns.
struct SortedSphere {
  double x, y, z, r;
  int id;
};

}  // namespace

void build_pair_list(const Eigen::Matrix3Xd& x, const Eigen::VectorXd& radius, double skin,
                     const CellGrid& grid, PairList& out, const std::vector<int>* body) {
  const int n = static_cast<int>(x.cols());
  const auto& start = grid.start();
  const auto& sorted = grid.sorted();
  const int threads = team_for(n);  // rows are built alike by any split
  std::vector<std::vector<int>> rows_of_thread(threads);
  std::vector<int> count(n + 1, 0);
  std::vector<int> chunk_begin(threads + 1);
  for (int t = 0; t <= threads; ++t) chunk_begin[t] = int(std::int64_t(n) * t / threads);
  // Default-initialised: every entry is written before it is read.
  const std::unique_ptr<SortedSphere[]> spheres(new SortedSphere[n]);
  out.offsets.resize(n + 1);
  out.forget_parts();

  // The list is built in four passes over the same chunks of rows, each chunk by one thread: the
  // sorted copy of the spheres, each chunk's rows (into that thread's buffer), then, once the row
  // offsets are known, each chunk's rows into the list and its pairs' state cleared. The list's
  // arrays keep their memory from the last build into the same PairList (Simulation keeps a spare),
  // so a rebuild neither faults in fresh pages nor clears them twice.
  const auto copy_spheres = [&](int t) {
    for (int s = chunk_begin[t]; s < chunk_begin[t + 1]; ++s) {
      const int j = sorted[s];
      spheres[s] = {x(0, j), x(1, j), x(2, j), radius[j], j};
    }
  };
  // The candidate tests append without a branch (a row's partner is written, and counted only when
  // it passes): about half the candidates of a run are earlier rows and most of the rest are out of
  // reach, with no pattern a branch predictor could learn.
  const auto rows_of = [&](int t) {
    std::vector<int>& mine = rows_of_thread[t];
    mine.clear();
    std::vector<int> row;
    for (int i = chunk_begin[t]; i < chunk_begin[t + 1]; ++i) {
      int found = 0;
      int cx, cy, cz;
      const Vec3 xi = x.col(i);
      const double ri = radius[i];
      const int bi = body ? (*body)[i] : -1;
      grid.cell_coords(xi, cx, cy, cz);
      const int x_lo = cx > 0 ? cx - 1 : 0, x_hi = cx + 1 < grid.nx() ? cx + 1 : cx;
      for (int dz = -1; dz <= 1; ++dz) {
        const int z = cz + dz;
        if (z < 0 || z >= grid.nz()) continue;
        for (int dy = -1; dy <= 1; ++dy) {
          const int y = cy + dy;
          if (y < 0 || y >= grid.ny()) continue;
          const int s_begin = start[grid.linear(x_lo, y, z)], s_end = start[grid.linear(x_hi, y, z) + 1];
          if (row.size() < size_t(found + s_end - s_begin)) row.resize(size_t(found + s_end - s_begin));
          for (int s = s_begin; s < s_end; ++s) {
            const SortedSphere& o = spheres[s];
            const int j = o.id;
            const double reach = ri + o.r + skin;
            const Vec3 d = Vec3(o.x, o.y, o.z) - xi;
            const bool same_body = bi >= 0 && bi == (*body)[j];
            row[found] = j;
            found += (j > i) & !same_body & (d.squaredNorm() < reach * reach);
          }
        }
      }
      std::sort(row.begin(), row.begin() + found);
      count[i + 1] = found;
      mine.insert(mine.end(), row.begin(), row.begin() + found);
    }
  };
  const auto offsets = [&] {
    out.offsets[0] = 0;
    for (int i = 0; i < n; ++i) out.offsets[i + 1] = out.offsets[i] + count[i + 1];
    const size_t p = size_t(out.offsets[n]);
    out.neighbor.resize(p);
    out.history.resize(p * out.stride);
    out.touching.resize(p);
    out.normal_force.resize(p);
    out.overlap.resize(p);
  };
  const auto fill = [&](int t) {
    const int first = out.offsets[chunk_begin[t]], last = out.offsets[chunk_begin[t + 1]];
    std::copy(rows_of_thread[t].begin(), rows_of_thread[t].end(), out.neighbor.begin() + first);
    std::fill(out.history.begin() + size_t(first) * out.stride, out.history.begin() + size_t(last) * out.stride, 0.0);
    std::fill(out.touching.begin() + first, out.touching.begin() + last, std::uint8_t{0});
    std::fill(out.normal_force.begin() + first, out.normal_force.begin() + last, 0.0);
    std::fill(out.overlap.begin() + first, out.overlap.begin() + last, 0.0);
  };
  // One thread: no OpenMP region (see parallel_for).
  if (threads == 1) {
    copy_spheres(0);
    rows_of(0);
    offsets();
    fill(0);
  } else {
#pragma omp parallel num_threads(threads)
    {
      const int t = omp_get_thread_num();
      copy_spheres(t);
#pragma omp barrier
      rows_of(t);
#pragma omp barrier
#pragma omp single
      offsets();
      fill(t);
    }
  }
}

const std::vector<int>& PairList::row_parts(int parts) const {
  const int n = static_cast<int>(offsets.size()) - 1;
  if (int(row_parts_.size()) == parts + 1 && row_parts_.back() == n) return row_parts_;
  // Parts of equal numbers of pairs, not of rows: rows near walls and the free surface hold fewer.
  row_parts_.resize(parts + 1);
  for (int t = 0; t <= parts; ++t) {
    const int target = int(std::int64_t(pairs()) * t / parts);
    row_parts_[t] = t == parts ? n : int(std::lower_bound(offsets.begin(), offsets.end(), target) - offsets.begin());
  }
  return row_parts_;
}

namespace {

// The pair at `old_slot` of `old` is the pair at `slot` of `fresh`: its state moves over.
void carry_pair(const PairList& old, int old_slot, PairList& fresh, int slot) {
  const int stride = fresh.stride;
  std::copy_n(old.history.begin() + size_t(old_slot) * stride, stride, fresh.history.begin() + size_t(slot) * stride);
  fresh.touching[slot] = 1;
  fresh.normal_force[slot] = old.normal_force[old_slot];
  fresh.overlap[slot] = old.overlap[old_slot];
}

bool is_identity(const std::vector<int>& map) {
  for (int k = 0; k < int(map.size()); ++k)
    if (map[k] != k) return false;
  return true;
}

}  // namespace

void carry_history(const PairList& old, const std::vector<int>& old_to_new, PairList& fresh) {
  const int n = static_cast<int>(fresh.offsets.size()) - 1;
  const int old_rows = static_cast<int>(old.offsets.size()) - 1;
  if (old_rows == n && int(old_to_new.size()) == n && is_identity(old_to_new)) {
    // Same numbering (most rebuilds: the particles are re-sorted only every few): row i of both lists
    // holds i's partners in ascending order, so each row is one merge, and rows are independent.
    parallel_for(n, [&](int i) {
      int k = fresh.offsets[i];
      const int k_end = fresh.offsets[i + 1];
      for (int o = old.offsets[i]; o < old.offsets[i + 1]; ++o) {
        if (!old.touching[o]) continue;
        const int j = old.neighbor[o];
        while (k < k_end && fresh.neighbor[k] < j) ++k;
        if (k == k_end) break;
        if (fresh.neighbor[k] == j) carry_pair(old, o, fresh, k);  // else: out of range, the contact ended
      }
    });
    return;
  }
  // Bucket the old touching pairs by their new lower index, then merge row by row.
  struct Carried { int j; int old_slot; };
  std::vector<int> bucket_start(n + 1, 0);
  auto new_pair = [&](int i_old, int k) {
    int a = old_to_new[i_old], b = old_to_new[old.neighbor[k]];
    return a < b ? std::pair{a, b} : std::pair{b, a};
  };
  for (int i = 0; i < old_rows; ++i)
    for (int k = old.offsets[i]; k < old.offsets[i + 1]; ++k)
      if (old.touching[k]) ++bucket_start[new_pair(i, k).first + 1];
  for (int i = 0; i < n; ++i) bucket_start[i + 1] += bucket_start[i];
  std::vector<Carried> carried(bucket_start[n]);
  std::vector<int> fill(bucket_start.begin(), bucket_start.end() - 1);
  for (int i = 0; i < old_rows; ++i)
    for (int k = old.offsets[i]; k < old.offsets[i + 1]; ++k)
      if (old.touching[k]) {
        const auto [a, b] = new_pair(i, k);
        carried[fill[a]++] = {b, k};
      }
  parallel_for(n, [&](int i) {
    auto first = carried.begin() + bucket_start[i], last = carried.begin() + bucket_start[i + 1];
    if (first == last) return;
    std::sort(first, last, [](const Carried& l, const Carried& r) { return l.j < r.j; });
    int k = fresh.offsets[i];
    const int k_end = fresh.offsets[i + 1];
    for (auto c = first; c != last; ++c) {
      while (k < k_end && fresh.neighbor[k] < c->j) ++k;
      if (k == k_end) break;
      if (fresh.neighbor[k] != c->j) continue;  // the pair moved out of range: its contact ended
      carry_pair(old, c->old_slot, fresh, k);
    }
  });
}

}  // namespace demcal
