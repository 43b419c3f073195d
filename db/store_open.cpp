// Opening a store and the transaction plumbing every write method shares.
#include <utility>

#include "db/file_check.hpp"
#include "db/schema.hpp"
#include "db/store.hpp"
#include "db/transaction.hpp"

namespace demcal::db {

Store Store::open(const std::string& path, OpenMode mode) {
  // Everything that can refuse the file happens here, through a read-only connection, before a
  // writable one exists: a foreign file must come out of a failed open untouched.
  const StoreFileInfo info = inspect_store_file(path);

  if (mode == OpenMode::read_only) {
    if (!info.exists) throw DbError(path, "no demcal results store here (missing or empty file)");
    if (info.schema_version < kOldestReadableVersion) {
      throw DbError(path, "results store has schema version " +
                              std::to_string(info.schema_version) + "; open it for writing once " +
                              "to upgrade it to version " + std::to_string(kSchemaVersion));
    }
    Connection connection = Connection::open(path, Access::read_only);
    configure_connection(connection);
    return Store(std::move(connection), mode);
  }

  Connection connection = Connection::open(path, Access::read_write_create);
  configure_connection(connection);
  if (info.schema_version < kSchemaVersion) migrate_to_current(connection);
  enable_write_ahead_log(connection);
  return Store(std::move(connection), mode);
}

Store::Store(Connection connection, OpenMode mode)
    : connection_(std::move(connection)), mode_(mode) {}

void Store::require_writable(const char* operation) const {
  if (mode_ == OpenMode::read_only) {
    throw DbError(path(), std::string("opened read-only; cannot ") + operation);
  }
}

void Store::transaction(const std::function<void()>& body) {
  require_writable("write");
  WriteTransaction transaction(connection_);
  body();
  transaction.commit();
}

}  // namespace demcal::db
