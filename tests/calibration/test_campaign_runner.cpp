// The campaign runner against a real store: every trial runs once, a second run resumes with
// nothing to do, budgets and a stop request end a run early and the next one picks up the rest.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <unistd.h>

#include "calibration/campaign/campaign.hpp"
#include "db/store.hpp"
#include "study_fixture.hpp"

namespace demcal::calibration {
namespace {

namespace fs = std::filesystem;
using testing::tiny_study;

fs::path fresh_db(const std::string& name) {
  // Per process: builds in other directories may run this suite at the same time.
  const fs::path dir = fs::temp_directory_path() / ("demcal_campaign_runner_test_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path p = dir / name;
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(p.string() + suffix);
  return p;
}

CampaignOptions options(const fs::path& db, int jobs = 2) {
  CampaignOptions o;
  o.db_path = db.string();
  o.jobs = jobs;
  o.cores = 2;
  return o;
}

TEST(CampaignRunner, TheProgressLinesFollowTheBestPoint) {
  // The progress follows the best point without re-ranking the store after each trial: the last
  // line must name the ranking's first point, after the best has changed on the way. The friction
  // does not move this scene's floor force; the restitution does (the bounce), so the points go from
  // worst to best against a target above the rebound of restitution 0.5.
  auto j = tiny_study();
  j["replicates"] = 2;
  j["parameters"] = {{"friction", {{"path", "/interactions/0/friction"}, {"value", 0.3}}},
                     {"restitution", {{"path", "/interactions/0/restitution"}, {"low", 0.2}, {"high", 0.8}}}};
  j["targets"][0]["value"] = -0.6;
  const Study s = read_study(j, "study.json");
  const fs::path db = fresh_db("progress.sqlite");
  std::ostringstream log;
  CampaignOptions o = options(db, 1);
  o.log = &log;
  ASSERT_EQ(run_campaign(s, o).end, CampaignEnd::finished);
  const db::Store store = db::Store::open(db.string(), db::OpenMode::read_only);
  std::vector<std::string> lines;
  std::istringstream in(log.str());
  for (std::string line; std::getline(in, line);)
    if (line.rfind("[", 0) == 0) lines.push_back(line);
  ASSERT_EQ(lines.size(), 12u);
  EXPECT_NE(lines.back().find("best: point " + std::to_string(store.ranking(1).at(0).point_id) + " "), std::string::npos)
      << lines.back();
  std::set<std::string> named;  // the best point each line names (the ETA after it left out)
  for (const std::string& line : lines) {
    const std::size_t from = line.find("best: point ");
    named.insert(line.substr(from, line.find("  ETA") - from));
  }
  EXPECT_GE(named.size(), 3u) << "the best did not change on the way: the check above is weak on this study\n" << log.str();
}

TEST(CampaignRunner, RunsEveryTrialOnceThenResumesWithNothingToDo) {
  auto j = tiny_study();
  j["replicates"] = 2;
  const Study s = read_study(j, "study.json");
  const fs::path db = fresh_db("once.sqlite");
  const CampaignReport first = run_campaign(s, options(db));
  EXPECT_EQ(first.end, CampaignEnd::finished) << first.message;
  EXPECT_EQ(first.ran, 12);
  EXPECT_EQ(first.counts.complete, 12);
  const CampaignReport second = run_campaign(s, options(db));
  EXPECT_EQ(second.ran, 0);
  EXPECT_EQ(second.counts.complete, 12);

  const db::Store store = db::Store::open(db.string(), db::OpenMode::read_only);
  const auto rows = store.ranking(-1);
  ASSERT_EQ(rows.size(), 6u);
  for (const auto& r : rows) {
    EXPECT_EQ(r.replicates, 2);
    EXPECT_EQ(r.criteria_total, 1);
    EXPECT_TRUE(r.objective);
  }
  for (std::size_t i = 1; i < rows.size(); ++i)
    if (rows[i].criteria_passed == rows[i - 1].criteria_passed) {
      EXPECT_LE(*rows[i - 1].objective, *rows[i].objective);
    }
  const db::PointDetail d = store.show_point(rows[0].point_id);
  ASSERT_EQ(d.trials.size(), 2u);
  EXPECT_EQ(d.trials[0].trial.attempts, 1);
  EXPECT_FALSE(d.trials[0].measurements.empty());
}

TEST(CampaignRunner, MaxTrialsStopsAndTheNextRunFinishes) {
  auto j = tiny_study();
  j["budget"] = {{"max_trials", 4}};
  const fs::path db = fresh_db("budget.sqlite");
  const CampaignReport first = run_campaign(read_study(j, "study.json"), options(db, 1));
  EXPECT_EQ(first.end, CampaignEnd::budget) << first.message;
  EXPECT_EQ(first.ran, 4);
  EXPECT_EQ(first.counts.pending, 2);
  // The budget is not part of the study's identity: raising it resumes the same campaign.
  j["budget"] = {{"max_trials", 100}};
  const CampaignReport second = run_campaign(read_study(j, "study.json"), options(db, 1));
  EXPECT_EQ(second.end, CampaignEnd::finished) << second.message;
  EXPECT_EQ(second.ran, 2);
  EXPECT_EQ(second.counts.complete, 6);
}

TEST(CampaignRunner, StopRequestClaimsNothing) {
  const fs::path db = fresh_db("stop.sqlite");
  std::atomic<bool> stop{true};
  CampaignOptions o = options(db);
  o.stop = &stop;
  const CampaignReport r = run_campaign(read_study(tiny_study(), "study.json"), o);
  EXPECT_EQ(r.end, CampaignEnd::interrupted);
  EXPECT_EQ(r.ran, 0);
  EXPECT_EQ(r.counts.pending, 6);
}

TEST(CampaignRunner, RefusesAStoreOfAnotherStudy) {
  const fs::path db = fresh_db("other.sqlite");
  run_campaign(read_study(tiny_study(), "study.json"), options(db));
  auto j = tiny_study();
  j["replicates"] = 2;
  EXPECT_THROW(run_campaign(read_study(j, "study.json"), options(db)), InputError);
}

TEST(CampaignCores, AnExplicitCountWinsThenOmpNumThreadsThenTheHardware) {
  const char* saved = std::getenv("OMP_NUM_THREADS");
  const std::string kept = saved ? saved : "";
  EXPECT_EQ(campaign_cores(3), 3);
  setenv("OMP_NUM_THREADS", "1", 1);
  EXPECT_EQ(campaign_cores(0), 1);
  EXPECT_EQ(campaign_cores(2), 2);
  // Not a positive number: as if unset.
  setenv("OMP_NUM_THREADS", "zero", 1);
  EXPECT_EQ(campaign_cores(0), std::max(1, int(std::thread::hardware_concurrency())));
  unsetenv("OMP_NUM_THREADS");
  EXPECT_EQ(campaign_cores(0), std::max(1, int(std::thread::hardware_concurrency())));
  if (saved) setenv("OMP_NUM_THREADS", kept.c_str(), 1);
}

}  // namespace
}  // namespace demcal::calibration
