#include "storage/statement.hpp"

#include "storage/storage_error.hpp"

namespace lf::storage {
namespace {

// The statement's first line, shortened: enough to find it in the source.
std::string sql_excerpt(std::string_view sql) {
  const std::size_t start = sql.find_first_not_of(" \n\t");
  if (start == std::string_view::npos) return "";
  sql.remove_prefix(start);
  const std::size_t end = std::min(sql.find('\n'), std::size_t{60});
  return std::string(sql.substr(0, end));
}

[[noreturn]] void fail(sqlite3* db, int code, const std::string& what) {
  throw StorageError(std::string("storage: ")
                         .append(what)
                         .append(": ")
                         .append(db != nullptr ? sqlite3_errmsg(db) : sqlite3_errstr(code)),
                     code);
}

}  // namespace

Statement::Statement(sqlite3* db, std::string_view sql) {
  sqlite3_stmt* raw = nullptr;
  const int code = sqlite3_prepare_v3(db, sql.data(), static_cast<int>(sql.size()),
                                      SQLITE_PREPARE_PERSISTENT, &raw, nullptr);
  statement_.reset(raw);
  if (code != SQLITE_OK)
    fail(db, code, std::string("preparing '").append(sql_excerpt(sql)).append("'"));
  if (!statement_) fail(db, SQLITE_MISUSE, "preparing an empty statement");
}

void Statement::check_bind(int code, int index) const {
  if (code == SQLITE_OK) return;
  fail(sqlite3_db_handle(statement_.get()), code,
       std::string("binding parameter ").append(std::to_string(index)));
}

Statement& Statement::bind(int index, std::int64_t value) {
  check_bind(sqlite3_bind_int64(statement_.get(), index, value), index);
  return *this;
}

Statement& Statement::bind(int index, double value) {
  check_bind(sqlite3_bind_double(statement_.get(), index, value), index);
  return *this;
}

Statement& Statement::bind(int index, std::string_view text) {
  check_bind(sqlite3_bind_text64(statement_.get(), index, text.data(), text.size(),
                                 SQLITE_TRANSIENT, SQLITE_UTF8),
             index);
  return *this;
}

Statement& Statement::bind_null(int index) {
  check_bind(sqlite3_bind_null(statement_.get(), index), index);
  return *this;
}

bool Statement::step() {
  const int code = sqlite3_step(statement_.get());
  if (code == SQLITE_ROW) return true;
  if (code == SQLITE_DONE) return false;
  sqlite3* db = sqlite3_db_handle(statement_.get());
  const std::string sql = sql_excerpt(sqlite3_sql(statement_.get()));
  sqlite3_reset(statement_.get());
  fail(db, sqlite3_extended_errcode(db), std::string("running '").append(sql).append("'"));
}

void Statement::run() {
  while (step()) {
  }
  reset();
}

void Statement::reset() {
  sqlite3_reset(statement_.get());
  sqlite3_clear_bindings(statement_.get());
}

bool Statement::is_null(int column) const {
  return sqlite3_column_type(statement_.get(), column) == SQLITE_NULL;
}

std::int64_t Statement::int64(int column) const {
  return sqlite3_column_int64(statement_.get(), column);
}

double Statement::real(int column) const {
  return sqlite3_column_double(statement_.get(), column);
}

std::string Statement::text(int column) const {
  const unsigned char* value = sqlite3_column_text(statement_.get(), column);
  if (value == nullptr) return "";
  const int bytes = sqlite3_column_bytes(statement_.get(), column);
  return std::string(reinterpret_cast<const char*>(value), static_cast<std::size_t>(bytes));
}

std::optional<std::int64_t> Statement::optional_int64(int column) const {
  if (is_null(column)) return std::nullopt;
  return int64(column);
}

std::optional<double> Statement::optional_real(int column) const {
  if (is_null(column)) return std::nullopt;
  return real(column);
}

std::optional<std::string> Statement::optional_text(int column) const {
  if (is_null(column)) return std::nullopt;
  return text(column);
}

}  // namespace lf::storage
