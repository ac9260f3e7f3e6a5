// lf-bench-tracking: the report of bench/run_tracking_bench.sh. Reads each run's instance,
// solution and lf-sim summary and recording; writes the Markdown table, the SVG and the JSON.
// Exit: 0 every target met, 3 a target missed (outputs still written), 2 bad usage, 1 a file error.
#include <exception>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "base/command_line.hpp"
#include "bench/bench_env.hpp"
#include "bench/tracking_case.hpp"
#include "bench/tracking_plot.hpp"
#include "bench/tracking_report.hpp"
#include "planner/io/instance_json.hpp"

namespace {

using namespace lf::bench;

constexpr const char* kUsage =
    "usage: lf-bench-tracking --case NAME=INSTANCE,SOLUTION,SUMMARY,RECORDING [--case ...]\n"
    "                         [--out-md FILE] [--out-svg FILE] [--out-json FILE] [--command TEXT]";

struct Command {
  std::vector<TrackingCaseFiles> cases;
  std::string out_md, out_svg, out_json, command;
};

// Nothing for --help; throws base::UsageError naming the flag.
std::optional<Command> parse_command(int argc, const char* const* argv) {
  Command command;
  lf::base::CommandLine cli(kUsage);
  cli.value("--case", [&](const lf::base::FlagValue& v) {
    try {
      command.cases.push_back(parse_case_files(v.text));
    } catch (const std::invalid_argument& error) {
      v.fail(error.what());
    }
  });
  cli.value("--out-md", [&](const lf::base::FlagValue& v) { command.out_md = v.text; });
  cli.value("--out-svg", [&](const lf::base::FlagValue& v) { command.out_svg = v.text; });
  cli.value("--out-json", [&](const lf::base::FlagValue& v) { command.out_json = v.text; });
  cli.value("--command", [&](const lf::base::FlagValue& v) { command.command = v.text; });
  if (!cli.parse(argc, argv)) return std::nullopt;
  if (command.cases.empty()) throw lf::base::UsageError("--case: at least one is required");
  return command;
}

int run(int argc, char** argv) {
  auto parsed = lf::base::options_or_exit<Command>("lf-bench-tracking", kUsage,
                                                   [&] { return parse_command(argc, argv); });
  if (const int* exit_code = std::get_if<int>(&parsed)) return *exit_code;
  const Command& command = std::get<Command>(parsed);
  std::vector<TrackingCase> runs;
  for (const TrackingCaseFiles& files : command.cases) runs.push_back(load_tracking_case(files));
  const TrackingProvenance provenance{
      machine_description(), utc_timestamp(), git_commit(LF_BENCH_SOURCE_DIR),
      command.command.empty() ? shell_command(argc, argv) : command.command};
  const std::string markdown = tracking_markdown(runs, provenance);
  std::cout << markdown;
  if (!command.out_md.empty()) lf::planner::write_text_file(command.out_md, markdown);
  if (!command.out_json.empty()) {
    lf::planner::write_text_file(command.out_json, tracking_json(runs, provenance).dump(2) + "\n");
  }
  if (!command.out_svg.empty()) {
    const std::string caption =
        provenance.machine + " | " + provenance.date + " | " + provenance.commit;
    lf::planner::write_text_file(
        command.out_svg,
        tracking_plot_svg(runs, "LF: planned vs flown paths over DDS (lock-step)", caption));
  }
  const std::vector<std::string> missed = missed_targets(runs);
  for (const std::string& line : missed)
    std::cerr << "lf-bench-tracking: target missed: " << line << '\n';
  return missed.empty() ? 0 : 3;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& error) {
    std::cerr << "lf-bench-tracking: " << error.what() << '\n';
    return 1;
  }
}
