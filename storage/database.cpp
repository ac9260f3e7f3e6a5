#include "storage/database.hpp"

#include <string>

#include "storage/storage_error.hpp"

namespace lf::storage {
namespace {

bool is_not_a_database(int code) {
  const int primary = code & 0xff;
  return primary == SQLITE_NOTADB || primary == SQLITE_CORRUPT;
}

}  // namespace

Database::Database(const std::filesystem::path& path, const ConnectionOptions& options)
    : path_(path) {
  sqlite3* raw = nullptr;
  const int access = options.read_only_file
                         ? SQLITE_OPEN_READONLY
                         : SQLITE_OPEN_READWRITE | (options.create ? SQLITE_OPEN_CREATE : 0);
  const int flags = access | SQLITE_OPEN_NOMUTEX | SQLITE_OPEN_EXRESCODE;
  const int code = sqlite3_open_v2(path.c_str(), &raw, flags, nullptr);
  db_.reset(raw);
  if (!db_)
    throw StorageError(std::string("storage: ").append(path.string()).append(": no memory"));
  if (code != SQLITE_OK) fail(code, "cannot open");
  configure(options);
}

void Database::configure(const ConnectionOptions& options) {
  sqlite3_busy_timeout(db_.get(), static_cast<int>(options.busy_timeout.count()));
  // Reading the schema touches the file header first: a non-database fails here, not later.
  pragma_int("schema_version");
  execute("PRAGMA foreign_keys = ON");
  if (options.query_only || options.read_only_file) {
    execute("PRAGMA query_only = ON");
    return;
  }
  set_wal_mode();
  execute("PRAGMA synchronous = NORMAL");
}

void Database::set_wal_mode() {
  Statement statement = prepare("PRAGMA journal_mode = WAL");
  const std::string mode = statement.step() ? statement.text(0) : "";
  if (mode != "wal") {
    throw StorageError(std::string("storage: ")
                           .append(path_.string())
                           .append(": cannot switch to WAL mode (journal mode stays '")
                           .append(mode)
                           .append("')"));
  }
}

void Database::fail(int code, std::string_view what) const {
  std::string message = std::string("storage: ").append(path_.string()).append(": ");
  if (is_not_a_database(code)) {
    throw NotADatabase(message.append("not an SQLite database, or corrupt (")
                           .append(sqlite3_errmsg(db_.get()))
                           .append(")"),
                       code);
  }
  throw StorageError(message.append(what).append(": ").append(sqlite3_errmsg(db_.get())), code);
}

void Database::execute(std::string_view sql) {
  const std::string statement(sql);
  char* error = nullptr;
  const int code = sqlite3_exec(db_.get(), statement.c_str(), nullptr, nullptr, &error);
  sqlite3_free(error);  // sqlite3_errmsg() still holds the message
  if (code != SQLITE_OK) fail(sqlite3_extended_errcode(db_.get()), statement.substr(0, 60));
}

Statement Database::prepare(std::string_view sql) {
  try {
    return Statement(db_.get(), sql);
  } catch (const StorageError& error) {
    if (is_not_a_database(error.sqlite_code())) fail(error.sqlite_code(), "prepare");
    throw;
  }
}

std::int64_t Database::pragma_int(std::string_view pragma) {
  try {
    Statement statement(db_.get(), std::string("PRAGMA ").append(pragma));
    return statement.step() ? statement.int64(0) : 0;
  } catch (const StorageError& error) {
    fail(error.sqlite_code(), std::string("PRAGMA ").append(pragma));
  }
}

}  // namespace lf::storage
