// lf-history-server: a recorded mission history, read-only, for the web view's history page and
// get_history over TCP, with no fleet, planner or DDS (server/history_server.hpp). Runs until
// SIGINT or SIGTERM.
#include <chrono>
#include <iostream>
#include <optional>
#include <string>
#include <thread>

#include "base/command_line.hpp"
#include "base/stop_signals.hpp"
#include "base/text_file.hpp"
#include "base/tool_report.hpp"
#include "server/history_server.hpp"
#include "server/server_flags.hpp"

namespace {

constexpr const char* kProgram = "lf-history-server";
constexpr const char* kUsage =
    "usage: lf-history-server --db FILE --http ADDR:PORT [--listen ADDR:PORT] [--tokens FILE]\n"
    "                         [--web-root DIR]\n"
    "  --db       a mission history lf-server wrote (SQLite); opened read-only, never changed\n"
    "  --http     the web view's address: its history page over HTTP, get_history over the\n"
    "             WebSocket at /api (docs/web.md)\n"
    "  --listen   also the TCP API's address (lfctl history); none by default\n"
    "  --tokens   token file, as lf-server's (docs/api.md); none: open access\n"
    "  --web-root the web view's files, default those installed with lf-server";

struct Arguments {
  std::string db, http, listen, tokens, web_root;
};

using Address = std::pair<std::string, unsigned short>;

Address address_flag(const char* flag, const std::string& text) {
  const auto address = lf::server::split_address_port(text);
  if (!address)
    throw lf::base::UsageError(std::string(flag) + ": expected ADDRESS:PORT, got '" + text + "'");
  return *address;
}

// Nothing for --help; throws lf::base::UsageError naming the flag.
std::optional<Arguments> parse(int argc, const char* const* argv) {
  Arguments args;
  lf::base::CommandLine cli(kUsage);
  const auto text = [&cli](const char* flag, std::string& into) {
    cli.value(flag, [&into](const lf::base::FlagValue& v) { into = v.text; });
  };
  text("--db", args.db);
  text("--http", args.http);
  text("--listen", args.listen);
  text("--tokens", args.tokens);
  text("--web-root", args.web_root);
  if (!cli.parse(argc, argv)) return std::nullopt;
  if (args.db.empty()) throw lf::base::UsageError("--db: required");
  if (args.http.empty() && args.listen.empty())
    throw lf::base::UsageError("--http: required (or --listen for the TCP API alone)");
  return args;
}

lf::server::HistoryServerOptions server_options(const Arguments& args) {
  lf::server::HistoryServerOptions options;
  options.database = args.db;
  if (!args.http.empty()) {
    const Address http = address_flag("--http", args.http);
    options.http =
        lf::server::HttpOptions{http.first, http.second,
                                args.web_root.empty() ? lf::server::default_web_root()
                                                      : std::filesystem::path(args.web_root)};
  } else if (!args.web_root.empty()) {
    throw lf::base::UsageError("--web-root: only with --http");
  }
  if (!args.listen.empty()) options.listen = address_flag("--listen", args.listen);
  if (!std::filesystem::exists(args.db))
    throw lf::base::UsageError("--db: no file '" + args.db + "'");
  if (!args.tokens.empty())
    options.access = lf::api::AccessControl(
        lf::api::parse_token_config(lf::base::read_text_file(args.tokens, args.tokens)));
  return options;
}

void announce(const Arguments& args, const lf::server::HistoryServer& server,
              const lf::server::HistoryServerOptions& options) {
  std::cerr << kProgram << ": " << args.db << ", read-only";
  if (const auto port = server.http_port())
    std::cerr << "; history page on http://" << options.http->address << ":" << *port
              << "/history.html";
  if (const auto port = server.tcp_port())
    std::cerr << "; TCP API on " << options.listen->first << ":" << *port;
  std::cerr << "\n";
  const bool open_beyond_loopback =
      (options.http && !lf::server::is_loopback(options.http->address)) ||
      (options.listen && !lf::server::is_loopback(options.listen->first));
  if (args.tokens.empty() && open_beyond_loopback)
    std::cerr << kProgram << ": warning: open access (no --tokens) beyond loopback: anyone who "
              << "reaches it can read the history\n";
}

}  // namespace

int main(int argc, char** argv) {
  lf::base::StopSignals signals;
  auto parsed =
      lf::base::options_or_exit<Arguments>(kProgram, kUsage, [&] { return parse(argc, argv); });
  if (const int* exit_code = std::get_if<int>(&parsed)) return *exit_code;
  const Arguments& args = std::get<Arguments>(parsed);
  try {
    lf::server::HistoryServerOptions options;
    try {
      options = server_options(args);
    } catch (const lf::base::UsageError& error) {
      return lf::base::report_usage_error(kProgram, error.what());
    }
    lf::server::HistoryServer server(options);
    announce(args, server, options);
    std::thread runner([&server] { server.run(); });
    while (!signals.wait_for(std::chrono::milliseconds(200))) {
    }
    std::cerr << kProgram << ": stopping (signal " << signals.signal_number() << ")\n";
    server.stop();
    runner.join();
  } catch (const std::exception& error) {
    std::cerr << kProgram << ": " << error.what() << "\n";
    return 2;
  }
  return 0;
}
