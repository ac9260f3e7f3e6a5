#include "planner/io/json_fields.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <system_error>

namespace lf::planner::io_detail {

void fail(const std::string& where, const std::string& problem) {
  throw FieldError(where.empty() ? problem : where + ": " + problem);
}

std::string member(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

std::string element(const std::string& parent, std::size_t index) {
  return parent + "[" + std::to_string(index) + "]";
}

std::string describe(const json& value) {
  constexpr std::size_t kMaxShown = 40;  // keeps the error on one readable line
  switch (value.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::object:
      return "an object";
    case json::value_t::array:
      return "an array";
    case json::value_t::string: {
      std::string shown = value.dump();
      if (shown.size() > kMaxShown) shown = shown.substr(0, kMaxShown) + "...\"";
      return "string " + shown;
    }
    case json::value_t::boolean:
      return value.get<bool>() ? "true" : "false";
    default:
      return value.dump();
  }
}

json parse_json_text(std::string_view text) {
  try {
    return json::parse(text);
  } catch (const json::exception& error) {
    // nlohmann prefixes "[json.exception.parse_error.101] "; the rest carries line and column.
    std::string message = error.what();
    if (const auto end = message.find("] "); message.starts_with("[json.") && end != message.npos) {
      message.erase(0, end + 2);
    }
    throw FieldError("malformed JSON: " + message);
  }
}

void require_object(const json& value, const std::string& where) {
  if (!value.is_object()) fail(where, "expected an object, got " + describe(value));
}

const json& require_array(const json& value, const std::string& where) {
  if (!value.is_array()) fail(where, "expected an array, got " + describe(value));
  return value;
}

const json& required(const json& object, std::string_view key, const std::string& where) {
  const json* value = optional(object, key);
  if (value == nullptr) fail(member(where, key), "missing required field");
  return *value;
}

const json* optional(const json& object, std::string_view key) {
  const auto found = object.find(key);
  if (found == object.end() || found->is_null()) return nullptr;
  return &*found;
}

double finite_number(const json& value, const std::string& where) {
  // Booleans are not numbers in nlohmann, and JSON itself cannot hold NaN or infinity, but
  // hand-written files try "nan", null or 1e999; the isfinite check is a second guard.
  if (!value.is_number()) fail(where, "expected a finite number, got " + describe(value));
  const double number = value.get<double>();
  if (!std::isfinite(number)) fail(where, "expected a finite number, got " + describe(value));
  return number;
}

double positive_number(const json& value, const std::string& where) {
  const double number = finite_number(value, where);
  if (number <= 0) fail(where, "must be positive, got " + value.dump());
  return number;
}

std::size_t non_negative_integer(const json& value, const std::string& where) {
  if (!value.is_number_integer() || value.get<long long>() < 0) {
    fail(where, "expected a non-negative integer, got " + describe(value));
  }
  return value.get<std::size_t>();
}

std::string non_empty_string(const json& value, const std::string& where) {
  if (!value.is_string() || value.get_ref<const std::string&>().empty()) {
    fail(where, "expected a non-empty string, got " + describe(value));
  }
  return value.get<std::string>();
}

namespace {

std::string unreadable_reason(const std::filesystem::path& file) {
  std::error_code error;
  const auto status = std::filesystem::status(file, error);
  if (!std::filesystem::exists(status)) return "no such file";
  if (std::filesystem::is_directory(status)) return "it is a directory";
  return "cannot open it";
}

}  // namespace

std::string read_file_or_fail(const std::filesystem::path& file, const std::string& shown_name) {
  std::error_code error;
  std::ifstream stream;
  if (std::filesystem::is_regular_file(file, error)) stream.open(file, std::ios::binary);
  if (!stream.is_open()) {
    throw FieldError("cannot read '" + shown_name + "' (" + unreadable_reason(file) + ")");
  }
  std::ostringstream contents;
  contents << stream.rdbuf();
  if (stream.bad()) throw FieldError("cannot read '" + shown_name + "' (read error)");
  return contents.str();
}

}  // namespace lf::planner::io_detail
