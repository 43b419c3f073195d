#pragma once
// The one exception type the results store throws. It always names the database file, because a
// campaign user may have several results files open in a shell and "database is locked" alone
// does not say which one.
#include <stdexcept>
#include <string>

namespace demcal::db {

class DbError : public std::runtime_error {
 public:
  // what() is "FILE: MESSAGE" or, when SQLite reported something, "FILE: MESSAGE: SQLITE MESSAGE".
  DbError(std::string file, std::string message, std::string sqlite_message = {},
          int sqlite_code = 0);

  const std::string& file() const noexcept { return file_; }
  // Empty when the error was detected by demcal rather than reported by SQLite.
  const std::string& sqlite_message() const noexcept { return sqlite_message_; }
  // SQLite's extended result code (SQLITE_CONSTRAINT_PRIMARYKEY, ...), or 0 as above.
  int sqlite_code() const noexcept { return sqlite_code_; }

 private:
  std::string file_;
  std::string sqlite_message_;
  int sqlite_code_ = 0;
};

}  // namespace demcal::db
