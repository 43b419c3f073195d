// `demcal run` as a user meets it: a campaign killed with SIGKILL in the middle and started again
// ends with every trial complete exactly once and the same ranking as a run never interrupted.
#include <gtest/gtest.h>

#include "app_test_support.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "kernel/contact/registry.hpp"

namespace {

namespace fs = std::filesystem;

// Per process: builds in other directories may run this suite at the same time.
const fs::path kDir = fs::temp_directory_path() / ("demcal_campaign_test_" + std::to_string(getpid()));

// Two beads bouncing on a floor for 0.2 s: about a tenth of a second per trial, long enough to be
// killed in the middle of a campaign of eight. One thread per trial keeps results bitwise
// reproducible, which is what lets the two rankings be compared exactly.
const char* kStudy = R"({
  "name": "kill_and_resume",
  "tests": [{"test": "custom", "duration": 0.2, "threads": 1,
    "materials": {"glass": {"density": 2500, "young": 5e7, "poisson": 0.25}},
    "interactions": [{"between": ["glass","glass"], "restitution": 0.5, "friction": 0.3}],
    "model": {"normal": "hertz", "tangential": "mindlin", "adhesion": "none", "rolling": "none"},
    "particles": [{"material": "glass", "radius": 0.005, "position": [0,0,0.006], "velocity": [0.2,0,-0.5]},
                  {"material": "glass", "radius": 0.005, "position": [0.02,0,0.006], "velocity": [-0.2,0,-0.5]}],
    "walls": [{"name": "floor", "type": "plane", "point": [0,0,0], "normal": [0,0,1]}]}],
  "models": {"normal": ["hertz"], "tangential": ["mindlin", "linear_spring_coulomb"]},
  "parameters": {"friction": {"path": "/interactions/0/friction", "low": 0.1, "high": 0.7}},
  "design": {"type": "full_factorial", "levels": 2},
  "replicates": 2,
  "targets": [{"measurement": "walls.floor.mean_force.x", "range": [-0.001, 0.001]},
              {"measurement": "particles.max_speed", "value": 0.3, "tolerance": 0.1}],
  "jobs": 2
})";

using demcal::app_test::Result;

Result run(const std::string& args) { return demcal::app_test::run_demcal(args, demcal::app_test::Streams::stdout_only); }

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Starts `demcal run` with stderr into `log`; returns the child's pid.
pid_t start_run(const fs::path& study, const fs::path& db, const fs::path& log) {
  fs::remove(log);  // an old log would satisfy the wait for progress before the child starts
  return demcal::app_test::start_logged({DEMCAL_EXE, "run", study.string(), "--db", db.string()}, log.string());
}

// Waits (up to 20 s) until the run's log holds `line`, e.g. "[2/8]": that many trials are stored.
void wait_for_progress(const fs::path& log, const std::string& line) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (read(log).find(line) == std::string::npos && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
}

void remove_db(const fs::path& db) {
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(db.string() + suffix);
}

// The ranking without its wall-time column, which differs between any two runs.
nlohmann::json ranking_without_times(const fs::path& db) {
  const Result r = run("rank " + db.string() + " --json");
  EXPECT_EQ(r.code, 0);
  nlohmann::json rows = nlohmann::json::parse(r.out);
  for (auto& row : rows) row.erase("wall_seconds");
  return rows;
}

TEST(Campaign, KilledMidRunResumesToTheSameRanking) {
  fs::create_directories(kDir);
  const fs::path study = kDir / "study.json";
  std::ofstream(study) << kStudy;
  const fs::path killed = kDir / "killed.sqlite", whole = kDir / "whole.sqlite", log = kDir / "killed.log";
  remove_db(killed);
  remove_db(whole);

  const pid_t pid = start_run(study, killed, log);
  ASSERT_GT(pid, 0);
  // Kill once two trials are stored: mid-campaign, with the other worker's trial running.
  wait_for_progress(log, "[2/8]");
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the campaign ended before it could be killed:\n" << read(log);
  EXPECT_EQ(read(log).find("finished:"), std::string::npos) << read(log);
  // Killed in the middle: some trials stored, not all.
  const nlohmann::json partial = ranking_without_times(killed);
  ASSERT_GE(partial.size(), 1u) << read(log);
  int stored = 0;
  for (const auto& row : partial) stored += row["replicates"].get<int>();
  EXPECT_GE(stored, 2);
  EXPECT_LT(stored, 8);

  const Result resumed = run("run " + study.string() + " --db " + killed.string());
  EXPECT_EQ(resumed.code, 0) << resumed.out;
  EXPECT_EQ(run("run " + study.string() + " --db " + whole.string()).code, 0);

  // Every point has its two replicates, each complete, each once.
  const nlohmann::json ranking = ranking_without_times(killed);
  ASSERT_EQ(ranking.size(), 4u);
  int trials = 0;
  for (const auto& row : ranking) {
    EXPECT_EQ(row["replicates"], 2);
    const std::string shown = run("show " + killed.string() + " " + std::to_string(row["point_id"].get<int>())).out;
    const std::regex trial_line(R"(trial \d+ rep (\d): (\w+))");
    std::set<std::string> reps;
    for (auto it = std::sregex_iterator(shown.begin(), shown.end(), trial_line); it != std::sregex_iterator(); ++it) {
      EXPECT_EQ((*it)[2], "complete") << shown;
      EXPECT_TRUE(reps.insert((*it)[1]).second) << "replicate " << (*it)[1] << " twice:\n" << shown;
      ++trials;
    }
  }
  EXPECT_EQ(trials, 8);
  EXPECT_EQ(ranking, ranking_without_times(whole));
}

