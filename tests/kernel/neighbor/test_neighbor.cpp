// The Verlet pair list equals a brute-force search on random configurations, before and after the
// particles are re-sorted in memory, and contact history follows the particles through re-sorting.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "kernel/neighbor/pair_list.hpp"
#include "tests/kernel/kernel_test_support.hpp"

namespace demcal {
namespace {

std::set<std::pair<int, int>> brute_force(const ParticleStore& P, double skin) {
  std::set<std::pair<int, int>> out;
  for (int i = 0; i < P.size(); ++i)
    for (int j = i + 1; j < P.size(); ++j) {
      const double reach = P.radius[i] + P.radius[j] + skin;
      if ((P.position.col(i) - P.position.col(j)).squaredNorm() < reach * reach)
        out.insert({std::min(P.id[i], P.id[j]), std::max(P.id[i], P.id[j])});
    }
  return out;
}

std::set<std::pair<int, int>> listed(const ParticleStore& P, const PairList& L) {
  std::set<std::pair<int, int>> out;
  for (int i = 0; i < P.size(); ++i)
    for (int k = L.offsets[i]; k < L.offsets[i + 1]; ++k) {
      const int j = L.neighbor[k];
      EXPECT_GT(j, i);
      out.insert({std::min(P.id[i], P.id[j]), std::max(P.id[i], P.id[j])});
    }
  return out;
}

ParticleStore random_cloud(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> pos(0.0, 0.1), rad(0.002, 0.006);
  ParticleStore P;
  for (int k = 0; k < n; ++k)
    P.add_sphere(Vec3(pos(rng), pos(rng), 0.5 * pos(rng)), Vec3::Zero(), Vec3::Zero(), rad(rng), 1000.0, 0, false);
  return P;
}

// The pair list of P with `stride` history doubles a pair; `grid` is left built over P.
PairList build_list(const ParticleStore& P, double skin, CellGrid& grid, int stride) {
  PairList L;
  L.stride = stride;
  grid.build(P.position, 2 * P.radius.maxCoeff() + skin, 100000);
  build_pair_list(P.position, P.radius, skin, grid, L);
  return L;
}

TEST(NeighborList, EqualsBruteForceBeforeAndAfterSorting) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    ParticleStore P = random_cloud(1500, seed);
    const double skin = 0.001;
    CellGrid grid;
    PairList L;
    grid.build(P.position, 2 * P.radius.maxCoeff() + skin, 100000);
    build_pair_list(P.position, P.radius, skin, grid, L);
    EXPECT_EQ(listed(P, L), brute_force(P, skin));
    P.permute(grid.sorted());
    grid.build(P.position, 2 * P.radius.maxCoeff() + skin, 100000);
    build_pair_list(P.position, P.radius, skin, grid, L);
    EXPECT_EQ(listed(P, L), brute_force(P, skin));
  }
}

TEST(NeighborList, HistorySurvivesResorting) {
  ParticleStore P = random_cloud(800, 7);
  const double skin = 0.001;
  CellGrid grid;
  PairList old = build_list(P, skin, grid, 3);
  // Tag every pair's history with its two ids; mark every other pair touching.
  for (int i = 0; i < P.size(); ++i)
    for (int k = old.offsets[i]; k < old.offsets[i + 1]; ++k) {
      const int a = std::min(P.id[i], P.id[old.neighbor[k]]), b = std::max(P.id[i], P.id[old.neighbor[k]]);
      old.touching[k] = (k % 2 == 0);
      old.history[3 * k] = a;
      old.history[3 * k + 1] = b;
      old.history[3 * k + 2] = 1.0;
    }
  const std::vector<int> order = grid.sorted();
  std::vector<int> old_to_new(P.size());
  for (int k = 0; k < P.size(); ++k) old_to_new[order[k]] = k;
  P.permute(order);
  grid.build(P.position, 2 * P.radius.maxCoeff() + skin, 100000);
  PairList fresh;
  fresh.stride = 3;
  build_pair_list(P.position, P.radius, skin, grid, fresh);
  carry_history(old, old_to_new, fresh);
  int carried = 0, touching_before = 0;
  for (auto t : old.touching) touching_before += t;
  for (int i = 0; i < P.size(); ++i)
    for (int k = fresh.offsets[i]; k < fresh.offsets[i + 1]; ++k) {
      if (!fresh.touching[k]) {
        EXPECT_EQ(fresh.history[3 * k + 2], 0.0);
        continue;
      }
      ++carried;
      const int a = std::min(P.id[i], P.id[fresh.neighbor[k]]), b = std::max(P.id[i], P.id[fresh.neighbor[k]]);
      EXPECT_EQ(fresh.history[3 * k], a);
      EXPECT_EQ(fresh.history[3 * k + 1], b);
    }
  EXPECT_EQ(carried, touching_before);
}

