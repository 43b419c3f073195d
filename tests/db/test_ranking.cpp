// The ranking view: order, numbering, column contract, and a campaign-sized store.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "db/store.hpp"
#include "test_support.hpp"

namespace demcal::db {
namespace {

using testing::scalar_int;
using testing::StoreFixture;

using StoreRanking = StoreFixture;

TEST_F(StoreRanking, PassedDescendingThenObjectiveAscendingThenPointId) {
  const std::int64_t a = add_point("a", 1);
  const std::int64_t b = add_point("b", 2);
  const std::int64_t c = add_point("c", 3);
  const std::int64_t d = add_point("d", 4);
  const std::int64_t e = add_point("e", 5);
  const std::int64_t unscored = add_point("f", 6);
  store.write_point_scores(a, {}, {1, 3, 0.01, 2, 1.0});
  store.write_point_scores(b, {}, {3, 3, 0.50, 2, 1.0});
  store.write_point_scores(c, {}, {3, 3, 0.10, 2, 1.0});
  store.write_point_scores(d, {}, {3, 3, std::nullopt, 2, 1.0});  // objective unknown
  store.write_point_scores(e, {}, {3, 3, 0.10, 2, 1.0});          // ties c; higher id

  const std::vector<RankingRow> rows = store.ranking(-1);
  ASSERT_EQ(rows.size(), 5u);
  const std::vector<std::int64_t> expected = {c, e, b, d, a};
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].rank, static_cast<std::int64_t>(i + 1));
    EXPECT_EQ(rows[i].point_id, expected[i]) << "rank " << i + 1;
    EXPECT_NE(rows[i].point_id, unscored);
  }
  EXPECT_FALSE(rows[3].objective);
  EXPECT_EQ(rows[0].normal, "hertz");
  EXPECT_EQ(rows[0].parameters["youngs_modulus"], 3);
  EXPECT_EQ(rows[0].criteria_total, 3);

  const std::vector<RankingRow> top2 = store.ranking(2);
  ASSERT_EQ(top2.size(), 2u);
  EXPECT_EQ(top2[1].point_id, e);
  EXPECT_TRUE(store.ranking(0).empty());
}

TEST_F(StoreRanking, TwoPointsCompareAsTheRankingOrdersThem) {
  // ranks_before repeats the view's order on two points (what the campaign's progress line uses to
  // follow the best point without ranking the whole store): it must agree with the view on every
  // pair, ties and unknown objectives included.
  std::vector<std::int64_t> ids;
  const std::vector<PointSummary> scores = {{1, 3, 0.01, 2, 1.0}, {3, 3, 0.50, 2, 1.0}, {3, 3, 0.10, 2, 1.0},
                                            {3, 3, std::nullopt, 2, 1.0}, {3, 3, 0.10, 2, 1.0}, {1, 3, std::nullopt, 1, 1.0}};
  for (std::size_t k = 0; k < scores.size(); ++k) {
    std::string name = "p";
    name += std::to_string(k);
    ids.push_back(add_point(name, double(k)));
    store.write_point_scores(ids.back(), {}, scores[k]);
  }
  const std::vector<RankingRow> rows = store.ranking(-1);
  ASSERT_EQ(rows.size(), ids.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    for (std::size_t j = 0; j < rows.size(); ++j) {
      if (i == j) continue;
      EXPECT_EQ(store.ranks_before(rows[i].point_id, rows[j].point_id), i < j) << i << " against " << j;
    }
  }
  const std::optional<RankingRow> row = store.point_ranking_row(rows[2].point_id);
  ASSERT_TRUE(row);
  EXPECT_EQ(row->point_id, rows[2].point_id);
  EXPECT_EQ(row->objective, rows[2].objective);
  EXPECT_EQ(row->criteria_passed, rows[2].criteria_passed);
  EXPECT_EQ(row->parameters, rows[2].parameters);
  EXPECT_FALSE(store.point_ranking_row(add_point("unscored", 9)));
}

