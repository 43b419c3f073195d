#pragma once
// Decides whether a path may be used as a demcal results store, without writing a single byte to
// it. A user who points demcal at the wrong file (another tool's SQLite database, a CSV) must
// get a clear refusal and find that file exactly as it was.
#include <cstdint>
#include <string>

namespace demcal::db {

struct StoreFileInfo {
  // False when the path does not exist or is a zero-length file: a new store may be created.
  bool exists = false;
  // PRAGMA user_version of an existing store (0 when !exists).
  std::int64_t schema_version = 0;
};

// Throws DbError, naming the file, when it is a directory, not an SQLite database, an SQLite
// database of some other application, a damaged store (truncated, overwritten: PRAGMA quick_check),
// or a store newer than this build. Reads through a
// read-only connection only.
StoreFileInfo inspect_store_file(const std::string& file);

// Refusal messages, exactly as they follow "FILE: " in DbError::what().
inline constexpr const char* kNotSqliteMessage =
    "not a demcal results database (file is not an SQLite database)";
inline constexpr const char* kCorruptStoreMessage =
    "damaged demcal results database (truncated or overwritten; SQLite's quick_check failed); "
    "restore it from a copy, or give a new --db FILE";
inline constexpr const char* kForeignSqliteMessage =
    "not a demcal results database (file is an SQLite database but not a demcal results store)";

}  // namespace demcal::db
