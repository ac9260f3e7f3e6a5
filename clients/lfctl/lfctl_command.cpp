// lfctl's command line: global options and one command, turned into the API request to send.
// Parsing never talks to the server; a bad command line throws UsageError.
#include "clients/lfctl/lfctl_command.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>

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

std::string take_choice(Words& words, const std::string& what,
                        const std::vector<std::string>& choices) {
  const std::string value = words.take(what);
  for (const auto& choice : choices)
    if (value == choice) return value;
  std::string expected;
  for (const auto& choice : choices) expected.append(expected.empty() ? "" : ", ").append(choice);
  throw UsageError(what + ": expected one of " + expected + ", got '" + value + "'");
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
  const bool by_id = !words.done() && words.peek() == "--id";
  if (by_id) words.take("--id");
  json list = json::array();
  while (!words.done()) {
    const std::string word = words.take(by_id ? "N" : "ROBOT");
    if (by_id)
      list.push_back(to_integer(word, "--id"));
    else
      list.push_back(word);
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
  while (!words.done()) {
    const std::string option = take_choice(words, "option", {"--velocity", "--ttl-ms"});
    if (option == "--velocity")
      obstacle["velocity"] = take_point(words, "--velocity", 3);
    else
      obstacle["ttl_ms"] = to_integer(words.take("--ttl-ms T"), "--ttl-ms");
  }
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

void parse_history(Words& words, Command& command) {
  // --db may come before the kind too: `lfctl history --db FILE goals`.
  if (!words.done() && words.peek() == "--db") {
    words.take("--db");
    command.db = words.take("--db value");
    if (command.db.empty()) throw UsageError("--db: expected a file, got ''");
  }
  command.request = {
      {"type", "get_history"},
      {"kind", take_choice(words, "history kind", {"goals", "plans", "events", "telemetry"})}};
  while (!words.done()) {
    const std::string option = take_choice(
        words, "option", {"--robot", "--from-ms", "--to-ms", "--limit", "--cursor", "--db"});
    if (option == "--db" && !words.done() && words.peek().empty())
      throw UsageError("--db: expected a file, got ''");
    const std::string value = words.take(option + " value");
    if (option == "--db")
      command.db = value;
    else if (option == "--robot")
      command.request["robots"].push_back(value);
    else if (option == "--cursor")
      command.request["cursor"] = value;
    else
      command.request[field_name(option)] = to_integer(value, option);
  }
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
  while (!words.done()) {
    const std::string option = take_choice(words, "option",
                                           {"--rate-hz", "--trigger", "--goal-mode",
                                            "--time-limit-ms", "--commit-ahead", "--robot-margin"});
    if (option == "--rate-hz")
      command.request["rate_hz"] = to_number(words.take("R"), option);
    else if (option == "--trigger")
      command.request["trigger"] = take_choice(words, option, {"periodic", "event", "one_shot"});
    else if (option == "--goal-mode")
      command.request["goal_mode"] = take_choice(words, option, {"synchronous", "asynchronous"});
    else if (option == "--commit-ahead")
      command.request["commit_ahead_s"] = to_number(words.take("S"), option);
    else if (option == "--robot-margin")
      command.request["robot_margin"] = to_number(words.take("M"), option);
    else
      command.request["time_limit_ms"] = to_integer(words.take("T"), option);
  }
  if (command.request.size() == 1) throw UsageError("planner set: give at least one option");
  command.view = View::planner_set;
}

void parse_watch(Words& words, Command& command) {
  while (!words.done()) {
    const std::string option = take_choice(words, "option", {"--interval-s", "--count"});
    if (option == "--count")
      command.count = to_integer(words.take("N"), option);
    else
      command.interval_s = to_number(words.take("S"), option);
  }
  if (command.count < 0 || command.interval_s < 0)
    throw UsageError("watch: --count and --interval-s must not be negative");
  command.watch = true;
  command.request = {{"type", "get_state"}};
  command.view = View::status;
}

void parse_simple(const std::string& name, Words& words, Command& command) {
  if (name == "estop") {
    const bool land = !words.done() && words.peek() == "--land";
    if (land) words.take("--land");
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

void set_server(const std::string& value, Command& command) {
  const auto colon = value.rfind(':');
  if (colon == std::string::npos || colon == 0)
    throw UsageError(std::string("--server: expected HOST:PORT, got '").append(value) + "'");
  const long long port = to_integer(value.substr(colon + 1), "--server port");
  if (port < 1 || port > 65535) throw UsageError("--server: port must be in [1, 65535]");
  command.host = value.substr(0, colon);
  command.port = static_cast<unsigned short>(port);
}

void set_timeout(const std::string& value, Command& command) {
  const double seconds = to_number(value, "--timeout");
  if (seconds <= 0 || seconds > 3600) throw UsageError("--timeout: seconds must be in (0, 3600]");
  command.connect_timeout = std::max(std::chrono::milliseconds(1),
                                     std::chrono::milliseconds(std::llround(seconds * 1000)));
  command.reply_timeout = command.connect_timeout;
}

bool is_help_flag(const std::string& word) {
  return word == "--help" || word == "-h";
}

bool wants_help(const std::vector<std::string>& args, std::size_t from) {
  for (std::size_t i = from; i < args.size(); ++i)
    if (is_help_flag(args[i])) return true;
  return false;
}

// The options before the command; returns the index of the command word.
std::size_t parse_global_options(const std::vector<std::string>& args, Command& command) {
  std::size_t i = 0;
  for (; i < args.size() && args[i].rfind('-', 0) == 0; ++i) {
    const std::string& flag = args[i];
    if (is_help_flag(flag)) {
      command.help = true;
      return i;
    }
    if (flag == "--json") {
      command.json = true;
      continue;
    }
    if (flag != "--server" && flag != "--token" && flag != "--timeout")
      throw UsageError(std::string("unknown option '").append(flag) + "'");
    if (i + 1 >= args.size()) throw UsageError(flag + ": missing value");
    const std::string& value = args[++i];
    if (flag == "--server")
      set_server(value, command);
    else if (flag == "--timeout")
      set_timeout(value, command);
    else
      command.token = value;
  }
  return i;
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
  } catch (UsageError& error) {
    if (is_command(name)) error.command = name;  // show that command's usage, not all of them
    throw;
  }
  return command;
}

}  // namespace lf::lfctl
