// The fleet's processes in start order (server, agent, sim, missiond), stopped in the reverse
// order so that goals stop before the robots and the robots before the server: SIGINT, then
// SIGKILL after each one's grace. Destruction kills whatever still runs.
#include "bench/fleet_process_set.hpp"

namespace lf::bench {

FleetProcess& FleetProcessSet::start(const std::string& name,
                                     const std::vector<std::string>& arguments,
                                     const std::filesystem::path& log, std::chrono::seconds grace) {
  entries_.push_back({std::make_unique<FleetProcess>(name, arguments, log), grace});
  return *entries_.back().process;
}

const FleetProcess* FleetProcessSet::first_exited() {
  for (Entry& entry : entries_)
    if (!entry.process->running()) {
      entry.died_early = true;
      return entry.process.get();
    }
  return nullptr;
}

std::vector<ProcessOutcome> FleetProcessSet::stop_all() {
  for (auto entry = entries_.rbegin(); entry != entries_.rend(); ++entry) {
    if (entry->process->running())
      entry->process->stop(entry->grace);
    else
      entry->died_early = true;  // exited on its own before its turn
  }
  std::vector<ProcessOutcome> outcomes;
  for (const Entry& entry : entries_)
    outcomes.push_back({entry.process->name(), entry.process->pid(), entry.process->exit_code(),
                        entry.process->killed(), entry.died_early, entry.process->log().string()});
  return outcomes;
}

}  // namespace lf::bench
