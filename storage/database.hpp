// One SQLite connection, configured for the mission history: WAL, synchronous=NORMAL, foreign
// keys, busy timeout. Implements RAII over sqlite3 and the checks that name an unusable file.
#pragma once

#include <sqlite3.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string_view>

#include "storage/statement.hpp"

namespace lf::storage {

struct ConnectionOptions {
  // How long a statement waits for another connection's lock before failing with SQLITE_BUSY.
  std::chrono::milliseconds busy_timeout{5000};
  // Refuse writes on this connection (PRAGMA query_only): for the read side.
  bool query_only = false;
  // Create the file when it does not exist.
  bool create = true;
  // Open the file itself read-only (SQLITE_OPEN_READONLY, implies query_only): a history that no
  // one writes, which may be a file this user may not write.
  bool read_only_file = false;
};

class Database {
 public:
  // Opens (or creates) the file and configures the connection. Throws NotADatabase for a file that
  // is not an SQLite database or is corrupt, StorageError for other failures (both name the file).
  explicit Database(const std::filesystem::path& path, const ConnectionOptions& options = {});

  // Runs one or more statements that take no parameters (schema, pragmas).
  void execute(std::string_view sql);
  Statement prepare(std::string_view sql);
  // The value of a pragma that returns one integer, e.g. "user_version".
  std::int64_t pragma_int(std::string_view pragma);

  std::int64_t last_insert_rowid() const { return sqlite3_last_insert_rowid(db_.get()); }
  const std::filesystem::path& path() const { return path_; }
  sqlite3* handle() const { return db_.get(); }

 private:
  struct Closer {
    void operator()(sqlite3* db) const { sqlite3_close_v2(db); }
  };
  void configure(const ConnectionOptions& options);
  void set_wal_mode();
  [[noreturn]] void fail(int code, std::string_view what) const;

  std::filesystem::path path_;
  std::unique_ptr<sqlite3, Closer> db_;
};

}  // namespace lf::storage
