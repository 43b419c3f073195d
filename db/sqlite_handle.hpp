#pragma once
// Thin RAII ownership of SQLite's C handles. Nothing here knows about demcal's schema: it only
// turns every SQLite failure into a DbError that names the file, and makes sure no handle leaks
// and no statement is left mid-step (a half-stepped SELECT pins a WAL read snapshot and blocks
// checkpoints for the rest of an overnight campaign).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>

#include "db/db_error.hpp"

struct sqlite3;
struct sqlite3_stmt;

namespace demcal::db {

enum class ColumnType { integer, real, text, blob, null };

// A prepared statement. Bind indices are 1-based and column indices 0-based, as in SQLite.
class Statement {
 public:
  Statement() = default;
  Statement(sqlite3* db, std::string file, std::string_view sql);
  ~Statement();
  Statement(Statement&& other) noexcept;
  Statement& operator=(Statement&& other) noexcept;
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& bind_int64(int index, std::int64_t value);
  Statement& bind_double(int index, double value);
  Statement& bind_text(int index, std::string_view value);
  Statement& bind_null(int index);
  // NULL when the optional is empty.
  Statement& bind_optional_int64(int index, const std::optional<std::int64_t>& value);
  Statement& bind_optional_double(int index, const std::optional<double>& value);

  // True when a row is available, false when the statement has finished.
  bool step();
  // Steps to completion; for statements that return no rows (or whose rows are irrelevant).
  void run();
  // Rewinds and clears all bindings so the statement can be reused.
  void reset() noexcept;

  int column_count() const;
  std::string column_name(int column) const;
  ColumnType column_type(int column) const;
  bool column_is_null(int column) const;
  std::int64_t column_int64(int column) const;
  double column_double(int column) const;
  std::string column_text(int column) const;
  std::optional<std::int64_t> column_optional_int64(int column) const;
  std::optional<double> column_optional_double(int column) const;

  sqlite3_stmt* raw() const noexcept { return stmt_; }

 private:
  [[noreturn]] void fail(const std::string& what) const;

  sqlite3_stmt* stmt_ = nullptr;
  sqlite3* db_ = nullptr;
  std::string file_;
};

// A borrowed cached statement that is reset when it goes out of scope, whatever happened.
class ScopedStatement {
 public:
  explicit ScopedStatement(Statement& statement) noexcept : statement_(&statement) {}
  ~ScopedStatement() { statement_->reset(); }
  ScopedStatement(const ScopedStatement&) = delete;
  ScopedStatement& operator=(const ScopedStatement&) = delete;

  Statement* operator->() const noexcept { return statement_; }
  Statement& operator*() const noexcept { return *statement_; }

 private:
  Statement* statement_;
};

enum class Access { read_only, read_write_create };

// An open database connection, movable so Store can be returned by value.
class Connection {
 public:
  // `file` is the name as the user gave it; it is what every error message shows.
  static Connection open(const std::string& file, Access access);

  Connection() = default;
  ~Connection();
  Connection(Connection&& other) noexcept;
  Connection& operator=(Connection&& other) noexcept;
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  // Runs one or more SQL statements that return no rows of interest.
  void exec(std::string_view sql);
  Statement prepare(std::string_view sql);
  // Prepares once per connection; later calls reuse the compiled statement.
  ScopedStatement cached(const std::string& sql);

  std::int64_t last_insert_rowid() const;
  std::int64_t changes() const;
  // True while an explicit transaction (BEGIN ... COMMIT) is open.
  bool in_transaction() const;

  const std::string& file() const noexcept { return file_; }
  sqlite3* raw() const noexcept { return db_; }

 private:
  void close() noexcept;

  sqlite3* db_ = nullptr;
  std::string file_;
  // Node-based, so a Statement& stays valid while other statements are added.
  std::unordered_map<std::string, Statement> cache_;
};

}  // namespace demcal::db
