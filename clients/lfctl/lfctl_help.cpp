// lfctl's help texts: the overview (`lfctl --help`) and each command's own usage
// (`lfctl COMMAND --help`, `lfctl help COMMAND`): synopsis, options and examples.
#include "clients/lfctl/lfctl_help.hpp"

#include <array>
#include <string_view>

namespace lf::lfctl {
namespace {

struct CommandHelp {
  std::string_view name;
  std::string_view summary;  // its line in the overview
  std::string_view usage;    // its own help: synopsis, what it does, options, examples
};

// One entry per command; the texts follow docs/api.md's requests.
constexpr std::array<CommandHelp, 9> kCommands = {{
    {"status", "robots, goals, tracking errors, planner, obstacles",
     "usage: lfctl [OPTIONS] status\n"
     "\n"
     "Shows every robot (status, position, goal, tracking error), the planner and the obstacles\n"
     "(get_state). No options.\n"
     "\n"
     "examples:\n"
     "  lfctl status\n"
     "  lfctl --json status\n"},
    {"watch", "status, refreshed in place",
     "usage: lfctl [OPTIONS] watch [--interval-s S] [--count N]\n"
     "\n"
     "Shows the status again every S seconds, clearing the terminal in between.\n"
     "\n"
     "options:\n"
     "  --interval-s S   seconds between refreshes (default 1)\n"
     "  --count N        stop after N refreshes (default 0: until interrupted)\n"
     "\n"
     "examples:\n"
     "  lfctl watch\n"
     "  lfctl watch --interval-s 0.5 --count 20\n"},
    {"goal", "give robots goals, or cancel them",
     "usage: lfctl [OPTIONS] goal set ROBOT X Y Z [ROBOT X Y Z ...]\n"
     "       lfctl [OPTIONS] goal cancel ROBOT [ROBOT ...]\n"
     "       lfctl [OPTIONS] goal cancel --id N [N ...]\n"
     "\n"
     "goal set gives each ROBOT the goal X Y Z (metres), replacing its previous goal; robots not\n"
     "named keep theirs. goal cancel cancels the goals of the robots named, or the goals with\n"
     "these ids (as goal set printed them).\n"
     "\n"
     "options:\n"
     "  --id N...   cancel: goal ids instead of robots\n"
     "\n"
     "examples:\n"
     "  lfctl goal set cf01 2 2 1 cf02 1 3 1\n"
     "  lfctl goal cancel cf01\n"
     "  lfctl goal cancel --id 12 13\n"},
    {"obstacle", "add, remove or list obstacles",
     "usage: lfctl [OPTIONS] obstacle add ID sphere X Y Z R [--velocity VX VY VZ] [--ttl-ms T]\n"
     "       lfctl [OPTIONS] obstacle add ID cylinder X Y R ZMIN ZMAX [--velocity VX VY VZ]\n"
     "                                    [--ttl-ms T]\n"
     "       lfctl [OPTIONS] obstacle add ID box X0 Y0 Z0 X1 Y1 Z1 [--ttl-ms T]\n"
     "       lfctl [OPTIONS] obstacle remove ID [ID ...]\n"
     "       lfctl [OPTIONS] obstacle list\n"
     "\n"
     "obstacle add reports an obstacle (a known ID is replaced whole): a sphere, a vertical\n"
     "cylinder or an axis-aligned box from corner X0 Y0 Z0 to X1 Y1 Z1. obstacle remove removes\n"
     "obstacles by id (unknown ids are listed, not an error); obstacle list shows them.\n"
     "\n"
     "options:\n"
     "  --velocity VX VY VZ   add: moves at this velocity, m/s (spheres and cylinders only)\n"
     "  --ttl-ms T            add: removed T ms after the report (default: until removed)\n"
     "\n"
     "examples:\n"
     "  lfctl obstacle add crate box 3 3 0 3.2 3.2 1\n"
     "  lfctl obstacle add person1 cylinder 0.5 3 0.25 0 2 --velocity 0.8 0 0 --ttl-ms 2000\n"
     "  lfctl obstacle remove crate person1\n"},
    {"history", "the mission history, from the server or a database file",
     "usage: lfctl [OPTIONS] history goals|plans|events|telemetry [--robot R]... [--from-ms T]\n"
     "                               [--to-ms T] [--limit N] [--cursor C] [--db FILE]\n"
     "\n"
     "Shows one page of the recorded goals, plans, server events or telemetry, oldest first\n"
     "(get_history). With --db it reads a mission database offline instead: read-only, no server\n"
     "needed, the same filters and pages.\n"
     "\n"
     "options:\n"
     "  --robot R      only rows of robot R (repeat for several)\n"
     "  --from-ms T    rows at or after T (ms since the Unix epoch)\n"
     "  --to-ms T      rows before T\n"
     "  --limit N      rows per page, 1 to 1000 (default 100)\n"
     "  --cursor C     the next page: the cursor the previous page printed\n"
     "  --db FILE      read this mission database (lf-server --db) instead of the server\n"
     "\n"
     "examples:\n"
     "  lfctl history goals --robot cf01 --limit 20\n"
     "  lfctl history events --db out/demo.db\n"},
    {"planner", "show or change the planner's settings",
     "usage: lfctl [OPTIONS] planner [show]\n"
     "       lfctl [OPTIONS] planner set [--rate-hz R] [--trigger periodic|event|one_shot]\n"
     "                                   [--goal-mode synchronous|asynchronous] [--time-limit-ms "
     "T]\n"
     "                                   [--commit-ahead S] [--robot-margin M]\n"
     "\n"
     "planner show prints the planner's state, settings and statistics; planner set changes the\n"
     "settings given (at least one; role operator).\n"
     "\n"
     "options:\n"
     "  --rate-hz R                           replans per second, 0.1 to 50\n"
     "  --trigger periodic|event|one_shot     replan every 1/R s, on changes (at most R Hz), or\n"
     "                                        once per goal set (no replans while it is flown)\n"
     "  --goal-mode synchronous|asynchronous  new goals start together when all are reached,\n"
     "                                        or each at once\n"
     "  --time-limit-ms T                     planner time per replan, 0: automatic\n"
     "  --commit-ahead S                      seconds a new plan keeps the current one after\n"
     "                                        its deadline, 0 to 2\n"
     "  --robot-margin M                      metres added to the robots' radius for planning,\n"
     "                                        0 to 1 (room for tracking error)\n"
     "\n"
     "examples:\n"
     "  lfctl planner\n"
     "  lfctl planner set --rate-hz 5 --trigger event\n"
     "  lfctl planner set --commit-ahead 0.3 --robot-margin 0.1\n"},
    {"pause", "stop replanning",
     "usage: lfctl [OPTIONS] pause\n"
     "\n"
     "Stops replanning: robots follow their last plans to their ends and hold there (role\n"
     "operator). lfctl resume restarts it. No options.\n"
     "\n"
     "example:\n"
     "  lfctl pause\n"},
    {"resume", "restart replanning (also after an emergency stop)",
     "usage: lfctl [OPTIONS] resume\n"
     "\n"
     "Restarts replanning from where the robots are, after pause or estop (role operator).\n"
     "No options.\n"
     "\n"
     "example:\n"
     "  lfctl resume\n"},
    {"estop", "emergency stop: every robot holds (or lands)",
     "usage: lfctl [OPTIONS] estop [--land]\n"
     "\n"
     "Emergency stop: pauses the planner and tells every robot at once to hold its position\n"
     "(role operator). Goals stay; goal set is refused until lfctl resume.\n"
     "\n"
     "options:\n"
     "  --land   land instead: multirotors descend straight down, ground robots stop\n"
     "\n"
     "examples:\n"
     "  lfctl estop\n"
     "  lfctl estop --land\n"},
}};

constexpr std::string_view kGlobalOptions =
    "  --server HOST:PORT  lf-server's API address (default 127.0.0.1:7700)\n"
    "  --token T           the token to send (servers with a token file)\n"
    "  --json              print the server's result JSON instead of tables\n"
    "  --timeout S         give up connecting, or waiting for a reply, after S seconds\n"
    "                      (default 5 to connect, 10 for a reply)\n";

const CommandHelp* find(const std::string& name) {
  for (const auto& command : kCommands)
    if (command.name == name) return &command;
  return nullptr;
}

}  // namespace

bool is_command(const std::string& name) {
  return find(name) != nullptr;
}

std::string overview() {
  std::string text =
      "usage: lfctl [OPTIONS] COMMAND ...\n"
      "       lfctl COMMAND --help   (or lfctl help COMMAND): the command's usage and examples\n"
      "\n"
      "options:\n";
  text.append(kGlobalOptions).append("\ncommands:\n");
  for (const auto& command : kCommands) {
    std::string name(command.name);
    name.resize(10, ' ');
    text.append("  ").append(name).append(command.summary).append("\n");
  }
  return text.append(
      "\nexit codes: 0 done, 1 the server refused, 2 bad usage, 3 no server or connection lost\n");
}

std::string command_help(const std::string& name) {
  const CommandHelp* command = find(name);
  if (command == nullptr) return overview();
  // The global options in short: the command's own are what this help is for.
  return std::string(command->usage)
      .append("\nOPTIONS: --server HOST:PORT, --token T, --json, --timeout S (see lfctl --help)\n");
}

}  // namespace lf::lfctl
