// Studies of stages (calibration/study/stages.hpp, calibration/campaign/staged_campaign.hpp) on the
// sliding-sphere twin of test_optimizer_campaign.cpp: a sphere launched at 1 m/s slides on a plane
// and slows at mu g, so its mean speed over 0.04 s fixes the friction. Stage 1 finds the friction
// with BOBYQA; stage 2 takes it from stage 1's best point, fixed or as its optimiser's start. The
// checks are exact: stage 2's points must carry stage 1's best value itself, and a resumed run must
// leave stage 1's trials as they were.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <streambuf>
#include <tuple>

#include <unistd.h>

#include "calibration/campaign/staged_campaign.hpp"
#include "calibration/scoring/measurements.hpp"
#include "calibration/study/scene_runner.hpp"
#include "db/store.hpp"
#include "study_fixture.hpp"

namespace demcal::calibration {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path fresh_db(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("demcal_stages_test_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path p = dir / name;
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(p.string() + suffix);
  return p;
}

// As test_optimizer_campaign.cpp's twin: one sphere at its static Hertz overlap, launched along x.
json sliding_sphere() {
  const double r = 0.005, rho = 2500, young = 5e7, nu = 0.25, g = 9.81;
  const double m = rho * 4.0 / 3.0 * M_PI * r * r * r;
  const double e_star = young / (2.0 * (1.0 - nu * nu));
  const double overlap = std::pow(m * g / (4.0 / 3.0 * e_star * std::sqrt(r)), 2.0 / 3.0);
  json scene = testing::tiny_scene(0.04);
  scene["interactions"][0]["restitution"] = 0.3;
  scene["particles"] = json::array(
      {{{"material", "glass"}, {"radius", r}, {"position", {0, 0, r - overlap}}, {"velocity", {1.0, 0, 0}}}});
  return scene;
}

json speed_target(double value) {
  return json::array({{{"name", "speed"}, {"measurement", "particles.mean_speed"}, {"value", value}, {"tolerance", 0.002}}});
}

// Stage "slide": BOBYQA over the friction for a speed of 0.91 m/s (mu about 0.23). Stage "settle":
// the friction fixed at slide's best, the restitution at two levels.
json staged_study() {
  json s;
  s["name"] = "chain";
  s["models"] = {{"normal", {"hertz"}}, {"tangential", {"mindlin"}}};
  s["tests"] = json::array({sliding_sphere()});
  json slide;
  slide["name"] = "slide";
  slide["parameters"] = {{"friction", {{"path", "/interactions/0/friction"}, {"low", 0.1}, {"high", 0.5}}}};
  slide["optimizer"] = {{"method", "nlopt:LN_BOBYQA"}, {"max_evaluations", 8}};
  slide["targets"] = speed_target(0.91);
  json settle;
  settle["name"] = "settle";
  settle["from"] = "slide";
  settle["fix"] = {"friction"};
  settle["parameters"] = {{"friction", {{"path", "/interactions/0/friction"}, {"low", 0.1}, {"high", 0.5}}},
                          {"restitution", {{"path", "/interactions/0/restitution"}, {"low", 0.2}, {"high", 0.6}}}};
  settle["design"] = {{"type", "full_factorial"}, {"levels", 2}};
  settle["targets"] = speed_target(0.91);
  s["stages"] = json::array({slide, settle});
  return s;
}

CampaignOptions options(const fs::path& db) {
  CampaignOptions o;
  o.db_path = db.string();
  o.jobs = 1;
  o.cores = 1;
  return o;
}

// The store's points of the stage `stage`, by the stages table: (point id, parameters).
std::vector<std::pair<std::int64_t, json>> stage_points(const db::Store& store, const std::string& stage) {
  db::Statement q = store.connection().prepare(
      "SELECT p.id, p.parameters FROM points AS p JOIN stages AS st ON st.study_id = p.study_id WHERE st.stage = ? "
      "ORDER BY p.id");
  q.bind_text(1, stage);
  std::vector<std::pair<std::int64_t, json>> out;
  while (q.step()) out.push_back({q.column_int64(0), json::parse(q.column_text(1))});
  return out;
}

double best_of_stage(const db::Store& store, const std::string& stage, const std::string& parameter) {
  db::Statement q = store.connection().prepare("SELECT best FROM stages WHERE stage = ? AND status = 'finished'");
  q.bind_text(1, stage);
  EXPECT_TRUE(q.step()) << stage;
  return json::parse(q.column_text(0)).at(0).at("parameters").at(parameter).get<double>();
}

std::string trial_state(const db::Store& store, const std::string& stage) {
  db::Statement q = store.connection().prepare(
      "SELECT group_concat(t.id || ':' || t.attempts || ':' || t.finished_at, ',') FROM trials AS t "
      "JOIN points AS p ON p.id = t.point_id JOIN stages AS st ON st.study_id = p.study_id WHERE st.stage = ?");
  q.bind_text(1, stage);
  return q.step() ? q.column_text(0) : "";
}

std::int64_t finished_trials(const db::Store& store, const std::string& stage) {
  db::Statement q = store.connection().prepare(
      "SELECT count(*) FROM trials AS t JOIN points AS p ON p.id = t.point_id JOIN stages AS st ON st.study_id = p.study_id "
      "WHERE st.stage = ? AND t.status NOT IN ('pending', 'running')");
  q.bind_text(1, stage);
  return q.step() ? q.column_int64(0) : -1;
}

TEST(Stages, TheSecondStageHoldsTheFirstStagesBestPoint) {
  const fs::path db = fresh_db("chain.sqlite");
  const StagedStudy st = read_staged_study(staged_study(), "chain.json");
  const StagedReport r = run_staged_campaign(st, options(db));
  ASSERT_EQ(r.campaign.end, CampaignEnd::finished) << r.campaign.message;
  const db::Store store = db::Store::open(db.string(), db::OpenMode::read_only);
  // Stage 1's best is the first of its ranking; it is the optimiser's best as well.
  const double best = best_of_stage(store, "slide", "friction");
  EXPECT_EQ(best, store.optimizer_runs().at(0).result.at("best").at("friction").get<double>());
  EXPECT_NEAR(best, 0.23, 0.03);  // (1 - 0.91) / (g 0.04): the sliding law, to the optimiser's few steps
  const auto settle = stage_points(store, "settle");
  ASSERT_EQ(settle.size(), 2u);
  for (const auto& [id, parameters] : settle) EXPECT_EQ(parameters.at("friction").get<double>(), best) << id;
  EXPECT_NE(settle[0].second.at("restitution"), settle[1].second.at("restitution"));
  // The stage row says where the value came from.
  db::Statement q = store.connection().prepare("SELECT from_stage, from_point_id, inherited FROM stages WHERE stage = 'settle'");
  ASSERT_TRUE(q.step());
  EXPECT_EQ(q.column_text(0), "slide");
  EXPECT_EQ(json::parse(q.column_text(2)).at("fix").at("friction").get<double>(), best);
  const auto slide = stage_points(store, "slide");
  EXPECT_TRUE(std::any_of(slide.begin(), slide.end(), [&](const auto& p) { return p.first == q.column_int64(1); }));
  // Both stages rank in the stage_ranking view, each from 1.
  db::Statement v = store.connection().prepare("SELECT stage, min(stage_rank), count(*) FROM stage_ranking GROUP BY stage ORDER BY stage");
  ASSERT_TRUE(v.step());
  EXPECT_EQ(v.column_text(0), "settle");
  EXPECT_EQ(v.column_int64(1), 1);
  EXPECT_EQ(v.column_int64(2), 2);
  ASSERT_TRUE(v.step());
  EXPECT_EQ(v.column_text(0), "slide");
}

class StartingStage : public ::testing::TestWithParam<std::string> {};

TEST_P(StartingStage, BeginsItsSearchAtTheEarlierBest) {
  const fs::path db = fresh_db("start_" + std::string(GetParam() == "ceres" ? "ceres" : "nlopt") + ".sqlite");
  json j = staged_study();
  json& settle = j["stages"][1];
  settle.erase("fix");
  settle.erase("design");
  settle["start"] = {"friction"};
  settle["parameters"].erase("restitution");
  settle["optimizer"] = {{"method", GetParam()}, {"max_evaluations", 8}};  // ceres: 3 for its first batch, 2 kept back
  const StagedReport r = run_staged_campaign(read_staged_study(j, "chain.json"), options(db));
  ASSERT_EQ(r.campaign.end, CampaignEnd::finished) << r.campaign.message;
  const db::Store store = db::Store::open(db.string(), db::OpenMode::read_only);
  const double best = best_of_stage(store, "slide", "friction");
  const auto runs = store.optimizer_runs();
  ASSERT_EQ(runs.size(), 2u);
  const json& history = runs[1].result.at("history");
  ASSERT_FALSE(history.empty());
  const auto first = store.show_point(history[0].at("point_id").get<std::int64_t>());
  // The unit coordinate round trip (value -> unit -> value) may move the last bit.
  EXPECT_NEAR(first.point.record.parameters.at("friction").get<double>(), best, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Stages, StartingStage, ::testing::Values("nlopt:LN_BOBYQA", "ceres"),
                         [](const auto& info) { return info.param == "ceres" ? std::string("ceres") : std::string("bobyqa"); });

// A stream that raises `stop` when the runner announces stage 2: Ctrl-C arriving between the stages.
class StopAtSecondStage : public std::stringbuf {
 public:
  explicit StopAtSecondStage(std::atomic<bool>& stop) : stop_(stop) {}
  int sync() override {
    if (str().find("stage 2/2") != std::string::npos) stop_ = true;
    return 0;
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    const std::streamsize out = std::stringbuf::xsputn(s, n);
    if (str().find("stage 2/2") != std::string::npos) stop_ = true;
    return out;
  }

 private:
  std::atomic<bool>& stop_;
};

TEST(Stages, AnInterruptionBetweenStagesResumesWithoutRerunningTheFirst) {
  const fs::path db = fresh_db("resume.sqlite");
  const StagedStudy st = read_staged_study(staged_study(), "chain.json");
  std::atomic<bool> stop{false};
  StopAtSecondStage buf(stop);
  std::ostream log(&buf);
  CampaignOptions first = options(db);
  first.stop = &stop;
  first.log = &log;
  const StagedReport interrupted = run_staged_campaign(st, first);
  EXPECT_EQ(interrupted.campaign.end, CampaignEnd::interrupted) << interrupted.campaign.message;
  std::string slide_before;
  std::int64_t slide_trials = 0;
  {
    const db::Store store = db::Store::open(db.string(), db::OpenMode::read_only);
    slide_before = trial_state(store, "slide");
    slide_trials = std::int64_t(stage_points(store, "slide").size());
    EXPECT_GT(slide_trials, 2);
    EXPECT_EQ(finished_trials(store, "settle"), 0);  // stage 2 ran nothing
  }
  std::ostringstream again_log;
  CampaignOptions again = options(db);
  again.log = &again_log;
  const StagedReport resumed = run_staged_campaign(st, again);
  ASSERT_EQ(resumed.campaign.end, CampaignEnd::finished) << resumed.campaign.message;
  EXPECT_EQ(resumed.campaign.ran, 2);  // the two settle trials, nothing of slide
  EXPECT_NE(again_log.str().find("stage 1/2 'slide' (chain/slide): finished in an earlier run, not run again"),
            std::string::npos)
      << again_log.str();
  const db::Store store = db::Store::open(db.string(), db::OpenMode::read_only);
  EXPECT_EQ(trial_state(store, "slide"), slide_before);  // same trials, each claimed once, finished when they were
  const double best = best_of_stage(store, "slide", "friction");
  for (const auto& [id, parameters] : stage_points(store, "settle")) EXPECT_EQ(parameters.at("friction").get<double>(), best);
}

TEST(Stages, ABudgetStopInALaterStageResumesThere) {
  const fs::path db = fresh_db("budget.sqlite");
  json j = staged_study();
  j["stages"][1]["budget"] = {{"max_trials", 1}};  // its own trials: stage 1's do not count
  const StagedReport first = run_staged_campaign(read_staged_study(j, "chain.json"), options(db));
  EXPECT_EQ(first.campaign.end, CampaignEnd::budget) << first.campaign.message;
  {
    const db::Store store = db::Store::open(db.string(), db::OpenMode::read_only);
    EXPECT_EQ(store.trial_counts().pending, 1);
  }
  j["stages"][1]["budget"] = {{"max_trials", 10}};  // a budget is no part of the study's identity
  const StagedReport second = run_staged_campaign(read_staged_study(j, "chain.json"), options(db));
  EXPECT_EQ(second.campaign.end, CampaignEnd::finished) << second.campaign.message;
  EXPECT_EQ(second.campaign.ran, 1);
}

// A design stage's combinations share the jobs: with two jobs, the table's one trial of each of two
// combinations start together (one after the other, the first would run alone on two jobs).
TEST(Stages, ADesignStagesCombinationsRunSideBySide) {
  const fs::path db = fresh_db("side_by_side.sqlite");
  json j = staged_study();
  j["models"]["tangential"] = {"mindlin", "linear_spring_coulomb"};
  j["stages"][0]["optimizer"]["max_evaluations"] = 3;
  json& table = j["stages"][1];
  table["name"] = "table";
  table.erase("design");
  table["parameters"].erase("restitution");  // friction fixed: one point a combination
  CampaignOptions o = options(db);
  o.jobs = 2;
  o.cores = 2;
  const StagedReport r = run_staged_campaign(read_staged_study(j, "chain.json"), o);
  ASSERT_EQ(r.campaign.end, CampaignEnd::finished) << r.campaign.message;
  const db::Store store = db::Store::open(db.string(), db::OpenMode::read_only);
  db::Statement q = store.connection().prepare(
      "SELECT count(*), count(DISTINCT p.study_id), max(t.started_at) < min(t.finished_at) FROM trials AS t "
      "JOIN points AS p ON p.id = t.point_id JOIN stages AS st ON st.study_id = p.study_id WHERE st.stage = 'table'");
  ASSERT_TRUE(q.step());
  EXPECT_EQ(q.column_int64(0), 2);
  EXPECT_EQ(q.column_int64(1), 2);  // a study per combination
  EXPECT_EQ(q.column_int64(2), 1) << "the second combination's trial started after the first's had finished";
  // Each combination's stage row holds its own best point.
  db::Statement b = store.connection().prepare("SELECT count(*) FROM stages WHERE stage = 'table' AND status = 'finished'");
  ASSERT_TRUE(b.step());
  EXPECT_EQ(b.column_int64(0), 2);
}

// A screen stage after another: its screen runs on its own points, though the store already holds
// level-0 points of the first stage, and it promotes its own best.
TEST(Stages, AScreenStageScreensItsOwnPoints) {
  const fs::path db = fresh_db("screen.sqlite");
  json j = staged_study();
  j["stages"][1]["fidelity"] = json::parse(R"({"mode": "screen",
    "levels": [{"name": "reference", "patches": []},
               {"name": "short", "patches": [{"path": "/duration", "multiply": 0.5}]}],
    "screen": {"level": "short", "promote": {"best": 1}}})");
  const StagedReport r = run_staged_campaign(read_staged_study(j, "chain.json"), options(db));
  ASSERT_EQ(r.campaign.end, CampaignEnd::finished) << r.campaign.message;
  const db::Store store = db::Store::open(db.string(), db::OpenMode::read_only);
  db::Statement q = store.connection().prepare(
      "SELECT p.fidelity_level, count(*) FROM points AS p JOIN stages AS st ON st.study_id = p.study_id "
      "WHERE st.stage = 'settle' GROUP BY 1 ORDER BY 1");
  ASSERT_TRUE(q.step());
  EXPECT_EQ(q.column_int64(0), 0);
  EXPECT_EQ(q.column_int64(1), 1);  // the one promoted
  ASSERT_TRUE(q.step());
  EXPECT_EQ(q.column_int64(0), 1);
  EXPECT_EQ(q.column_int64(1), 2);  // both screened
}

TEST(Stages, AStoreOfAnotherStudyIsRefused) {
  const fs::path db = fresh_db("other.sqlite");
  const Study plain = read_study(testing::tiny_study(), "tiny.json");
  run_campaign(plain, options(db));
  try {
    run_staged_campaign(read_staged_study(staged_study(), "chain.json"), options(db));
    FAIL() << "expected a refusal";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), db.string() + ": holds the results of another study ('tiny', or an earlier version of "
                                                   "this one); give a new --db FILE");
  }
}

