#pragma once
// Scope guards for transactions. A guard that is destroyed without commit() rolls back, so a
// write that throws halfway leaves nothing behind.
#include "db/sqlite_handle.hpp"

namespace demcal::db {

// BEGIN IMMEDIATE when no transaction is open: the write lock is taken up front, so a busy
// database fails at BEGIN (after busy_timeout) instead of midway through the writes. Inside an
// already open transaction it becomes a SAVEPOINT, so a failed inner write is undone on its own
// while the caller's outer transaction carries on.
class WriteTransaction {
 public:
  explicit WriteTransaction(Connection& connection);
  ~WriteTransaction();
  WriteTransaction(const WriteTransaction&) = delete;
  WriteTransaction& operator=(const WriteTransaction&) = delete;

  void commit();

 private:
  Connection& connection_;
  bool nested_;
  bool finished_ = false;
};

// A read snapshot (BEGIN DEFERRED) so several queries see one consistent state while the
// campaign runner keeps writing; a no-op inside an already open transaction.
class ReadTransaction {
 public:
  explicit ReadTransaction(Connection& connection);
  ~ReadTransaction();
  ReadTransaction(const ReadTransaction&) = delete;
  ReadTransaction& operator=(const ReadTransaction&) = delete;

 private:
  Connection& connection_;
  bool owned_;
};

}  // namespace demcal::db
