#include "bench/bench_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <sstream>
#include <utility>

namespace lf::bench {
namespace {

std::string format_fixed(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

std::string format_optional(const std::optional<double>& value, int decimals) {
  return value ? format_fixed(*value, decimals) : "-";
}

std::string format_success(const SuiteSummary& summary) {
  return format_fixed(100 * summary.success_rate(), 1) + "% (" + std::to_string(summary.successes) +
         "/" + std::to_string(summary.instances) + ")";
}

// Invalid solutions are planner bugs; the cell must stand out even in a plain-text terminal.
std::string format_invalid(int invalid) {
  return invalid == 0 ? "0" : "**" + std::to_string(invalid) + " INVALID (BUG)**";
}

std::string format_rejected(int rejected) {
  return rejected == 0 ? "0" : "**" + std::to_string(rejected) + " (BUG)**";
}

std::string instance_name(const InstanceRecord& record) {
  return record.suite + " n=" + std::to_string(record.agents) + " #" +
         std::to_string(record.index) + " (seed " + std::to_string(record.instance_seed) + ")";
}

// Validator summaries hold one violation per line; the report keeps the first (the JSON output
// has them all) so that a broken planner does not bury the table under pages of detail.
std::string first_line(const std::string& text) {
  return text.substr(0, text.find('\n'));
}

// A Markdown list item naming the instance, or empty when the record shows no problem.
std::string problem_line(const InstanceRecord& record) {
  std::string kind, detail;
  if (record.invalid_solution()) {
    kind = "INVALID SOLUTION (planner bug)";
    detail = record.violations;
  } else if (record.status == "invalid") {
    kind = "PLANNER REJECTED A VALID INSTANCE (bug)";
    detail = record.message;
  } else if (record.status == "generation_failed") {
    kind = "GENERATION FAILED";
    detail = record.message;
  } else {
    return {};
  }
  return "- **" + kind + "**: " + instance_name(record) + ": " + first_line(detail) + "\n";
}

SuiteSummary summarize_group(const std::vector<const InstanceRecord*>& group) {
  SuiteSummary summary;
  summary.suite = group.front()->suite;
  summary.agents = group.front()->agents;
  summary.limit_ms = group.front()->limit_ms;
  summary.instances = static_cast<int>(group.size());
  std::vector<double> times_to_first, cost_ratios, preprocess_times;
  for (const InstanceRecord* record : group) {
    summary.successes += record->success();
    summary.solved += record->solved();
    summary.invalid += record->invalid_solution();
    summary.rejected += record->status == "invalid";
    summary.generation_failures += record->status == "generation_failed";
    if (record->status != "generation_failed") preprocess_times.push_back(record->preprocess_ms);
    if (record->solved()) times_to_first.push_back(record->time_to_first_ms);
    // A zero lower bound (every start already within r_t of its goal) has no meaningful ratio.
    if (record->solved() && record->valid == true && record->lower_bound > 0)
      cost_ratios.push_back(double(record->sum_of_costs) / record->lower_bound);
  }
  summary.median_time_to_first_ms = median(times_to_first);
  summary.p95_time_to_first_ms = percentile(std::move(times_to_first), 0.95);
  summary.median_cost_ratio = median(std::move(cost_ratios));
  summary.median_preprocess_ms = median(std::move(preprocess_times));
  return summary;
}

}  // namespace

std::optional<double> median(std::vector<double> values) {
  if (values.empty()) return std::nullopt;
  std::sort(values.begin(), values.end());
  const std::size_t middle = values.size() / 2;
  if (values.size() % 2 == 1) return values[middle];
  return (values[middle - 1] + values[middle]) / 2;
}

std::optional<double> percentile(std::vector<double> values, double q) {
  if (values.empty()) return std::nullopt;
  std::sort(values.begin(), values.end());
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size())));
  return values[std::clamp<std::size_t>(rank, 1, values.size()) - 1];
}

std::vector<SuiteSummary> summarize(const std::vector<InstanceRecord>& records) {
  std::vector<std::pair<std::string, int>> keys;
  std::vector<std::vector<const InstanceRecord*>> groups;
  for (const InstanceRecord& record : records) {
    const std::pair key{record.suite, record.agents};
    auto found = std::find(keys.begin(), keys.end(), key);
    if (found == keys.end()) {
      keys.push_back(key);
      groups.emplace_back();
      found = std::prev(keys.end());
    }
    groups[found - keys.begin()].push_back(&record);
  }
  std::vector<SuiteSummary> summaries;
  for (const auto& group : groups) summaries.push_back(summarize_group(group));
  return summaries;
}

std::string markdown_table(const std::vector<SuiteSummary>& summaries) {
  std::ostringstream out;
  out << "| suite | n | instances | limit ms | success within limit | median t_first ms "
         "| p95 t_first ms | median SoC/LB | invalid | rejected | median preprocess ms |\n"
      << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const SuiteSummary& s : summaries) {
    out << "| " << s.suite << " | " << s.agents << " | " << s.instances << " | "
        << format_fixed(s.limit_ms, 0) << " | " << format_success(s) << " | "
        << format_optional(s.median_time_to_first_ms, 1) << " | "
        << format_optional(s.p95_time_to_first_ms, 1) << " | "
        << format_optional(s.median_cost_ratio, 3) << " | " << format_invalid(s.invalid) << " | "
        << format_rejected(s.rejected) << " | " << format_optional(s.median_preprocess_ms, 1)
        << " |\n";
  }
  return out.str();
}

std::string problem_report(const std::vector<InstanceRecord>& records) {
  constexpr int kMaxListed = 20;
  std::string report;
  int problems = 0;
  for (const InstanceRecord& record : records) {
    const std::string line = problem_line(record);
    if (line.empty()) continue;
    if (++problems <= kMaxListed) report += line;
  }
  if (problems > kMaxListed)
    report += "- ... and " + std::to_string(problems - kMaxListed) +
              " more (all violations are in the --out-json records)\n";
  return report;
}

}  // namespace lf::bench
