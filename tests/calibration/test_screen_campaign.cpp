// Multi-fidelity ("screen") campaigns against a real store: every point at the coarse level, the
// best k again at level 0, the ranking saying which level each row is; a campaign stopped in its
// screen phase resumes without redoing a trial; a ladder campaign fills the fidelity_errors view
// with what the speed-error analysis computes.
#include <gtest/gtest.h>

#include <filesystem>

#include <unistd.h>

#include "calibration/analysis/speed_error.hpp"
#include "calibration/campaign/campaign.hpp"
#include "calibration/campaign/screen_campaign.hpp"
#include "db/store.hpp"
#include "study_fixture.hpp"

namespace demcal::calibration {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::tiny_study;

fs::path fresh_db(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("demcal_screen_campaign_test_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path p = dir / name;
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(p.string() + suffix);
  return p;
}

CampaignOptions options(const fs::path& db) {
  CampaignOptions o;
  o.db_path = db.string();
  o.jobs = 1;
  o.cores = 2;
  return o;
}

json screen_study(int best) {
  json s = tiny_study();
  s["fidelity"] = json::parse(R"({"mode": "screen", "levels": [
    {"name": "reference"},
    {"name": "coarse", "patches": [{"path": "/materials/glass/young", "multiply": 0.2}]}],
    "screen": {"level": "coarse", "promote": {}}})");
  s["fidelity"]["screen"]["promote"]["best"] = best;
  return s;
}

TEST(ScreenCampaign, PromotesTheBestKToLevelZero) {
  const Study s = read_study(screen_study(2), "study.json");
  const fs::path db = fresh_db("best.sqlite");
  const CampaignReport r = run_campaign(s, options(db));
  EXPECT_EQ(r.end, CampaignEnd::finished) << r.message;
  EXPECT_EQ(r.ran, 6 + 2);
  EXPECT_EQ(r.counts.complete, 8);

  const db::Store store = db::Store::open(db.string(), db::OpenMode::read_only);
  const auto rows = store.ranking(-1);
  ASSERT_EQ(rows.size(), 8u);
  std::vector<db::RankingRow> coarse, fine;
  for (const auto& row : rows) (row.fidelity_level == 1 ? coarse : fine).push_back(row);
  ASSERT_EQ(coarse.size(), 6u);
  ASSERT_EQ(fine.size(), 2u);
  // The level-0 rows are the two best coarse rows' design points, in their models and parameters.
  for (std::size_t k = 0; k < 2; ++k) {
    const bool found = std::any_of(fine.begin(), fine.end(), [&](const db::RankingRow& f) {
      return f.tangential == coarse[k].tangential && f.parameters == coarse[k].parameters;
    });
    EXPECT_TRUE(found) << "coarse rank " << k + 1 << " was not promoted";
  }
  for (const auto& f : fine)
    for (const auto& t : store.show_point(f.point_id).trials) EXPECT_EQ(t.trial.fidelity, 0);
  for (const auto& c : coarse)
    for (const auto& t : store.show_point(c.point_id).trials) EXPECT_EQ(t.trial.fidelity, 1);

  const CampaignReport again = run_campaign(s, options(db));
  EXPECT_EQ(again.ran, 0);
  EXPECT_EQ(again.counts.complete, 8);
}

TEST(ScreenCampaign, StoppedInTheScreenItResumesWithoutRedoingATrial) {
  json j = screen_study(3);
  j["budget"] = {{"max_trials", 4}};
  const fs::path db = fresh_db("resume.sqlite");
  const CampaignReport first = run_campaign(read_study(j, "study.json"), options(db));
  EXPECT_EQ(first.end, CampaignEnd::budget) << first.message;
  EXPECT_EQ(first.ran, 4);
  j.erase("budget");  // not part of the study's identity: the same campaign goes on
  const CampaignReport second = run_campaign(read_study(j, "study.json"), options(db));
  EXPECT_EQ(second.end, CampaignEnd::finished) << second.message;
  EXPECT_EQ(second.ran, 2 + 3);
  EXPECT_EQ(second.counts.complete, 9);
  const db::Store store = db::Store::open(db.string(), db::OpenMode::read_only);
  db::Statement q = store.connection().prepare("SELECT max(attempts) FROM trials");
  ASSERT_TRUE(q.step());
  EXPECT_EQ(q.column_int64(0), 1);
}

TEST(ScreenCampaign, PromotesOnlyPassingRowsOfTheScreenLevel) {
  FidelitySpec spec;
  spec.screen_level = 1;
  spec.promote_passing = true;
  spec.promote_best = 2;
  std::vector<db::RankingRow> rows(5);
  const int passed[] = {1, 1, 1, 0, 1}, level[] = {1, 0, 1, 1, 1};
  for (int k = 0; k < 5; ++k) {
    rows[k].point_id = k + 10;
    rows[k].criteria_total = 1;
    rows[k].criteria_passed = passed[k];
    rows[k].fidelity_level = level[k];
  }
  EXPECT_EQ(promoted_point_ids(rows, spec), (std::vector<std::int64_t>{10, 12}));
  spec.promote_best.reset();
  EXPECT_EQ(promoted_point_ids(rows, spec), (std::vector<std::int64_t>{10, 12, 14}));
}

TEST(LadderCampaign, StoresLevelCostAndTheErrorsTheAnalysisComputes) {
  json j = tiny_study();
  j["replicates"] = 2;
  j["models"]["tangential"] = {"mindlin"};
  j["fidelity"] = json::parse(R"({"levels": [{"name": "reference"},
    {"name": "soft", "patches": [{"path": "/materials/glass/young", "multiply": 0.1}]}]})");
  const fs::path db = fresh_db("ladder.sqlite");
  const CampaignReport r = run_campaign(read_study(j, "study.json"), options(db));
  EXPECT_EQ(r.counts.complete, 3 * 2 * 2);
  const db::Store store = db::Store::open(db.string(), db::OpenMode::read_only);
  {
    db::Statement q = store.connection().prepare(
        "SELECT count(*) FROM trials WHERE cpu_seconds > 0 AND particle_steps = particles * steps AND particle_steps > 0");
    ASSERT_TRUE(q.step());
    EXPECT_EQ(q.column_int64(0), 12);
  }
  const SpeedErrorAnalysis a = speed_error_of_store(store, 0.05);
  EXPECT_EQ(a.level_names, (std::vector<std::string>{"reference", "soft"}));
  const auto m = std::find_if(a.measurements.begin(), a.measurements.end(),
                              [](const MeasurementSpeedError& x) { return x.measurement == "contacts.max_overlap"; });
  ASSERT_NE(m, a.measurements.end());
  ASSERT_EQ(m->levels.size(), 2u);
  ASSERT_TRUE(m->levels[1].error);
  EXPECT_GT(*m->levels[1].error, 0.5);  // E / 10 overlaps much deeper: the analysis must see it
  db::Statement q = store.connection().prepare(
      "SELECT max(error) FROM fidelity_errors WHERE fidelity_level = 1 AND name = 'contacts.max_overlap'");
  ASSERT_TRUE(q.step());
  EXPECT_NEAR(q.column_double(0), *m->levels[1].error, 1e-9);
}

}  // namespace
}  // namespace demcal::calibration
