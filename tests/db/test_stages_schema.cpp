// Schema version 5 (studies of stages): a version-4 store migrates in place keeping its trials, and
// read-only commands open a version-4 store as it is, since version 5 only added the stages table
// and the stage_ranking view.
#include <gtest/gtest.h>

#include <filesystem>

#include "db/db_error.hpp"
#include "db/schema.hpp"
#include "db/store.hpp"
#include "test_support.hpp"

namespace demcal::db {
namespace {

using testing::make_point;
using testing::scalar_int;
using testing::TempDir;

// A store with one finished trial, taken back to what a version-4 build wrote.
void write_version_4_store(const std::string& path) {
  Store store = Store::open(path, OpenMode::create_or_open);
  const std::int64_t study = store.ensure_study("s", {{"name", "s"}}, "h");
  const std::int64_t point = store.ensure_point(study, make_point("p1", 1.0));
  store.ensure_trial(point, 1, 0, 7, "t1");
  const auto trial = store.claim_next_trial("w", 60, unix_now());
  ASSERT_TRUE(trial);
  TrialResult r;
  r.trial_id = trial->id;
  r.measurements = {{"force", 2.5}};
  store.finish_trial(r);
  store.connection().exec("DROP VIEW condition_measurements; DROP VIEW stage_ranking; DROP TABLE stages; PRAGMA user_version = 4");
}

TEST(StagesSchema, AVersion4StoreOpensReadOnlyAsItIs) {
  TempDir dir;
  const std::string path = dir.file("v4.sqlite");
  write_version_4_store(path);
  Store store = Store::open(path, OpenMode::read_only);
  EXPECT_EQ(scalar_int(store, "PRAGMA user_version"), 4);
  EXPECT_EQ(store.trial_counts().complete, 1);
  EXPECT_EQ(store.ranking(10).size(), 0u);  // no scores were written: the view works, and is empty
  store.export_csv(dir.file("out"));       // exports what it has, no stages.csv
  EXPECT_FALSE(std::filesystem::exists(dir.file("out/stages.csv")));
  EXPECT_TRUE(std::filesystem::exists(dir.file("out/trials.csv")));
}

TEST(StagesSchema, AVersion4StoreMigratesKeepingItsTrials) {
  TempDir dir;
  const std::string path = dir.file("v4.sqlite");
  write_version_4_store(path);
  Store store = Store::open(path, OpenMode::create_or_open);
  EXPECT_EQ(scalar_int(store, "PRAGMA user_version"), kSchemaVersion);
  EXPECT_EQ(store.measurements_of("force"), std::vector<double>{2.5});
  EXPECT_EQ(scalar_int(store, "SELECT count(*) FROM stages"), 0);
  EXPECT_EQ(scalar_int(store, "SELECT count(*) FROM stage_ranking"), 0);
  // A stage row must name a study, and its status is one of two words.
  EXPECT_THROW(store.connection().exec("INSERT INTO stages (staged_name, staged_hash, stage, position, study_id, status) "
                                       "VALUES ('x', 'h', 'a', 0, 1, 'done')"),
               DbError);
}

TEST(StagesSchema, AVersion3StoreIsStillRefusedReadOnly) {
  TempDir dir;
  const std::string path = dir.file("v3.sqlite");
  write_version_4_store(path);
  {
    Store store = Store::open(path, OpenMode::create_or_open);  // back to 6, then down to 3
    store.connection().exec("DROP VIEW condition_measurements; DROP VIEW stage_ranking; DROP TABLE stages; DROP VIEW builds; "
                            "ALTER TABLE trials DROP COLUMN demcal_version; ALTER TABLE trials DROP COLUMN demcal_commit; "
                            "ALTER TABLE trials DROP COLUMN results_key; PRAGMA user_version = 3");
  }
  EXPECT_THROW(Store::open(path, OpenMode::read_only), DbError);
}

}  // namespace
}  // namespace demcal::db
