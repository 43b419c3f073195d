// Files that are not demcal stores are refused with an exact message and left untouched.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "db/file_check.hpp"
#include "db/schema.hpp"
#include "db/store.hpp"
#include "test_support.hpp"

namespace demcal::db {
namespace {

using testing::read_bytes;
using testing::TempDir;
using testing::write_bytes;

// Opens `path` in `mode`, expects a DbError whose message is exactly `expected`, and checks the
// file's bytes are unchanged and no journal/WAL file was created beside it.
void expect_refused(const std::string& path, OpenMode mode, const std::string& expected) {
  const std::string before = read_bytes(path);
  try {
    Store::open(path, mode);
    ADD_FAILURE() << "opened " << path;
  } catch (const DbError& error) {
    EXPECT_EQ(std::string(error.what()), expected);
    EXPECT_EQ(error.file(), path);
  }
  EXPECT_EQ(read_bytes(path), before) << "file was modified";
  for (const char* suffix : {"-journal", "-wal", "-shm"}) {
    EXPECT_FALSE(std::filesystem::exists(path + suffix)) << path << suffix;
  }
}

void make_foreign_sqlite(const std::string& path) {
  Connection foreign = Connection::open(path, Access::read_write_create);
  foreign.exec("CREATE TABLE foo (a INTEGER, b TEXT); INSERT INTO foo VALUES (1, 'x')");
}

TEST(StoreRefuse, ForeignSqliteFile) {
  TempDir dir;
  const std::string path = dir.file("results.sqlite");
  make_foreign_sqlite(path);
  const std::string expected = path +
      ": not a demcal results database (file is an SQLite database but not a demcal results "
      "store)";
  expect_refused(path, OpenMode::create_or_open, expected);
  expect_refused(path, OpenMode::read_only, expected);
}

TEST(StoreRefuse, EmptySqliteDatabaseOfSomeoneElse) {
  // A valid SQLite file with no tables and application_id 0 is still not ours to initialise.
  TempDir dir;
  const std::string path = dir.file("results.sqlite");
  {
    Connection foreign = Connection::open(path, Access::read_write_create);
    foreign.exec("CREATE TABLE tmp (x); DROP TABLE tmp");
  }
  expect_refused(path, OpenMode::create_or_open, path + ": " + kForeignSqliteMessage);
}

TEST(StoreRefuse, DemcalTablesUnderAnotherApplicationId) {
  TempDir dir;
  const std::string path = dir.file("results.sqlite");
  { Store store = Store::open(path, OpenMode::create_or_open); }
  {
    // Back to a rollback journal, as most other applications' files are, then re-stamped.
    Connection other = Connection::open(path, Access::read_write_create);
    other.exec("PRAGMA journal_mode = DELETE; PRAGMA application_id = 42");
  }
  expect_refused(path, OpenMode::create_or_open, path + ": " + kForeignSqliteMessage);
}

TEST(StoreRefuse, ForeignWalDatabaseKeepsItsBytes) {
  TempDir dir;
  const std::string path = dir.file("results.sqlite");
  Connection foreign = Connection::open(path, Access::read_write_create);
  foreign.exec("PRAGMA journal_mode = WAL; CREATE TABLE foo (a); INSERT INTO foo VALUES (1)");
  // The other application still has it open, so its -wal file holds live data.
  const std::string before = read_bytes(path);
  const std::string wal_before = read_bytes(path + "-wal");
  try {
    Store::open(path, OpenMode::create_or_open);
    FAIL() << "opened a foreign WAL database";
  } catch (const DbError& error) {
    EXPECT_EQ(std::string(error.what()), path + ": " + kForeignSqliteMessage);
  }
  EXPECT_EQ(read_bytes(path), before);
  EXPECT_EQ(read_bytes(path + "-wal"), wal_before);
  Statement count = foreign.prepare("SELECT count(*) FROM foo");
  ASSERT_TRUE(count.step());
  EXPECT_EQ(count.column_int64(0), 1);
}

TEST(StoreRefuse, ApplicationIdWithoutDemcalTables) {
  TempDir dir;
  const std::string path = dir.file("results.sqlite");
  {
    Connection other = Connection::open(path, Access::read_write_create);
    other.exec("PRAGMA application_id = " + std::to_string(kApplicationId) +
               "; CREATE TABLE foo (a)");
  }
  expect_refused(path, OpenMode::create_or_open, path + ": " + kForeignSqliteMessage);
}

TEST(StoreRefuse, RandomBytes) {
  TempDir dir;
  const std::string path = dir.file("results.sqlite");
  std::mt19937 random(12345);
  std::string bytes(8192, '\0');
  for (char& c : bytes) c = static_cast<char>(random() & 0xff);
  write_bytes(path, bytes);
  const std::string expected =
      path + ": not a demcal results database (file is not an SQLite database)";
  expect_refused(path, OpenMode::create_or_open, expected);
  expect_refused(path, OpenMode::read_only, expected);
}

TEST(StoreRefuse, TextFile) {
  TempDir dir;
  const std::string path = dir.file("results.sqlite");
  write_bytes(path, "point_id,objective\n1,0.25\n2,\"0,5\"\n");
  expect_refused(path, OpenMode::create_or_open,
                 path + ": not a demcal results database (file is not an SQLite database)");
}

TEST(StoreRefuse, TruncatedSqliteHeader) {
  TempDir dir;
  const std::string path = dir.file("results.sqlite");
  write_bytes(path, std::string("SQLite format 3\0", 16) + "short");
  expect_refused(path, OpenMode::create_or_open, path + ": " + kNotSqliteMessage);
}

TEST(StoreRefuse, NewerSchemaVersion) {
  TempDir dir;
  const std::string path = dir.file("results.sqlite");
  { Store store = Store::open(path, OpenMode::create_or_open); }
  {
    Connection future = Connection::open(path, Access::read_write_create);
    future.exec("PRAGMA user_version = " + std::to_string(kSchemaVersion + 1));
  }
  // A WAL store may legitimately keep -wal/-shm files beside it; only the main file is compared.
  const std::string before = read_bytes(path);
  try {
    Store::open(path, OpenMode::create_or_open);
    FAIL() << "opened a newer store";
  } catch (const DbError& error) {
    EXPECT_EQ(std::string(error.what()),
              path + ": results store has schema version " + std::to_string(kSchemaVersion + 1) +
                  ", newer than this build of demcal supports (" +
                  std::to_string(kSchemaVersion) + "); use a newer demcal");
  }
  EXPECT_EQ(read_bytes(path), before);
  EXPECT_THROW(Store::open(path, OpenMode::read_only), DbError);
  EXPECT_EQ(read_bytes(path), before);
}

// A real store of a few pages, checkpointed into its main file and closed (no -wal left beside it).
std::string make_store_bytes(const std::string& path) {
  {
    Store store = Store::open(path, OpenMode::create_or_open);
    const std::int64_t study = store.ensure_study("s", {{"name", "s"}}, "h");
    const std::int64_t point = store.ensure_point(study, testing::make_point("p1", 1.0));
    for (int k = 0; k < 200; ++k) store.ensure_trial(point, k, 0, k, "trial-hash-" + std::to_string(k));
    store.connection().exec("PRAGMA wal_checkpoint(TRUNCATE); PRAGMA journal_mode = DELETE");
  }
  return read_bytes(path);
}

// The refusal every damaged store gets, after which the file is byte for byte what it was.
void expect_damaged_refused(const std::string& path) {
  const std::string expected_head = path + ": " + kCorruptStoreMessage + ": ";
  for (OpenMode mode : {OpenMode::create_or_open, OpenMode::read_only}) {
    const std::string before = read_bytes(path);
    try {
      Store::open(path, mode);
      ADD_FAILURE() << "opened a damaged store";
    } catch (const DbError& error) {
      EXPECT_EQ(std::string(error.what()).substr(0, expected_head.size()), expected_head) << error.what();
    }
    EXPECT_EQ(read_bytes(path), before) << "file was modified";
    for (const char* suffix : {"-journal", "-wal", "-shm"}) EXPECT_FALSE(std::filesystem::exists(path + suffix));
  }
}

TEST(StoreRefuse, TruncatedStore) {
  TempDir dir;
  const std::string path = dir.file("results.sqlite");
  const std::string whole = make_store_bytes(path);
  ASSERT_GT(whole.size(), 8 * 4096u);  // several pages, so half of it cuts b-trees
  write_bytes(path, whole.substr(0, whole.size() / 2));
  expect_damaged_refused(path);
}

TEST(StoreRefuse, OverwrittenPagesOfAStore) {
  TempDir dir;
  const std::string path = dir.file("results.sqlite");
  std::string bytes = make_store_bytes(path);
  // Random bytes over everything after the first page: the header and schema still read as a store.
  std::mt19937 random(2026);
  for (std::size_t i = 4096; i < bytes.size(); ++i) bytes[i] = static_cast<char>(random() & 0xff);
  write_bytes(path, bytes);
  expect_damaged_refused(path);
}

TEST(StoreRefuse, ZeroLengthFileIsNoStoreToRead) {
  // Read-only (rank, show, analyze): refused and left as it was. A run creates a store in it, as it
  // would at a new path (SQLite treats a zero-length file as an empty database).
  TempDir dir;
  const std::string path = dir.file("results.sqlite");
  write_bytes(path, "");
  expect_refused(path, OpenMode::read_only, path + ": no demcal results store here (missing or empty file)");
}

}  // namespace
}  // namespace demcal::db
