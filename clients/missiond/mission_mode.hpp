// lf-missiond's mission modes (--mode) and their names, in one table for lf-missiond and for the
// launcher, which passes the mode on (launcher/launch_options.hpp).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "fleet_api/name_table.hpp"

namespace lf::missions {

enum class MissionMode { async, sync, follow };

inline constexpr fleet::NameTable<MissionMode, 3> kMissionModeNames = {{
    {MissionMode::async, "async"},
    {MissionMode::sync, "sync"},
    {MissionMode::follow, "follow"},
}};

constexpr const char* to_string(MissionMode mode) {
  return fleet::name_in(kMissionModeNames, mode, "async");
}

// The mode named `name` exactly, or none.
constexpr std::optional<MissionMode> parse_mission_mode(std::string_view name) {
  return fleet::value_in(kMissionModeNames, name);
}

// A bad --mode's error text: "expected async, sync or follow, got 'NAME'".
inline std::string bad_mission_mode(std::string_view name) {
  return std::string("expected ")
      .append(fleet::names_of(kMissionModeNames))
      .append(", got '")
      .append(name)
      .append("'");
}

}  // namespace lf::missions
