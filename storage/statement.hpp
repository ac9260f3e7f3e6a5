// A prepared SQLite statement: RAII over sqlite3_stmt, typed binds by 1-based index, row access.
// Implements the only way lf_storage runs parameterised SQL (no string-built values anywhere).
#pragma once

#include <sqlite3.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace lf::storage {

class Statement {
 public:
  // Prepares sql on db; throws StorageError naming the SQL's first words on failure.
  Statement(sqlite3* db, std::string_view sql);

  Statement& bind(int index, std::int64_t value);
  Statement& bind(int index, int value) { return bind(index, static_cast<std::int64_t>(value)); }
  Statement& bind(int index, double value);
  Statement& bind(int index, std::string_view text);
  Statement& bind(int index, const char* text) { return bind(index, std::string_view(text)); }
  Statement& bind_null(int index);
  template <typename T>
  Statement& bind(int index, const std::optional<T>& value) {
    return value ? bind(index, *value) : bind_null(index);
  }

  // Runs one step: true when a row is available, false when done. Throws StorageError.
  bool step();
  // Runs a statement that returns no rows to completion, then resets it for reuse.
  void run();
  // Ready for new binds and steps (bindings cleared).
  void reset();

  bool is_null(int column) const;
  std::int64_t int64(int column) const;
  double real(int column) const;
  std::string text(int column) const;
  std::optional<std::int64_t> optional_int64(int column) const;
  std::optional<double> optional_real(int column) const;
  std::optional<std::string> optional_text(int column) const;

 private:
  struct Finalizer {
    void operator()(sqlite3_stmt* statement) const { sqlite3_finalize(statement); }
  };
  void check_bind(int code, int index) const;
  std::unique_ptr<sqlite3_stmt, Finalizer> statement_;
};

}  // namespace lf::storage