TEST_F(StoreRanking, SelectStarColumnsAreTheContract) {
  const std::int64_t p = add_point("a");
  store.write_point_scores(p, {}, {1, 2, 0.5, 3, 7.5});
  Statement select = store.connection().prepare("SELECT * FROM ranking LIMIT 10");
  const std::vector<std::string> expected = {
      "rank",           "point_id",       "normal",    "tangential", "adhesion",
      "rolling",        "parameters",     "criteria_passed",           "criteria_total",
      "objective",      "replicates",     "wall_seconds",              "fidelity_level"};
  std::vector<std::string> names;
  for (int c = 0; c < select.column_count(); ++c) names.push_back(select.column_name(c));
  EXPECT_EQ(names, expected);
  ASSERT_TRUE(select.step());
  EXPECT_EQ(select.column_int64(0), 1);
  EXPECT_EQ(select.column_int64(1), p);
  EXPECT_EQ(select.column_text(6), R"({"friction":0.5,"youngs_modulus":10000000.0})");
  EXPECT_EQ(select.column_double(11), 7.5);
}

TEST_F(StoreRanking, TwentyThousandPointsFiveTrialsEach) {
  constexpr int kPoints = 20000;
  constexpr int kReplicates = 5;
  // Deterministic scores with many ties in criteria_passed, so the objective decides within each.
  auto passed_of = [](int i) { return (i * 7) % 4; };
  auto objective_of = [](int i) { return static_cast<double>((i * 7919) % 10007) / 10007.0; };
  std::vector<std::int64_t> ids(kPoints);
  store.transaction([&] {
    for (int i = 0; i < kPoints; ++i) {
      const std::string index = std::to_string(i);
      ids[i] = add_point(std::string("p").append(index), 1e6 + i);
      double sum = 0;
      for (int r = 0; r < kReplicates; ++r) {
        TrialResult result;
        const std::string hash = std::string("t").append(index).append("_").append(
            std::to_string(r));
        result.trial_id = store.ensure_trial(ids[i], r, 0, 1000 * i + r, hash);
        result.status = TrialStatus::complete;
        result.wall_seconds = 1.0;
        result.finished_at = 0;
        const double angle = 30.0 + objective_of(i) + 0.01 * r;
        sum += angle;
        result.measurements = {{"angle_of_repose", angle}, {"bulk_density", 1500.0 + r}};
        store.finish_trial(result);
      }
      store.write_point_scores(ids[i], {{"angle_of_repose", sum / kReplicates, true, 30, 32}},
                               {passed_of(i), 3, objective_of(i), kReplicates, 5.0});
    }
  });
  EXPECT_EQ(store.trial_counts().complete, kPoints * kReplicates);
  EXPECT_EQ(scalar_int(store, "SELECT count(*) FROM measurements"), 2 * kPoints * kReplicates);

  std::vector<int> order(kPoints);
  for (int i = 0; i < kPoints; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](int x, int y) {
    if (passed_of(x) != passed_of(y)) return passed_of(x) > passed_of(y);
    if (objective_of(x) != objective_of(y)) return objective_of(x) < objective_of(y);
    return ids[x] < ids[y];
  });

  const std::vector<RankingRow> all = store.ranking(-1);
  ASSERT_EQ(all.size(), static_cast<std::size_t>(kPoints));
  for (int k = 0; k < kPoints; ++k) {
    ASSERT_EQ(all[k].rank, k + 1);
    ASSERT_EQ(all[k].point_id, ids[order[k]]) << "rank " << k + 1;
  }
  const std::vector<RankingRow> top = store.ranking(10);
  ASSERT_EQ(top.size(), 10u);
  EXPECT_EQ(top[0].point_id, ids[order[0]]);
  EXPECT_EQ(top[0].criteria_passed, 3);
  EXPECT_EQ(top[0].replicates, kReplicates);

  const auto means = store.point_measurement_means();
  ASSERT_EQ(means.size(), static_cast<std::size_t>(kPoints));
  EXPECT_EQ(means[0].complete_trials, kReplicates);
  EXPECT_DOUBLE_EQ(means[0].means.at("bulk_density"), 1502.0);
}

}  // namespace
}  // namespace demcal::db
