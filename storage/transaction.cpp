#include "storage/transaction.hpp"

namespace lf::storage {

Transaction::Transaction(Database& db, TransactionKind kind) : db_(db) {
  db_.execute(kind == TransactionKind::immediate ? "BEGIN IMMEDIATE" : "BEGIN DEFERRED");
}

Transaction::~Transaction() {
  if (!open_) return;
  // No throwing from a destructor; a failed rollback leaves SQLite to roll back on close.
  sqlite3_exec(db_.handle(), "ROLLBACK", nullptr, nullptr, nullptr);
}

void Transaction::commit() {
  db_.execute("COMMIT");
  open_ = false;
}

}  // namespace lf::storage
