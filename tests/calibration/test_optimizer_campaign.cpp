// Optimizer campaigns against a real store and a real (tiny) scene. Twin experiment: a sphere
// launched sliding on a plane decelerates at mu g (test_friction.cpp checks that law), so its
// mean speed after 0.04 s is a monotone function of the friction coefficient. The scene is run
// once at mu = 0.23, its speed becomes the target, and NLopt and Ceres must recover mu = 0.23
// within 5 % from a search over [0.1, 0.5]. A campaign stopped by its budget and resumed stores
// no evaluation twice and ends where an uninterrupted one does.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include <unistd.h>

#include "calibration/campaign/campaign.hpp"
#include "calibration/campaign/optimizer_campaign.hpp"
#include "calibration/report/report_html.hpp"
#include "calibration/scoring/measurements.hpp"
#include "calibration/study/scene_runner.hpp"
#include "db/store.hpp"
#include "study_fixture.hpp"

namespace demcal::calibration {
namespace {

namespace fs = std::filesystem;

// Not the centre of the search range (0.3), where both optimisers start.
constexpr double kTrueFriction = 0.23;

fs::path fresh_db(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("demcal_optimizer_campaign_test_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path p = dir / name;
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(p.string() + suffix);
  return p;
}

// One glass sphere (r = 5 mm) launched at 1 m/s along x, resting at its static Hertz overlap on
// the floor. Sliding lasts 2 v0 / (7 mu g) = 0.058 s at mu = 0.5, longer than the 0.04 s run, so
// over the whole search range the speed at the end is v0 - mu g t.
nlohmann::json sliding_sphere(double friction) {
  const double r = 0.005, rho = 2500, young = 5e7, nu = 0.25, g = 9.81;
  const double m = rho * 4.0 / 3.0 * M_PI * r * r * r;
  const double e_star = young / (2.0 * (1.0 - nu * nu));  // sphere on a wall of the same material
  const double overlap = std::pow(m * g / (4.0 / 3.0 * e_star * std::sqrt(r)), 2.0 / 3.0);
  nlohmann::json scene = testing::tiny_scene(0.04);
  scene["interactions"][0]["friction"] = friction;
  scene["interactions"][0]["restitution"] = 0.3;
  scene["particles"] = nlohmann::json::array(
      {{{"material", "glass"}, {"radius", r}, {"position", {0, 0, r - overlap}}, {"velocity", {1.0, 0, 0}}}});
  return scene;
}

double measured_speed(double friction) {
  const auto m = scene_measurements(run_scene(sliding_sphere(friction), "twin.json"));
  return m.at("particles.mean_speed");
}

nlohmann::json twin_study(const std::string& method, double target_speed) {
  nlohmann::json s;
  s["name"] = "twin";
  s["tests"] = nlohmann::json::array({sliding_sphere(0.2)});  // the friction is set per point
  s["models"] = {{"normal", {"hertz"}}, {"tangential", {"mindlin"}}};
  s["parameters"] = {{"friction", {{"path", "/interactions/0/friction"}, {"low", 0.1}, {"high", 0.5}}}};
  s["optimizer"] = {{"method", method}, {"max_evaluations", 40}, {"xtol_rel", 1e-4}};
  // Tolerance: 0.1 % of the speed, the size of a friction error of about 0.003 (the speed moves
  // by g t = 0.39 m/s per unit of mu).
  s["targets"] = nlohmann::json::array({{{"name", "speed"},
                                         {"measurement", "particles.mean_speed"},
                                         {"value", target_speed},
                                         {"tolerance", 1e-3 * target_speed}}});
  return s;
}

CampaignOptions options(const fs::path& db) {
  CampaignOptions o;
  o.db_path = db.string();
  o.jobs = 2;
  o.cores = 2;
  return o;
}

double best_friction(const db::Store& store) {
  const auto runs = store.optimizer_runs();
  EXPECT_EQ(runs.size(), 1u);
  return runs.at(0).result.at("best").at("friction").get<double>();
}

TEST(TwinExperiment, SpeedDependsOnFrictionAsSlidingPredicts) {
  // The premise of the twin: at mu the speed is v0 - mu g t (to 1 %: the sphere's small bounce
  // at the start and the tangential spring's elastic stage).
  for (double mu : {0.1, 0.3, 0.5}) EXPECT_NEAR((1.0 - measured_speed(mu)) / (mu * 9.81 * 0.04), 1.0, 0.01) << mu;
}

TEST(TwinExperiment, NloptBobyqaRecoversTheFriction) {
  const fs::path db = fresh_db("nlopt.sqlite");
  const Study s = read_study(twin_study("nlopt:LN_BOBYQA", measured_speed(kTrueFriction)), "twin.json");
  const CampaignReport r = run_campaign(s, options(db));
  EXPECT_EQ(r.end, CampaignEnd::finished) << r.message;
  const db::Store store = db::Store::open(db.string(), db::OpenMode::read_only);
  // 5 %: a useful calibration's bar. The speed is near-linear in mu, so the optimiser lands far closer.
  EXPECT_NEAR(best_friction(store) / kTrueFriction, 1.0, 0.05);
  const auto top = store.ranking(1);
  ASSERT_EQ(top.size(), 1u);
  EXPECT_NEAR(top[0].parameters["friction"].get<double>() / kTrueFriction, 1.0, 0.05);
  EXPECT_EQ(top[0].point_id, *store.optimizer_runs()[0].best_point_id);
}

TEST(TwinExperiment, CeresRecoversTheFrictionWithAStandardError) {
  const fs::path db = fresh_db("ceres.sqlite");
  auto j = twin_study("ceres", measured_speed(kTrueFriction));
  j["optimizer"]["relative_step"] = 0.02;
  const Study s = read_study(j, "twin.json");
  const CampaignReport r = run_campaign(s, options(db));
  EXPECT_EQ(r.end, CampaignEnd::finished) << r.message;
  const db::Store store = db::Store::open(db.string(), db::OpenMode::read_only);
  EXPECT_NEAR(best_friction(store) / kTrueFriction, 1.0, 0.05);
  const auto run = store.optimizer_runs().at(0);
  ASSERT_TRUE(run.result.contains("standard_errors")) << run.result.dump();
  // The residual is (speed - target) / tol with d speed / d mu = -g t, so the friction's standard
  // error is tol / (g t) = 1e-3 x 0.91 / 0.39 = 2.3e-3; 10 %: the slope from differences of a
  // sampled DEM run.
  const double se = run.result["standard_errors"]["friction"].get<double>();
  const double expected = 1e-3 * measured_speed(kTrueFriction) / (9.81 * 0.04);
  EXPECT_NEAR(se / expected, 1.0, 0.1) << run.result.dump();
  EXPECT_DOUBLE_EQ(run.result["correlation"][0][0].get<double>(), 1.0);
}

TEST(TwinExperiment, CeresStoresThePackingNoiseOfItsReplicates) {
  // Two replicates of a scene of explicit particles are the same run, so the packing moves the
  // estimate by nothing; one target for one parameter leaves no degrees of freedom for a scatter.
  const fs::path db = fresh_db("ceres_replicates.sqlite");
  auto j = twin_study("ceres", measured_speed(kTrueFriction));
  j["optimizer"]["relative_step"] = 0.02;
  j["replicates"] = 2;
  const CampaignReport r = run_campaign(read_study(j, "twin.json"), options(db));
  EXPECT_EQ(r.end, CampaignEnd::finished) << r.message;
  const auto run = db::Store::open(db.string(), db::OpenMode::read_only).optimizer_runs().at(0);
  ASSERT_TRUE(run.result.contains("standard_errors_one_packing")) << run.result.dump();
  EXPECT_EQ(run.result["packing_replicates"], 2);
  EXPECT_EQ(run.result["standard_errors_one_packing"]["friction"].get<double>(), 0.0);
  EXPECT_GT(run.result["standard_errors"]["friction"].get<double>(), 0.0);
  EXPECT_FALSE(run.result.contains("standard_errors_from_scatter"));
  // The report tabulates the fit with its errors.
  const std::string html = report_html(db::Store::open(db.string(), db::OpenMode::read_only));
  const std::size_t table = html.find("<table id=\"least-squares\">");
  ASSERT_NE(table, std::string::npos);
  const std::string rows = html.substr(table, html.find("</table>", table) - table);
  EXPECT_NE(rows.find("<td>friction</td>"), std::string::npos) << rows;
  EXPECT_NE(rows.find("&plusmn;&nbsp;0</td>"), std::string::npos) << rows;  // the identical replicates' packing error
}

TEST(OptimizerCampaign, ResumeAfterTheBudgetStoresNoEvaluationTwice) {
  const double target = measured_speed(kTrueFriction);
  auto j = twin_study("nlopt:LN_BOBYQA", target);
  j["replicates"] = 2;
  const fs::path whole = fresh_db("whole.sqlite"), split = fresh_db("split.sqlite");
  const CampaignReport uninterrupted = run_campaign(read_study(j, "twin.json"), options(whole));
  ASSERT_EQ(uninterrupted.end, CampaignEnd::finished) << uninterrupted.message;

  j["budget"] = {{"max_trials", 6}};
  const CampaignReport first = run_campaign(read_study(j, "twin.json"), options(split));
  EXPECT_EQ(first.end, CampaignEnd::budget) << first.message;
  EXPECT_EQ(first.ran, 6);
  j.erase("budget");
  const CampaignReport second = run_campaign(read_study(j, "twin.json"), options(split));
  EXPECT_EQ(second.end, CampaignEnd::finished) << second.message;
  EXPECT_EQ(first.ran + second.ran, uninterrupted.ran);
  // A third run has nothing left to run: the whole path is replayed from the store.
  const CampaignReport third = run_campaign(read_study(j, "twin.json"), options(split));
  EXPECT_EQ(third.ran, 0);

  const db::Store a = db::Store::open(whole.string(), db::OpenMode::read_only);
  const db::Store b = db::Store::open(split.string(), db::OpenMode::read_only);
  EXPECT_EQ(a.trial_counts().complete, b.trial_counts().complete);
  EXPECT_EQ(b.trial_counts().total(), b.trial_counts().complete);
  // Every trial was claimed once, and each point has exactly its two replicates, replicate r with
  // the same packing seed at every point (common random numbers) and the two replicates' differing.
  const auto rows = b.ranking(-1);
  std::set<std::string> seen;
  std::map<int, std::set<std::int64_t>> seeds;
  for (const auto& row : rows) {
    EXPECT_TRUE(seen.insert(row.parameters.dump()).second) << "point evaluated twice: " << row.parameters.dump();
    const db::PointDetail d = b.show_point(row.point_id);
    ASSERT_EQ(d.trials.size(), 2u);
    for (const auto& t : d.trials) {
      EXPECT_EQ(t.trial.attempts, 1);
      seeds[t.trial.replicate].insert(t.trial.seed);
    }
  }
  ASSERT_EQ(seeds.size(), 2u);
  EXPECT_EQ(seeds[1].size(), 1u);
  EXPECT_EQ(seeds[2].size(), 1u);
  EXPECT_NE(*seeds[1].begin(), *seeds[2].begin());
  // The same path, so the same ranking and the same optimiser summary.
  const auto rows_a = a.ranking(-1);
  ASSERT_EQ(rows_a.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows_a[i].parameters, rows[i].parameters);
    EXPECT_EQ(rows_a[i].objective, rows[i].objective);
  }
  EXPECT_EQ(a.optimizer_runs().at(0).result["history"], b.optimizer_runs().at(0).result["history"]);
  EXPECT_EQ(a.optimizer_runs().at(0).evaluations, b.optimizer_runs().at(0).evaluations);
}

TEST(OptimizerCampaign, RaisingMaxEvaluationsContinuesTheSamePath) {
  auto j = twin_study("nlopt:LN_BOBYQA", measured_speed(kTrueFriction));
  const fs::path whole = fresh_db("max_whole.sqlite"), grown = fresh_db("max_grown.sqlite");
  const CampaignReport full = run_campaign(read_study(j, "twin.json"), options(whole));
  j["optimizer"]["max_evaluations"] = 3;
  const CampaignReport first = run_campaign(read_study(j, "twin.json"), options(grown));
  EXPECT_EQ(first.ran, 3);
  EXPECT_EQ(db::Store::open(grown.string(), db::OpenMode::read_only).optimizer_runs().at(0).status,
            "max_evaluations");
  // Same study identity (max_evaluations is not part of it), so the same store resumes it.
  j["optimizer"]["max_evaluations"] = 40;
  const CampaignReport second = run_campaign(read_study(j, "twin.json"), options(grown));
  EXPECT_EQ(first.ran + second.ran, full.ran);
  EXPECT_EQ(db::Store::open(whole.string(), db::OpenMode::read_only).optimizer_runs().at(0).result["history"],
            db::Store::open(grown.string(), db::OpenMode::read_only).optimizer_runs().at(0).result["history"]);
}

// Two combinations, one replicate, two jobs: both searches run at once. Each must follow the path
// it follows alone (the same points in the same order, the same best), and a budget stop with both
// running resumes to the same store as the uninterrupted run.
nlohmann::json two_combination_twin() {
  auto j = twin_study("nlopt:LN_BOBYQA", measured_speed(kTrueFriction));
  j["models"] = {{"normal", {"hertz"}}, {"tangential", {"mindlin", "linear_spring_coulomb"}}};
  j["optimizer"]["max_evaluations"] = 12;
  return j;
}

// Per combination (by tangential model): the parameters of the points its optimiser asked for,
// in its order, then its best objective.
std::map<std::string, std::vector<std::string>> search_paths(const fs::path& db) {
  const db::Store store = db::Store::open(db.string(), db::OpenMode::read_only);
  std::map<std::string, std::vector<std::string>> out;
  for (const db::OptimizerRunRecord& run : store.optimizer_runs()) {
    auto& path = out[run.tangential];
    for (const auto& h : run.result.at("history"))
      path.push_back(store.show_point(h.at("point_id").get<std::int64_t>()).point.record.parameters.dump());
    path.push_back("best " + std::to_string(run.best_objective.value_or(-1)));
  }
  return out;
}

TEST(OptimizerCampaign, CombinationsSearchedAtOnceFollowTheirOwnPaths) {
  const Study study = read_study(two_combination_twin(), "twin.json");
  const fs::path alone = fresh_db("paths_alone.sqlite"), together = fresh_db("paths_together.sqlite");
  CampaignOptions one = options(alone);
  one.jobs = 1;
  one.cores = 1;
  ASSERT_EQ(run_campaign(study, one).end, CampaignEnd::finished);
  std::ostringstream log;
  CampaignOptions two = options(together);
  two.log = &log;
  const CampaignReport r = run_campaign(study, two);
  ASSERT_EQ(r.end, CampaignEnd::finished) << r.message;
  EXPECT_NE(log.str().find("2 job(s) x 1 thread(s), 2 combinations searched at once"), std::string::npos) << log.str();
  const auto a = search_paths(alone), b = search_paths(together);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a, b);
  EXPECT_GT(a.at("mindlin").size(), 3u);  // the searches took several steps, not just their start
}

TEST(OptimizerCampaign, ABudgetStopWithSearchesAtOnceResumesToTheSameStore) {
  auto j = two_combination_twin();
  const fs::path whole = fresh_db("at_once_whole.sqlite"), split = fresh_db("at_once_split.sqlite");
  const CampaignReport uninterrupted = run_campaign(read_study(j, "twin.json"), options(whole));
  ASSERT_EQ(uninterrupted.end, CampaignEnd::finished) << uninterrupted.message;
  j["budget"] = {{"max_trials", 5}};
  const CampaignReport first = run_campaign(read_study(j, "twin.json"), options(split));
  EXPECT_EQ(first.end, CampaignEnd::budget) << first.message;
  EXPECT_EQ(first.ran, 5);  // the budget counts the trials both searches have running
  j.erase("budget");
  const CampaignReport second = run_campaign(read_study(j, "twin.json"), options(split));
  EXPECT_EQ(second.end, CampaignEnd::finished) << second.message;
  EXPECT_EQ(first.ran + second.ran, uninterrupted.ran);
  EXPECT_EQ(search_paths(whole), search_paths(split));
  const db::Store b = db::Store::open(split.string(), db::OpenMode::read_only);
  EXPECT_EQ(b.trial_counts().total(), b.trial_counts().complete);
}

TEST(OptimizerCampaign, StopRequestRunsNothingAndSaysSo) {
  const fs::path db = fresh_db("stop.sqlite");
  std::atomic<bool> stop{true};
  CampaignOptions o = options(db);
  o.stop = &stop;
  const CampaignReport r = run_campaign(read_study(twin_study("ceres", 0.9), "twin.json"), o);
  EXPECT_EQ(r.end, CampaignEnd::interrupted) << r.message;
  EXPECT_EQ(r.ran, 0);
  const db::Store store = db::Store::open(db.string(), db::OpenMode::read_only);
  const auto runs = store.optimizer_runs();
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].status, "stopped");
  EXPECT_EQ(runs[0].message, "interrupted");
  // The first batch was enqueued and is left pending for the next run.
  EXPECT_EQ(r.counts.pending, 3);
}

TEST(OptimizerCampaign, TargetResiduals) {
  Target value;
  value.value = 2.0;
  value.tolerance = 0.5;
  EXPECT_DOUBLE_EQ(target_residual(value, 3.0), 2.0);
  Target range;
  range.low = 1.0;
  range.high = 3.0;
  EXPECT_DOUBLE_EQ(target_residual(range, 2.5), 0.0);
  EXPECT_DOUBLE_EQ(target_residual(range, 4.0), 1.0);
  EXPECT_DOUBLE_EQ(target_residual(range, 0.5), -0.5);
}

TEST(OptimizerCampaign, StudyNeedsATarget) {
  auto j = twin_study("nlopt:LN_BOBYQA", 0.9);
  j.erase("targets");
  EXPECT_EQ(testing::study_errors(j),
            "study.json: /optimizer: an optimizer needs at least one target (\"targets\") to minimise, got none")
      << testing::study_errors(j);
}

}  // namespace
}  // namespace demcal::calibration
