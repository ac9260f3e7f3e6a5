// lfctl's command line: global options and one command, turned into the API request to send.
// Parsing never talks to the server; a bad command line throws UsageError.
#pragma once

#include <chrono>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "base/command_line.hpp"

namespace lf::lfctl {

// A command line lfctl cannot run: what() says what to do.
struct UsageError : base::UsageError {
  using base::UsageError::UsageError;
  std::string command;  // the command whose usage to show; empty: lfctl's overview
};

// How a command's result is shown as text.
enum class View {
  status,
  goals_set,
  cancelled,
  obstacles_added,
  obstacles_removed,
  obstacle_list,
  history,
  planner,
  planner_set,
  planner_state,
  estop
};

struct Command {
  std::string host = "127.0.0.1";
  unsigned short port = 7700;
  std::string token;
  bool json = false;
  bool help = false;   // print help and exit 0
  std::string topic;   // the command the help is for (empty: the overview)
  bool watch = false;  // repeat get_state every interval_s, count times (0: forever)
  double interval_s = 1.0;
  long count = 0;
  std::string db;          // history only: read this mission database instead of the server
  nlohmann::json request;  // without id and token
  View view = View::status;
  // --timeout: how long a connect may wait, so that a blackholed address fails in seconds, and
  // how long a reply may take.
  std::chrono::milliseconds connect_timeout{5000};
  std::chrono::milliseconds reply_timeout{10000};
};

Command parse_command(const std::vector<std::string>& args);

}  // namespace lf::lfctl
