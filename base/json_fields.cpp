#include "base/json_fields.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace lf::base::fields {
namespace {

std::string with_field(const std::string& field, const std::string& problem) {
  return field.empty() ? problem : std::string(field).append(": ").append(problem);
}

// Cuts `text` to at most `max_bytes` without splitting a UTF-8 sequence.
std::string utf8_prefix(const std::string& text, std::size_t max_bytes) {
  if (text.size() <= max_bytes) return text;
  std::size_t end = max_bytes;
  while (end > 0 && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80) --end;
  return text.substr(0, end);
}

}  // namespace

FieldError::FieldError(std::string field, const std::string& problem)
    : std::runtime_error(with_field(field, problem)), field_(std::move(field)) {}

void fail(const std::string& where, const std::string& problem) {
  throw FieldError(where, problem);
}

std::string shown_name(std::string_view name) {
  // A name with control characters or quotes, or a long one, is shown quoted and escaped, so
  // that the error stays one readable line.
  constexpr std::size_t kMaxPlainName = 64;
  const bool plain =
      name.size() <= kMaxPlainName && std::all_of(name.begin(), name.end(), [](char c) {
        return static_cast<unsigned char>(c) >= 0x20 && c != 0x7f && c != '"' && c != '\\';
      });
  return plain ? std::string(name) : quoted(std::string(name));
}

std::string member(const std::string& parent, std::string_view key) {
  const std::string shown = shown_name(key);
  return parent.empty() ? shown : std::string(parent).append(".").append(shown);
}

std::string labelled(const std::string& where, std::string_view name) {
  return std::string(where).append(" (").append(shown_name(name)).append(")");
}

std::string element(const std::string& parent, std::size_t index) {
  return std::string(parent).append("[").append(std::to_string(index)).append("]");
}

std::string quoted(const std::string& text) {
  constexpr std::size_t kMaxShown = 40;  // keeps the error on one readable line
  constexpr auto kInvalidUtf8 = json::error_handler_t::replace;  // shown as U+FFFD
  if (text.size() <= kMaxShown) return json(text).dump(-1, ' ', false, kInvalidUtf8);
  return json(utf8_prefix(text, kMaxShown)).dump(-1, ' ', false, kInvalidUtf8).append("...");
}

std::string describe(const json& value) {
  switch (value.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::object:
      return "an object";
    case json::value_t::array:
      return "an array";
    case json::value_t::string:
      return std::string("string ").append(quoted(value.get_ref<const std::string&>()));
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
    fail("", "malformed JSON: " + message);
  }
}

void require_object(const json& value, const std::string& where) {
  if (!value.is_object()) fail(where, "expected an object, got " + describe(value));
}

void require_known_fields(const json& object, const std::string& where,
                          const std::vector<std::string_view>& known) {
  require_object(object, where);
  for (const auto& [key, unused] : object.items()) {
    if (std::find(known.begin(), known.end(), std::string_view(key)) != known.end()) continue;
    std::string expected;
    for (std::string_view name : known) {
      if (!expected.empty()) expected += ", ";
      expected += name;
    }
    fail(member(where, key), "unknown field (expected " + expected + ")");
  }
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
  // hand-written text tries "nan", null or 1e999; the isfinite check is a second guard.
  if (!value.is_number() || !std::isfinite(value.get<double>())) {
    fail(where, "expected a finite number, got " + describe(value));
  }
  return value.get<double>();
}

double positive_number(const json& value, const std::string& where) {
  const double number = finite_number(value, where);
  if (number <= 0) fail(where, "must be positive, got " + value.dump());
  return number;
}

double non_negative_number(const json& value, const std::string& where) {
  const double number = finite_number(value, where);
  if (number < 0) fail(where, "must not be negative, got " + describe(value));
  return number;
}

double number_in_range(const json& value, const std::string& where, double min, double max) {
  const double number = finite_number(value, where);
  if (number < min || number > max) {
    fail(where, std::string("must be in [")
                    .append(json(min).dump())
                    .append(", ")
                    .append(json(max).dump())
                    .append("], got ")
                    .append(value.dump()));
  }
  return number;
}

std::int64_t integer_in_range(const json& value, const std::string& where, std::int64_t min,
                              std::int64_t max) {
  // number_unsigned beyond int64 is out of every range here.
  const bool integer =
      value.is_number_integer() &&
      (value.is_number_unsigned()
           ? value.get<std::uint64_t>() <=
                 static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())
           : true);
  if (!integer) fail(where, "expected an integer, got " + describe(value));
  const std::int64_t number = value.get<std::int64_t>();
  if (number < min || number > max) {
    fail(where, std::string("must be in [")
                    .append(std::to_string(min))
                    .append(", ")
                    .append(std::to_string(max))
                    .append("], got ")
                    .append(std::to_string(number)));
  }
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

}  // namespace lf::base::fields
