// Names of enums on the wire, in the API and in the mission history, looked up both ways from one
// table per enum, so that a name is spelled in one place only.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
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

}  // namespace lf::fleet
