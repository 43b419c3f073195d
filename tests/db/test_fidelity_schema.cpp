// Schema version 3 (fidelity ladders): a version-2 store migrates in place, keeping every trial
// and measurement, and gains the CPU-time and particle-steps columns and the fidelity_errors view;
// finish_trial stores the new costs.
#include <gtest/gtest.h>

#include "db/db_error.hpp"
#include "db/schema.hpp"
#include "db/store.hpp"
#include "test_support.hpp"

namespace demcal::db {
namespace {

using testing::make_point;
using testing::scalar_int;
using testing::TempDir;

TEST(FidelitySchema, MigratesAVersion2StoreWithoutLosingResults) {
  TempDir dir;
  const std::string path = dir.file("v2.sqlite");
  {
    Store store = Store::open(path, OpenMode::create_or_open);
    const std::int64_t study = store.ensure_study("s", {{"name", "s"}}, "h");
    const std::int64_t point = store.ensure_point(study, make_point("p1", 1.0));
    const std::int64_t trial = store.ensure_trial(point, 1, 0, 7, "t1");
    store.claim_next_trial("w", 60, unix_now());
    TrialResult r;
    r.trial_id = trial;
    r.wall_seconds = 1.5;
    r.measurements = {{"force", 2.5}};
    store.finish_trial(r);
    // Take it back to what a version-2 build wrote.
    store.connection().exec("DROP VIEW condition_measurements; DROP VIEW stage_ranking; DROP TABLE stages; DROP VIEW builds; ALTER TABLE trials DROP COLUMN demcal_version; "
                            "ALTER TABLE trials DROP COLUMN demcal_commit; ALTER TABLE trials DROP COLUMN results_key; "
                            "DROP VIEW fidelity_errors; ALTER TABLE trials DROP COLUMN cpu_seconds; "
                            "ALTER TABLE trials DROP COLUMN particle_steps; PRAGMA user_version = 2");
  }
  // Read-only opening does not migrate; it says how to.
  EXPECT_THROW(Store::open(path, OpenMode::read_only), DbError);
  Store store = Store::open(path, OpenMode::create_or_open);
  EXPECT_EQ(scalar_int(store, "PRAGMA user_version"), kSchemaVersion);
  EXPECT_EQ(store.trial_counts().complete, 1);
  EXPECT_EQ(store.measurements_of("force"), std::vector<double>{2.5});
  EXPECT_EQ(scalar_int(store, "SELECT count(*) FROM trials WHERE cpu_seconds IS NULL AND particle_steps IS NULL"), 1);
  // The only point is at level 0: its own reference, error 0.
  EXPECT_EQ(scalar_int(store, "SELECT count(*) FROM fidelity_errors WHERE error = 0 AND name = 'force'"), 1);
}

TEST(FidelitySchema, StoresCpuSecondsAndParticleSteps) {
  TempDir dir;
  Store store = Store::open(dir.file("v3.sqlite"), OpenMode::create_or_open);
  const std::int64_t study = store.ensure_study("s", {{"name", "s"}}, "h");
  const std::int64_t point = store.ensure_point(study, make_point("p1", 1.0));
  const std::int64_t trial = store.ensure_trial(point, 1, 2, 7, "t1");
  store.claim_next_trial("w", 60, unix_now());
  TrialResult r;
  r.trial_id = trial;
  r.cpu_seconds = 0.75;
  r.particle_steps = 123456789012;
  store.finish_trial(r);
  Statement q = store.connection().prepare("SELECT cpu_seconds, particle_steps, fidelity FROM trials");
  ASSERT_TRUE(q.step());
  EXPECT_DOUBLE_EQ(q.column_double(0), 0.75);
  EXPECT_EQ(q.column_int64(1), 123456789012);
  EXPECT_EQ(q.column_int64(2), 2);
}

}  // namespace
}  // namespace demcal::db
