// The expected wall time of a campaign from the costs in its store: a tiny campaign is run into a real
// store, then planned. Only computed estimates are compared, never the wall time of a run.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <unistd.h>

#include "calibration/campaign/campaign.hpp"
#include "calibration/analysis/campaign_estimate.hpp"
#include "calibration/study/stages.hpp"
#include "db/store.hpp"
#include "db/trial_costs.hpp"
#include "kernel/common/input_error.hpp"
#include "study_fixture.hpp"

namespace demcal::calibration {
namespace {

namespace fs = std::filesystem;
using testing::tiny_study;

fs::path fresh_db(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("demcal_campaign_estimate_test_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path p = dir / name;
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(p.string() + suffix);
  return p;
}

// One trial at a time, so that every trial stores its CPU seconds.
void run_trials(const Study& study, const fs::path& db) {
  CampaignOptions o;
  o.db_path = db.string();
  o.jobs = 1;
  o.cores = 1;
  run_campaign(study, o);
}

db::StoredCosts costs_of(const fs::path& db) {
  return db::stored_costs(db::Store::open(db.string(), db::OpenMode::read_only));
}

// tiny_study with 2 replicates: 2 combinations x 3 friction levels x 2 = 12 trials; the budget runs 4.
Study tiny(std::optional<int> max_trials = std::nullopt) {
  auto j = tiny_study();
  j["replicates"] = 2;
  if (max_trials) j["budget"] = {{"max_trials", *max_trials}};
  return read_study(j, "study.json");
}

db::TrialCost complete_trial(double cpu_seconds, const std::string& tangential = "mindlin", int level = 0) {
  db::TrialCost c;
  c.normal = "hertz";
  c.tangential = tangential;
  c.adhesion = "none";
  c.rolling = "none";
  c.fidelity_level = level;
  c.wall_seconds = cpu_seconds;
  c.cpu_seconds = cpu_seconds;
  c.particles = 2;
  c.steps = 100;
  c.particle_steps = 200;
  return c;
}

TEST(CampaignEstimate, HalvesWithTwiceTheWorkersAndCountsNoFinishedTrial) {
  const fs::path db = fresh_db("half.sqlite");
  run_trials(tiny(4), db);
  const db::StoredCosts stored = costs_of(db);
  ASSERT_EQ(stored.trials.size(), 4u);

  const CampaignEstimate one = estimate_campaign(tiny(), &stored, {1, 1});
  EXPECT_EQ(one.planned, 12);
  EXPECT_EQ(one.finished, 4);
  EXPECT_EQ(one.to_run, 8);
  EXPECT_FALSE(one.at_most);
  ASSERT_EQ(one.kinds.size(), 1u);
  EXPECT_EQ(one.kinds[0].measured, 4);
  EXPECT_EQ(one.kinds[0].from_wall, 0);
  const double mean = one.kinds[0].mean_cpu_seconds;
  ASSERT_GT(mean, 0.0);
  ASSERT_TRUE(one.wall_low_seconds && one.wall_high_seconds);
  // The 8 trials left, one after another; the 4 finished ones cost nothing.
  EXPECT_DOUBLE_EQ(*one.wall_low_seconds, 8 * mean);
  EXPECT_DOUBLE_EQ(*one.wall_high_seconds, 8 * mean);
  for (int w : {2, 4, 8}) {
    const CampaignEstimate e = estimate_campaign(tiny(), &stored, {w, 1});
    EXPECT_DOUBLE_EQ(*e.wall_low_seconds, *one.wall_low_seconds / w) << w << " workers";
  }
  // More workers than trials: one round.
  EXPECT_DOUBLE_EQ(*estimate_campaign(tiny(), &stored, {16, 1}).wall_low_seconds, mean);

  // The rest run: nothing is left to cost.
  run_trials(tiny(), db);
  const db::StoredCosts all = costs_of(db);
  const CampaignEstimate done = estimate_campaign(tiny(), &all, {4, 1});
  EXPECT_EQ(done.finished, 12);
  EXPECT_EQ(done.to_run, 0);
  EXPECT_DOUBLE_EQ(*done.wall_low_seconds, 0.0);
}

TEST(CampaignEstimate, ThreadsDivideByTheMeasuredTwoThreadEfficiency) {
  db::StoredCosts stored;
  stored.trials = {complete_trial(100.0), complete_trial(300.0)};  // mean 200 CPU s
  // 10 trials left on 5 workers of 2 threads: 2 rounds of 200 / (2 e).
  const CampaignEstimate e = estimate_campaign(tiny(), &stored, {5, 2});
  EXPECT_EQ(e.to_run, 10);
  EXPECT_DOUBLE_EQ(e.kinds[0].mean_cpu_seconds, 200.0);
  EXPECT_DOUBLE_EQ(*e.wall_low_seconds, 2 * 200.0 / (2 * kTwoThreadEfficiencyHigh));
  EXPECT_DOUBLE_EQ(*e.wall_high_seconds, 2 * 200.0 / (2 * kTwoThreadEfficiencyLow));
  // One thread: the CPU seconds themselves, no range.
  const CampaignEstimate one = estimate_campaign(tiny(), &stored, {5, 1});
  EXPECT_DOUBLE_EQ(*one.wall_low_seconds, 400.0);
  EXPECT_DOUBLE_EQ(*one.wall_high_seconds, 400.0);
}

TEST(CampaignEstimate, WallSecondsStandInForMissingCpuTime) {
  db::StoredCosts stored;
  stored.trials = {complete_trial(50.0)};
  stored.trials[0].cpu_seconds.reset();
  stored.trials[0].wall_seconds = 80.0;
  const CampaignEstimate e = estimate_campaign(tiny(), &stored, {11, 1});
  EXPECT_EQ(e.kinds[0].from_wall, 1);
  EXPECT_DOUBLE_EQ(*e.wall_low_seconds, 80.0);
}

TEST(CampaignEstimate, WithoutAStoreOrAFinishedTrialItSaysWhy) {
  const CampaignEstimate none = estimate_campaign(tiny(), nullptr, {4, 2});
  EXPECT_EQ(none.to_run, 12);
  EXPECT_FALSE(none.wall_low_seconds);
  EXPECT_NE(none.why.find("cannot be estimated without a store"), std::string::npos) << none.why;

  db::StoredCosts empty;
  const CampaignEstimate e = estimate_campaign(tiny(), &empty, {4, 2});
  EXPECT_FALSE(e.wall_low_seconds);
  EXPECT_EQ(e.why, "the store has no finished trial yet to measure its cost: run one first");
}

TEST(CampaignEstimate, FailedTrialsCountInTheMeanCost) {
  // A failed trial may have run to a time limit: planned trials will fail the same way as often.
  db::StoredCosts stored;
  stored.trials = {complete_trial(10.0), complete_trial(70.0)};
  stored.trials[1].status = db::TrialStatus::failed;
  const CampaignEstimate e = estimate_campaign(tiny(), &stored, {10, 1});
  EXPECT_EQ(e.kinds[0].measured, 2);
  EXPECT_EQ(e.kinds[0].not_complete, 1);
  EXPECT_EQ(e.to_run, 10);
  EXPECT_DOUBLE_EQ(*e.wall_low_seconds, 40.0);
}

TEST(CampaignEstimate, AnOptimizerStudyIsAnUpperBoundInBatches) {
  auto j = tiny_study();
  j.erase("design");
  j["replicates"] = 2;
  j["optimizer"] = {{"method", "nlopt:LN_BOBYQA"}, {"max_evaluations", 6}};
  const Study study = read_study(j, "study.json");
  db::StoredCosts stored;
  stored.trials = {complete_trial(10.0)};
  // 4 workers: batches of 2 (the replicates), 2 combinations at once, 2 workers each: 6 rounds; the
  // stored trial shortens the first combination's last batch only.
  const CampaignEstimate e = estimate_campaign(study, &stored, {4, 1});
  EXPECT_TRUE(e.at_most);
  EXPECT_EQ(e.planned, 24);
  EXPECT_EQ(e.to_run, 23);
  EXPECT_DOUBLE_EQ(*e.wall_low_seconds, 60.0);
  // One worker: every trial after the other.
  EXPECT_DOUBLE_EQ(*estimate_campaign(study, &stored, {1, 1}).wall_low_seconds, 230.0);
  // A search that ended runs nothing more: the other one's 12 trials in 6 batches.
  stored.ended_searches.push_back({"", "hertz", "mindlin", "none", "none"});
  const CampaignEstimate ended = estimate_campaign(study, &stored, {4, 1});
  EXPECT_EQ(ended.planned, 13);
  EXPECT_EQ(ended.to_run, 12);
  EXPECT_DOUBLE_EQ(*ended.wall_low_seconds, 60.0);
}

TEST(CampaignEstimate, EachFidelityLevelCostsWhatItsOwnTrialsCost) {
  auto j = tiny_study();
  j["fidelity"] = {{"levels", {{{"name", "fine"}}, {{"name", "coarse"}, {"patches", {{{"path", "/duration"}, {"multiply", 0.5}}}}}}}};
  const Study study = read_study(j, "study.json");
  db::StoredCosts stored;
  stored.trials = {complete_trial(30.0, "mindlin", 0), complete_trial(10.0, "mindlin", 1)};
  const CampaignEstimate e = estimate_campaign(study, &stored, {1, 1});
  ASSERT_EQ(e.kinds.size(), 2u);
  EXPECT_EQ(e.kinds[0].label, "level 0 'fine'");
  EXPECT_EQ(e.kinds[1].label, "level 1 'coarse'");
  // 6 points at each level, one trial each, one finished at each level: 5 x 30 + 5 x 10.
  EXPECT_EQ(e.to_run, 10);
  EXPECT_DOUBLE_EQ(*e.wall_low_seconds, 200.0);

  stored.trials.pop_back();
  const CampaignEstimate unknown = estimate_campaign(study, &stored, {1, 1});
  EXPECT_FALSE(unknown.wall_low_seconds);
  EXPECT_EQ(unknown.why, "the store has no finished trial of level 1 'coarse' yet to measure its cost: run one first");
}

// "slide": BOBYQA over the friction, at most 8 evaluations; "settle": the friction from slide's best,
// the restitution at two levels.
nlohmann::json chain_study() {
  nlohmann::json j;
  j["name"] = "chain";
  j["models"] = {{"normal", {"hertz"}}, {"tangential", {"mindlin"}}};
  j["tests"] = nlohmann::json::array({testing::tiny_scene()});
  const nlohmann::json friction = {{"path", "/interactions/0/friction"}, {"low", 0.1}, {"high", 0.5}};
  const nlohmann::json target = nlohmann::json::array(
      {{{"name", "floor"}, {"measurement", "walls.floor.mean_force.z"}, {"value", -0.1}, {"tolerance", 0.02}}});
  nlohmann::json slide = {{"name", "slide"}, {"parameters", {{"friction", friction}}}, {"targets", target},
                          {"optimizer", {{"method", "nlopt:LN_BOBYQA"}, {"max_evaluations", 8}}}};
  nlohmann::json settle = {{"name", "settle"}, {"from", "slide"}, {"fix", {"friction"}}, {"targets", target},
                           {"design", {{"type", "full_factorial"}, {"levels", 2}}}};
  settle["parameters"] = {{"friction", friction},
                          {"restitution", {{"path", "/interactions/0/restitution"}, {"low", 0.2}, {"high", 0.6}}}};
  j["stages"] = nlohmann::json::array({slide, settle});
  return j;
}

TEST(CampaignEstimate, StagesRunOneAfterTheOtherEachAtItsOwnCost) {
  const StagedStudy staged = read_staged_study(chain_study(), "chain.json");

  db::StoredCosts stored;
  stored.trials = {complete_trial(10.0), complete_trial(20.0)};
  stored.trials[0].stage = "slide";
  stored.trials[1].stage = "settle";
  const CampaignEstimate e = estimate_staged_campaign(staged, &stored, {2, 1});
  ASSERT_EQ(e.kinds.size(), 2u);
  EXPECT_EQ(e.kinds[0].label, "stage 'slide'");
  EXPECT_EQ(e.kinds[1].label, "stage 'settle'");
  EXPECT_TRUE(e.at_most);
  EXPECT_EQ(e.planned, 10);
  EXPECT_EQ(e.to_run, 8);
  // slide: 7 evaluations one after another (one trial a batch) x 10 s; then settle: 1 trial x 20 s.
  EXPECT_DOUBLE_EQ(*e.wall_low_seconds, 90.0);
}

// A stage with no finished trial yet takes the cost of an earlier stage on the same tests (a table
// stage that re-runs the search's best points), and says so; on other tests it cannot.
TEST(CampaignEstimate, AStageWithoutTrialsOnTheSameTestsIsCostedAsTheStageThatHasThem) {
  db::StoredCosts stored;
  stored.trials = {complete_trial(10.0)};
  stored.trials[0].stage = "slide";
  const CampaignEstimate e = estimate_staged_campaign(read_staged_study(chain_study(), "chain.json"), &stored, {2, 1});
  ASSERT_TRUE(e.wall_low_seconds) << e.why;
  ASSERT_EQ(e.kinds.size(), 2u);
  EXPECT_EQ(e.kinds[1].measured, 0);
  EXPECT_EQ(e.kinds[1].costed_as, "stage 'slide'");
  EXPECT_EQ(e.kinds[1].mean_cpu_seconds, 10.0);
  // slide: 7 evaluations one after another x 10 s; then settle: its 2 trials side by side, 10 s.
  EXPECT_DOUBLE_EQ(*e.wall_low_seconds, 80.0);
  EXPECT_NE(std::find(e.notes.begin(), e.notes.end(),
                      "stage 'settle' has no finished trial of its own: costed as the trials of stage 'slide', which run the same "
                      "tests (at other parameter values, which move a trial's cost too)"),
            e.notes.end());

  nlohmann::json j = chain_study();
  j["stages"][1]["tests"] = nlohmann::json::array({testing::tiny_scene(0.02)});
  const CampaignEstimate other = estimate_staged_campaign(read_staged_study(j, "chain.json"), &stored, {2, 1});
  EXPECT_FALSE(other.wall_low_seconds);
  EXPECT_EQ(other.why, "the store has no finished trial of stage 'settle' yet to measure its cost: run one first");
}

TEST(CampaignEstimate, AStoreOfAnotherStudyIsRefused) {
  const Study study = tiny();
  db::StoredStudy other_study;
  other_study.name = "pilot";
  other_study.hash = "0123";
  const std::vector<db::StoredStudy> other{other_study};
  try {
    check_store_of_study("pilot.sqlite", other, study);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "pilot.sqlite: holds the results of another study ('pilot', or an earlier version of "
                                     "this one); expected the results of 'tiny' (study hash " + study.hash + ")");
  }
  db::StoredStudy same;
  same.name = "tiny";
  same.hash = study.hash;
  EXPECT_NO_THROW(check_store_of_study("tiny.sqlite", {same}, study));
  EXPECT_NO_THROW(check_store_of_study("new.sqlite", {}, study));
}

// A store of a study of stages may hold what an earlier version of it ran, where this version has the
// same stage at the same place (stages_store.hpp); `validate --db` takes its costs then.
TEST(CampaignEstimate, AStoreOfAnEarlierVersionOfTheStagesIsTakenWhereTheStagesAreTheSame) {
  const StagedStudy staged = read_staged_study(chain_study(), "chain.json");
  auto stage_study = [&](const std::string& stage, int position, const std::string& hash) {
    db::StoredStudy s;
    s.name = "chain/" + stage;
    s.hash = hash;
    s.staged_name = "chain";
    s.staged_hash = "an earlier version";
    s.stage = stage;
    s.position = position;
    return s;
  };
  const std::string slide = staged.stages[0].checked.hash;
  EXPECT_NO_THROW(check_store_of_staged_study("chain.sqlite", {stage_study("slide", 0, slide)}, staged));
  // settle's study follows from slide's best: only the run can compare it.
  EXPECT_NO_THROW(check_store_of_staged_study("chain.sqlite", {stage_study("slide", 0, slide), stage_study("settle", 1, "x")}, staged));
  const std::string expected = "; expected the stages of 'chain' (staged study hash " + staged.hash + ")";
  try {
    check_store_of_staged_study("chain.sqlite", {stage_study("slide", 0, "edited")}, staged);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "chain.sqlite: holds the results of stage 'slide' as an earlier version of this "
                                     "study ran it, since edited" + expected);
  }
  try {
    check_store_of_staged_study("chain.sqlite", {stage_study("slide", 1, slide)}, staged);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "chain.sqlite: holds the results of stage 'slide' of an earlier version of this "
                                     "study, which this version does not have at its place (stage 2)" + expected);
  }
  db::StoredStudy other = stage_study("slide", 0, slide);
  other.staged_name = "another";
  try {
    check_store_of_staged_study("chain.sqlite", {other}, staged);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "chain.sqlite: holds the results of another study ('chain/slide', or an earlier "
                                     "version of this one)" + expected);
  }
}

}  // namespace
}  // namespace demcal::calibration
