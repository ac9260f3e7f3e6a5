// lfctl's offline history: `lfctl history KIND --db FILE` reads a mission database directly and
// read-only with lf_storage, checked and answered exactly like lf-server's get_history.
#pragma once

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

namespace lf::lfctl {

// The request or a cursor is not acceptable, as the server would answer it: `code` is the API's
// error code (invalid_argument, not_found).
struct HistoryRequestError : std::runtime_error {
  HistoryRequestError(std::string error_code, const std::string& message)
      : std::runtime_error(message), code(std::move(error_code)) {}
  std::string code;
};

// The database cannot be read (not an SQLite file, not a mission history, gone since parsing).
struct HistoryFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The get_history result (`kind`, `items`, `next_cursor`) for `request`, a get_history request
// without id (docs/api.md), read from `db_file`. Never writes to the file.
nlohmann::json read_history_page(const std::string& db_file, const nlohmann::json& request);

}  // namespace lf::lfctl
