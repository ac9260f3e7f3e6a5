// Internal: reads one request line into a JSON document, stricter than plain JSON parsing.
// Implements the line rules of docs/api.md: unique keys, bounded nesting, overflow named by field.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

namespace lf::api::detail {

struct JsonLineProblem {
  std::string field;    // JSON path, empty for the whole line
  std::string message;  // starts with the field when there is one
};

// The outcome of reading a line. A number literal too large for a double (1e999) is a field
// error, not a syntax error: the document is then read with 0 in its place, so that the request's
// id can still be read, and `overflow` names the field. `document` is empty when the line is not
// JSON (then `syntax` says why) or the overflow left the rest unreadable.
struct JsonLine {
  std::optional<nlohmann::json> document;
  std::optional<JsonLineProblem> overflow;
  std::optional<JsonLineProblem> syntax;  // also duplicate keys and too deep nesting
};

JsonLine read_json_line(std::string_view line);

}  // namespace lf::api::detail
