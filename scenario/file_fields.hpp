// Internal helpers of the JSON readers: typed field access whose errors name the field path,
// e.g. "agents[3] (cf04).start[2]: expected a finite number, got string \"nan\"".
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <string_view>

namespace lf::planner::io_detail {

using nlohmann::json;

// One field's problem; the public readers rethrow it as their own error type.
class FieldError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

[[noreturn]] void fail(const std::string& where, const std::string& problem);

// Field paths: member("agents[3]", "start") is "agents[3].start"; a root member has no dot.
std::string member(const std::string& parent, std::string_view key);
std::string element(const std::string& parent, std::size_t index);

// A short description of a value for error messages: `string "nan"`, `null`, `an array`.
std::string describe(const json& value);

json parse_json_text(std::string_view text);

void require_object(const json& value, const std::string& where);
const json& require_array(const json& value, const std::string& where);
// The member `key` of object `value` at path `where`; missing (or null) is an error.
const json& required(const json& object, std::string_view key, const std::string& where);
// The member or nullptr when absent or null (null means "not given" in hand-written files).
const json* optional(const json& object, std::string_view key);

double finite_number(const json& value, const std::string& where);
double positive_number(const json& value, const std::string& where);
std::size_t non_negative_integer(const json& value, const std::string& where);
std::string non_empty_string(const json& value, const std::string& where);

// A fixed-length array of finite numbers.
template <int N>
Eigen::Matrix<double, N, 1> fixed_vector(const json& value, const std::string& where) {
  const json& array = require_array(value, where);
  if (array.size() != N) {
    fail(where, "expected " + std::to_string(N) + " numbers, got " + std::to_string(array.size()));
  }
  Eigen::Matrix<double, N, 1> result;
  for (int i = 0; i < N; ++i) result[i] = finite_number(array[i], element(where, i));
  return result;
}

// The whole file, or a FieldError "cannot read 'shown_name' (reason)".
std::string read_file_or_fail(const std::filesystem::path& file, const std::string& shown_name);

}  // namespace lf::planner::io_detail
