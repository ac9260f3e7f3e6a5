// lfctl's command line: global options and one command, turned into the API request to send.
// Parsing never talks to the server; a bad command line throws UsageError.
#include "clients/lfctl/lfctl_command.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>

#include "clients/lfctl/lfctl_help.hpp"

namespace lf::lfctl {
namespace {

using nlohmann::json;

// The words of the command after the global options, read front to back.
class Words {
 public:
  Words(const std::vector<std::string>& words, std::size_t first) : words_(words), next_(first) {}
  bool done() const { return next_ >= words_.size(); }
  const std::string& peek() const { return words_[next_]; }
  std::string take(const std::string& what) {
    if (done()) throw UsageError(std::string("missing ").append(what));
    return words_[next_++];
  }
  // The words not taken yet, for a CommandLine of the command's flags.
  std::vector<std::string> rest() {
    const std::vector<std::string> words(words_.begin() + static_cast<std::ptrdiff_t>(next_),
                                         words_.end());
    next_ = words_.size();
    return words;
  }

 private:
  const std::vector<std::string>& words_;
  std::size_t next_;
};

double to_number(const std::string& text, const std::string& what) {
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno != 0 || !std::isfinite(value))
    throw UsageError(what + ": expected a number, got '" + text + "'");
  return value;
}

long long to_integer(const std::string& text, const std::string& what) {
  char* end = nullptr;
  errno = 0;
  const long long value = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno != 0)
    throw UsageError(what + ": expected an integer, got '" + text + "'");
  return value;
}

json take_point(Words& words, const std::string& what, int size) {
  json point = json::array();
  for (int i = 0; i < size; ++i) point.push_back(to_number(words.take(what), what));
  return point;
}

// `value` if it is one of `choices`, else a UsageError naming `what` and the choices.
std::string one_of(const std::string& value, const std::string& what,
                   const std::vector<std::string>& choices) {
  for (const auto& choice : choices)
    if (value == choice) return value;
  std::string expected;
  for (const auto& choice : choices) expected.append(expected.empty() ? "" : ", ").append(choice);
  throw UsageError(what + ": expected one of " + expected + ", got '" + value + "'");
}

std::string take_choice(Words& words, const std::string& what,
                        const std::vector<std::string>& choices) {
  return one_of(words.take(what), what, choices);
}

// The command's flags (and arguments) in the rest of its words; --help was seen before.
void parse_flags(const base::CommandLine& cli, Words& words) {
  cli.parse(words.rest());
}

void expect_done(const Words& words) {
  if (!words.done())
    throw UsageError(std::string("unexpected argument '").append(words.peek()) + "'");
}

void parse_goal(Words& words, Command& command) {
  const std::string action = take_choice(words, "goal action", {"set", "cancel"});
  if (action == "set") {
    json goals = json::array();
    while (!words.done()) {
      const std::string robot = words.take("ROBOT");
      goals.push_back({{"robot", robot}, {"position", take_point(words, "X Y Z of " + robot, 3)}});
    }
    if (goals.empty()) throw UsageError("goal set: give at least one ROBOT X Y Z");
    command.request = {{"type", "set_goals"}, {"goals", goals}};
    command.view = View::goals_set;
    return;
  }
  bool by_id = false;
  std::vector<std::string> targets;
  base::CommandLine cli("");
  cli.on_switch("--id", [&by_id] { by_id = true; });
  cli.positional([&targets](const base::FlagValue& v) { targets.push_back(v.text); });
  parse_flags(cli, words);
  json list = json::array();
  for (const std::string& target : targets) {
    if (by_id)
      list.push_back(to_integer(target, "--id"));
    else
      list.push_back(target);
  }
  if (list.empty()) throw UsageError("goal cancel: give robots or --id N...");
  command.request = {{"type", "cancel_goals"}, {by_id ? "goal_ids" : "robots", list}};
  command.view = View::cancelled;
}

json take_shape(Words& words) {
  const std::string type = take_choice(words, "shape", {"sphere", "cylinder", "box"});
  if (type == "sphere") {
    json center = take_point(words, "sphere X Y Z", 3);
    return {{"type", type}, {"center", center}, {"radius", to_number(words.take("R"), "R")}};
  }
  if (type == "cylinder") {
    json center = take_point(words, "cylinder X Y", 2);
    const double radius = to_number(words.take("R"), "R");
    return {{"type", type},
            {"center", center},
            {"radius", radius},
            {"z", take_point(words, "ZMIN ZMAX", 2)}};
  }
  json low = take_point(words, "box X0 Y0 Z0", 3);
  return {{"type", type}, {"min", low}, {"max", take_point(words, "box X1 Y1 Z1", 3)}};
}

