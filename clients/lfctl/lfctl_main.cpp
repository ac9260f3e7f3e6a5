// lfctl, the operator's command line for lf-server: status, goals, obstacles, history, planner.
// Exit codes: 0 success (or help), 1 server error reply, 2 bad command line (a --db file that is
// not there included), 3 server unreachable or --db not a mission history.
#include <chrono>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "base/tool_report.hpp"
#include "clients/lfctl/lfctl_command.hpp"
#include "clients/lfctl/lfctl_format.hpp"
#include "clients/lfctl/lfctl_help.hpp"
#include "clients/lfctl/lfctl_history_store.hpp"
#include "clients/line_client.hpp"

namespace {

using lf::lfctl::Command;
using nlohmann::json;

constexpr int kServerError = 1;
constexpr int kUnreachable = 3;

// `why` names the address and what failed (LineClient::connect_error()).
int unreachable(const std::string& why) {
  std::cerr << "lfctl: " << why << " (is lf-server running? check --server)\n";
  return kUnreachable;
}

int connection_lost(const Command& command) {
  std::cerr << "lfctl: no reply from lf-server at "
            << lf::clients::endpoint(command.host, command.port)
            << ": the connection dropped or no reply came within "
            << static_cast<double>(command.reply_timeout.count()) / 1000.0
            << " s (is lf-server still running?)\n";
  return kUnreachable;
}

void print_result(const Command& command, const json& result) {
  if (command.json)
    std::cout << result.dump(2) << "\n";
  else
    std::cout << lf::lfctl::format_result(command.view, result);
  std::cout.flush();
}

// Sends the command's request; prints the result (0), the server's error (1) or that it is
// unreachable (3).
int run_once(const Command& command, lf::clients::LineClient& client, bool clear_screen) {
  json request = command.request;
  if (!command.token.empty()) request["token"] = command.token;
  const json reply = client.request(request);
  if (!reply.is_object()) return connection_lost(command);
  if (!reply.value("ok", false)) {
    const json error = reply.value("error", json::object());
    std::cerr << "lfctl: " << error.value("code", "error") << ": " << error.value("message", "")
              << "\n";
    return kServerError;
  }
  const json result = reply.value("result", json::object());
  if (clear_screen) std::cout << "\x1b[2J\x1b[H";
  print_result(command, result);
  return 0;
}

int run_watch(const Command& command, lf::clients::LineClient& client) {
  const auto interval = std::chrono::duration<double>(command.interval_s);
  for (long i = 0; command.count == 0 || i < command.count; ++i) {
    if (i > 0) std::this_thread::sleep_for(interval);
    const int code = run_once(command, client, true);
    if (code != 0) return code;
  }
  return 0;
}

// `history --db FILE`: the page from the database file, as the server would give it.
int run_offline_history(const Command& command) {
  try {
    print_result(command, lf::lfctl::read_history_page(command.db, command.request));
    return 0;
  } catch (const lf::lfctl::HistoryRequestError& error) {
    std::cerr << "lfctl: " << error.code << ": " << error.what() << "\n";
    return kServerError;
  } catch (const lf::lfctl::HistoryFileError& error) {
    std::cerr << "lfctl: " << error.what() << "\n";
    return kUnreachable;
  }
}

int run(const Command& command) {
  if (command.help) {
    std::cout << lf::lfctl::command_help(command.topic);
    return 0;
  }
  if (!command.db.empty()) return run_offline_history(command);
  lf::clients::LineClient client(command.host, command.port, std::chrono::milliseconds(0),
                                 command.reply_timeout, command.connect_timeout);
  if (!client.connected()) return unreachable(client.connect_error());
  return command.watch ? run_watch(command, client) : run_once(command, client, false);
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  try {
    return run(lf::lfctl::parse_command(args));
  } catch (const lf::lfctl::UsageError& error) {
    const std::string help = error.command.empty() ? "--help" : error.command + " --help";
    return lf::base::report_usage_error("lfctl", error.what(), "lfctl " + help);
  }
}
