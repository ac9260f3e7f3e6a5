// A transaction on one connection: BEGIN (IMMEDIATE for writes) at construction, COMMIT on
// commit(), ROLLBACK when it goes out of scope uncommitted (an exception, an early return).
#pragma once

#include "storage/database.hpp"

namespace lf::storage {

// immediate takes the write lock at BEGIN, so a busy database fails there (after the busy
// timeout) rather than half way through; deferred is for a consistent snapshot of reads.
enum class TransactionKind { immediate, deferred };

class Transaction {
 public:
  explicit Transaction(Database& db, TransactionKind kind = TransactionKind::immediate);
  ~Transaction();
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;

  void commit();

 private:
  Database& db_;
  bool open_ = true;
};

}  // namespace lf::storage
