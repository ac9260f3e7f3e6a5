// Internal: wire names of enums, looked up both ways from one table per enum.
// Implements to_string / parse_* for the API's enums and the "a, b or c" lists of error texts.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace lf::api::detail {

template <class Enum, std::size_t N>
using NameTable = std::array<std::pair<Enum, std::string_view>, N>;

template <class Enum, std::size_t N>
constexpr std::string_view name_in(const NameTable<Enum, N>& table, Enum value) {
  for (const auto& [entry, name] : table) {
    if (entry == value) return name;
  }
  return "?";
}

template <class Enum, std::size_t N>
constexpr std::optional<Enum> value_in(const NameTable<Enum, N>& table, std::string_view name) {
  for (const auto& [entry, entry_name] : table) {
    if (entry_name == name) return entry;
  }
  return std::nullopt;
}

// "a, b or c".
template <class Enum, std::size_t N>
std::string names_of(const NameTable<Enum, N>& table) {
  std::string text;
  for (std::size_t i = 0; i < N; ++i) {
    if (i > 0) text.append(i + 1 == N ? " or " : ", ");
    text.append(table[i].second);
  }
  return text;
}

}  // namespace lf::api::detail
