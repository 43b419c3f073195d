// demcal analyze's logic on a synthetic store whose measurement is a known function of two
// parameters: y = 3 + 2 a + 5 a^2, independent of b. The quadratic surface must fit it exactly,
// rank a first with all of the variance, b with none; too few points fall back to a linear fit
// and say so; a measurement that never varies is listed, not analysed; fidelity levels are analysed
// apart, never pooled.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include <unistd.h>

#include "calibration/analysis/analysis.hpp"
#include "db/store.hpp"

namespace demcal::calibration {
namespace {

namespace fs = std::filesystem;

double response(double a) { return 3.0 + 2.0 * a + 5.0 * a * a; }

// A store with a study whose ranges are a, b in [0, 1] and one complete trial per grid point.
fs::path synthetic_store(const std::string& name, int levels) {
  const fs::path dir = fs::temp_directory_path() / ("demcal_analysis_test_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path p = dir / name;
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(p.string() + suffix);
  db::Store store = db::Store::open(p.string(), db::OpenMode::create_or_open);
  const nlohmann::json study = {{"name", "synthetic"},
                                {"parameters",
                                 {{"a", {{"path", "/a"}, {"low", 0.0}, {"high", 1.0}}},
                                  {"b", {{"path", "/b"}, {"low", 0.0}, {"high", 1.0}}},
                                  {"fixed", {{"path", "/c"}, {"value", 7.0}}}}}};
  const std::int64_t study_id = store.ensure_study("synthetic", study, "hash-" + name);
  int n = 0;
  for (int i = 0; i < levels; ++i)
    for (int j = 0; j < levels; ++j) {
      const double a = double(i) / (levels - 1), b = double(j) / (levels - 1);
      db::PointRecord point;
      point.hash = name + std::to_string(n);
      point.normal = "hertz";
      point.tangential = "mindlin";
      point.adhesion = "none";
      point.rolling = "none";
      point.parameters = {{"a", a}, {"b", b}, {"fixed", 7.0}};
      const std::int64_t pid = store.ensure_point(study_id, point);
      const std::int64_t tid = store.ensure_trial(pid, 1, 0, n, point.hash + "-t");
      db::TrialResult r;
      r.trial_id = tid;
      r.measurements = {{"y", response(a)}, {"count", 100.0}};
      store.finish_trial(r);
      ++n;
    }
  return p;
}

TEST(Analysis, QuadraticSurfaceFindsTheParameterThatMatters) {
  const fs::path p = synthetic_store("grid.sqlite", 4);
  const Analysis a = analyze_store(db::Store::open(p.string(), db::OpenMode::read_only));
  ASSERT_EQ(a.combinations.size(), 1u);
  const CombinationAnalysis& c = a.combinations[0];
  EXPECT_EQ(c.combination, "hertz mindlin none none");
  EXPECT_EQ(c.points, 16);
  EXPECT_EQ(c.parameters, (std::vector<std::string>{"a", "b"}));  // "fixed" does not vary
  EXPECT_EQ(c.constant, (std::vector<std::string>{"count"}));
  ASSERT_EQ(c.measurements.size(), 1u);
  const MeasurementSensitivity& m = c.measurements[0];
  EXPECT_EQ(m.measurement, "y");
  EXPECT_EQ(m.surface, "quadratic");
  EXPECT_TRUE(m.note.empty()) << m.note;
  // 1e-9: the response is exactly quadratic, so only rounding separates the fit from it.
  EXPECT_NEAR(m.r_squared, 1.0, 1e-9);
  ASSERT_EQ(m.parameters.size(), 2u);
  EXPECT_EQ(m.parameters[0].name, "a");
  EXPECT_NEAR(m.parameters[0].first_order, 1.0, 1e-9);
  EXPECT_NEAR(m.parameters[0].total, 1.0, 1e-9);
  EXPECT_EQ(m.parameters[1].name, "b");
  EXPECT_NEAR(m.parameters[1].total, 0.0, 1e-9);
  // Main effect of a: mean over a in {2/3, 1} minus mean over a in {0, 1/3}; of b: 0.
  const double upper = (response(2.0 / 3) + response(1.0)) / 2, lower = (response(0.0) + response(1.0 / 3)) / 2;
  EXPECT_NEAR(*m.parameters[0].main_effect, upper - lower, 1e-12);
  EXPECT_NEAR(*m.parameters[1].main_effect, 0.0, 1e-12);
  // Sobol variance of the surface over a ~ U(0, 1): Var(2 a + 5 a^2) = 4/12 + 20 (1/4 - 1/6) + 25 (1/5 - 1/9).
  EXPECT_NEAR(m.variance, 4.0 / 12 + 20.0 * (0.25 - 1.0 / 6) + 25.0 * (0.2 - 1.0 / 9), 1e-9);
}

TEST(Analysis, TooFewPointsForAQuadraticFallBackToLinearAndSaySo) {
  const fs::path p = synthetic_store("small.sqlite", 2);  // 4 points, a quadratic in 2 has 6 terms
  const Analysis a = analyze_store(db::Store::open(p.string(), db::OpenMode::read_only));
  const MeasurementSensitivity& m = a.combinations.at(0).measurements.at(0);
  EXPECT_EQ(m.surface, "linear");
  EXPECT_EQ(m.note, "too few points for a quadratic surface (4 < 6 terms): linear fit");
  EXPECT_EQ(m.parameters[0].name, "a");
  EXPECT_NEAR(m.parameters[0].total, 1.0, 1e-9);
  EXPECT_NEAR(m.parameters[1].total, 0.0, 1e-9);
  std::ostringstream table;
  print_analysis(table, a);
  EXPECT_NE(table.str().find("note: too few points for a quadratic surface (4 < 6 terms): linear fit"),
            std::string::npos)
      << table.str();
  const nlohmann::json j = to_json(a);
  EXPECT_EQ(j[0]["measurements"][0]["surface"], "linear");
  EXPECT_EQ(j[0]["measurements"][0]["parameters"][0]["name"], "a");
}

TEST(Analysis, LogRangesAreAnalysedInDecades) {
  // y = log10(E): linear in the analysed input, so a quadratic fits it exactly.
  std::vector<AnalysisPoint> points;
  for (double e : {1e6, 1e7, 1e8, 3e6, 3e7, 3e8})
    points.push_back({"x", {{"young", e}}, {{"y", std::log10(e)}}});
  const Analysis a = analyze_points(points, {{"young", 1e6, 1e9, true}});
  const MeasurementSensitivity& m = a.combinations.at(0).measurements.at(0);
  EXPECT_EQ(m.parameters[0].name, "log10(young)");
  EXPECT_NEAR(m.r_squared, 1.0, 1e-9);
  // Sobol variance over log10 E ~ U(6, 9): 9 / 12.
  EXPECT_NEAR(m.variance, 0.75, 1e-9);
}

// Level 0 answers y = 3 + 2 a + 5 a^2, level 1 ("coarse") y = 10 b on the same 4 x 4 grid. Analysed
// apart, each surface is exact and names its own parameter; pooled, neither would fit (R^2 < 1) and
// both parameters would share the variance.
TEST(Analysis, FidelityLevelsAreAnalysedApartNotPooled) {
  const fs::path dir = fs::temp_directory_path() / ("demcal_analysis_test_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path p = dir / "levels.sqlite";
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(p.string() + suffix);
  {
    db::Store store = db::Store::open(p.string(), db::OpenMode::create_or_open);
    const nlohmann::json study = {
        {"name", "levels"},
        {"parameters", {{"a", {{"path", "/a"}, {"low", 0.0}, {"high", 1.0}}}, {"b", {{"path", "/b"}, {"low", 0.0}, {"high", 1.0}}}}},
        {"fidelity", {{"levels", {{{"name", "reference"}}, {{"name", "coarse"}}}}}}};
    const std::int64_t study_id = store.ensure_study("levels", study, "hash-levels");
    int n = 0;
    for (int level = 0; level < 2; ++level)
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
          const double a = i / 3.0, b = j / 3.0;
          db::PointRecord point;
          point.hash = "levels" + std::to_string(n);
          point.normal = "hertz";
          point.tangential = "mindlin";
          point.adhesion = "none";
          point.rolling = "none";
          point.parameters = {{"a", a}, {"b", b}};
          point.fidelity_level = level;
          const std::int64_t pid = store.ensure_point(study_id, point);
          db::TrialResult r;
          r.trial_id = store.ensure_trial(pid, 1, level, n, point.hash + "-t");
          r.measurements = {{"y", level == 0 ? response(a) : 10.0 * b}};
          store.finish_trial(r);
          ++n;
        }
  }
  const Analysis a = analyze_store(db::Store::open(p.string(), db::OpenMode::read_only));
  ASSERT_EQ(a.combinations.size(), 2u);
  EXPECT_EQ(a.level_names, (std::vector<std::string>{"reference", "coarse"}));
  for (int level = 0; level < 2; ++level) {
    const CombinationAnalysis& c = a.combinations[std::size_t(level)];
    EXPECT_EQ(c.fidelity_level, level);
    EXPECT_EQ(c.points, 16);
    const MeasurementSensitivity& m = c.measurements.at(0);
    EXPECT_NEAR(m.r_squared, 1.0, 1e-9) << "level " << level;
    EXPECT_EQ(m.parameters.at(0).name, level == 0 ? "a" : "b");
    EXPECT_NEAR(m.parameters.at(0).total, 1.0, 1e-9);
    EXPECT_NEAR(m.parameters.at(1).total, 0.0, 1e-9);
  }
  std::ostringstream table;
  print_analysis(table, a);
  EXPECT_NE(table.str().find("each fidelity level is analysed on its own"), std::string::npos) << table.str();
  EXPECT_NE(table.str().find("== hertz mindlin none none at fidelity level 1 (coarse): 16 point(s)"), std::string::npos)
      << table.str();
  const nlohmann::json j = to_json(a);
  EXPECT_EQ(j[1]["fidelity_level"], 1);
  EXPECT_EQ(j[1]["fidelity_name"], "coarse");
}

}  // namespace
}  // namespace demcal::calibration
