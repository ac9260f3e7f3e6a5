// The fleet's processes in start order (server, agent, sim, missiond), stopped in the reverse
// order so that goals stop before the robots and the robots before the server: SIGINT, then
// SIGKILL after each one's grace. Destruction kills whatever still runs.
#include "launcher/fleet_process_set.hpp"

namespace lf::launcher {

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

ProcessOutcome FleetProcessSet::outcome(const Entry& entry) {
  return {entry.process->name(),   entry.process->pid(), entry.process->exit_code(),
          entry.process->killed(), entry.died_early,     entry.process->log().string()};
}

std::vector<ProcessOutcome> FleetProcessSet::stop_all(
    const std::function<void(const ProcessOutcome&)>& stopped) {
  for (auto entry = entries_.rbegin(); entry != entries_.rend(); ++entry) {
    if (entry->process->running())
      entry->process->stop(entry->grace);
    else
      entry->died_early = true;  // exited on its own before its turn
    if (stopped) stopped(outcome(*entry));
  }
  std::vector<ProcessOutcome> outcomes;
  for (const Entry& entry : entries_) outcomes.push_back(outcome(entry));
  return outcomes;
}

}  // namespace lf::launcher
