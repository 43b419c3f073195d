// The RAII layer: values round-trip, errors name the file, guards roll back.
#include <gtest/gtest.h>

#include <sqlite3.h>

#include <stdexcept>

#include "db/sqlite_handle.hpp"
#include "db/transaction.hpp"
#include "test_support.hpp"

namespace demcal::db {
namespace {

using testing::TempDir;

std::int64_t count_rows(Connection& connection) {
  Statement count = connection.prepare("SELECT count(*) FROM t");
  count.step();
  return count.column_int64(0);
}

TEST(SqliteHandle, BindsAndReadsEveryType) {
  TempDir dir;
  Connection connection = Connection::open(dir.file("a.sqlite"), Access::read_write_create);
  connection.exec("CREATE TABLE t (i INTEGER, r REAL, s TEXT, n)");
  Statement insert = connection.prepare("INSERT INTO t VALUES (?, ?, ?, ?)");
  insert.bind_int64(1, -9007199254740993LL).bind_double(2, 0.1).bind_text(3, "a,\"b\"");
  insert.bind_null(4);
  insert.run();

  Statement select = connection.prepare("SELECT i, r, s, n FROM t");
  ASSERT_TRUE(select.step());
  EXPECT_EQ(select.column_count(), 4);
  EXPECT_EQ(select.column_name(2), "s");
  EXPECT_EQ(select.column_int64(0), -9007199254740993LL);
  EXPECT_EQ(select.column_double(1), 0.1);
  EXPECT_EQ(select.column_text(2), "a,\"b\"");
  EXPECT_EQ(select.column_type(3), ColumnType::null);
  EXPECT_FALSE(select.column_optional_double(3).has_value());
  EXPECT_FALSE(select.step());
}

TEST(SqliteHandle, ErrorsNameTheFileAndCarrySqliteMessage) {
  TempDir dir;
  const std::string file = dir.file("b.sqlite");
  Connection connection = Connection::open(file, Access::read_write_create);
  connection.exec("CREATE TABLE t (x INTEGER PRIMARY KEY)");
  connection.exec("INSERT INTO t VALUES (1)");
  try {
    connection.exec("INSERT INTO t VALUES (1)");
    FAIL() << "duplicate key accepted";
  } catch (const DbError& error) {
    EXPECT_EQ(error.file(), file);
    EXPECT_EQ(std::string(error.what()).rfind(file + ": ", 0), 0u) << error.what();
    EXPECT_NE(error.sqlite_message().find("UNIQUE constraint failed"), std::string::npos);
    EXPECT_EQ(error.sqlite_code(), SQLITE_CONSTRAINT_PRIMARYKEY);
  }
  EXPECT_THROW(connection.prepare("SELEKT 1"), DbError);
}

TEST(SqliteHandle, CachedStatementIsResetAfterUse) {
  TempDir dir;
  Connection connection = Connection::open(dir.file("c.sqlite"), Access::read_write_create);
  connection.exec("CREATE TABLE t (x)");
  connection.exec("INSERT INTO t VALUES (1), (2)");
  for (int i = 0; i < 3; ++i) {
    auto first = connection.cached("SELECT x FROM t ORDER BY x");
    ASSERT_TRUE(first->step());
    EXPECT_EQ(first->column_int64(0), 1);  // a leftover cursor would start at row 2
  }
  // No statement is left mid-step, so no read transaction stays open.
  EXPECT_FALSE(connection.in_transaction());
}

TEST(SqliteHandle, WriteTransactionRollsBackWhenNotCommitted) {
  TempDir dir;
  Connection connection = Connection::open(dir.file("d.sqlite"), Access::read_write_create);
  connection.exec("CREATE TABLE t (x)");
  try {
    WriteTransaction transaction(connection);
    connection.exec("INSERT INTO t VALUES (1)");
    throw std::runtime_error("interrupted");
  } catch (const std::runtime_error&) {
  }
  EXPECT_FALSE(connection.in_transaction());
  EXPECT_EQ(count_rows(connection), 0);
}

TEST(SqliteHandle, NestedWriteTransactionUndoesOnlyItself) {
  TempDir dir;
  Connection connection = Connection::open(dir.file("e.sqlite"), Access::read_write_create);
  connection.exec("CREATE TABLE t (x)");
  {
    WriteTransaction outer(connection);
    connection.exec("INSERT INTO t VALUES (1)");
    {
      WriteTransaction inner(connection);
      connection.exec("INSERT INTO t VALUES (2)");
    }
    EXPECT_TRUE(connection.in_transaction());
    outer.commit();
  }
  EXPECT_EQ(count_rows(connection), 1);
}

}  // namespace
}  // namespace demcal::db
