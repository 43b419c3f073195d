// `mpirun -np N demcal run STUDY.json` as a user meets it: the same trials, bit for bit, and the same
// ranking as `demcal run` on one machine, for a design and an optimizer study; a trial whose process
// is killed runs again on another rank and is stored once; one killed twice is stored failed with
// the reason; a killed coordinator or worker rank ends the job and leaves a store that the next run
// finishes. Skipped, saying why, where demcal was built without MPI or mpirun is missing; there a
// run started by mpirun as several processes is refused instead. Several srun tasks without an MPI
// plugin are refused in either build.
#include <gtest/gtest.h>

#include "app_test_support.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <bit>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "db/store.hpp"

namespace {

namespace fs = std::filesystem;
using demcal::app_test::run_demcal;
using demcal::app_test::run_shell;
using demcal::app_test::Streams;

const fs::path kDir = fs::temp_directory_path() / ("demcal_mpi_test_" + std::to_string(getpid()));

// Two beads bouncing on a floor for 0.2 s, about a tenth of a second per trial: 8 trials, long
// enough for a test to catch a trial's process and kill it. No "threads": each trial gets the
// cores / jobs threads of a local run, on the MPI workers too.
const char* kScene = R"({"test": "custom", "duration": 0.2,
    "materials": {"glass": {"density": 2500, "young": 5e7, "poisson": 0.25}},
    "interactions": [{"between": ["glass","glass"], "restitution": 0.5, "friction": 0.3}],
    "model": {"normal": "hertz", "tangential": "mindlin", "adhesion": "none", "rolling": "none"},
    "particles": [{"material": "glass", "radius": 0.005, "position": [0,0,0.006], "velocity": [0.2,0,-0.5]},
                  {"material": "glass", "radius": 0.005, "position": [0.02,0,0.006], "velocity": [-0.2,0,-0.5]}],
    "walls": [{"name": "floor", "type": "plane", "point": [0,0,0], "normal": [0,0,1]}]})";

nlohmann::json design_study() {
  return {{"name", "mpi_design"},
          {"tests", {nlohmann::json::parse(kScene)}},
          {"models", {{"normal", {"hertz"}}, {"tangential", {"mindlin", "linear_spring_coulomb"}}}},
          {"parameters", {{"friction", {{"path", "/interactions/0/friction"}, {"low", 0.1}, {"high", 0.7}}}}},
          {"design", {{"type", "full_factorial"}, {"levels", 2}}},
          {"replicates", 2},
          {"targets", {{{"measurement", "particles.max_speed"}, {"value", 0.3}, {"tolerance", 0.1}}}},
          {"jobs", 2}};
}

// Why these tests cannot run here; empty when they can.
std::string mpi_missing() {
#ifndef DEMCAL_WITH_MPI
  return "demcal was built without MPI (CMake found none, or -DCMAKE_DISABLE_FIND_PACKAGE_MPI=ON; Debian: apt-get install libopenmpi-dev openmpi-bin)";
#else
  if (run_shell("command -v mpirun").code != 0) return "mpirun is not on PATH (Debian: apt-get install openmpi-bin)";
  return {};
#endif
}

// Skips a test that needs mpirun where it cannot run, saying why; fails instead where the environment
// says MPI must be there (DEMCAL_REQUIRE_MPI=1, as .ci/run sets it), so a CI whose MPI went missing
// does not pass by skipping.
#define SKIP_WITHOUT_MPI()                                                          \
  do {                                                                              \
    if (const std::string why = mpi_missing(); !why.empty()) {                      \
      if (const char* need = std::getenv("DEMCAL_REQUIRE_MPI"); need && *need == '1') \
        FAIL() << "DEMCAL_REQUIRE_MPI=1, but " << why;                              \
      GTEST_SKIP() << why;                                                          \
    }                                                                               \
  } while (0)

