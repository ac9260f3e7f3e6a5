// The fleet's processes in start order (server, agent, sim, missiond), stopped in the reverse
// order so that goals stop before the robots and the robots before the server: SIGINT, then
// SIGKILL after each one's grace. Destruction kills whatever still runs.
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "launcher/fleet_process.hpp"

namespace lf::launcher {

struct ProcessOutcome {
  std::string name;
  pid_t pid = 0;
  std::optional<int> exit_code;  // empty: could not be reaped
  bool killed = false;           // needed SIGKILL
  bool died_early = false;       // exited before it was told to stop
  std::string log;
};

class FleetProcessSet {
 public:
  // Starts one more process; `grace` is how long it may take to stop after SIGINT.
  FleetProcess& start(const std::string& name, const std::vector<std::string>& arguments,
                      const std::filesystem::path& log, std::chrono::seconds grace);
  // The first process that has exited on its own, if any.
  const FleetProcess* first_exited();
  // Stops every process, the last started first, telling `stopped` of each as it is done;
  // returns their outcomes in start order.
  std::vector<ProcessOutcome> stop_all(
      const std::function<void(const ProcessOutcome&)>& stopped = {});

 private:
  struct Entry {
    std::unique_ptr<FleetProcess> process;
    std::chrono::seconds grace;
    bool died_early = false;
  };
  static ProcessOutcome outcome(const Entry& entry);

  std::vector<Entry> entries_;
};

}  // namespace lf::launcher
