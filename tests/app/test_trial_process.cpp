// A trial in a process of its own (`demcal trial`), as an MPI worker runs it: the same bits as the
// trial run in the campaign's process, and a process that dies is told apart from a trial that
// failed, with how it died.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "calibration/campaign/trial_process.hpp"
#include "calibration/campaign/trial_wire.hpp"
#include "calibration/study/plan.hpp"
#include "tests/calibration/study_fixture.hpp"

namespace demcal::calibration {
namespace {

namespace fs = std::filesystem;

std::string tiny_request_text() {
  const Study s = read_study(testing::tiny_study(), "study.json");
  return request_to_json(trial_request(s, plan_campaign(s).points[2], 1, 7)).dump();
}

TEST(TrialProcess, GivesTheBitsOfTheTrialRunInProcess) {
  const ProcessRun run = run_trial_process(DEMCAL_EXE, tiny_request_text(), "1");
  ASSERT_TRUE(run.outcome) << run.death;
  const TrialOutcome here = run_trial_request(request_from_json(nlohmann::json::parse(tiny_request_text())));
  EXPECT_EQ(run.outcome->status, db::TrialStatus::complete) << run.outcome->reason;
  EXPECT_EQ(run.outcome->measurements, here.measurements);
  EXPECT_EQ(run.outcome->steps, here.steps);
  // Its own process: the CPU seconds are the trial's alone.
  ASSERT_TRUE(run.outcome->cpu_seconds);
  EXPECT_GT(*run.outcome->cpu_seconds, 0.0);
}

TEST(TrialProcess, AProcessKilledBySignalIsADeathWithTheSignal) {
  // A stand-in for demcal whose process is killed as the kernel's OOM killer would kill it.
  const fs::path exe = fs::temp_directory_path() / ("demcal_trial_killed_" + std::to_string(getpid()) + ".sh");
  std::ofstream(exe) << "#!/bin/sh\nkill -9 $$\n";
  fs::permissions(exe, fs::perms::owner_all);
  const ProcessRun run = run_trial_process(exe.string(), tiny_request_text(), "1");
  fs::remove(exe);
  EXPECT_FALSE(run.outcome);
  EXPECT_EQ(run.death, "killed by signal 9 (Killed)");
}

// Whether process `pid` still runs (a zombie that nobody has reaped yet does not).
bool still_runs(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto close = stat.rfind(')');
  return close != std::string::npos && close + 2 < stat.size() && stat[close + 2] != 'Z' && stat[close + 2] != 'X';
}

TEST(TrialProcess, DiesWithTheWorkerThatStartedIt) {
  // A worker rank killed (and the job ended by the launcher) must not leave its trial computing for
  // hours: the stand-in trial writes its pid and sleeps; its worker, a forked copy of this test, is
  // killed; the trial must be gone at once, not after its 30 s.
  const fs::path dir = fs::temp_directory_path() / ("demcal_trial_orphan_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path exe = dir / "trial.sh", pid_file = dir / "pid";
  std::ofstream(exe) << "#!/bin/sh\necho $$ > " << pid_file.string() << ".tmp && mv " << pid_file.string() << ".tmp "
                     << pid_file.string() << "\nexec sleep 30\n";
  fs::permissions(exe, fs::perms::owner_all);
  const std::string request = tiny_request_text();
  const pid_t worker = fork();
  if (worker == 0) {
    run_trial_process(exe.string(), request, "1");
    _exit(0);
  }
  ASSERT_GT(worker, 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (!fs::exists(pid_file) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_TRUE(fs::exists(pid_file)) << "the stand-in trial did not start";
  pid_t trial = 0;
  std::ifstream(pid_file) >> trial;
  ASSERT_GT(trial, 0);
  EXPECT_TRUE(still_runs(trial));
  kill(worker, SIGKILL);
  waitpid(worker, nullptr, 0);
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(3);
  while (still_runs(trial) && std::chrono::steady_clock::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  const bool orphan = still_runs(trial);
  if (orphan) kill(trial, SIGKILL);
  EXPECT_FALSE(orphan) << "the trial outlived its worker";
  fs::remove_all(dir);
}

TEST(TrialProcess, ARequestItCannotReadIsADeathWithTheReason) {
  const ProcessRun run = run_trial_process(DEMCAL_EXE, R"({"tests": []})", "1");
  EXPECT_FALSE(run.outcome);
  EXPECT_EQ(run.death, "exited with status 2: trial request: missing \"threads\"");
}

TEST(TrialProcess, TwoDeathsMakeAFailedTrialNamingBoth) {
  const TrialOutcome same = died_every_time("killed by signal 9 (Killed)", "killed by signal 9 (Killed)");
  EXPECT_EQ(same.status, db::TrialStatus::failed);
  EXPECT_EQ(same.reason, "its process died in each of 2 runs: killed by signal 9 (Killed), both times");
  EXPECT_EQ(died_every_time("killed by signal 11 (Segmentation fault)", "killed by signal 9 (Killed)").reason,
            "its process died in each of 2 runs: killed by signal 11 (Segmentation fault); then killed by signal 9 (Killed)");
}

}  // namespace
}  // namespace demcal::calibration
