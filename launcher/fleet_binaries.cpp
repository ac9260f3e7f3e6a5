// Where the launcher finds the programs it runs: next to its own executable (an installed set)
// or in the build tree it was built in (build/launcher/../server/lf-server, ...).
#include "launcher/fleet_binaries.hpp"

#include <unistd.h>

#include <stdexcept>

namespace lf::launcher {
namespace {

bool executable(const std::filesystem::path& file) {
  return std::filesystem::is_regular_file(file) && access(file.c_str(), X_OK) == 0;
}

// The running program's name, for messages.
std::string own_name() {
  std::error_code error;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::string("this program") : self.filename().string();
}

std::filesystem::path required(const std::filesystem::path& bin_dir, const std::string& name,
                               const std::string& build_subdir) {
  if (auto found = find_tool(bin_dir, name, build_subdir)) return *found;
  throw std::runtime_error(std::string("cannot find ")
                               .append(name)
                               .append(" next to ")
                               .append(own_name())
                               .append(" or in ")
                               .append((bin_dir.parent_path() / build_subdir).string())
                               .append(" (build it: cmake --build BUILD --target ")
                               .append(name)
                               .append(")"));
}

}  // namespace

std::filesystem::path own_directory() {
  std::error_code error;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::filesystem::current_path() : self.parent_path();
}

std::optional<std::filesystem::path> find_tool(const std::filesystem::path& bin_dir,
                                               const std::string& name,
                                               const std::string& build_subdir) {
  for (const auto& candidate : {bin_dir / name, bin_dir.parent_path() / build_subdir / name})
    if (executable(candidate)) return candidate.lexically_normal();
  return std::nullopt;
}

FleetBinaries find_fleet_binaries(const std::filesystem::path& bin_dir) {
  return {required(bin_dir, "lf-server", "server"),
          required(bin_dir, "lf-agent", "control_agents/tools"),
          required(bin_dir, "lf-sim", "sim_fleet/tools"),
          required(bin_dir, "lf-missiond", "clients/missiond"),
          find_tool(bin_dir, "lfctl", "clients")};
}

}  // namespace lf::launcher
