#include "db/transaction.hpp"

namespace demcal::db {

namespace {

// Rollback runs from destructors during unwinding, so it must not throw. If SQLite already
// rolled the transaction back itself (it does on some I/O errors) these statements fail
// harmlessly.
void rollback_quietly(Connection& connection, bool nested) noexcept {
  try {
    if (nested) {
      connection.exec("ROLLBACK TO demcal_write; RELEASE demcal_write");
    } else if (connection.in_transaction()) {
      connection.exec("ROLLBACK");
    }
  } catch (...) {
  }
}

}  // namespace

WriteTransaction::WriteTransaction(Connection& connection)
    : connection_(connection), nested_(connection.in_transaction()) {
  connection_.exec(nested_ ? "SAVEPOINT demcal_write" : "BEGIN IMMEDIATE");
}

WriteTransaction::~WriteTransaction() {
  if (!finished_) rollback_quietly(connection_, nested_);
}

void WriteTransaction::commit() {
  try {
    connection_.exec(nested_ ? "RELEASE demcal_write" : "COMMIT");
  } catch (...) {
    // A failed COMMIT (e.g. disk full) can leave the transaction open; undo it before reporting.
    rollback_quietly(connection_, nested_);
    finished_ = true;
    throw;
  }
  finished_ = true;
}

ReadTransaction::ReadTransaction(Connection& connection)
    : connection_(connection), owned_(!connection.in_transaction()) {
  if (owned_) connection_.exec("BEGIN DEFERRED");
}

ReadTransaction::~ReadTransaction() {
  if (!owned_) return;
  try {
    connection_.exec("COMMIT");
  } catch (...) {
    rollback_quietly(connection_, false);
  }
}

}  // namespace demcal::db
