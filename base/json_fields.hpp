// Typed access to the fields of a JSON document, for every reader of LF's JSON (the TCP API's
// requests, instance and fleet files, pedestrian files): errors name the field path, e.g.
// "agents[3] (cf04).start[2]: expected a finite number, got string \"nan\"". Each reader keeps
// its own error type and turns FieldError into it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace lf::base::fields {

using nlohmann::json;

// One field's problem: what() is "FIELD: problem" (just the problem for the whole document).
class FieldError : public std::runtime_error {
 public:
  FieldError(std::string field, const std::string& problem);
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

[[noreturn]] void fail(const std::string& where, const std::string& problem);

// Field paths: member("goals[3]", "position") is "goals[3].position"; a root member has no dot.
std::string member(const std::string& parent, std::string_view key);
// An entry with its name, for errors: labelled("agents[1]", "cf02") is "agents[1] (cf02)".
std::string labelled(const std::string& where, std::string_view name);
// A name or key as errors show it: itself, or quoted and escaped when it has control
// characters or quotes or is long (so the error stays one line).
std::string shown_name(std::string_view name);
std::string element(const std::string& parent, std::size_t index);

// A string as a JSON literal, cut to 40 bytes (on a UTF-8 boundary, then "...").
std::string quoted(const std::string& text);
// A short description of a value for error messages: `string "x"`, `null`, `an array`, `1.5`.
std::string describe(const json& value);

// The document in `text`; FieldError "malformed JSON: ..." (with line and column) otherwise.
json parse_json_text(std::string_view text);

void require_object(const json& value, const std::string& where);
// An object whose members are all among `known`; otherwise "where.key: unknown field (expected
// a, b, c)" for the first other one.
void require_known_fields(const json& object, const std::string& where,
                          const std::vector<std::string_view>& known);
const json& require_array(const json& value, const std::string& where);
// The member `key` of object `value` at path `where`; missing (or null) is an error.
const json& required(const json& object, std::string_view key, const std::string& where);
// The member or nullptr when absent or null (null means "not given" in hand-written files).
const json* optional(const json& object, std::string_view key);

double finite_number(const json& value, const std::string& where);
double positive_number(const json& value, const std::string& where);
double non_negative_number(const json& value, const std::string& where);
double number_in_range(const json& value, const std::string& where, double min, double max);
std::int64_t integer_in_range(const json& value, const std::string& where, std::int64_t min,
                              std::int64_t max);
std::size_t non_negative_integer(const json& value, const std::string& where);
std::string non_empty_string(const json& value, const std::string& where);

}  // namespace lf::base::fields
