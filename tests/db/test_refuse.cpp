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

}  // namespace
}  // namespace demcal::db
