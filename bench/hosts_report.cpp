// The report of the benchmark across hosts (see the header).
#include "bench/hosts_report.hpp"

#include <algorithm>
#include <map>
#include <sstream>

#include "bench/bench_report.hpp"
#include "bench/markdown_table.hpp"

namespace lf::bench {
namespace {

// The runs of one fleet size.
struct SizeGroup {
  int robots = 0;
  int agent_hosts = 0;
  std::vector<const HostsRunResult*> runs;
};

// The runs that went to the end, by fleet size; the others are listed under the tables.
std::vector<SizeGroup> by_size(const std::vector<HostsRunResult>& runs) {
  std::map<int, SizeGroup> groups;
  for (const HostsRunResult& run : runs) {
    if (!run.error.empty()) continue;
    SizeGroup& group = groups[run.robots];
    group.robots = run.robots;
    group.agent_hosts = run.agent_hosts;
    group.runs.push_back(&run);
  }
  std::vector<SizeGroup> sizes;
  for (auto& [robots, group] : groups) sizes.push_back(group);
  return sizes;
}

template <class Value>
double median_of(const SizeGroup& group, Value value) {
  std::vector<double> values;
  for (const HostsRunResult* run : group.runs) values.push_back(value(*run));
  return median(values).value_or(0);
}

std::string fixed(double value, int decimals) {
  return format_fixed(value, decimals);
}

double replans_per_s(const HostsRunResult& run) {
  return run.window_s > 0 ? static_cast<double>(run.replans) / run.window_s : 0;
}

double cpu_of(const HostsRunResult& run, const std::string& prefix) {
  double percent = 0;
  for (const ProcessCpu& process : run.cpu)
    if (process.process.rfind(prefix, 0) == 0) percent += process.percent;
  return percent;
}

const TopicCount* topic_of(const HostsRunResult& run, const std::string& topic) {
  for (const TopicCount& count : run.topics.topics)
    if (count.topic == topic) return &count;
  return nullptr;
}

double miss_percent(const HostsRunResult& r) {
  return r.replans > 0 ? 100.0 * static_cast<double>(r.deadline_misses) / r.replans : 100.0;
}

double goals_per_minute(const HostsRunResult& r) {
  return r.window_s > 0 ? 60.0 * static_cast<double>(r.goals_reached) / r.window_s : 0.0;
}

int most_lost(const SizeGroup& g) {
  int most = 0;
  for (const HostsRunResult* r : g.runs) most = std::max(most, r->most_lost_at_once);
  return most;
}

// "a / b" of two medians over the group's runs.
template <class First, class Second>
std::string two(const SizeGroup& g, First first, Second second, int decimals) {
  return fixed(median_of(g, first), decimals) + " / " + fixed(median_of(g, second), decimals);
}

// Sustained: the median run replans at 95 % of the rate or more, misses at most 1 % of its
// deadlines and never loses a robot.
bool sustained(const SizeGroup& g, double rate_hz) {
  return median_of(g, replans_per_s) >= 0.95 * rate_hz && median_of(g, miss_percent) <= 1.0 &&
         most_lost(g) == 0;
}

std::vector<TableColumn<SizeGroup>> fleet_columns(double rate_hz) {
  using R = const HostsRunResult&;
  return {
      {"robots", [](const SizeGroup& g) { return std::to_string(g.robots); }},
      {"agent hosts", [](const SizeGroup& g) { return std::to_string(g.agent_hosts); }},
      {"runs", [](const SizeGroup& g) { return std::to_string(g.runs.size()); }},
      {"replans/s", [](const SizeGroup& g) { return fixed(median_of(g, replans_per_s), 2); }},
      {"deadline misses %",
       [](const SizeGroup& g) { return fixed(median_of(g, miss_percent), 1); }},
      {"solved in full %",
       [](const SizeGroup& g) {
         return fixed(median_of(g,
                                [](R r) {
                                  return r.recorded > 0
                                             ? 100.0 * static_cast<double>(r.solved) / r.recorded
                                             : 0.0;
                                }),
                      1);
       }},
      {"solve p50 / p99 ms",
       [](const SizeGroup& g) {
         return two(
             g, [](R r) { return r.solve_p50_ms; }, [](R r) { return r.solve_p99_ms; }, 1);
       }},
      {"goals/min", [](const SizeGroup& g) { return fixed(median_of(g, goals_per_minute), 1); }},
      {"state age p50 / p99 ms",
       [](const SizeGroup& g) {
         return two(
             g, [](R r) { return median(r.state_age_ms).value_or(0); },
             [](R r) { return percentile(r.state_age_ms, 0.99).value_or(0); }, 0);
       }},
      {"most lost at once", [](const SizeGroup& g) { return std::to_string(most_lost(g)); }},
      {"collisions",
       [](const SizeGroup& g) {
         long long sum = 0;
         for (const HostsRunResult* r : g.runs) sum += r->collision_events;
         return std::to_string(sum);
       }},
      {"CPU % server / sim / agents",
       [](const SizeGroup& g) {
         return two(
                    g, [](R r) { return cpu_of(r, "lf-server"); },
                    [](R r) { return cpu_of(r, "lf-sim"); }, 0) +
                " / " + fixed(median_of(g, [](R r) { return cpu_of(r, "lf-agent"); }), 0);
       }},
      {"at " + fixed(rate_hz, 0) + " Hz", [rate_hz](const SizeGroup& g) {
         return sustained(g, rate_hz) ? std::string("sustained") : std::string("**not**");
       }}};
}

std::string discovery_table(const std::vector<SizeGroup>& sizes) {
  const auto all = [](const SizeGroup& g) {
    std::vector<double> values;
    for (const HostsRunResult* r : g.runs)
      for (double s : r->discovery_s) values.push_back(s < 0 ? 1e9 : s);
    return values;
  };
  const auto cell = [](double s) { return s >= 1e9 ? std::string("never") : fixed(s, 2); };
  const std::vector<TableColumn<SizeGroup>> columns{
      {"robots", [](const SizeGroup& g) { return std::to_string(g.robots); }},
      {"robots per agent host",
       [](const SizeGroup& g) { return std::to_string(g.robots / std::max(1, g.agent_hosts)); }},
      {"agent starts", [all](const SizeGroup& g) { return std::to_string(all(g).size()); }},
      {"median s", [all, cell](const SizeGroup& g) { return cell(median(all(g)).value_or(0)); }},
      {"p90 s",
       [all, cell](const SizeGroup& g) { return cell(percentile(all(g), 0.9).value_or(0)); }},
      {"max s",
       [all, cell](const SizeGroup& g) { return cell(percentile(all(g), 1.0).value_or(0)); }}};
  return render_markdown_table(columns, sizes);
}

// One row per fleet size and topic.
struct TopicRow {
  const SizeGroup* group;
  std::string topic;
};

std::string topic_table(const std::vector<SizeGroup>& sizes) {
  std::vector<TopicRow> rows;
  for (const SizeGroup& group : sizes)
    for (const char* topic : {"lf/plan", "lf/robot_state", "lf/pose", "lf/command", "lf/heartbeat"})
      rows.push_back({&group, topic});
  const auto per_s = [](const TopicRow& row, bool bytes) {
    return median_of(*row.group, [&](const HostsRunResult& r) {
      const TopicCount* count = topic_of(r, row.topic);
      if (count == nullptr || r.topics.seconds <= 0) return 0.0;
      return static_cast<double>(bytes ? count->bytes : count->samples) / r.topics.seconds;
    });
  };
  const std::vector<TableColumn<TopicRow>> columns{
      {"robots", [](const TopicRow& r) { return std::to_string(r.group->robots); }},
      {"topic", [](const TopicRow& r) { return "`" + r.topic + "`"; }, true},
      {"samples/s", [per_s](const TopicRow& r) { return fixed(per_s(r, false), 0); }},
      {"bytes/sample",
       [per_s](const TopicRow& r) {
         const double samples = per_s(r, false);
         return samples > 0 ? fixed(per_s(r, true) / samples, 0) : std::string("-");
       }},
      {"samples/s per robot",
       [per_s](const TopicRow& r) { return fixed(per_s(r, false) / r.group->robots, 1); }},
      {"B/s per robot",
       [per_s](const TopicRow& r) { return fixed(per_s(r, true) / r.group->robots, 0); }}};
  return render_markdown_table(columns, rows);
}

double host_rate(const HostsRunResult& run, const std::string& prefix, bool tx) {
  double sum = 0;
  for (const HostTraffic& host : run.hosts)
    if (host.host.rfind(prefix, 0) == 0) sum += tx ? host.tx_bytes : host.rx_bytes;
  return sum;
}

std::string link_table(const std::vector<SizeGroup>& sizes) {
  const auto kbps = [](const SizeGroup& g, const std::string& host, bool tx, bool per_host) {
    return median_of(g,
                     [&](const HostsRunResult& r) {
                       return host_rate(r, host, tx) / (per_host ? std::max(1, r.agent_hosts) : 1);
                     }) /
           1000.0;
  };
  const auto pair = [kbps](const std::string& host, bool per_host) {
    return [kbps, host, per_host](const SizeGroup& g) {
      return fixed(kbps(g, host, true, per_host), 0) + " / " +
             fixed(kbps(g, host, false, per_host), 0);
    };
  };
  const std::vector<TableColumn<SizeGroup>> columns{
      {"robots", [](const SizeGroup& g) { return std::to_string(g.robots); }},
      {"server host tx / rx kB/s", pair("server", false)},
      {"mocap host tx / rx kB/s", pair("mocap", false)},
      {"each agent host tx / rx kB/s", pair("agents", true)},
      {"all hosts tx kB/s",
       [kbps](const SizeGroup& g) {
         return fixed(kbps(g, "server", true, false) + kbps(g, "mocap", true, false) +
                          kbps(g, "agents", true, false),
                      0);
       }},
      {"tx B/s per robot", [kbps](const SizeGroup& g) {
         return fixed(1000.0 *
                          (kbps(g, "server", true, false) + kbps(g, "mocap", true, false) +
                           kbps(g, "agents", true, false)) /
                          g.robots,
                      0);
       }}};
  return render_markdown_table(columns, sizes);
}

// Least squares bytes = a + b * waypoints over every plan sample.
struct PlanFit {
  double a = 0, b = 0, worst_residual = 0;
  std::size_t samples = 0;
};

PlanFit fit_plan_sizes(const std::vector<HostsRunResult>& runs) {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const HostsRunResult& run : runs)
    for (const PlanSize& plan : run.topics.plans) {
      if (plan.waypoints < 0) continue;
      n += 1;
      sx += plan.waypoints;
      sy += static_cast<double>(plan.bytes);
      sxx += static_cast<double>(plan.waypoints) * plan.waypoints;
      sxy += static_cast<double>(plan.waypoints) * static_cast<double>(plan.bytes);
    }
  PlanFit fit;
  fit.samples = static_cast<std::size_t>(n);
  const double denominator = n * sxx - sx * sx;
  if (n < 2 || denominator == 0) return fit;
  fit.b = (n * sxy - sx * sy) / denominator;
  fit.a = (sy - fit.b * sx) / n;
  for (const HostsRunResult& run : runs)
    for (const PlanSize& plan : run.topics.plans)
      if (plan.waypoints >= 0)
        fit.worst_residual = std::max(fit.worst_residual, std::abs(static_cast<double>(plan.bytes) -
                                                                   fit.a - fit.b * plan.waypoints));
  return fit;
}

std::string plan_size_section(const std::vector<SizeGroup>& sizes,
                              const std::vector<HostsRunResult>& runs) {
  std::ostringstream out;
  const PlanFit fit = fit_plan_sizes(runs);
  out << "Each robot's plan is one `lf/plan` sample. Over " << fit.samples
      << " plan samples: bytes = " << fixed(fit.a, 1) << " + " << fixed(fit.b, 2)
      << " x waypoints (largest residual " << fixed(fit.worst_residual, 1)
      << " bytes). A fleet's plan is one sample per robot it changes.\n\n";
  const auto waypoints = [](const SizeGroup& g, double q) {
    std::vector<double> values;
    for (const HostsRunResult* r : g.runs)
      for (const PlanSize& plan : r->topics.plans) values.push_back(plan.waypoints);
    return percentile(values, q).value_or(0);
  };
  const std::vector<TableColumn<SizeGroup>> columns{
      {"robots", [](const SizeGroup& g) { return std::to_string(g.robots); }},
      {"waypoints p50 / max",
       [waypoints](const SizeGroup& g) {
         return fixed(waypoints(g, 0.5), 0) + " / " + fixed(waypoints(g, 1.0), 0);
       }},
      {"fleet plan at p50 kB",
       [waypoints, fit](const SizeGroup& g) {
         return fixed(g.robots * (fit.a + fit.b * waypoints(g, 0.5)) / 1000.0, 1);
       }},
      {"at 100 waypoints kB",
       [fit](const SizeGroup& g) { return fixed(g.robots * (fit.a + fit.b * 100) / 1000.0, 1); }},
      {"at 1000 waypoints kB",
       [fit](const SizeGroup& g) { return fixed(g.robots * (fit.a + fit.b * 1000) / 1000.0, 1); }},
      {"at 4096 (the IDL's bound) kB",
       [fit](const SizeGroup& g) { return fixed(g.robots * (fit.a + fit.b * 4096) / 1000.0, 1); }}};
  out << render_markdown_table(columns, sizes);
  return out.str();
}

std::string participant_table(const std::vector<ParticipantLimit>& limits) {
  const std::vector<TableColumn<ParticipantLimit>> columns{
      {"max_participant_index",
       [](const ParticipantLimit& l) { return std::to_string(l.max_participant_index); }},
      {"processes started", [](const ParticipantLimit& l) { return std::to_string(l.attempted); }},
      {"participants made", [](const ParticipantLimit& l) { return std::to_string(l.created); }},
      {"the first refusal", [](const ParticipantLimit& l) { return l.refusal; }, true}};
  return render_markdown_table(columns, limits);
}

}  // namespace

