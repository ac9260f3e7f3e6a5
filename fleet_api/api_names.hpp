// Internal: wire names of the API's enums, looked up both ways from one table per enum
// (fleet_api/name_table.hpp). Implements to_string / parse_* for the API's enums and the
// "a, b or c" lists of error texts.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "fleet_api/name_table.hpp"

namespace lf::api::detail {

template <class Enum, std::size_t N>
using NameTable = fleet::NameTable<Enum, N>;

template <class Enum, std::size_t N>
constexpr std::string_view name_in(const NameTable<Enum, N>& table, Enum value) {
  return fleet::name_in(table, value, "?");
}

using fleet::names_of;  // "a, b or c"
using fleet::value_in;

}  // namespace lf::api::detail
