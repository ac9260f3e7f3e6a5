#include "fleet_api/api_fields.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fleet_api/api_limits.hpp"

namespace lf::api::detail {
namespace {

bool is_id_character(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '.' || c == '-';
}

std::string id_of_alphabet(const json& value, const std::string& where, std::size_t max_length,
                           std::string_view what) {
  if (value.is_string()) {
    const std::string& text = value.get_ref<const std::string&>();
    if (!text.empty() && text.size() <= max_length && std::ranges::all_of(text, is_id_character)) {
      return text;
    }
  }
  fail(where, std::string("expected ")
                  .append(what)
                  .append(" (1 to ")
                  .append(std::to_string(max_length))
                  .append(" characters of A-Z a-z 0-9 _ . -), got ")
                  .append(describe(value)));
}

template <class ReadId>
std::vector<std::string> unique_id_list(const json& value, const std::string& where,
                                        ReadId read_id) {
  const json& array = bounded_list(value, where);
  std::vector<std::string> ids;
  ids.reserve(array.size());
  UniqueNames unique(where);
  for (std::size_t i = 0; i < array.size(); ++i) {
    const std::string at = element(where, i);
    ids.push_back(read_id(array[i], at));
    unique.add(ids.back(), i, at);
  }
  return ids;
}

}  // namespace

void fail_too_large(const std::string& where, const std::string& problem) {
  throw TooLargeField(where, problem);
}

ObjectFields::ObjectFields(const json& value, std::string path,
                           std::initializer_list<std::string_view> known)
    : ObjectFields(value, std::move(path), std::vector<std::string_view>(known)) {}

ObjectFields::ObjectFields(const json& value, std::string path,
                           const std::vector<std::string_view>& known)
    : object_(value), path_(std::move(path)) {
  base::fields::require_known_fields(value, path_, known);
}

const json& ObjectFields::required(std::string_view key) const {
  const json* value = optional(key);
  if (value == nullptr) fail(member(path_, key), "missing required field");
  return *value;
}

const json* ObjectFields::optional(std::string_view key) const {
  const auto found = object_.find(key);
  return found == object_.end() ? nullptr : &*found;
}

std::int64_t unix_ms(const json& value, const std::string& where) {
  return integer_in_range(value, where, 0, std::numeric_limits<std::int64_t>::max());
}

std::int64_t goal_id(const json& value, const std::string& where) {
  return integer_in_range(value, where, 1, std::numeric_limits<std::int64_t>::max());
}

template <int N>
Eigen::Matrix<double, N, 1> fixed_vector(const json& value, const std::string& where) {
  if (!value.is_array() || value.size() != N) {
    fail(where, std::string("expected an array of ")
                    .append(std::to_string(N))
                    .append(" numbers, got ")
                    .append(value.is_array() ? std::to_string(value.size()).append(" entries")
                                             : describe(value)));
  }
  Eigen::Matrix<double, N, 1> result;
  for (int i = 0; i < N; ++i) result[i] = finite_number(value[i], element(where, i));
  return result;
}

Eigen::Vector3d vector3(const json& value, const std::string& where) {
  return fixed_vector<3>(value, where);
}

Eigen::Vector2d vector2(const json& value, const std::string& where) {
  return fixed_vector<2>(value, where);
}

std::string bounded_string(const json& value, const std::string& where, std::size_t max_length) {
  if (!value.is_string())
    fail(where, std::string("expected a string, got ").append(describe(value)));
  const std::string& text = value.get_ref<const std::string&>();
  if (text.empty() || text.size() > max_length) {
    fail(where, std::string("expected 1 to ")
                    .append(std::to_string(max_length))
                    .append(" bytes, got ")
                    .append(std::to_string(text.size())));
  }
  return text;
}

std::string robot_id(const json& value, const std::string& where) {
  return id_of_alphabet(value, where, kMaxRobotIdLength, "a robot id");
}

std::string object_id(const json& value, const std::string& where) {
  return id_of_alphabet(value, where, kMaxObjectIdLength, "an id");
}

const json& bounded_list(const json& value, const std::string& where) {
  if (!value.is_array())
    fail(where, std::string("expected an array, got ").append(describe(value)));
  if (value.empty()) fail(where, "expected at least one entry, got an empty array");
  if (value.size() > kMaxListEntries) {
    fail_too_large(where, std::string("at most ")
                              .append(std::to_string(kMaxListEntries))
                              .append(" entries, got ")
                              .append(std::to_string(value.size())));
  }
  return value;
}

std::vector<std::string> robot_id_list(const json& value, const std::string& where) {
  return unique_id_list(value, where, robot_id);
}

std::vector<std::string> object_id_list(const json& value, const std::string& where) {
  return unique_id_list(value, where, object_id);
}

void UniqueNames::add(const std::string& name, std::size_t index, const std::string& where) {
  add_key(name, json(name).dump(), index, where);
}

void UniqueNames::add(std::int64_t number, std::size_t index, const std::string& where) {
  add_key(std::to_string(number), std::to_string(number), index, where);
}

void UniqueNames::add_key(const std::string& key, const std::string& shown, std::size_t index,
                          const std::string& where) {
  const auto [found, inserted] = first_index_.emplace(key, index);
  if (!inserted) {
    fail(where, std::string(shown)
                    .append(" is already named by ")
                    .append(element(list_path_, found->second)));
  }
}

}  // namespace lf::api::detail
