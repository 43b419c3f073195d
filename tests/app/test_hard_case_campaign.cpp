// A hard case through a tiny campaign ("never NaN in the database"): the time-step factor is
// a study parameter, and at 3 x the critical step of linear springs (omega dt = 3, past the leapfrog
// limit 2) the trial must be stored as `unstable` with the watchdog's reason, while the campaign goes
// on to the stable point; nothing stored for either may be NaN, infinite or a NULL standing for one.
#include <gtest/gtest.h>

#include "app_test_support.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

const fs::path kDir = fs::temp_directory_path() / ("demcal_hard_case_test_" + std::to_string(getpid()));

// Eight glass beads thrown at a floor: at factor 3 the first contact blows up.
const char* kStudy = R"({
  "name": "hard_case_step",
  "tests": [{"test": "custom", "duration": 0.02, "threads": 1, "gravity": [0, 0, -9.81],
    "materials": {"glass": {"density": 2500, "young": 5e7, "poisson": 0.25}},
    "interactions": [{"between": ["glass","glass"], "restitution": 0.5, "friction": 0.3}],
    "model": {"normal": "linear_spring_dashpot", "tangential": "linear_spring_coulomb", "adhesion": "none", "rolling": "none"},
    "time_step": {"factor": 0.2, "allow_above_critical": true},
    "particles": [
      {"material": "glass", "radius": 0.005, "position": [0.000, 0.000, 0.006], "velocity": [0, 0, -0.5]},
      {"material": "glass", "radius": 0.005, "position": [0.0101, 0.000, 0.006], "velocity": [0, 0, -0.5]},
      {"material": "glass", "radius": 0.005, "position": [0.000, 0.0101, 0.006], "velocity": [0, 0, -0.5]},
      {"material": "glass", "radius": 0.005, "position": [0.0101, 0.0101, 0.006], "velocity": [0, 0, -0.5]},
      {"material": "glass", "radius": 0.005, "position": [0.000, 0.000, 0.0162], "velocity": [0, 0, -0.5]},
      {"material": "glass", "radius": 0.005, "position": [0.0101, 0.000, 0.0162], "velocity": [0, 0, -0.5]},
      {"material": "glass", "radius": 0.005, "position": [0.000, 0.0101, 0.0162], "velocity": [0, 0, -0.5]},
      {"material": "glass", "radius": 0.005, "position": [0.0101, 0.0101, 0.0162], "velocity": [0, 0, -0.5]}],
    "walls": [{"name": "floor", "type": "plane", "point": [0,0,0], "normal": [0,0,1]}]}],
  "models": {"normal": ["linear_spring_dashpot"], "tangential": ["linear_spring_coulomb"]},
  "parameters": {"step_factor": {"path": "/time_step/factor", "low": 0.2, "high": 3.0}},
  "design": {"type": "full_factorial", "levels": 2},
  "replicates": 1,
  "targets": [{"measurement": "particles.max_speed", "value": 0.1, "tolerance": 0.05}],
  "jobs": 1
})";

// `sqlite3 -json DB SQL` parsed; an empty result is [].
nlohmann::json query(const fs::path& db, const std::string& sql) {
  const auto r = demcal::app_test::run_shell("sqlite3 -json " + db.string() + " \"" + sql + "\"",
                                             demcal::app_test::Streams::stdout_only);
  EXPECT_EQ(r.code, 0) << sql;
  return r.out.empty() ? nlohmann::json::array() : nlohmann::json::parse(r.out);
}

TEST(HardCaseCampaign, StepPastTheLimitIsStoredUnstableWithAReasonAndNoNaN) {
  fs::create_directories(kDir);
  const fs::path study = kDir / "study.json", db = kDir / "hard.sqlite";
  std::ofstream(study) << kStudy;
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(db.string() + suffix);
  const auto run = demcal::app_test::run_demcal("run " + study.string() + " --db " + db.string());
  ASSERT_EQ(run.code, 0) << run.out;  // an unstable trial is an outcome, not a campaign failure

  const auto trials = query(db, "select t.status, t.reason, json_extract(p.parameters, '$.step_factor') as factor "
                                "from trials t join points p on p.id = t.point_id order by factor");
  ASSERT_EQ(trials.size(), 2u) << trials.dump();
  EXPECT_EQ(trials[0]["status"], "complete") << trials.dump();
  EXPECT_EQ(trials[1]["status"], "unstable") << trials.dump();
  ASSERT_TRUE(trials[1]["reason"].is_string()) << trials.dump();
  const std::string reason = trials[1]["reason"];
  EXPECT_NE(reason.find("watchdog"), std::string::npos) << reason;

  // SQLite turns a bound NaN into NULL, so a NULL measurement is where a NaN would hide.
  EXPECT_EQ(query(db, "select count(*) as n from measurements where value is null or abs(value) > 1e300")[0]["n"], 0);
  // No text column may spell out a non-finite number either (JSON dumps of results and series).
  for (const char* table_column : {"trials.reason", "trials.resolved_parameters", "series.json", "scores.value"}) {
    const std::string tc = table_column;
    const std::string table = tc.substr(0, tc.find('.')), column = tc.substr(tc.find('.') + 1);
    const auto hits = query(db, "select count(*) as n from " + table + " where lower(cast(" + column +
                                    " as text)) like '%nan%' or lower(cast(" + column + " as text)) like '%inf%'");
    EXPECT_EQ(hits[0]["n"], 0) << tc;
  }
  fs::remove_all(kDir);
}

}  // namespace