// A rebuild builds into the list before last (Simulation keeps it for its memory), in the same
// numbering when the particles were not re-sorted: what that list held must not leak into the new one.
TEST(NeighborList, ARebuildIntoAnOldListCarriesTheTouchingPairsAndClearsTheRest) {
  ParticleStore P = random_cloud(2400, 11);  // over 2000: parallel rows on two threads
  const double skin = 0.001;
  CellGrid grid;
  PairList old = build_list(P, skin, grid, 3);
  std::set<std::pair<int, int>> was_touching;
  for (int i = 0; i < P.size(); ++i)
    for (int k = old.offsets[i]; k < old.offsets[i + 1]; ++k) {
      const int j = old.neighbor[k];
      old.touching[k] = (k % 3 != 0);
      old.history[3 * k] = i, old.history[3 * k + 1] = j, old.history[3 * k + 2] = 1.0;
      old.normal_force[k] = 2.0, old.overlap[k] = 1e-4;
      if (old.touching[k]) was_touching.insert({i, j});
    }
  // A list that held something else: another cloud's pairs, all touching, their parts worked out.
  CellGrid other;
  const ParticleStore Q = random_cloud(3000, 12);
  PairList reused = build_list(Q, skin, other, 3);
  {
    std::fill(reused.history.begin(), reused.history.end(), 7.0);
    std::fill(reused.touching.begin(), reused.touching.end(), std::uint8_t{1});
    std::fill(reused.normal_force.begin(), reused.normal_force.end(), 7.0);
    std::fill(reused.overlap.begin(), reused.overlap.end(), 7.0);
    ASSERT_EQ(reused.row_parts(2).back(), Q.size());
  }
  // Every sphere moves a little: some pairs come into range, some leave it.
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> jitter(-0.0008, 0.0008);
  for (int i = 0; i < P.size(); ++i) P.position.col(i) += Vec3(jitter(rng), jitter(rng), jitter(rng));
  grid.build(P.position, 2 * P.radius.maxCoeff() + skin, 100000);
  build_pair_list(P.position, P.radius, skin, grid, reused);
  EXPECT_EQ(listed(P, reused), brute_force(P, skin));
  std::vector<int> same(P.size());
  for (int k = 0; k < P.size(); ++k) same[k] = k;
  carry_history(old, same, reused);
  int carried = 0, kept_in_range = 0;
  for (int i = 0; i < P.size(); ++i)
    for (int k = reused.offsets[i]; k < reused.offsets[i + 1]; ++k) {
      const int j = reused.neighbor[k];
      const bool touching = was_touching.count({i, j}) > 0;
      kept_in_range += touching;
      ASSERT_EQ(reused.touching[k] != 0, touching) << i << " " << j;
      if (touching) {
        ++carried;
        EXPECT_EQ(reused.history[3 * k], i);
        EXPECT_EQ(reused.history[3 * k + 1], j);
        EXPECT_EQ(reused.normal_force[k], 2.0);
        EXPECT_EQ(reused.overlap[k], 1e-4);
      } else {
        for (int q = 0; q < 3; ++q) EXPECT_EQ(reused.history[3 * k + q], 0.0);
        EXPECT_EQ(reused.normal_force[k], 0.0);
        EXPECT_EQ(reused.overlap[k], 0.0);
      }
    }
  EXPECT_GT(carried, 0);
  EXPECT_LT(kept_in_range, int(was_touching.size()));  // the jitter moved some touching pairs out of range
  // The parts are this list's, not the other cloud's.
  const std::vector<int>& parts = reused.row_parts(2);
  ASSERT_EQ(parts.size(), 3u);
  EXPECT_EQ(parts.back(), P.size());
  EXPECT_NEAR(reused.offsets[parts[1]], 0.5 * reused.pairs(), 0.02 * reused.pairs());
}

}  // namespace
}  // namespace demcal
