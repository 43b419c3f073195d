// Creating and reopening a store: identity, version, journal mode, read-only use.
#include <gtest/gtest.h>

#include <filesystem>

#include "db/schema.hpp"
#include "db/store.hpp"
#include "test_support.hpp"

namespace demcal::db {
namespace {

using testing::read_bytes;
using testing::scalar_int;
using testing::TempDir;

std::string text_of(Store& store, const std::string& sql) {
  Statement statement = store.connection().prepare(sql);
  EXPECT_TRUE(statement.step());
  return statement.column_text(0);
}

TEST(StoreOpen, CreatesStampedWalStore) {
  TempDir dir;
  const std::string path = dir.file("results.sqlite");
  Store store = Store::open(path, OpenMode::create_or_open);
  EXPECT_EQ(store.path(), path);
  EXPECT_EQ(scalar_int(store, "PRAGMA user_version"), kSchemaVersion);
  EXPECT_EQ(scalar_int(store, "PRAGMA application_id"), kApplicationId);
  EXPECT_EQ(text_of(store, "PRAGMA journal_mode"), "wal");
  EXPECT_EQ(scalar_int(store, "PRAGMA foreign_keys"), 1);
  EXPECT_EQ(scalar_int(store, "PRAGMA synchronous"), 1);  // NORMAL
  for (const std::string& table : required_tables()) {
    EXPECT_EQ(scalar_int(store, "SELECT count(*) FROM sqlite_schema WHERE type = 'table' AND "
                                "name = '" + table + "'"),
              1)
        << table;
  }
  EXPECT_EQ(scalar_int(store, "SELECT count(*) FROM sqlite_schema WHERE name = 'ranking' AND "
                              "type = 'view'"),
            1);
}

TEST(StoreOpen, HeaderCarriesApplicationIdAndVersion) {
  TempDir dir;
  const std::string path = dir.file("results.sqlite");
  { Store store = Store::open(path, OpenMode::create_or_open); }
  // Bytes 60..63 and 68..71 of the SQLite header, big-endian: what `file` and other tools see.
  const std::string bytes = read_bytes(path);
  ASSERT_GE(bytes.size(), 100u);
  auto be32 = [&](std::size_t at) {
    return (static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at])) << 24) |
           (static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at + 1])) << 16) |
           (static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at + 2])) << 8) |
           static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at + 3]));
  };
  EXPECT_EQ(be32(60), static_cast<std::uint32_t>(kSchemaVersion));
  EXPECT_EQ(be32(68), static_cast<std::uint32_t>(kApplicationId));
}

TEST(StoreOpen, ReopenKeepsData) {
  TempDir dir;
  const std::string path = dir.file("results.sqlite");
  std::int64_t study = 0;
  {
    Store store = Store::open(path, OpenMode::create_or_open);
    study = store.ensure_study("s", {{"a", 1}}, "h");
  }
  Store again = Store::open(path, OpenMode::create_or_open);
  EXPECT_EQ(again.ensure_study("s", {{"a", 1}}, "h"), study);
  EXPECT_EQ(scalar_int(again, "SELECT count(*) FROM study"), 1);
  EXPECT_EQ(scalar_int(again, "PRAGMA user_version"), kSchemaVersion);
}

TEST(StoreOpen, ZeroLengthFileBecomesAStore) {
  TempDir dir;
  const std::string path = dir.file("results.sqlite");
  testing::write_bytes(path, "");
  Store store = Store::open(path, OpenMode::create_or_open);
  EXPECT_EQ(scalar_int(store, "PRAGMA application_id"), kApplicationId);
}

TEST(StoreOpen, ReadOnlyReadsButRefusesWrites) {
  TempDir dir;
  const std::string path = dir.file("results.sqlite");
  {
    Store writer = Store::open(path, OpenMode::create_or_open);
    writer.ensure_study("s", {{"a", 1}}, "h");
  }
  Store reader = Store::open(path, OpenMode::read_only);
  EXPECT_EQ(reader.mode(), OpenMode::read_only);
  EXPECT_EQ(reader.trial_counts().total(), 0);
  EXPECT_TRUE(reader.ranking(10).empty());
  try {
    reader.ensure_study("t", {{"b", 2}}, "h2");
    FAIL() << "read-only store accepted a write";
  } catch (const DbError& error) {
    EXPECT_EQ(std::string(error.what()), path + ": opened read-only; cannot add a study");
  }
  EXPECT_THROW(reader.connection().exec("INSERT INTO study (name, json, hash) VALUES "
                                        "('x', '{}', 'x')"),
               DbError);
}

TEST(StoreOpen, ReadOnlyNeedsAnExistingStore) {
  TempDir dir;
  const std::string path = dir.file("missing.sqlite");
  EXPECT_THROW(Store::open(path, OpenMode::read_only), DbError);
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(StoreOpen, CreateFailsClearlyInMissingDirectory) {
  TempDir dir;
  const std::string path = dir.file("no/such/dir/results.sqlite");
  try {
    Store::open(path, OpenMode::create_or_open);
    FAIL() << "opened a store in a missing directory";
  } catch (const DbError& error) {
    EXPECT_EQ(error.file(), path);
  }
}

TEST(StoreOpen, DirectoryIsRefused) {
  TempDir dir;
  EXPECT_THROW(Store::open(dir.path().string(), OpenMode::create_or_open), DbError);
}

}  // namespace
}  // namespace demcal::db
