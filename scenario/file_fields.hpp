// Internal: the file readers' own field rules on top of the shared field library
// (base/json_fields.hpp): fixed-length points and flags as instance and fleet files write them,
// e.g. "agents[3] (cf04).start: expected 3 numbers, got 2".
#pragma once

#include <Eigen/Core>
#include <string>

#include "base/json_fields.hpp"

namespace lf::scenario::detail {

// The shared field library, named as the readers' own.
using base::fields::describe;
using base::fields::element;
using base::fields::fail;
using base::fields::FieldError;
using base::fields::finite_number;
using base::fields::json;
using base::fields::member;
using base::fields::non_empty_string;
using base::fields::non_negative_integer;
using base::fields::non_negative_number;
using base::fields::optional;
using base::fields::parse_json_text;
using base::fields::positive_number;
using base::fields::require_array;
using base::fields::require_object;
using base::fields::required;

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

// An optional true or false member of `value`; absent is false.
bool optional_flag(const json& value, const char* key, const std::string& where);

}  // namespace lf::scenario::detail