// Open MPI refuses root without --allow-run-as-root, and more ranks than cores without --oversubscribe.
// Its shared-memory transport's single-copy reads fail in containers that forbid ptrace (CI's):
// messages go by copy in and out instead, which every machine can do.
std::vector<std::string> mpirun_words(int ranks) {
  std::vector<std::string> w = {"mpirun", "--oversubscribe", "--mca", "btl_vader_single_copy_mechanism", "none",
                                "-np", std::to_string(ranks)};
  if (geteuid() == 0) w.insert(w.begin() + 1, "--allow-run-as-root");
  return w;
}

std::string joined(const std::vector<std::string>& words) {
  std::string s;
  for (const std::string& w : words) s += (s.empty() ? "" : " ") + w;
  return s;
}

void remove_db(const fs::path& db) {
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(db.string() + suffix);
}

fs::path write_study(const std::string& name, const nlohmann::json& study) {
  fs::create_directories(kDir);
  const fs::path p = kDir / (name + ".json");
  std::ofstream(p) << study.dump(2);
  return p;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every trial by its content hash (point, replicate, level, seed): status, reason and each
// measurement's exact bits. Trial ids may differ (an optimizer's searches interleave by timing).
std::map<std::string, std::string> trials_by_hash(const fs::path& db) {
  const demcal::db::Store store = demcal::db::Store::open(db.string(), demcal::db::OpenMode::read_only);
  std::map<std::string, std::string> out;
  demcal::db::Statement q = store.connection().prepare(
      "SELECT t.hash, t.status, coalesce(t.reason, ''), m.name, m.value FROM trials AS t "
      "LEFT JOIN measurements AS m ON m.trial_id = t.id ORDER BY t.id, m.name");
  while (q.step()) {
    std::string& row = out[q.column_text(0)];
    if (row.empty()) {
      row += q.column_text(1);
      row += ' ';
      row += q.column_text(2);
      row += ':';
    }
    if (!q.column_is_null(3)) {
      row += ' ';
      row += q.column_text(3);
      row += '=';
      row += q.column_is_null(4) ? std::string("null") : std::to_string(std::bit_cast<std::uint64_t>(q.column_double(4)));
    }
  }
  return out;
}

// The ranking without point ids and wall times: ids follow the order points were made in.
nlohmann::json ranking(const fs::path& db) {
  const auto r = run_demcal("rank " + db.string() + " --json", Streams::stdout_only);
  EXPECT_EQ(r.code, 0);
  nlohmann::json rows = nlohmann::json::parse(r.out);
  for (auto& row : rows) {
    row.erase("wall_seconds");
    row.erase("point_id");
  }
  return rows;
}

// `mpirun -np RANKS demcal run STUDY --db DB` in the background, stderr into `log`.
pid_t start_mpirun(int ranks, const fs::path& study, const fs::path& db, const fs::path& log) {
  std::vector<std::string> words = mpirun_words(ranks);
  for (const std::string& w : {std::string(DEMCAL_EXE), std::string("run"), study.string(), std::string("--db"), db.string()})
    words.push_back(w);
  return demcal::app_test::start_logged(words, log.string());
}

pid_t parent_of(pid_t pid) {
  const std::string stat = read(fs::path("/proc") / std::to_string(pid) / "stat");
  const auto close = stat.rfind(')');
  if (close == std::string::npos) return 0;
  std::istringstream rest(stat.substr(close + 2));
  char state = 0;
  pid_t ppid = 0;
  rest >> state >> ppid;
  return ppid;
}

struct TrialProcess {
  pid_t pid = 0;
  pid_t worker = 0;   // its parent: the worker rank
  std::string label;  // the trial id (`demcal trial --trial ID`)
};

// The `demcal trial` processes under `root` (the mpirun this test started, a few generations up).
std::vector<TrialProcess> trial_processes(pid_t root) {
  std::vector<TrialProcess> out;
  const std::string exe = fs::canonical(DEMCAL_EXE).string();
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator("/proc", ec)) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::vector<std::string> args;
    std::stringstream cmd(read(entry.path() / "cmdline"));
    for (std::string a; std::getline(cmd, a, '\0');) args.push_back(a);
    if (args.size() != 4 || args[0] != exe || args[1] != "trial") continue;
    const pid_t pid = std::stoi(name);
    const pid_t worker = parent_of(pid);
    for (pid_t p = worker, k = 0; p > 1 && k < 6; p = parent_of(p), ++k)
      if (p == root) {
        out.push_back({pid, worker, args[3]});
        break;
      }
  }
  return out;
}

