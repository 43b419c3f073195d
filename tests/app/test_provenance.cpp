// Provenance as a user meets it: `demcal --version` says what was built, every trial row names its
// build, and `demcal run` refuses to resume a store of a build whose results could differ (another
// results key, or none recorded) unless --allow-version-change, naming the builds and their trials.
// A store of the same results key but another commit (a docs commit, say) resumes.
#include <gtest/gtest.h>

#include "app_test_support.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "calibration/campaign/campaign.hpp"
#include "calibration/study/study.hpp"

namespace {

namespace fs = std::filesystem;
using demcal::app_test::Result;
using demcal::app_test::run_demcal;

const fs::path kDir = fs::temp_directory_path() / ("demcal_provenance_test_" + std::to_string(getpid()));

// One bead dropped on a floor for 10 ms at two friction values: two short trials.
const char* kStudy = R"({
  "name": "provenance",
  "tests": [{"test": "custom", "duration": 0.01, "threads": 1,
    "materials": {"glass": {"density": 2500, "young": 5e7, "poisson": 0.25}},
    "interactions": [{"between": ["glass","glass"], "restitution": 0.5, "friction": 0.3}],
    "model": {"normal": "hertz", "tangential": "mindlin", "adhesion": "none", "rolling": "none"},
    "particles": [{"material": "glass", "radius": 0.005, "position": [0,0,0.006], "velocity": [0.2,0,-0.5]}],
    "walls": [{"name": "floor", "type": "plane", "point": [0,0,0], "normal": [0,0,1]}]}],
  "models": {"normal": ["hertz"], "tangential": ["mindlin"]},
  "parameters": {"friction": {"path": "/interactions/0/friction", "low": 0.1, "high": 0.7}},
  "design": {"type": "full_factorial", "levels": 2},
  "targets": [{"measurement": "particles.max_speed", "value": 0.3, "tolerance": 0.1}],
  "jobs": 1
})";

struct Paths {
  fs::path study, db;
};

Paths fresh(const std::string& name) {
  fs::create_directories(kDir);
  Paths p{kDir / (name + ".json"), kDir / (name + ".sqlite")};
  std::ofstream(p.study) << kStudy;
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(p.db.string() + suffix);
  return p;
}

// Runs the study in this process as a build stamped `build` would: the store then holds trials of it.
void run_as(const Paths& p, const demcal::db::BuildStamp& build) {
  demcal::calibration::CampaignOptions opt;
  opt.db_path = p.db.string();
  opt.jobs = 1;
  opt.cores = 1;
  opt.build = build;
  const auto report = demcal::calibration::run_campaign(demcal::calibration::load_study(p.study.string()), opt);
  ASSERT_EQ(report.counts.complete, 2);
}

// The line of `demcal --version` that starts with `label `, without the label.
std::string version_field(const std::string& label) {
  const Result r = run_demcal("--version", demcal::app_test::Streams::stdout_only);
  std::smatch m;
  const std::regex line("(^|\n)" + label + " ([^\n]*)");
  return std::regex_search(r.out, m, line) ? m[2].str() : std::string();
}

TEST(Provenance, VersionNamesTheBuild) {
  const Result r = run_demcal("--version", demcal::app_test::Streams::stdout_only);
  EXPECT_EQ(r.code, 0);
  EXPECT_TRUE(std::regex_search(r.out, std::regex("^demcal [0-9]+\\.[0-9]+\\.[0-9]+\n"))) << r.out;
  EXPECT_TRUE(std::regex_search(r.out, std::regex("\ncommit ([0-9a-f]{12}(-dirty)?|unknown)\n"))) << r.out;
  EXPECT_TRUE(std::regex_search(r.out, std::regex("\nbuild [A-Za-z]*, [^\n]+\n"))) << r.out;
  EXPECT_TRUE(std::regex_search(r.out, std::regex("\ncontact laws [^\n]+, picked at load time\n"))) << r.out;
  EXPECT_TRUE(std::regex_search(r.out, std::regex("\nresults key [0-9a-f]{16} \\("))) << r.out;
}

TEST(Provenance, EveryTrialStoresTheBuildThatRanIt) {
  const Paths p = fresh("stamped");
  const Result run = run_demcal("run " + p.study.string() + " --db " + p.db.string());
  ASSERT_EQ(run.code, 0) << run.out;
  const std::string key = version_field("results key").substr(0, 16);
  const std::string commit = version_field("commit");
  const std::string version = version_field("demcal");
  const Result builds = run_demcal("builds " + p.db.string(), demcal::app_test::Streams::stdout_only);
  EXPECT_EQ(builds.out, "results key " + key + " (demcal " + version + ", commit " + commit + "): 2 trial(s), ids 1..2\n");
  const Result show = run_demcal("show " + p.db.string() + " 1", demcal::app_test::Streams::stdout_only);
  EXPECT_NE(show.out.find("  build " + version + ' ' + commit + " key " + key + '\n'), std::string::npos) << show.out;
}

TEST(Provenance, ResumeRefusesAStoreOfAnotherResultsKey) {
  const Paths p = fresh("other_key");
  run_as(p, {"0.0.9", "0123456789ab", "feedfacefeedface"});
  const std::string key = version_field("results key").substr(0, 16);
  const std::string me = "results key " + key + " (demcal " + version_field("demcal") + ", commit " +
                         version_field("commit") + ")";
  const Result refused = run_demcal("run " + p.study.string() + " --db " + p.db.string());
  EXPECT_EQ(refused.code, 2);
  EXPECT_EQ(refused.out, "demcal run: " + p.db.string() +
                             ": finished trials were stored by a build whose results could differ from this one's, " +
                             me + ":\n  results key feedfacefeedface (demcal 0.0.9, commit 0123456789ab): 2 trial(s), "
                                  "ids 1..2\nrun with --allow-version-change to add this build's trials to the same "
                                  "store anyway, or give a new --db FILE\n");

  // With the flag it goes on, and says so; the stored trials keep their build.
  const Result allowed = run_demcal("run " + p.study.string() + " --db " + p.db.string() + " --allow-version-change");
  EXPECT_EQ(allowed.code, 0) << allowed.out;
  EXPECT_NE(allowed.out.find("--allow-version-change: adding this build's trials anyway"), std::string::npos);
  const Result builds = run_demcal("builds " + p.db.string(), demcal::app_test::Streams::stdout_only);
  EXPECT_EQ(builds.out, "results key feedfacefeedface (demcal 0.0.9, commit 0123456789ab): 2 trial(s), ids 1..2\n");
}

TEST(Provenance, ResumeRefusesTrialsOfNoRecordedBuild) {
  // What a store written before builds were recorded holds: finished trials with no results key.
  const Paths p = fresh("no_key");
  run_as(p, {});
  const Result refused = run_demcal("run " + p.study.string() + " --db " + p.db.string());
  EXPECT_EQ(refused.code, 2);
  EXPECT_NE(refused.out.find("\n  unknown build (stored before demcal recorded builds): 2 trial(s), ids 1..2\n"),
            std::string::npos)
      << refused.out;
}

TEST(Provenance, SameResultsKeyFromAnotherCommitResumes) {
  // A commit that touched only docs or tests keeps the results key: the campaign goes on.
  const Paths p = fresh("same_key");
  run_as(p, {"0.1.0", "0000docs0000", version_field("results key").substr(0, 16)});
  const Result resumed = run_demcal("run " + p.study.string() + " --db " + p.db.string());
  EXPECT_EQ(resumed.code, 0) << resumed.out;
  EXPECT_EQ(resumed.out.find("results could differ"), std::string::npos) << resumed.out;
}

}  // namespace