// The chain with a third stage: the restitution again at two levels, from settle's best friction,
// against a slower speed.
json chain_with_a_third_stage() {
  json j = staged_study();
  json again = j["stages"][1];
  again["name"] = "again";
  again["from"] = "settle";
  again["targets"] = speed_target(0.9);
  j["stages"].push_back(again);
  return j;
}

std::string refusal(const json& j, const fs::path& db) {
  try {
    run_staged_campaign(read_staged_study(j, "chain.json"), options(db));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Stages, AStageAddedAfterTheOthersRanIsAllThatRuns) {
  const fs::path db = fresh_db("added.sqlite");
  ASSERT_EQ(run_staged_campaign(read_staged_study(staged_study(), "chain.json"), options(db)).campaign.end,
            CampaignEnd::finished);
  std::string slide_before, settle_before;
  {
    const db::Store store = db::Store::open(db.string(), db::OpenMode::read_only);
    slide_before = trial_state(store, "slide");
    settle_before = trial_state(store, "settle");
  }
  std::ostringstream log;
  CampaignOptions again = options(db);
  again.log = &log;
  const StagedReport r = run_staged_campaign(read_staged_study(chain_with_a_third_stage(), "chain.json"), again);
  ASSERT_EQ(r.campaign.end, CampaignEnd::finished) << r.campaign.message;
  EXPECT_EQ(r.campaign.ran, 2);  // the new stage's two points
  EXPECT_NE(log.str().find("stage 1/3 'slide' (chain/slide): finished in an earlier run, not run again"), std::string::npos)
      << log.str();
  const db::Store store = db::Store::open(db.string(), db::OpenMode::read_only);
  EXPECT_EQ(trial_state(store, "slide"), slide_before);
  EXPECT_EQ(trial_state(store, "settle"), settle_before);
  EXPECT_EQ(finished_trials(store, "again"), 2);
  // The new stage starts from the earlier version's settle.
  const double best = best_of_stage(store, "slide", "friction");
  for (const auto& [id, parameters] : stage_points(store, "again")) EXPECT_EQ(parameters.at("friction").get<double>(), best);
}

// Stage 1 stopped by its budget part way; the study then gains a stage. Stage 1 goes on with the
// trials it has: none runs twice, and it ends with the points an uninterrupted run has.
TEST(Stages, AStageAddedWhileTheFirstWasUnfinishedKeepsTheFirstsTrials) {
  const fs::path whole = fresh_db("whole.sqlite");
  ASSERT_EQ(run_staged_campaign(read_staged_study(chain_with_a_third_stage(), "chain.json"), options(whole)).campaign.end,
            CampaignEnd::finished);
  const fs::path db = fresh_db("unfinished.sqlite");
  json j = staged_study();
  j["stages"][0]["budget"] = {{"max_trials", 3}};
  ASSERT_EQ(run_staged_campaign(read_staged_study(j, "chain.json"), options(db)).campaign.end, CampaignEnd::budget);
  std::string first_three;
  {
    const db::Store store = db::Store::open(db.string(), db::OpenMode::read_only);
    first_three = trial_state(store, "slide");
    ASSERT_EQ(finished_trials(store, "slide"), 3);
  }
  const StagedReport r = run_staged_campaign(read_staged_study(chain_with_a_third_stage(), "chain.json"), options(db));
  ASSERT_EQ(r.campaign.end, CampaignEnd::finished) << r.campaign.message;
  const db::Store store = db::Store::open(db.string(), db::OpenMode::read_only);
  const db::Store reference = db::Store::open(whole.string(), db::OpenMode::read_only);
  EXPECT_EQ(trial_state(store, "slide").rfind(first_three, 0), 0u);  // its three trials first, as they were
  EXPECT_EQ(r.campaign.ran, finished_trials(reference, "slide") - 3 + 4);
  for (const char* stage : {"slide", "settle", "again"}) {
    SCOPED_TRACE(stage);
    EXPECT_EQ(finished_trials(store, stage), finished_trials(reference, stage));
    EXPECT_EQ(stage_points(store, stage).size(), stage_points(reference, stage).size());
  }
  EXPECT_EQ(best_of_stage(store, "slide", "friction"), best_of_stage(reference, "slide", "friction"));
  db::Statement q = store.connection().prepare("SELECT max(attempts) FROM trials");
  ASSERT_TRUE(q.step());
  EXPECT_EQ(q.column_int64(0), 1);
}

TEST(Stages, AStageEditedAfterItRanNeedsANewStore) {
  const fs::path db = fresh_db("edited.sqlite");
  ASSERT_EQ(run_staged_campaign(read_staged_study(staged_study(), "chain.json"), options(db)).campaign.end,
            CampaignEnd::finished);
  std::string before;
  {
    const db::Store store = db::Store::open(db.string(), db::OpenMode::read_only);
    before = trial_state(store, "slide") + "|" + trial_state(store, "settle");
  }
  json j = staged_study();
  j["stages"][0]["targets"] = speed_target(0.9);
  EXPECT_EQ(refusal(j, db), db.string() + ": holds the results of stage 'slide' as an earlier version of this study ran "
                                          "it, since edited; give a new --db FILE");
  j = staged_study();
  j["stages"][1]["targets"] = speed_target(0.9);  // known to differ only once slide's best is taken
  EXPECT_EQ(refusal(j, db).rfind(db.string() + ": holds the results of stage 'settle' ('chain/settle", 0), 0u)
      << refusal(j, db);
  j = staged_study();
  j["stages"][1]["name"] = "rest";
  EXPECT_EQ(refusal(j, db), db.string() + ": holds the results of stage 'settle' of an earlier version of this study, "
                                          "which this version does not have at its place (stage 2); give a new --db FILE");
  const db::Store store = db::Store::open(db.string(), db::OpenMode::read_only);
  EXPECT_EQ(trial_state(store, "slide") + "|" + trial_state(store, "settle"), before);  // nothing changed
  EXPECT_EQ(finished_trials(store, "rest"), 0);
}

std::string staged_errors(const json& j) {
  try {
    read_staged_study(j, "chain.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Stages, BadStagesAreRefusedWithTheirPaths) {
  EXPECT_EQ(staged_errors(staged_study()), "");
  json j = staged_study();
  j["stages"][1]["from"] = "bulk";
  EXPECT_EQ(staged_errors(j), "chain.json: /stages/1/from: expected the name of an earlier stage (slide), got 'bulk'");
  j = staged_study();
  j["stages"][1]["fix"] = {"rolling_friction"};
  EXPECT_EQ(staged_errors(j),
            "chain.json: /stages/1/fix/0: expected a parameter of stage 'slide', got 'rolling_friction'\n"
            "chain.json: /stages/1/fix/0: expected a parameter this stage declares (its \"path\" under \"parameters\"), "
            "got 'rolling_friction'");
  j = staged_study();
  j["stages"][1]["start"] = {"restitution"};
  EXPECT_EQ(staged_errors(j),
            "chain.json: /stages/1/start/0: expected a parameter of stage 'slide', got 'restitution'\n"
            "chain.json: /stages/1/start/0: \"start\" sets where an optimiser starts: this stage has no \"optimizer\" "
            "(hold it with \"fix\")");
  j = staged_study();
  j["stages"][1].erase("fix");
  EXPECT_EQ(staged_errors(j), "chain.json: /stages/1: a stage with \"from\" takes values from it: expected \"fix\" "
                              "and/or \"start\" (lists of parameter names)");
  j = staged_study();
  j["stages"][0]["targets"][0]["measurement"] = "particles.mean_sped";
  EXPECT_EQ(staged_errors(j).rfind("chain.json: /stages/0/targets/0/measurement: ", 0), 0u) << staged_errors(j);
  // Only that: the stage after it takes from a stage that did not read, and does not list what it lacks.
  EXPECT_EQ(staged_errors(j).find("is not one of"), std::string::npos) << staged_errors(j);
  EXPECT_EQ(staged_errors(j).find("expected a parameter of stage"), std::string::npos) << staged_errors(j);
  j = staged_study();
  j["replicates"] = 0;  // a default: the message points at the top level
  EXPECT_EQ(staged_errors(j).rfind("chain.json: /replicates: ", 0), 0u) << staged_errors(j);
  j = staged_study();
  j["stages"][1]["name"] = "slide";
  EXPECT_EQ(staged_errors(j).rfind("chain.json: /stages/1/name: expected a name no other stage has, got 'slide' again", 0), 0u)
      << staged_errors(j);
  j = staged_study();
  j["stages"] = json::array();
  EXPECT_EQ(staged_errors(j), "chain.json: /stages: expected a non-empty list of stages, got []");
}

// Stages that calibrate different combinations, gathered by one stage that lists them all in
// "from": stage "stick" finds mindlin's friction for 0.91 m/s, stage "slip" linear_spring_coulomb's
// for 0.95 m/s (a lower friction) and fixes the restitution at 0.4; stage "table" holds each
// combination at the best point of the stage that calibrated it. "slip" alone has a restitution:
// the mindlin point keeps the table's own 0.3.
json gathering_study() {
  json s = staged_study();
  json stick = s["stages"][0], slip = s["stages"][0];
  stick["name"] = "stick";
  stick["models"] = json::array({{{"normal", "hertz"}, {"tangential", "mindlin"}}});
  slip["name"] = "slip";
  slip["models"] = json::array({{{"normal", "hertz"}, {"tangential", "linear_spring_coulomb"}}});
  slip["targets"] = speed_target(0.95);
  slip["parameters"]["restitution"] = {{"path", "/interactions/0/restitution"}, {"value", 0.4}};
  json table;
  table["name"] = "table";
  table["from"] = {"stick", "slip"};
  table["fix"] = {"friction", "restitution"};
  table["models"] = json::array({stick["models"][0], slip["models"][0]});
  table["parameters"] = {{"friction", {{"path", "/interactions/0/friction"}, {"low", 0.1}, {"high", 0.5}}},
                         {"restitution", {{"path", "/interactions/0/restitution"}, {"value", 0.3}}}};
  table["targets"] = speed_target(0.91);
  s["stages"] = json::array({stick, slip, table});
  return s;
}

TEST(Stages, AStageFromSeveralStagesTakesEachCombinationFromTheStageThatHasIt) {
  const fs::path db = fresh_db("gather.sqlite");
  const StagedReport r = run_staged_campaign(read_staged_study(gathering_study(), "chain.json"), options(db));
  ASSERT_EQ(r.campaign.end, CampaignEnd::finished) << r.campaign.message;
  const db::Store store = db::Store::open(db.string(), db::OpenMode::read_only);
  const double stick = best_of_stage(store, "stick", "friction"), slip = best_of_stage(store, "slip", "friction");
  EXPECT_LT(slip, stick - 0.05);  // (1 - v) / (g 0.04): 0.13 against 0.23
  db::Statement q = store.connection().prepare(
      "SELECT st.from_stage, p.tangential, p.parameters FROM stages AS st JOIN points AS p ON p.study_id = st.study_id "
      "WHERE st.stage = 'table' ORDER BY st.from_stage");
  std::vector<std::tuple<std::string, std::string, json>> rows;
  while (q.step()) rows.push_back({q.column_text(0), q.column_text(1), json::parse(q.column_text(2))});
  ASSERT_EQ(rows.size(), 2u);
  const auto& [from_slip, tangential_slip, values_slip] = rows[0];
  const auto& [from_stick, tangential_stick, values_stick] = rows[1];
  EXPECT_EQ(from_slip, "slip");
  EXPECT_EQ(tangential_slip, "linear_spring_coulomb");
  EXPECT_EQ(values_slip.at("friction").get<double>(), slip);
  EXPECT_EQ(values_slip.at("restitution").get<double>(), 0.4);
  EXPECT_EQ(from_stick, "stick");
  EXPECT_EQ(tangential_stick, "mindlin");
  EXPECT_EQ(values_stick.at("friction").get<double>(), stick);
  EXPECT_EQ(values_stick.at("restitution").get<double>(), 0.3);
}

TEST(Stages, AListOfStagesIsCheckedNameByName) {
  EXPECT_EQ(staged_errors(gathering_study()), "");
  json j = gathering_study();
  j["stages"][2]["from"] = {"stick", "stick"};
  EXPECT_EQ(staged_errors(j), "chain.json: /stages/2/from/1: expected each earlier stage once, got 'stick' again");
  j = gathering_study();
  j["stages"][2]["from"] = {"stick", 3};
  EXPECT_EQ(staged_errors(j), "chain.json: /stages/2/from/1: expected the name of an earlier stage, got a number (3)");
  j = gathering_study();
  j["stages"][2]["from"] = json::array();
  EXPECT_EQ(staged_errors(j), "chain.json: /stages/2/from: expected the name of an earlier stage or a non-empty list of "
                              "them, got []");
  j = gathering_study();
  j["stages"][2]["from"] = {"stick"};  // linear_spring_coulomb and the restitution are slip's alone
  EXPECT_EQ(staged_errors(j), "chain.json: /stages/2/fix/1: expected a parameter of stage 'stick', got 'restitution'\n"
                              "chain.json: /stages/2/models: combination hertz linear_spring_coulomb none none is not "
                              "one of stage 'stick': a stage takes the best point of the same combination from its "
                              "\"from\" stage");
  j = gathering_study();
  j["stages"][2]["fix"] = {"friction", "rolling_friction"};
  EXPECT_EQ(staged_errors(j).rfind("chain.json: /stages/2/fix/1: expected a parameter of stages 'stick', 'slip', got "
                                   "'rolling_friction'",
                                   0),
            0u)
      << staged_errors(j);
}

}  // namespace
}  // namespace demcal::calibration

namespace demcal::calibration {
namespace {

// An optimizer's "start" (what a stage with "start" writes): range parameters only, inside their range,
// kept in unit coordinates of the range.
TEST(OptimizerStart, NamesRangeParametersInsideTheirRanges) {
  json j = testing::tiny_study();  // friction in [0.2, 0.6], restitution fixed
  j.erase("design");
  j["optimizer"] = {{"method", "nlopt:LN_BOBYQA"}, {"start", {{"friction", 0.3}}}};
  const Study s = read_study(j, "study.json");
  ASSERT_EQ(s.optimizer->start_unit.size(), 1u);
  EXPECT_NEAR(s.optimizer->start_unit[0], 0.25, 1e-15);
  j["optimizer"]["start"] = {{"restitution", 0.5}};
  EXPECT_EQ(testing::study_errors(j),
            "study.json: /optimizer/start/restitution: expected the name of a parameter with a range (friction), got "
            "'restitution'");
  j["optimizer"]["start"] = {{"friction", 0.7}};
  EXPECT_EQ(testing::study_errors(j).rfind("study.json: /optimizer/start/friction: ", 0), 0u) << testing::study_errors(j);
}

}  // namespace
}  // namespace demcal::calibration
