// The versioned schema: an ordered list of migrations, applied in one transaction when a database
// is opened. Implements the version check (PRAGMA user_version) and the migration log table.
#pragma once

#include <span>

#include "storage/database.hpp"

namespace lf::storage {

struct Migration {
  int version;              // 1, 2, 3, ... in order, no gaps
  const char* description;  // one line, kept in schema_migrations
  const char* sql;          // statements run as they are, inside the migration transaction
};

// This build's migrations, oldest first.
std::span<const Migration> schema_migrations();
// The version this build writes: the last migration's.
int latest_schema_version();

// The version stored in the file (PRAGMA user_version; 0 for a new file).
int schema_version(Database& db);

// For a reader that must not write: throws SchemaTooNew when the file's version is above
// `version` (this build's by default), StorageError naming the file and both versions when it is
// below, or the file has no schema at all.
void require_schema(Database& db, int version = latest_schema_version());

// Brings the schema up to the last of `migrations`, all in one IMMEDIATE transaction (a failure
// leaves the file as it was), and returns the version now stored. Throws SchemaTooNew when the
// file's version is above the last migration's, std::logic_error for a list out of order.
int apply_migrations(Database& db, std::span<const Migration> migrations = schema_migrations());

}  // namespace lf::storage
