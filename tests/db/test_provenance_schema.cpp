// Schema version 4 (provenance): every finished trial stores the demcal version, commit and results
// key that ran it; a version-3 store migrates in place, keeping every trial (with an empty build),
// and the `builds` view says which trials came from which build.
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

// Finishes the next pending trial of `store` with one measurement, stamped with `build`.
void finish_next(Store& store, const BuildStamp& build, double force) {
  const auto trial = store.claim_next_trial("w", 60, unix_now());
  ASSERT_TRUE(trial);
  TrialResult r;
  r.trial_id = trial->id;
  r.measurements = {{"force", force}};
  r.build = build;
  store.finish_trial(r);
}

TEST(ProvenanceSchema, TrialsStoreTheirBuildAndTheViewGroupsThem) {
  TempDir dir;
  Store store = Store::open(dir.file("v4.sqlite"), OpenMode::create_or_open);
  const std::int64_t study = store.ensure_study("s", {{"name", "s"}}, "h");
  const std::int64_t point = store.ensure_point(study, make_point("p1", 1.0));
  for (int k = 0; k < 4; ++k) {
    std::string hash = "t";  // (not "t" + std::to_string(k): GCC 12 warns falsely of a memcpy overlap there)
    hash += std::to_string(k);
    store.ensure_trial(point, k, 0, 7 + k, hash);
  }
  const BuildStamp old_build{"0.1.0", "aaaaaaaaaaaa", "1111111111111111"};
  const BuildStamp new_build{"0.2.0", "bbbbbbbbbbbb-dirty", "2222222222222222"};
  finish_next(store, old_build, 1.0);
  finish_next(store, old_build, 2.0);
  finish_next(store, new_build, 3.0);  // the fourth trial stays pending: it is in no build

  const PointDetail detail = store.show_point(point);
  ASSERT_EQ(detail.trials.size(), 4u);
  EXPECT_EQ(detail.trials[0].trial.build.version, "0.1.0");
  EXPECT_EQ(detail.trials[0].trial.build.commit, "aaaaaaaaaaaa");
  EXPECT_EQ(detail.trials[0].trial.build.results_key, "1111111111111111");
  EXPECT_EQ(detail.trials[2].trial.build.commit, "bbbbbbbbbbbb-dirty");
  EXPECT_EQ(detail.trials[3].trial.build.results_key, "");
  EXPECT_EQ(scalar_int(store, "SELECT count(*) FROM trials WHERE results_key IS NULL"), 1);

  const std::vector<BuildRow> builds = store.builds();
  ASSERT_EQ(builds.size(), 2u);
  EXPECT_EQ(builds[0].build.results_key, "1111111111111111");
  EXPECT_EQ(builds[0].trials, 2);
  EXPECT_EQ(builds[0].first_trial_id, detail.trials[0].trial.id);
  EXPECT_EQ(builds[0].last_trial_id, detail.trials[1].trial.id);
  EXPECT_EQ(builds[1].build.version, "0.2.0");
  EXPECT_EQ(builds[1].trials, 1);
}

TEST(ProvenanceSchema, MigratesAVersion3StoreKeepingItsTrials) {
  TempDir dir;
  const std::string path = dir.file("v3.sqlite");
  {
    Store store = Store::open(path, OpenMode::create_or_open);
    const std::int64_t study = store.ensure_study("s", {{"name", "s"}}, "h");
    const std::int64_t point = store.ensure_point(study, make_point("p1", 1.0));
    store.ensure_trial(point, 1, 0, 7, "t1");
    finish_next(store, {}, 2.5);
    // Take it back to what a version-3 build wrote.
    store.connection().exec("DROP VIEW condition_measurements; DROP VIEW stage_ranking; DROP TABLE stages; DROP VIEW builds; ALTER TABLE trials DROP COLUMN demcal_version; "
                            "ALTER TABLE trials DROP COLUMN demcal_commit; ALTER TABLE trials DROP COLUMN results_key; "
                            "PRAGMA user_version = 3");
  }
  EXPECT_THROW(Store::open(path, OpenMode::read_only), DbError);  // read-only does not migrate
  Store store = Store::open(path, OpenMode::create_or_open);
  EXPECT_EQ(scalar_int(store, "PRAGMA user_version"), kSchemaVersion);
  EXPECT_EQ(store.trial_counts().complete, 1);
  EXPECT_EQ(store.measurements_of("force"), std::vector<double>{2.5});
  // The old trial is there, of no known build: one row of the view, with an empty stamp.
  const std::vector<BuildRow> builds = store.builds();
  ASSERT_EQ(builds.size(), 1u);
  EXPECT_EQ(builds[0].build.results_key, "");
  EXPECT_EQ(builds[0].build.version, "");
  EXPECT_EQ(builds[0].trials, 1);
}

}  // namespace
}  // namespace demcal::db