void parse_obstacle_add(Words& words, Command& command) {
  json obstacle = {{"id", words.take("obstacle ID")}};
  obstacle["shape"] = take_shape(words);
  base::CommandLine cli("");
  cli.values("--velocity", 3, [&obstacle](const std::vector<base::FlagValue>& values) {
    obstacle["velocity"] = json::array();
    for (const base::FlagValue& v : values) obstacle["velocity"].push_back(v.number());
  });
  cli.value("--ttl-ms", [&obstacle](const base::FlagValue& v) {
    obstacle["ttl_ms"] = to_integer(v.text, v.flag);
  });
  parse_flags(cli, words);
  command.request = {{"type", "report_obstacles"}, {"obstacles", json::array({obstacle})}};
  command.view = View::obstacles_added;
}

void parse_obstacle(Words& words, Command& command) {
  const std::string action = take_choice(words, "obstacle action", {"add", "remove", "list"});
  if (action == "add") return parse_obstacle_add(words, command);
  if (action == "list") {
    expect_done(words);
    command.request = {{"type", "get_state"}};
    command.view = View::obstacle_list;
    return;
  }
  json ids = json::array();
  while (!words.done()) ids.push_back(words.take("ID"));
  if (ids.empty()) throw UsageError("obstacle remove: give at least one ID");
  command.request = {{"type", "remove_obstacles"}, {"ids", ids}};
  command.view = View::obstacles_removed;
}

// "--from-ms" -> "from_ms".
std::string field_name(const std::string& option) {
  std::string name = option.substr(2);
  for (char& c : name)
    if (c == '-') c = '_';
  return name;
}

void add_history_flags(base::CommandLine& cli, Command& command) {
  cli.value("--db", [&command](const base::FlagValue& v) {
    if (v.text.empty()) v.fail("expected a file, got ''");
    command.db = v.text;
  });
  cli.value("--robot",
            [&command](const base::FlagValue& v) { command.request["robots"].push_back(v.text); });
  cli.value("--cursor",
            [&command](const base::FlagValue& v) { command.request["cursor"] = v.text; });
  for (const char* flag : {"--from-ms", "--to-ms", "--limit"}) {
    cli.value(flag, [&command](const base::FlagValue& v) {
      command.request[field_name(v.flag)] = to_integer(v.text, v.flag);
    });
  }
}

void parse_history(Words& words, Command& command) {
  command.request = {{"type", "get_history"}};
  base::CommandLine cli("");
  add_history_flags(cli, command);
  // The kind, wherever it comes: `lfctl history --db FILE goals` too.
  cli.positional([&command](const base::FlagValue& v) {
    if (command.request.contains("kind"))
      throw UsageError(std::string("unexpected argument '").append(v.text) + "'");
    command.request["kind"] =
        one_of(v.text, "history kind", {"goals", "plans", "events", "telemetry"});
  });
  parse_flags(cli, words);
  if (!command.request.contains("kind")) throw UsageError("missing history kind");
  // A database file that is not there is a mistake in the command line, not an unreachable source.
  if (!command.db.empty() && !std::filesystem::is_regular_file(command.db))
    throw UsageError(std::string("--db: no file '").append(command.db).append("'"));
  command.view = View::history;
}

void parse_planner(Words& words, Command& command) {
  if (words.done() || words.peek() == "show") {
    if (!words.done()) words.take("show");
    expect_done(words);
    command.request = {{"type", "get_state"}};
    command.view = View::planner;
    return;
  }
  take_choice(words, "planner action", {"show", "set"});
  command.request = {{"type", "set_planner"}};
  base::CommandLine cli("");
  const auto number = [&cli, &command](const char* flag, const char* field) {
    cli.value(flag,
              [&command, field](const base::FlagValue& v) { command.request[field] = v.number(); });
  };
  const auto choice = [&cli, &command](const char* flag, const char* field,
                                       std::vector<std::string> choices) {
    cli.value(flag, [&command, field, choices](const base::FlagValue& v) {
      command.request[field] = one_of(v.text, v.flag, choices);
    });
  };
  number("--rate-hz", "rate_hz");
  number("--commit-ahead", "commit_ahead_s");
  number("--robot-margin", "robot_margin");
  choice("--trigger", "trigger", {"periodic", "event", "one_shot"});
  choice("--goal-mode", "goal_mode", {"synchronous", "asynchronous"});
  cli.value("--time-limit-ms", [&command](const base::FlagValue& v) {
    command.request["time_limit_ms"] = to_integer(v.text, v.flag);
  });
  parse_flags(cli, words);
  if (command.request.size() == 1) throw UsageError("planner set: give at least one option");
  command.view = View::planner_set;
}