// The `demcal run` process of MPI rank `rank` under `root`, 0 while it is not there yet.
pid_t rank_process(pid_t root, int rank) {
  const std::string exe = fs::canonical(DEMCAL_EXE).string();
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator("/proc", ec)) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::stringstream cmd(read(entry.path() / "cmdline")), env(read(entry.path() / "environ"));
    std::string arg0, arg1;
    std::getline(cmd, arg0, '\0');
    std::getline(cmd, arg1, '\0');
    if (arg0 != exe || arg1 != "run") continue;
    bool ours = false;
    for (std::string v; std::getline(env, v, '\0');) ours = ours || v == "OMPI_COMM_WORLD_RANK=" + std::to_string(rank);
    const pid_t pid = std::stoi(name);
    for (pid_t p = parent_of(pid), k = 0; ours && p > 1 && k < 6; p = parent_of(p), ++k)
      if (p == root) return pid;
  }
  return 0;
}

// The exit code of the run `pid` (128 + signal when killed); waits for it unless `now`, when a run
// still going gives -1.
int exit_code(pid_t pid, bool now = false) {
  int status = 0;
  if (waitpid(pid, &status, now ? WNOHANG : 0) == 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// The local run, for the MPI run to be compared with.
fs::path local_run(const fs::path& study, const std::string& name) {
  const fs::path db = kDir / (name + "_local.sqlite");
  remove_db(db);
  const auto r = run_demcal("run " + study.string() + " --db " + db.string());
  EXPECT_EQ(r.code, 0) << r.out;
  return db;
}

// After a resume: every trial of the study stored once and complete, with the local run's bits and ranking.
void expect_finished_as_locally(const fs::path& db, const fs::path& local, int trials) {
  const auto counts = demcal::db::Store::open(db.string(), demcal::db::OpenMode::read_only).trial_counts();
  EXPECT_EQ(counts.total(), trials);
  EXPECT_EQ(counts.complete, trials);
  EXPECT_EQ(trials_by_hash(db), trials_by_hash(local));
  EXPECT_EQ(ranking(db), ranking(local));
}

TEST(MpiRun, ThreeRanksGiveTheTrialsAndRankingOfTheLocalRun) {
  SKIP_WITHOUT_MPI();
  const fs::path study = write_study("design", design_study());
  const fs::path local = local_run(study, "design"), mpi = kDir / "design_mpi.sqlite";
  remove_db(mpi);
  const auto r = run_shell(joined(mpirun_words(3)) + " " + DEMCAL_EXE + " run " + study.string() + " --db " + mpi.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("8 to run; 2 MPI worker rank(s) x "), std::string::npos) << r.out;
  const auto trials = trials_by_hash(local);
  ASSERT_EQ(trials.size(), 8u);
  for (const auto& [hash, row] : trials) EXPECT_EQ(row.substr(0, 10), "complete :") << row;
  EXPECT_EQ(trials_by_hash(mpi), trials);
  EXPECT_EQ(ranking(mpi), ranking(local));
  EXPECT_EQ(demcal::db::Store::open(mpi.string(), demcal::db::OpenMode::read_only).trial_counts().total(), 8);
}

TEST(MpiRun, AnOptimizerStudyOnThreeRanksTakesTheLocalRunsPath) {
  SKIP_WITHOUT_MPI();
  nlohmann::json s = design_study();
  s["name"] = "mpi_optimizer";
  s.erase("design");
  s["replicates"] = 1;
  s["optimizer"] = {{"method", "nlopt:LN_BOBYQA"}, {"max_evaluations", 4}};
  const fs::path study = write_study("optimizer", s);
  const fs::path local = local_run(study, "optimizer"), mpi = kDir / "optimizer_mpi.sqlite";
  remove_db(mpi);
  const auto r = run_shell(joined(mpirun_words(3)) + " " + DEMCAL_EXE + " run " + study.string() + " --db " + mpi.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const auto trials = trials_by_hash(local);
  EXPECT_EQ(trials.size(), 8u);  // 4 evaluations of each of the 2 combinations
  EXPECT_EQ(trials_by_hash(mpi), trials);
  EXPECT_EQ(ranking(mpi), ranking(local));
}

TEST(MpiRun, ATrialWhoseProcessIsKilledRunsAgainOnAnotherRankAndIsStoredOnce) {
  SKIP_WITHOUT_MPI();
  const fs::path study = write_study("killed", design_study());
  const fs::path local = local_run(study, "killed"), mpi = kDir / "killed_mpi.sqlite", log = kDir / "killed.log";
  remove_db(mpi);
  const pid_t run = start_mpirun(3, study, mpi, log);
  ASSERT_GT(run, 0);
  TrialProcess killed, again;
  int code = -1;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while ((killed.pid == 0 || again.pid == 0) && std::chrono::steady_clock::now() < deadline &&
         (code = exit_code(run, true)) < 0) {
    for (const TrialProcess& p : trial_processes(run)) {
      if (killed.pid == 0) {
        kill(p.pid, SIGKILL);
        killed = p;
      } else if (p.label == killed.label && p.pid != killed.pid) {
        again = p;
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  if (code < 0) code = exit_code(run);
  ASSERT_EQ(code, 0) << read(log);
  ASSERT_NE(killed.pid, 0) << "no trial process seen:\n" << read(log);
  ASSERT_NE(again.pid, 0) << "trial " << killed.label << " not seen running again:\n" << read(log);
  EXPECT_NE(again.worker, killed.worker) << "it ran again on the rank it died on";
  const std::regex said("demcal run: trial " + killed.label +
                        R"( \(point \d+ rep \d\): its process on rank \d died \(killed by signal 9 \(Killed\)\); it runs again)");
  EXPECT_TRUE(std::regex_search(read(log), said)) << read(log);
  // Stored once, complete, with the bits of the local run.
  EXPECT_EQ(demcal::db::Store::open(mpi.string(), demcal::db::OpenMode::read_only).trial_counts().complete, 8);
  EXPECT_EQ(trials_by_hash(mpi), trials_by_hash(local));
}

TEST(MpiRun, ATrialWhoseProcessIsKilledTwiceIsStoredFailedWithTheReason) {
  SKIP_WITHOUT_MPI();
  const fs::path study = write_study("killed_twice", design_study());
  const fs::path mpi = kDir / "killed_twice_mpi.sqlite", log = kDir / "killed_twice.log";
  remove_db(mpi);
  const pid_t run = start_mpirun(3, study, mpi, log);
  ASSERT_GT(run, 0);
  std::string label;
  std::vector<pid_t> killed;
  int code = -1;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (killed.size() < 2 && std::chrono::steady_clock::now() < deadline && (code = exit_code(run, true)) < 0) {
    for (const TrialProcess& p : trial_processes(run))
      if ((label.empty() || p.label == label) && (killed.empty() || killed.back() != p.pid)) {
        kill(p.pid, SIGKILL);
        label = p.label;
        killed.push_back(p.pid);
        break;
      }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  if (code < 0) code = exit_code(run);
  ASSERT_EQ(code, 0) << read(log);
  ASSERT_EQ(killed.size(), 2u) << read(log);
  EXPECT_NE(read(log).find("demcal run: trial " + label), std::string::npos) << read(log);
  EXPECT_NE(read(log).find("died (killed by signal 9 (Killed)); stored failed"), std::string::npos) << read(log);
  const demcal::db::Store store = demcal::db::Store::open(mpi.string(), demcal::db::OpenMode::read_only);
  const auto trial = store.trial(std::stoll(label));
  ASSERT_TRUE(trial);
  EXPECT_EQ(trial->status, demcal::db::TrialStatus::failed);
  EXPECT_EQ(trial->reason, "its process died in each of 2 runs: killed by signal 9 (Killed), both times");
  const auto counts = store.trial_counts();
  EXPECT_EQ(counts.complete, 7);
  EXPECT_EQ(counts.failed, 1);
}

TEST(MpiRun, AKilledCoordinatorLeavesAStoreThatResumesToTheLocalRunsTrials) {
  // Rank 0 killed once a trial is stored: the launcher ends the job, and the same command run again
  // finishes the campaign with every trial stored once, with the local run's bits and ranking.
  SKIP_WITHOUT_MPI();
  const fs::path study = write_study("coordinator", design_study());
  const fs::path local = local_run(study, "coordinator"), mpi = kDir / "coordinator_mpi.sqlite",
                 log = kDir / "coordinator.log";
  remove_db(mpi);
  fs::remove(log);
  const pid_t run = start_mpirun(3, study, mpi, log);
  ASSERT_GT(run, 0);
  pid_t killed = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (killed == 0 && std::chrono::steady_clock::now() < deadline && exit_code(run, true) < 0) {
    if (read(log).find("[1/8]") != std::string::npos && (killed = rank_process(run, 0)) != 0) kill(killed, SIGKILL);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  const int code = exit_code(run);
  ASSERT_NE(killed, 0) << "the coordinator was not caught mid-campaign:\n" << read(log);
  EXPECT_NE(code, 0) << "the job went on without its coordinator:\n" << read(log);
  const auto stored = demcal::db::Store::open(mpi.string(), demcal::db::OpenMode::read_only).trial_counts();
  EXPECT_LT(stored.complete, 8) << "every trial was stored before the kill";

  const auto again = run_shell(joined(mpirun_words(3)) + " " + DEMCAL_EXE + " run " + study.string() + " --db " + mpi.string());
  ASSERT_EQ(again.code, 0) << again.out;
  expect_finished_as_locally(mpi, local, 8);
}

TEST(MpiRun, ALostWorkerRankEndsTheJobAndLeavesAStoreThatAPlainRunFinishes) {
  // Open MPI 4.1 cannot go on without a rank: the job ends. The trial that rank was running dies
  // with it instead of computing on as an orphan, nothing is stored twice, and `demcal run` without
  // mpirun finishes the campaign with the local run's bits and ranking. Trials of about 1.5 s, so
  // that an orphan would still be running when the job has ended.
  SKIP_WITHOUT_MPI();
  nlohmann::json s = design_study();
  s["name"] = "mpi_lost_rank";
  s["replicates"] = 1;
  s["tests"][0]["duration"] = 3.0;
  const fs::path study = write_study("lost_rank", s);
  const fs::path local = local_run(study, "lost_rank"), mpi = kDir / "lost_rank_mpi.sqlite", log = kDir / "lost_rank.log";
  remove_db(mpi);
  fs::remove(log);
  const pid_t run = start_mpirun(3, study, mpi, log);
  ASSERT_GT(run, 0);
  pid_t killed = 0;
  std::vector<pid_t> orphans;  // the trial processes rank 1 was running
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (killed == 0 && std::chrono::steady_clock::now() < deadline && exit_code(run, true) < 0) {
    if (const pid_t worker = rank_process(run, 1); worker != 0) {
      for (const TrialProcess& p : trial_processes(run))
        if (p.worker == worker) orphans.push_back(p.pid);
      if (!orphans.empty() && kill(worker, SIGKILL) == 0) killed = worker;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  const int code = exit_code(run);
  ASSERT_NE(killed, 0) << "rank 1 was not caught running a trial:\n" << read(log);
  EXPECT_NE(code, 0) << "the job went on without rank 1:\n" << read(log);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the kernel's signal, and the reaping
  for (const pid_t p : orphans)
    EXPECT_EQ(read(fs::path("/proc") / std::to_string(p) / "cmdline").find("trial"), std::string::npos)
        << "trial process " << p << " of the lost rank still runs after the job ended";
  const auto stored = demcal::db::Store::open(mpi.string(), demcal::db::OpenMode::read_only).trial_counts();
  EXPECT_LT(stored.complete, 4) << "every trial was stored before the kill";
  EXPECT_EQ(stored.total(), 4);

  const auto again = run_demcal("run " + study.string() + " --db " + mpi.string());
  ASSERT_EQ(again.code, 0) << again.out;
  EXPECT_NE(again.out.find("will run again"), std::string::npos) << again.out;
  expect_finished_as_locally(mpi, local, 4);
}

TEST(MpiRun, SeveralTasksOfSrunWithoutAnMpiPluginAreRefused) {
  // What srun --mpi=none sets in each task: no PMI variable, so MPI would make each task a job of
  // one process running the whole campaign. With and without MPI built, the run is refused.
  const fs::path study = write_study("plain_srun", design_study());
  const fs::path db = kDir / "plain_srun.sqlite";
  remove_db(db);
  const auto r = run_shell("env -u OMPI_COMM_WORLD_SIZE -u PMI_SIZE -u PMIX_RANK SLURM_STEP_NUM_TASKS=3 SLURM_PROCID=1 " +
                           std::string(DEMCAL_EXE) + " run " + study.string() + " --db " + db.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out,
            "demcal run: started as one of 3 tasks of srun (SLURM_STEP_NUM_TASKS=3) without an MPI plugin (no PMI_RANK or "
            "PMIX_RANK): each task would run the whole campaign into the same store. Start it with `srun --mpi=pmix` (or "
            "pmi2; `srun --mpi=list` shows the site's), or with mpirun (docs/cluster.md)\n");
  EXPECT_FALSE(fs::exists(db));
  // One task (srun -n 1, or a batch script's shell) runs as on a workstation.
  const auto one = run_shell("env -u OMPI_COMM_WORLD_SIZE -u PMI_SIZE -u PMIX_RANK SLURM_STEP_NUM_TASKS=1 SLURM_PROCID=0 " +
                             std::string(DEMCAL_EXE) + " run " + study.string() + " --db " + db.string());
  EXPECT_EQ(one.code, 0) << one.out;
  EXPECT_EQ(demcal::db::Store::open(db.string(), demcal::db::OpenMode::read_only).trial_counts().complete, 8);
}

// Only a build without MPI refuses; a build with MPI serves the same launch (the other MpiRun tests),
// and the launcher detection behind both is tested in every build (LaunchEnvironment.*).
#ifndef DEMCAL_WITH_MPI
TEST(MpiRun, WithoutMpiARunStartedAsSeveralProcessesIsRefused) {
  const fs::path study = write_study("refused", design_study());
  const fs::path db = kDir / "refused.sqlite";
  remove_db(db);
  // What Open MPI's mpirun sets in each process it starts.
  const auto r = run_shell("OMPI_COMM_WORLD_SIZE=3 OMPI_COMM_WORLD_RANK=1 " + std::string(DEMCAL_EXE) + " run " +
                           study.string() + " --db " + db.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out,
            "demcal run: started as one of 3 processes of a parallel launcher (OMPI_COMM_WORLD_SIZE=3), but this demcal "
            "was built without MPI: each process would run the whole campaign into the same store. Build it with MPI "
            "(docs/cluster.md), or run `demcal run` without mpirun or srun\n");
  EXPECT_FALSE(fs::exists(db));
}
#endif

}  // namespace
