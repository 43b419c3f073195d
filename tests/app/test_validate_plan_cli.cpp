// `demcal validate STUDY.json --workers W --threads T --db STORE` as a user meets it: a plan from a
// tiny campaign's store, and a message with a non-zero exit for every bad flag or store. Only the
// computed estimates are compared, never the wall time of a run.
#include <gtest/gtest.h>

#include "app_test_support.hpp"

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "tests/calibration/study_fixture.hpp"

namespace {

namespace fs = std::filesystem;
using demcal::app_test::Result;
using demcal::app_test::Streams;

const fs::path& dir() {
  static const fs::path d = [] {
    const fs::path p = fs::temp_directory_path() / ("demcal_validate_plan_test_" + std::to_string(getpid()));
    fs::create_directories(p);
    return p;
  }();
  return d;
}

fs::path write(const std::string& name, const nlohmann::json& j) {
  const fs::path p = dir() / name;
  std::ofstream(p) << j.dump(2);
  return p;
}

// tiny_study with 2 replicates: 12 trials.
nlohmann::json tiny() {
  nlohmann::json j = demcal::calibration::testing::tiny_study();
  j["replicates"] = 2;
  return j;
}

// A store holding the first 4 of the 12 trials, made once by `demcal run` (a budget is no part of
// the study's identity, so the study without it owns the store).
const fs::path& partial_store() {
  static const fs::path db = [] {
    nlohmann::json j = tiny();
    j["budget"] = {{"max_trials", 4}};
    const fs::path p = dir() / "partial.sqlite";
    const Result r = demcal::app_test::run_demcal("run " + write("tiny4.json", j).string() + " --db " + p.string() + " --jobs 1");
    EXPECT_EQ(r.code, 0) << r.out;
    return p;
  }();
  return db;
}

nlohmann::json plan(const std::string& flags) {
  const Result r = demcal::app_test::run_demcal(
      "validate " + write("tiny.json", tiny()).string() + " " + flags + " --db " + partial_store().string() + " --json",
      Streams::stdout_only);
  EXPECT_EQ(r.code, 0) << r.out;
  return nlohmann::json::parse(r.out);
}

TEST(ValidatePlan, TwiceTheWorkersHalveTheTimeAndFinishedTrialsCostNothing) {
  const nlohmann::json one = plan("--workers 1");
  EXPECT_EQ(one["planned"], 12);
  EXPECT_EQ(one["finished"], 4);
  EXPECT_EQ(one["to_run"], 8);
  const double mean = one["kinds"][0]["mean_cpu_seconds"];
  EXPECT_DOUBLE_EQ(one["wall_seconds"]["low"].get<double>(), 8 * mean);
  for (int w : {2, 4, 8}) {
    const nlohmann::json e = plan("--workers " + std::to_string(w));
    EXPECT_DOUBLE_EQ(e["wall_seconds"]["low"].get<double>(), 8 * mean / w) << w << " workers";
  }
  // Two threads: the range of the two-thread efficiency measured in docs/performance.md.
  const nlohmann::json two = plan("--workers 4 --threads 2");
  EXPECT_DOUBLE_EQ(two["wall_seconds"]["low"].get<double>(), 2 * mean / (2 * 0.85));
  EXPECT_DOUBLE_EQ(two["wall_seconds"]["high"].get<double>(), 2 * mean / (2 * 0.64));
}

TEST(ValidatePlan, PrintsTheExpectedWallTimeForPeople) {
  const Result r = demcal::app_test::run_demcal("validate " + write("tiny.json", tiny()).string() +
                                                " --workers 4 --threads 2 --db " + partial_store().string());
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("plan on 4 workers x 2 threads: 12 trial(s) planned, 4 finished in " + partial_store().string() +
                       ", 8 to run\n"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("8 trial(s) of equal cost on 4 worker(s) take 2 round(s)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("expected wall time on 4 workers x 2 threads: "), std::string::npos) << r.out;
}

TEST(ValidatePlan, WithoutAStoreItSaysWhyThereIsNoEstimate) {
  const Result r = demcal::app_test::run_demcal("validate " + write("tiny.json", tiny()).string() + " --workers 4");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("plan on 4 workers x 1 thread: 12 trial(s) planned, 0 finished, 12 to run\n"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("expected wall time on 4 workers x 1 thread: not estimated: it cannot be estimated without a "
                       "store"),
            std::string::npos)
      << r.out;
}

TEST(ValidatePlan, BadFlagsGiveAMessageAndANonZeroExit) {
  const std::string study = write("tiny.json", tiny()).string();
  const std::string usage =
      "usage: demcal validate STUDY.json [--workers W [--threads T] [--db STORE] [--json]] | SCENE.json";
  const std::vector<std::pair<std::string, std::string>> cases{
      {"--workers 0", "--workers: expected a whole number >= 1, got '0'"},
      {"--workers -3", "--workers: expected a whole number >= 1, got '-3'"},
      {"--workers 2.5", "--workers: expected a whole number >= 1, got '2.5'"},
      {"--workers", "--workers: expected a number after it"},
      {"--workers 4 --threads 0", "--threads: expected a whole number >= 1, got '0'"},
      {"--workers 4 --threads x", "--threads: expected a whole number >= 1, got 'x'"},
      {"--threads 2", "--threads: plans a campaign: give --workers W too (" + usage + ")"},
      {"--db s.sqlite", "--db: plans a campaign: give --workers W too (" + usage + ")"},
      {"--workers 4 --db", "--db: expected a results store after it"},
      {"--workers 4 --jobs 2", usage + "; unexpected '--jobs'"},
  };
  for (const auto& [flags, message] : cases) {
    const Result r = demcal::app_test::run_demcal("validate " + study + " " + flags);
    EXPECT_EQ(r.code, 2) << flags;
    EXPECT_EQ(r.out, "demcal validate: " + message + "\n") << flags;
  }
}

TEST(ValidatePlan, AStoreThatIsNotThisStudysIsRefused) {
  nlohmann::json other = tiny();
  other["name"] = "other";
  const std::string file = write("other.json", other).string();
  Result r = demcal::app_test::run_demcal("validate " + file + " --workers 2 --db " + partial_store().string());
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out.rfind("demcal validate: " + partial_store().string() +
                            ": holds the results of another study ('tiny', or an earlier version of this one); "
                            "expected the results of 'other' (study hash ",
                        0),
            0u)
      << r.out;

  const fs::path text = dir() / "notes.sqlite";
  std::ofstream(text) << "not a store\n";
  r = demcal::app_test::run_demcal("validate " + file + " --workers 2 --db " + text.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, "demcal validate: " + text.string() + ": not a demcal results database (file is not an SQLite database)\n");

  const fs::path missing = dir() / "missing.sqlite";
  r = demcal::app_test::run_demcal("validate " + file + " --workers 2 --db " + missing.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, "demcal validate: " + missing.string() + ": no demcal results store here (missing or empty file)\n");
  EXPECT_FALSE(fs::exists(missing));  // read-only: planning creates nothing

  const fs::path scene = write("scene.json", demcal::calibration::testing::tiny_scene());
  r = demcal::app_test::run_demcal("validate " + scene.string() + " --workers 2");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, "demcal validate: " + scene.string() + ": --workers plans the campaign of a study; this file is a scene\n");
}

}  // namespace
