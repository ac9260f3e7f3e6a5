// Names of enums on the wire, in the API and in the mission history, looked up both ways from one
// table per enum, so that a name is spelled in one place only; and the "a, b or c" list of a
// table for error texts.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace lf::fleet {

template <class Enum, std::size_t N>
using NameTable = std::array<std::pair<Enum, const char*>, N>;

// The name of `value`, or `fallback` for a value outside the table (only a cast makes one).
template <class Enum, std::size_t N>
constexpr const char* name_in(const NameTable<Enum, N>& table, Enum value, const char* fallback) {
  for (const auto& [entry, name] : table) {
    if (entry == value) return name;
  }
  return fallback;
}

// The value named `name` exactly (case matters), or none.
template <class Enum, std::size_t N>
constexpr std::optional<Enum> value_in(const NameTable<Enum, N>& table, std::string_view name) {
  for (const auto& [entry, entry_name] : table) {
    if (std::string_view(entry_name) == name) return entry;
  }
  return std::nullopt;
}

// "a, b or c": the names in the table's order, for error texts.
template <class Enum, std::size_t N>
std::string names_of(const NameTable<Enum, N>& table) {
  std::string text;
  for (std::size_t i = 0; i < N; ++i) {
    if (i > 0) text.append(i + 1 == N ? " or " : ", ");
    text.append(table[i].second);
  }
  return text;
}

}  // namespace lf::fleet
