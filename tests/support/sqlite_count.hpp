// End-to-end tests' own look into a mission database: one COUNT(*) query in plain SQL, read-only,
// so that a test checks what a tool reports against the file itself, not the tool's reading code.
#pragma once

#include <sqlite3.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace lf::test {

// The single integer `sql` yields with `parameters` bound in order (?1, ?2, ...); -1 when the file
// cannot be opened or the query fails.
inline long long sqlite_count(const std::filesystem::path& db, const std::string& sql,
                              const std::vector<std::int64_t>& parameters = {}) {
  sqlite3* handle = nullptr;
  long long count = -1;
  if (sqlite3_open_v2(db.c_str(), &handle, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
    sqlite3_stmt* statement = nullptr;
    if (sqlite3_prepare_v2(handle, sql.c_str(), -1, &statement, nullptr) == SQLITE_OK) {
      for (std::size_t i = 0; i < parameters.size(); ++i)
        sqlite3_bind_int64(statement, static_cast<int>(i + 1), parameters[i]);
      if (sqlite3_step(statement) == SQLITE_ROW) count = sqlite3_column_int64(statement, 0);
    }
    sqlite3_finalize(statement);
  }
  sqlite3_close(handle);
  return count;
}

}  // namespace lf::test
