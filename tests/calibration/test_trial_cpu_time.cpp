// A trial's CPU seconds are its own: a one-thread trial is timed by its thread's clock, so trials run
// side by side each store theirs; trials of several threads side by side store none (the process's
// clock would mix them).
#include <gtest/gtest.h>

#include <filesystem>

#include <unistd.h>

#include "calibration/campaign/campaign.hpp"
#include "db/store.hpp"
#include "study_fixture.hpp"

namespace demcal::calibration {
namespace {

namespace fs = std::filesystem;
using testing::tiny_study;

fs::path fresh_db(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("demcal_trial_cpu_test_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path p = dir / name;
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(p.string() + suffix);
  return p;
}

struct TimedTrials {
  std::int64_t trials = 0, with_cpu = 0, cpu_above_wall = 0;
};

TimedTrials run_timed(const std::string& name, int jobs, int cores) {
  nlohmann::json j = tiny_study();
  j["tests"][0]["duration"] = 0.02;  // long enough that a trial's clocks tick
  CampaignOptions o;
  o.db_path = fresh_db(name).string();
  o.jobs = jobs;
  o.cores = cores;
  const CampaignReport r = run_campaign(read_study(j, "study.json"), o);
  EXPECT_EQ(r.end, CampaignEnd::finished) << r.message;
  const db::Store store = db::Store::open(o.db_path, db::OpenMode::read_only);
  db::Statement q = store.connection().prepare(
      "SELECT count(*), count(cpu_seconds), coalesce(sum(cpu_seconds > wall_seconds + 0.01), 0) FROM trials");
  EXPECT_TRUE(q.step());
  return {q.column_int64(0), q.column_int64(1), q.column_int64(2)};
}

TEST(TrialCpuTime, OneThreadTrialsSideBySideEachStoreTheirOwn) {
  const TimedTrials t = run_timed("one_thread.sqlite", 2, 2);
  EXPECT_EQ(t.trials, 6);
  EXPECT_EQ(t.with_cpu, t.trials);
  // One thread cannot spend more CPU than wall time; the process's clock would, with two trials running.
  EXPECT_EQ(t.cpu_above_wall, 0);
}

TEST(TrialCpuTime, TrialsOfSeveralThreadsSideBySideStoreNone) {
  const TimedTrials t = run_timed("two_threads.sqlite", 2, 4);
  EXPECT_EQ(t.trials, 6);
  EXPECT_EQ(t.with_cpu, 0);
}

}  // namespace
}  // namespace demcal::calibration
