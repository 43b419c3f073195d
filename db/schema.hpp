#pragma once
// The versioned layout of a demcal results file. The version lives in PRAGMA user_version and the
// file's identity in PRAGMA application_id, both in the SQLite header, so `file` and demcal can
// tell a results store from any other SQLite file without reading a table.
#include <cstdint>
#include <string>
#include <vector>

#include "db/sqlite_handle.hpp"

namespace demcal::db {

// "DMCL" as a big-endian 32-bit integer.
inline constexpr std::int32_t kApplicationId = 0x444D434C;

// The schema version this build writes. Each version has exactly one migration (see schema.cpp)
// that takes a store from the previous version to it; version 0 is an empty file.
inline constexpr std::int64_t kSchemaVersion = 6;
// The oldest layout read-only commands (rank, show, export, analyze, report) open as it is: version 5
// only added the stages table, which they do not need. Older stores are upgraded by opening them for
// writing once.
inline constexpr std::int64_t kOldestReadableVersion = 4;

// Tables every demcal store has had since version 1; their absence means a foreign file.
const std::vector<std::string>& required_tables();

std::int64_t read_user_version(Connection& connection);
std::int64_t read_application_id(Connection& connection);

// Per-connection settings every store connection needs: busy_timeout and foreign_keys=ON.
void configure_connection(Connection& connection);

// Applies the missing migrations and stamps application_id and user_version, all in one
// IMMEDIATE transaction: a crash leaves the file at its old version, never in between. Throws
// DbError when the file is newer than this build, or when a version-0 file is not empty (it
// belongs to someone else).
void migrate_to_current(Connection& connection);

// WAL journal mode (persistent in the file) and synchronous=NORMAL (per connection). Called after
// migrate_to_current(), so a brand-new file is first created complete in one ordinary
// rollback-journal transaction and only then switched to WAL.
void enable_write_ahead_log(Connection& connection);

// The refusal message for a file whose schema is newer than kSchemaVersion.
std::string newer_schema_message(std::int64_t found_version);

}  // namespace demcal::db
