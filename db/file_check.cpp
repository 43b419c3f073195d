#include "db/file_check.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <filesystem>
#include <vector>
#include <system_error>

#include "db/db_error.hpp"
#include "db/schema.hpp"
#include "db/sqlite_handle.hpp"

namespace demcal::db {

namespace {

namespace fs = std::filesystem;

// Every SQLite 3 database starts with these 16 bytes (https://sqlite.org/fileformat.html). Checking
// them ourselves means a text or binary file is refused before SQLite even opens it.
constexpr std::array<char, 16> kSqliteMagic = {'S', 'Q', 'L', 'i', 't', 'e', ' ', 'f',
                                               'o', 'r', 'm', 'a', 't', ' ', '3', '\0'};
// The header is 100 bytes; anything shorter with the magic is a truncated file, not a database.
constexpr std::size_t kSqliteHeaderSize = 100;

struct Header {
  bool is_sqlite = false;
  std::uint32_t application_id = 0;  // bytes 68..71, big-endian
};

// Read through SQLite's own file layer, not an ifstream: POSIX record locks belong to the process, and
// closing any descriptor of a file drops every lock the process holds on it, so an ifstream closed
// while this process has the store open (each stage of a `demcal run` opens it again) would drop that
// connection's locks. Another process's connection, closing, would then take itself for the last one
// and delete the write-ahead log that this one still writes. SQLite's layer keeps such a descriptor
// open until its own locks on the file are gone.
Header read_header(const std::string& file) {
  std::array<unsigned char, kSqliteHeaderSize> bytes{};
  Header header;
  sqlite3_vfs* vfs = sqlite3_vfs_find(nullptr);
  if (!vfs) return header;
  // The VFS's file object, zeroed and aligned as malloc would give it.
  std::vector<std::max_align_t> storage((std::size_t(vfs->szOsFile) + sizeof(std::max_align_t) - 1) / sizeof(std::max_align_t));
  auto* handle = reinterpret_cast<sqlite3_file*>(storage.data());
  int flags_out = 0;
  if (vfs->xOpen(vfs, file.c_str(), handle, SQLITE_OPEN_READONLY | SQLITE_OPEN_MAIN_DB, &flags_out) != SQLITE_OK) {
    if (handle->pMethods) handle->pMethods->xClose(handle);
    return header;
  }
  const int read = handle->pMethods->xRead(handle, bytes.data(), int(bytes.size()), 0);
  handle->pMethods->xClose(handle);
  if (read != SQLITE_OK) return header;
  header.is_sqlite = std::equal(kSqliteMagic.begin(), kSqliteMagic.end(), bytes.begin(),
                                [](char a, unsigned char b) { return a == static_cast<char>(b); });
  for (std::size_t i = 68; i < 72; ++i) {
    header.application_id = (header.application_id << 8) | bytes[i];
  }
  return header;
}

// Without a -wal or -journal file beside it, the main file's header is the database's current
// header, so its application_id can be trusted without asking SQLite, which would otherwise
// create -wal/-shm files next to someone else's WAL-mode database.
bool header_is_current(const std::string& file) {
  std::error_code ec;
  return !fs::exists(file + "-wal", ec) && !fs::exists(file + "-journal", ec);
}

bool has_required_tables(Connection& connection) {
  Statement statement =
      connection.prepare("SELECT name FROM sqlite_schema WHERE type = 'table'");
  std::vector<std::string> present;
  while (statement.step()) present.push_back(statement.column_text(0));
  const auto& required = required_tables();
  return std::all_of(required.begin(), required.end(), [&](const std::string& table) {
    return std::find(present.begin(), present.end(), table) != present.end();
  });
}

}  // namespace

StoreFileInfo inspect_store_file(const std::string& file) {
  std::error_code ec;
  const fs::file_status status = fs::status(file, ec);
  if (ec && ec != std::errc::no_such_file_or_directory) {
    throw DbError(file, "cannot inspect file: " + ec.message());
  }
  if (!fs::exists(status)) return {};
  if (fs::is_directory(status)) throw DbError(file, "is a directory, not a demcal results store");

  const std::uintmax_t size = fs::file_size(file, ec);
  if (ec) throw DbError(file, "cannot read file size: " + ec.message());
  // SQLite itself treats a zero-length file as an empty database; so do we.
  if (size == 0) return {};
  const Header header = size < kSqliteHeaderSize ? Header{} : read_header(file);
  if (!header.is_sqlite) throw DbError(file, kNotSqliteMessage);
  if (header.application_id != static_cast<std::uint32_t>(kApplicationId) &&
      header_is_current(file)) {
    throw DbError(file, kForeignSqliteMessage);
  }

  StoreFileInfo info;
  info.exists = true;
  try {
    Connection connection = Connection::open(file, Access::read_only);
    sqlite3_busy_timeout(connection.raw(), 5000);
    const std::int64_t application_id = read_application_id(connection);
    if (application_id != kApplicationId || !has_required_tables(connection)) {
      throw DbError(file, kForeignSqliteMessage);
    }
    info.schema_version = read_user_version(connection);
    // A truncated or overwritten store can still have an intact first page (header and schema): only
    // reading every page finds the damage. quick_check reads each page once (about 0.1 s per 100 MB)
    // and checks the b-trees' structure; refusing here keeps a write from damaging the file further.
    Statement check = connection.prepare("PRAGMA quick_check(1)");
    const std::string verdict = check.step() ? check.column_text(0) : std::string("no answer");
    if (verdict != "ok") throw DbError(file, kCorruptStoreMessage, verdict);
  } catch (const DbError& error) {
    if (!error.sqlite_message().empty()) {
      const int primary = error.sqlite_code() & 0xff;
      if (primary == SQLITE_NOTADB || primary == SQLITE_CORRUPT) {
        // With demcal's application id in its header the file was a store: it is damaged, not foreign.
        const bool ours = header.application_id == static_cast<std::uint32_t>(kApplicationId);
        throw DbError(file, ours ? kCorruptStoreMessage : kNotSqliteMessage, error.sqlite_message(),
                      error.sqlite_code());
      }
    }
    throw;
  }
  if (info.schema_version > kSchemaVersion) {
    throw DbError(file, newer_schema_message(info.schema_version));
  }
  return info;
}

}  // namespace demcal::db
