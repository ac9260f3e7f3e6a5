#include "bench/mixed_report.hpp"

#include <sstream>

namespace lf::bench {

namespace {

const SuiteSummary* find(const std::vector<SuiteSummary>& summaries, const std::string& suite) {
  for (const SuiteSummary& summary : summaries)
    if (summary.suite == suite) return &summary;
  return nullptr;
}

std::string cell(const std::optional<double>& value, int decimals) {
  return value ? format_fixed(*value, decimals) : "-";
}

std::string verdict(bool met) {
  return met ? "met" : "**short**";
}

void row(std::ostringstream& out, const SuiteSummary& summary, const SuiteSummary* uniform,
         const MixedTarget& target) {
  const bool is_uniform = summary.suite == target.uniform_suite;
  std::optional<double> ratio;
  if (!is_uniform && uniform != nullptr && summary.median_time_to_first_ms &&
      uniform->median_time_to_first_ms && *uniform->median_time_to_first_ms > 0)
    ratio = *summary.median_time_to_first_ms / *uniform->median_time_to_first_ms;
  const bool success_met = summary.success_rate() >= target.min_success;
  out << "| " << summary.suite << " | " << summary.agents << " | " << summary.instances << " | "
      << format_fixed(100 * summary.success_rate(), 1) << " % (" << verdict(success_met) << ") | "
      << cell(summary.median_time_to_first_ms, 1) << " | " << cell(summary.p95_time_to_first_ms, 1)
      << " | " << cell(summary.median_preprocess_ms, 1) << " | ";
  if (is_uniform)
    out << "1 (baseline)";
  else if (ratio)
    out << format_fixed(*ratio, 2) << " (" << verdict(*ratio <= target.max_time_ratio) << ")";
  else
    out << "-";
  out << " | " << cell(summary.median_cost_ratio, 3) << " |\n";
}

}  // namespace

scenario::ArenaSpec mixed_arena(scenario::ArenaSpec arena) {
  using world::RobotKind;
  arena.agents = 40;
  arena.groups = {{.count = 8, .radius = 0.3, .max_speed = 0.7},
                  {.count = 8,
                   .radius = 0.25,
                   .max_speed = 0.5,
                   .kind = RobotKind::ground,
                   .height = 0.4,
                   .z = 0.2},
                  {.count = 24, .radius = 0.1, .max_speed = 1.2}};
  return arena;
}

std::string mixed_heading() {
  return "Mixed fleet (issue 32): 8 large multirotors (r 0.3 m, 0.7 m/s), 24 small ones (r 0.1 m, "
         "1.2 m/s) and 8 ground robots (r 0.25 m, 0.5 m/s, 0.4 m tall, on the floor) in the "
         "arena, planned together; the uniform fleet of the same count (r 0.2 m, 1 m/s) in the "
         "same arena is the baseline. The flyable suites: the same instances with each kind's "
         "acceleration limit (3 m/s^2 multirotors, 1.5 m/s^2 ground robots).\n\n";
}

std::string mixed_markdown_table(const std::vector<SuiteSummary>& summaries,
                                 const std::vector<MixedTarget>& targets) {
  std::ostringstream out;
  for (const MixedTarget& target : targets) {
    const SuiteSummary* mixed = find(summaries, target.mixed_suite);
    const SuiteSummary* uniform = find(summaries, target.uniform_suite);
    if (mixed == nullptr && uniform == nullptr) continue;
    if (out.tellp() == 0)
      out << "| suite | robots | instances | success (target >= "
          << format_fixed(100 * target.min_success, 0)
          << " %) | median first ms | p95 first ms | median preprocess ms | median first / "
             "uniform (target <= "
          << format_fixed(target.max_time_ratio, 1) << ") | median SoC/LB |\n"
          << "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const SuiteSummary& summary : summaries)
      if (summary.suite == target.mixed_suite || summary.suite == target.uniform_suite)
        row(out, summary, uniform, target);
  }
  return out.str();
}

}  // namespace lf::bench
