#include "db/db_error.hpp"

#include <utility>

namespace demcal::db {

namespace {

std::string compose(const std::string& file, const std::string& message,
                    const std::string& sqlite_message) {
  std::string out = file.empty() ? std::string("<database>") : file;
  out += ": ";
  out += message;
  if (!sqlite_message.empty()) {
    out += ": ";
    out += sqlite_message;
  }
  return out;
}

}  // namespace

DbError::DbError(std::string file, std::string message, std::string sqlite_message,
                 int sqlite_code)
    : std::runtime_error(compose(file, message, sqlite_message)),
      file_(std::move(file)),
      sqlite_message_(std::move(sqlite_message)),
      sqlite_code_(sqlite_code) {}

}  // namespace demcal::db