void parse_watch(Words& words, Command& command) {
  base::CommandLine cli("");
  cli.value("--count",
            [&command](const base::FlagValue& v) { command.count = to_integer(v.text, v.flag); });
  cli.value("--interval-s",
            [&command](const base::FlagValue& v) { command.interval_s = v.number(); });
  parse_flags(cli, words);
  if (command.count < 0 || command.interval_s < 0)
    throw UsageError("watch: --count and --interval-s must not be negative");
  command.watch = true;
  command.request = {{"type", "get_state"}};
  command.view = View::status;
}

void parse_simple(const std::string& name, Words& words, Command& command) {
  if (name == "estop") {
    bool land = false;
    base::CommandLine cli("");
    cli.on_switch("--land", [&land] { land = true; });
    parse_flags(cli, words);
    command.request = {{"type", "emergency_stop"}, {"mode", land ? "land" : "hold"}};
    command.view = View::estop;
  } else if (name == "status") {
    command.request = {{"type", "get_state"}};
    command.view = View::status;
  } else {
    command.request = {{"type", name}};
    command.view = View::planner_state;
  }
  expect_done(words);
}

void parse_action(const std::string& name, Words& words, Command& command) {
  if (name == "goal")
    parse_goal(words, command);
  else if (name == "obstacle")
    parse_obstacle(words, command);
  else if (name == "history")
    parse_history(words, command);
  else if (name == "planner")
    parse_planner(words, command);
  else if (name == "watch")
    parse_watch(words, command);
  else if (is_command(name))
    parse_simple(name, words, command);
  else
    throw UsageError(std::string("unknown command '").append(name) + "'");
}

void set_server(const base::FlagValue& value, Command& command) {
  const auto colon = value.text.rfind(':');
  if (colon == std::string::npos || colon == 0)
    value.fail(std::string("expected HOST:PORT, got '").append(value.text) + "'");
  const long long port = to_integer(value.text.substr(colon + 1), "--server port");
  if (port < 1 || port > 65535) value.fail("port must be in [1, 65535]");
  command.host = value.text.substr(0, colon);
  command.port = static_cast<unsigned short>(port);
}

void set_timeout(const base::FlagValue& value, Command& command) {
  const double seconds = value.number();
  if (seconds <= 0 || seconds > 3600) value.fail("seconds must be in (0, 3600]");
  command.connect_timeout = std::max(std::chrono::milliseconds(1),
                                     std::chrono::milliseconds(std::llround(seconds * 1000)));
  command.reply_timeout = command.connect_timeout;
}

bool wants_help(const std::vector<std::string>& args, std::size_t from) {
  for (std::size_t i = from; i < args.size(); ++i)
    if (args[i] == "--help" || args[i] == "-h") return true;
  return false;
}

// The options before the command; returns the index of the command word.
std::size_t parse_global_options(const std::vector<std::string>& args, Command& command) {
  base::CommandLine cli("");
  cli.on_switch("--json", [&command] { command.json = true; });
  cli.value("--server", [&command](const base::FlagValue& v) { set_server(v, command); });
  cli.value("--timeout", [&command](const base::FlagValue& v) { set_timeout(v, command); });
  cli.value("--token", [&command](const base::FlagValue& v) { command.token = v.text; });
  try {
    const std::optional<std::size_t> first = cli.parse_leading(args);
    if (!first) command.help = true;
    return first.value_or(args.size());
  } catch (const base::UsageError& error) {
    throw UsageError(error.what());  // lfctl's overview is the help to point to
  }
}

// Help for `topic` (empty: the overview); an unknown command is an error, not the overview.
Command& help_for(const std::string& topic, Command& command) {
  if (!topic.empty() && !is_command(topic))
    throw UsageError(std::string("unknown command '").append(topic) + "'");
  command.help = true;
  command.topic = topic;
  return command;
}

}  // namespace

Command parse_command(const std::vector<std::string>& args) {
  Command command;
  const std::size_t i = parse_global_options(args, command);
  if (command.help) return command;
  if (i >= args.size()) throw UsageError("missing COMMAND");
  const std::string& name = args[i];
  if (name == "help") return help_for(i + 1 < args.size() ? args[i + 1] : "", command);
  if (wants_help(args, i + 1)) return help_for(name, command);
  Words words(args, i + 1);
  try {
    parse_action(name, words, command);
  } catch (const base::UsageError& problem) {
    UsageError error(problem.what());
    if (is_command(name)) error.command = name;  // show that command's usage, not all of them
    throw error;
  }
  return command;
}

}  // namespace lf::lfctl
