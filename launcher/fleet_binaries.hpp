// Where the launcher finds the programs it runs: next to its own executable (an installed set)
// or in the build tree it was built in (build/launcher/../server/lf-server, ...).
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace lf::launcher {

struct FleetBinaries {
  std::filesystem::path server, agent, sim, missiond;
  std::optional<std::filesystem::path> lfctl;  // only named in the summary
};

// The directory of the running executable (/proc/self/exe).
std::filesystem::path own_directory();
// `name` in `bin_dir`, else in bin_dir/../`build_subdir`; empty when neither is executable.
std::optional<std::filesystem::path> find_tool(const std::filesystem::path& bin_dir,
                                               const std::string& name,
                                               const std::string& build_subdir);
// The fleet's tools; throws std::runtime_error naming the first required one missing.
FleetBinaries find_fleet_binaries(const std::filesystem::path& bin_dir);

}  // namespace lf::launcher