TEST(Campaign, SigtermStopsAfterTheRunningTrialsAndExits130) {
  fs::create_directories(kDir);
  const fs::path study = kDir / "study.json";
  std::ofstream(study) << kStudy;
  const fs::path db = kDir / "term.sqlite", log = kDir / "term.log";
  remove_db(db);
  const pid_t pid = start_run(study, db, log);
  wait_for_progress(log, "[1/8]");
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status)) << read(log);
  EXPECT_EQ(WEXITSTATUS(status), 130) << read(log);
  const std::string text = read(log);
  EXPECT_NE(text.find("interrupted; "), std::string::npos) << text;
  EXPECT_EQ(text.find("finished:"), std::string::npos) << text;
  // Nothing was left running: the next start has no trial to reset, and finishes the rest.
  const Result rerun = demcal::app_test::run_demcal("run " + study.string() + " --db " + db.string());
  const std::string& out = rerun.out;
  EXPECT_EQ(rerun.code, 0) << out;
  EXPECT_EQ(out.find("will run again"), std::string::npos) << out;
  EXPECT_NE(out.find("finished: 8 complete"), std::string::npos) << out;
}

// A second run on a store that a live run is writing would take the live run's trials for left-over
// ones and run them twice beside it; it is refused and the first run goes on undisturbed.
TEST(Campaign, ASecondRunOnAStoreInUseIsRefused) {
  fs::create_directories(kDir);
  const fs::path study = kDir / "study.json";
  std::ofstream(study) << kStudy;
  const fs::path db = kDir / "busy.sqlite", log = kDir / "busy.log";
  remove_db(db);
  const pid_t first = start_run(study, db, log);
  wait_for_progress(log, "[1/8]");
  // Held still while the second one starts, so that it cannot end first: a run's lock lasts as long as
  // its process, stopped or not.
  kill(first, SIGSTOP);
  const Result second = demcal::app_test::run_demcal("run " + study.string() + " --db " + db.string());
  kill(first, SIGCONT);
  EXPECT_EQ(second.code, 2) << second.out;
  EXPECT_NE(second.out.find(db.string() + ": another demcal run is writing this store (pid " + std::to_string(first)),
            std::string::npos)
      << second.out;
  EXPECT_EQ(second.out.find("will run again"), std::string::npos) << second.out;
  int status = 0;
  waitpid(first, &status, 0);
  ASSERT_TRUE(WIFEXITED(status)) << read(log);
  EXPECT_EQ(WEXITSTATUS(status), 0) << read(log);
  EXPECT_NE(read(log).find("finished: 8 complete"), std::string::npos) << read(log);
  // Once the first has ended the store is free: the same command replays it and runs nothing.
  const Result again = demcal::app_test::run_demcal("run " + study.string() + " --db " + db.string());
  EXPECT_EQ(again.code, 0) << again.out;
  EXPECT_NE(again.out.find("0 to run"), std::string::npos) << again.out;
}

TEST(Campaign, ValidatePrintsTheSizeOrEveryMistake) {
  fs::create_directories(kDir);
  const fs::path good = kDir / "study.json";
  std::ofstream(good) << kStudy;
  const Result ok = run("validate " + good.string());
  EXPECT_EQ(ok.code, 0);
  EXPECT_NE(ok.out.find("4 point(s), 8 trial(s)"), std::string::npos) << ok.out;

  nlohmann::json bad = nlohmann::json::parse(kStudy);
  bad["replicates"] = -1;
  bad["models"]["normal"] = {"herz"};
  const fs::path bad_file = kDir / "bad.json";
  std::ofstream(bad_file) << bad.dump();
  const Result refused = demcal::app_test::run_demcal("validate " + bad_file.string());
  const std::string& out = refused.out;
  EXPECT_EQ(refused.code, 2);
  // Every mistake, each with the file and its JSON path, in one message: the whole of it is the contract.
  EXPECT_EQ(out, "demcal validate: " + bad_file.string() + ": /models/normal/0: unknown normal model 'herz'; known: " +
                     demcal::contact::known_models(demcal::contact::Slot::Normal) + "\n" + bad_file.string() +
                     ": /replicates: expected an integer >= 1, got a number (-1)\n");
}

TEST(Campaign, RankRefusesAFileThatIsNotAStore) {
  fs::create_directories(kDir);
  const fs::path junk = kDir / "junk.sqlite";
  std::ofstream(junk) << "not a database";
  const std::string before = read(junk);
  EXPECT_EQ(run("rank " + junk.string()).code, 2);
  EXPECT_EQ(read(junk), before);
}

}  // namespace