std::string render_hosts_report(const HostsReport& report) {
  const std::vector<SizeGroup> sizes = by_size(report.runs);
  std::ostringstream out;
  out << "# The fleet across hosts\n\n"
      << "Machine: " << report.machine << ". Date: " << report.date << ". Commit: " << report.commit
      << ".\n\nCommand: `" << report.command << "`\n\n"
      << "Every host is a network namespace on one bridge (tests/support/netns_lan.hpp), so all of "
         "them share this machine's cores: the limits below are this machine's, not a LAN's. "
         "Medians over seeds.\n\n## Fleet size at the planner's rate\n\n"
      << render_markdown_table(fleet_columns(report.rate_hz), sizes)
      << "\n## Discovery: from an agent's start to the server holding each of its robots' "
         "states\n\n"
      << discovery_table(sizes)
      << "\n## What each topic carries (the monitor's copy: CDR bytes, before RTPS headers)\n\n"
      << topic_table(sizes) << "\n## Each host's link (bytes on the wire, every copy)\n\n"
      << link_table(sizes) << "\n## Plan message size\n\n"
      << plan_size_section(sizes, report.runs) << "\n## Participants per host and domain\n\n"
      << participant_table(report.limits);
  for (const HostsRunResult& run : report.runs)
    if (!run.error.empty())
      out << "\nRun " << run.robots << " robots seed " << run.seed << ": " << run.error << "\n";
  return out.str();
}

nlohmann::json to_json(const HostsReport& report) {
  nlohmann::json runs = nlohmann::json::array(), limits = nlohmann::json::array();
  for (const HostsRunResult& run : report.runs) runs.push_back(to_json(run));
  for (const ParticipantLimit& limit : report.limits) limits.push_back(to_json(limit));
  return {{"machine", report.machine},   {"date", report.date},       {"commit", report.commit},
          {"command", report.command},   {"rate_hz", report.rate_hz}, {"runs", runs},
          {"participant_limits", limits}};
}

HostsReport hosts_report_from_json(const nlohmann::json& json) {
  HostsReport report;
  report.machine = json.at("machine").get<std::string>();
  report.date = json.at("date").get<std::string>();
  report.commit = json.at("commit").get<std::string>();
  report.command = json.at("command").get<std::string>();
  report.rate_hz = json.at("rate_hz").get<double>();
  for (const auto& run : json.at("runs")) report.runs.push_back(hosts_run_from_json(run));
  for (const auto& limit : json.at("participant_limits"))
    report.limits.push_back(participant_limit_from_json(limit));
  return report;
}

}  // namespace lf::bench
