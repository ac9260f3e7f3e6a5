// lf-bench-hosts: the fleet across hosts (issue 29, item 5). Builds a LAN of network namespaces
// per run and measures discovery, bytes per topic and per link, plan sizes and the planner's rate
// for each fleet size, and the participant limit per host (bench/README.md, "Across hosts").
// Needs root. The same binary is the topic monitor (--monitor-s) and the participant holder
// (--hold-participant-s) that it starts on the LAN's hosts.
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

#include "base/command_line.hpp"
#include "bench/bench_env.hpp"
#include "bench/bench_flag_values.hpp"
#include "bench/hosts_report.hpp"
#include "bench/topic_monitor.hpp"
#include "fleet_api/domain_flags.hpp"
#include "fleet_api/participant.hpp"

namespace lf::bench {
namespace {

namespace fs = std::filesystem;

constexpr const char* kUsage =
    R"(usage: lf-bench-hosts [--robots 16,64,128] [--seeds 1,2,3] [--rate-hz 10] [--warmup-s 5]
                      [--window-s 20] [--monitor-s 10] [--participant-limits 9,20]
                      [--domain 101] [--port 7790] [--out out/bench-hosts]
                      [--out-md FILE] [--out-json FILE]
       lf-bench-hosts --from-json FILE --out-md FILE
The fleet across hosts, on a LAN of network namespaces (needs root): for each fleet size and seed,
lf-server, lf-sim and lf-missiond on their hosts and the agents on min(8, robots / 4) hosts; the
discovery time of each agent host, the planner's rate, goals, state ages, CPU, each host's link
and what every topic carries over --window-s and --monitor-s; then how many participants fit on
one host for each --participant-limits value. --from-json draws the tables again from a JSON
report.)";

struct HostsBenchOptions {
  std::vector<int> robots{16, 64, 128};
  std::vector<int> seeds{1, 2, 3};
  std::vector<int> participant_limits{9, 20};
  double rate_hz = 10, warmup_s = 5, window_s = 20;
  double monitor_s = 10;
  double hold_s = 0;  // > 0: hold a participant that long (a helper of the participant limit)
  std::string monitor_out, from_json, out_md, out_json;
  fs::path out_dir = "out/bench-hosts";
  int port = 7790;
  dds::DomainConfig domain;
};

void add_run_flags(base::CommandLine& cli, HostsBenchOptions& o) {
  cli.value("--robots", [&](const base::FlagValue& v) {
    o.robots = positive_int_list(v, "--robots needs positive integers, e.g. 16,64,128");
    for (int n : o.robots)
      if (n < 2 || n > 200) v.fail("each fleet 2 to 200 robots");
  });
  cli.value("--seeds", [&](const base::FlagValue& v) {
    o.seeds = positive_int_list(v, "--seeds needs positive integers, e.g. 1,2,3");
  });
  cli.value("--participant-limits", [&](const base::FlagValue& v) {
    o.participant_limits = positive_int_list(v, "--participant-limits needs indices 1 to 119");
    for (int n : o.participant_limits)
      if (n > dds::kMaxParticipantIndexLimit) v.fail("each at most 119");
  });
  cli.value("--rate-hz", [&](const base::FlagValue& v) {
    o.rate_hz = number_between(v, 1, 50, "--rate-hz needs 1 to 50");
  });
  cli.value("--warmup-s", [&](const base::FlagValue& v) {
    o.warmup_s = number_between(v, 0, 600, "--warmup-s needs 0 to 600");
  });
  cli.value("--window-s", [&](const base::FlagValue& v) {
    o.window_s = number_between(v, 1, 3600, "--window-s needs 1 to 3600");
  });
  cli.value("--port",
            [&](const base::FlagValue& v) { o.port = static_cast<int>(v.integer(1024, 65535)); });
  cli.value("--out", [&](const base::FlagValue& v) { o.out_dir = v.text; });
}

std::optional<HostsBenchOptions> parse_options(int argc, const char* const* argv) {
  HostsBenchOptions o;
  o.domain.domain_id = 101;
  base::CommandLine cli(kUsage);
  add_run_flags(cli, o);
  dds::add_domain_flags(cli, o.domain);
  cli.value("--monitor-s", [&](const base::FlagValue& v) {
    o.monitor_s = number_between(v, 1, 3600, "--monitor-s needs 1 to 3600");
  });
  cli.value("--monitor-out", [&](const base::FlagValue& v) { o.monitor_out = v.text; });
  cli.value("--hold-participant-s", [&](const base::FlagValue& v) {
    o.hold_s = number_between(v, 1, 3600, "--hold-participant-s needs 1 to 3600");
  });
  cli.value("--from-json", [&](const base::FlagValue& v) { o.from_json = v.text; });
  cli.value("--out-md", [&](const base::FlagValue& v) { o.out_md = v.text; });
  cli.value("--out-json", [&](const base::FlagValue& v) { o.out_json = v.text; });
  if (!cli.parse(argc, argv)) return std::nullopt;
  if (!o.from_json.empty() && o.out_md.empty())
    throw base::UsageError("--from-json: give --out-md");
  return o;
}

int agent_hosts_for(int robots) {
  return std::clamp(robots / 4, 1, 8);
}

int run_monitor(const HostsBenchOptions& o) {
  const TopicTraffic traffic = count_topic_traffic(o.domain, o.monitor_s);
  std::ofstream out(o.monitor_out);
  out << to_json(traffic).dump();
  if (!out) {
    std::cerr << "lf-bench-hosts: --monitor-out: cannot write '" << o.monitor_out << "'\n";
    return 1;
  }
  return 0;
}

int hold_participant(const HostsBenchOptions& o) {
  const dds::Participant participant(o.domain);
  std::cout << "participant ready" << std::endl;
  std::this_thread::sleep_for(std::chrono::duration<double>(o.hold_s));
  return 0;
}

bool write_text(const std::string& file, const std::string& text, const char* flag) {
  if (file.empty()) return true;
  std::ofstream out(file);
  out << text;
  if (!out) std::cerr << "lf-bench-hosts: " << flag << ": cannot write '" << file << "'\n";
  return static_cast<bool>(out);
}

HostsReport measure(const HostsBenchOptions& o, const fs::path& self, int argc, char** argv) {
  HostsReport report;
  report.machine = machine_description();
  report.date = utc_timestamp();
  report.commit = git_commit(LF_BENCH_SOURCE_DIR);
  report.command = shell_command(argc, argv);
  report.rate_hz = o.rate_hz;
  for (int robots : o.robots)
    for (int seed : o.seeds) {
      HostsRunOptions run;
      run.robots = robots;
      run.agent_hosts = agent_hosts_for(robots);
      run.seed = static_cast<std::uint64_t>(seed);
      run.rate_hz = o.rate_hz;
      run.warmup_s = o.warmup_s;
      run.window_s = o.window_s;
      run.monitor_s = o.monitor_s;
      run.domain = static_cast<int>(o.domain.domain_id);
      run.port = o.port;
      run.out_dir =
          fs::absolute(o.out_dir / (std::to_string(robots) + "-s" + std::to_string(seed)));
      run.binaries = {LF_SERVER_BINARY, LF_AGENT_BINARY, LF_SIM_BINARY, LF_MISSIOND_BINARY, self};
      std::cerr << "lf-bench-hosts: " << robots << " robots on " << run.agent_hosts
                << " agent hosts, seed " << seed << "\n";
      report.runs.push_back(run_across_hosts(run));
      if (!report.runs.back().error.empty())
        std::cerr << "lf-bench-hosts: " << report.runs.back().error << "\n";
    }
  for (int limit : o.participant_limits) {
    std::cerr << "lf-bench-hosts: participants with max_participant_index " << limit << "\n";
    report.limits.push_back(measure_participant_limit(
        limit, limit + 4, self, fs::absolute(o.out_dir / ("participants-" + std::to_string(limit))),
        static_cast<int>(o.domain.domain_id)));
  }
  return report;
}

}  // namespace
}  // namespace lf::bench

