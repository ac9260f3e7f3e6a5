// lf-bench-tracking: the report of bench/run_tracking_bench.sh. Reads each run's instance,
// solution and lf-sim summary and recording; writes the Markdown table, the SVG and the JSON.
// Exit: 0 every target met, 3 a target missed (outputs still written), 2 bad usage, 1 a file error.
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "base/tool_report.hpp"
#include "bench/bench_env.hpp"
#include "bench/flag_parser.hpp"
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

FlagParse parse(int argc, char** argv, Command& command) {
  const std::map<std::string, FlagHandler> handlers = {
      {"--case",
       [&](const std::string& value) {
         try {
           command.cases.push_back(parse_case_files(value));
           return std::string();
         } catch (const std::invalid_argument& error) {
           return std::string("--case: ").append(error.what());
         }
       }},
      {"--out-md", [&](const std::string& value) { return command.out_md = value, std::string(); }},
      {"--out-svg",
       [&](const std::string& value) { return command.out_svg = value, std::string(); }},
      {"--out-json",
       [&](const std::string& value) { return command.out_json = value, std::string(); }},
      {"--command",
       [&](const std::string& value) { return command.command = value, std::string(); }},
  };
  return parse_flags(argc, argv, handlers);
}

int run(int argc, char** argv) {
  Command command;
  const FlagParse flags = parse(argc, argv, command);
  if (flags.help) {
    std::cout << kUsage << '\n';
    return 0;
  }
  if (flags.error.empty() && command.cases.empty()) {
    return lf::base::report_usage_error("lf-bench-tracking", "--case: at least one is required");
  }
  if (!flags.error.empty()) {
    return lf::base::report_usage_error("lf-bench-tracking", flags.error);
  }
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
