// Internal: the request parsers' own field rules (known keys, ids, bounded lists), on top of the
// shared field library base/json_fields.hpp, whose errors name the field path, e.g.
// "goals[2].position[1]: expected a finite number, got string \"x\"".
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "base/json_fields.hpp"

namespace lf::api::detail {

// The shared field library, named as the parsers' own. A FieldError becomes an ApiError with
// the request's id: invalid_argument, or too_large for a TooLargeField.
using base::fields::describe;
using base::fields::element;
using base::fields::fail;
using base::fields::FieldError;
using base::fields::finite_number;
using base::fields::integer_in_range;
using base::fields::json;
using base::fields::member;
using base::fields::number_in_range;
using base::fields::positive_number;
using base::fields::quoted;

// A list longer than the API allows: too_large rather than invalid_argument.
class TooLargeField : public FieldError {
 public:
  using FieldError::FieldError;
};

[[noreturn]] void fail_too_large(const std::string& where, const std::string& problem);

// The fields of one JSON object. Construction checks that `value` is an object whose keys are
// all in `known` (an unknown key is an error naming it and listing the known ones).
class ObjectFields {
 public:
  ObjectFields(const json& value, std::string path, std::initializer_list<std::string_view> known);
  ObjectFields(const json& value, std::string path, const std::vector<std::string_view>& known);

  // The member `key`; a missing one is an error. (null is a value like any other, and no field
  // accepts it.)
  const json& required(std::string_view key) const;
  // The member or nullptr when absent.
  const json* optional(std::string_view key) const;
  bool has(std::string_view key) const { return optional(key) != nullptr; }
  std::string path_of(std::string_view key) const { return member(path_, key); }
  const std::string& path() const { return path_; }

 private:
  const json& object_;
  std::string path_;
};

std::int64_t unix_ms(const json& value, const std::string& where);
// Goal ids: the server's positive 64-bit integers.
std::int64_t goal_id(const json& value, const std::string& where);

// A fixed-length array of finite numbers.
Eigen::Vector3d vector3(const json& value, const std::string& where);
Eigen::Vector2d vector2(const json& value, const std::string& where);

// A string of at most `max_length` bytes (and at least one).
std::string bounded_string(const json& value, const std::string& where, std::size_t max_length);
// Robot ids (1-32) and obstacle ids (1-64): characters A-Z a-z 0-9 _ . -.
std::string robot_id(const json& value, const std::string& where);
std::string object_id(const json& value, const std::string& where);

// An array of 1 to kMaxListEntries entries (longer is too_large).
const json& bounded_list(const json& value, const std::string& where);
// A bounded list of robot ids, each named once.
std::vector<std::string> robot_id_list(const json& value, const std::string& where);
std::vector<std::string> object_id_list(const json& value, const std::string& where);

// Keeps names unique within one list: add() fails when `name` (the value at `where`) was added
// before, naming the entry that had it first.
class UniqueNames {
 public:
  explicit UniqueNames(std::string list_path) : list_path_(std::move(list_path)) {}
  void add(const std::string& name, std::size_t index, const std::string& where);
  void add(std::int64_t number, std::size_t index, const std::string& where);

 private:
  void add_key(const std::string& key, const std::string& shown, std::size_t index,
               const std::string& where);

  std::string list_path_;
  std::unordered_map<std::string, std::size_t> first_index_;
};

// A string naming one value of an enum, e.g. "hold" for StopMode::hold.
template <class Enum, class Parse>
Enum enum_value(const json& value, const std::string& where, Parse parse,
                const std::string& expected) {
  if (value.is_string()) {
    if (const std::optional<Enum> parsed = parse(value.get_ref<const std::string&>())) {
      return *parsed;
    }
  }
  fail(where, std::string("expected ").append(expected).append(", got ").append(describe(value)));
}

}  // namespace lf::api::detail