int main(int argc, char** argv) {
  using namespace lf::bench;
  auto parsed = lf::base::options_or_exit<HostsBenchOptions>(
      "lf-bench-hosts", kUsage, [&] { return parse_options(argc, argv); });
  if (const int* exit_code = std::get_if<int>(&parsed)) return *exit_code;
  const HostsBenchOptions& o = std::get<HostsBenchOptions>(parsed);
  try {
    if (!o.monitor_out.empty()) return run_monitor(o);
    if (o.hold_s > 0) return hold_participant(o);
    HostsReport report;
    if (!o.from_json.empty()) {
      std::ifstream in(o.from_json);
      report = hosts_report_from_json(nlohmann::json::parse(in));
    } else {
      if (geteuid() != 0) {
        std::cerr << "lf-bench-hosts: needs root for network namespaces (uid " << geteuid()
                  << ")\n";
        return 2;
      }
      report = measure(o, fs::canonical("/proc/self/exe"), argc, argv);
    }
    const std::string text = render_hosts_report(report);
    std::cout << text;
    const bool written = write_text(o.out_md, text, "--out-md") &&
                         write_text(o.out_json, to_json(report).dump(1), "--out-json");
    return written ? 0 : 1;
  } catch (const std::exception& error) {
    std::cerr << "lf-bench-hosts: " << error.what() << "\n";
    return 1;
  }
}
