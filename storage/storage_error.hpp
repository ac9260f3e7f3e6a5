// The errors lf_storage throws: SQLite failures, unusable database files, and malformed records.
// Implements the exception types; every message starts with "storage:" and names the file or field.
#pragma once

#include <stdexcept>
#include <string>

namespace lf::storage {

// SQLite reported a failure (I/O, constraint, busy beyond the timeout). sqlite_code is SQLite's
// extended result code, 0 when the failure is not SQLite's own.
class StorageError : public std::runtime_error {
 public:
  StorageError(const std::string& message, int sqlite_code = 0);
  int sqlite_code() const { return sqlite_code_; }

 private:
  int sqlite_code_;
};

// The file exists but is not an SQLite database, or its pages are corrupt.
class NotADatabase : public StorageError {
 public:
  using StorageError::StorageError;
};

// The database was written by a newer build: its schema version is above the newest migration.
class SchemaTooNew : public StorageError {
 public:
  SchemaTooNew(const std::string& message, int found_version, int supported_version);
  int found_version() const { return found_version_; }
  int supported_version() const { return supported_version_; }

 private:
  int found_version_;
  int supported_version_;
};

// A record or query argument is malformed; the message names the field (e.g. "goal.position.x").
class InvalidRecord : public std::invalid_argument {
 public:
  InvalidRecord(const std::string& field, const std::string& problem);
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

}  // namespace lf::storage
