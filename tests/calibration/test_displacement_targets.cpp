// Seed 002's measured marker displacements as a CSV target file, and its two errors (eq. 20: sum of
// relative errors, eq. 21: sum of squared errors) as study objectives.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "calibration/scoring/scoring.hpp"
#include "calibration/study/displacement_csv.hpp"
#include "study_fixture.hpp"

namespace demcal::calibration {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir() {
  const fs::path d = fs::temp_directory_path() / ("demcal_disp_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

std::string write(const std::string& name, const std::string& text) {
  const fs::path p = temp_dir() / name;
  std::ofstream(p) << text;
  return p.string();
}

std::string error_of(const std::string& path) {
  try {
    read_marker_csv(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(MarkerCsv, ReadsMarkersAndSkipsComments) {
  const auto rows = read_marker_csv(write("ok.csv", "# twin experiment\nmarker,dx_m,dy_m\n1,0.001,-0.002\n\n12, -1e-4 ,3e-4\n"));
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].marker, 12);
  EXPECT_DOUBLE_EQ(rows[1].dx, -1e-4);
  EXPECT_DOUBLE_EQ(rows[0].dy, -0.002);
  const auto targets = marker_targets(rows, "markers", 1e-4);
  ASSERT_EQ(targets.size(), 4u);
  EXPECT_EQ(targets[3].measurement, "markers.12.dy");
  EXPECT_DOUBLE_EQ(*targets[3].value, 3e-4);
  EXPECT_DOUBLE_EQ(*targets[3].tolerance, 1e-4);
}

TEST(MarkerCsv, BadLinesNameTheFileAndTheLine) {
  const std::string bad = write("bad.csv", "marker,dx_m,dy_m\n1,0.1,0.2\n2,0.1\n");
  EXPECT_EQ(error_of(bad), bad + ":3: expected marker,dx,dy with a positive integer marker and two numbers [m], got '2,0.1'");
  const std::string word = write("word.csv", "marker,dx_m,dy_m\n1,zero,0.2\n");
  EXPECT_NE(error_of(word).find(word + ":2: expected marker,dx,dy"), std::string::npos);
  const std::string twice = write("twice.csv", "marker,dx,dy\n1,0,0\n1,0,0\n");
  EXPECT_EQ(error_of(twice), twice + ":3: marker 1 appears twice");
  const std::string header = write("header.csv", "id,x,y\n1,0,0\n");
  EXPECT_EQ(error_of(header), header + ":1: expected the header 'marker,dx_m,dy_m', got 'id,x,y'");
  EXPECT_NE(error_of((temp_dir() / "missing.csv").string()).find("cannot read"), std::string::npos);
}

TEST(MarkerCsv, AStudyExpandsACsvTargetAndReportsItsErrors) {
  const std::string csv = write("study_targets.csv", "marker,dx_m,dy_m\n1,0.001,-0.002\n");
  nlohmann::json study = testing::tiny_study();
  study["targets"] = nlohmann::json::array({{{"csv", csv}, {"measurement_prefix", "walls.floor"}}});
  study["objective"] = "sum_squared_errors";
  // The custom scene's measurement names are known, so markers under walls.floor are refused by name.
  // The error points at the csv entry that brought the name in.
  EXPECT_NE(testing::study_errors(study).find("study.json: /targets/0/csv: unknown measurement 'walls.floor.1.dx'; known: "),
            std::string::npos)
      << testing::study_errors(study);
  study["targets"][0]["csv"] = write("study_bad.csv", "marker,dx_m,dy_m\nx,1,2\n");
  EXPECT_NE(testing::study_errors(study).find("/targets/0/csv: "), std::string::npos) << testing::study_errors(study);
  study["objective"] = "least_squares";
  EXPECT_NE(testing::study_errors(study).find("/objective: unknown objective 'least_squares'"), std::string::npos);
}

TEST(Seed002Errors, ObjectiveIsEquation20Or21OverTheMarkerTargets) {
  Study s;
  s.targets = marker_targets({{1, 0.002, -0.004}}, "markers", 0.0);
  s.json = {{"objective", "sum_relative_errors"}};
  const std::vector<TrialMeasurements> trials{
      {db::TrialStatus::complete, 1.0, {{"markers.1.dx", 0.003}, {"markers.1.dy", -0.003}}}};
  const PointScores a = score_point(s, trials);
  // |0.003 - 0.002| / 0.002 + |-0.003 + 0.004| / 0.004 = 0.5 + 0.25
  EXPECT_NEAR(*a.summary.objective, 0.75, 1e-12);
  s.json["objective"] = "sum_squared_errors";
  const PointScores b = score_point(s, trials);
  EXPECT_NEAR(*b.summary.objective, 1e-6 + 1e-6, 1e-18);  // [m^2]
  // Both errors are reported and count as passed: the point's runs were stable.
  ASSERT_EQ(b.scores.size(), 4u);
  EXPECT_EQ(b.scores[2].name, "error.sum_relative_eq20");
  EXPECT_NEAR(*b.scores[2].value, 0.75, 1e-12);
  EXPECT_TRUE(b.scores[3].passed);
  // An unstable point has no errors: ranked after every stable one.
  const PointScores c = score_point(s, {{db::TrialStatus::unstable, 1.0, {}}});
  EXPECT_FALSE(c.summary.objective.has_value());
  EXPECT_FALSE(c.scores[3].passed);
}

}  // namespace
}  // namespace demcal::calibration
