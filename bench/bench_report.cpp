#include "bench/bench_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iterator>
#include <limits>
#include <sstream>
#include <utility>

namespace lf::bench {
namespace {

// Shortest form, so checkpoints read "50 ms" but a short limit's quarter "0.25 ms".
std::string format_ms(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%g ms", value);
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
  } else if (record.trace_mismatch()) {
    kind = "COST TRACE DISAGREES WITH THE PATHS (planner bug)";
    detail = "trace ends at " +
             (record.cost_trace.empty() ? "nothing"
                                        : std::to_string(record.cost_trace.back().sum_of_costs)) +
             ", the paths cost " + std::to_string(record.sum_of_costs);
  } else {
    return {};
  }
  return "- **" + kind + "**: " + instance_name(record) + ": " + first_line(detail) + "\n";
}

constexpr double kUnsolved = std::numeric_limits<double>::infinity();

// SoC/LB of an anytime record at_ms after the call, or at its first solution when at_ms is
// empty; +inf while it has no solution, and always when it has no valid one within the limit.
double ratio_at(const InstanceRecord& record, std::optional<double> at_ms) {
  if (!record.success() || record.cost_trace.empty()) return kUnsolved;
  const std::optional<int> cost =
      at_ms ? cost_at(record.cost_trace, *at_ms) : record.cost_trace.front().sum_of_costs;
  return cost ? double(*cost) / record.lower_bound : kUnsolved;
}

AnytimeSummary summarize_anytime(const std::vector<const InstanceRecord*>& group, double limit_ms) {
  // A zero lower bound has no meaningful ratio (as in the returned-solution column).
  std::vector<const InstanceRecord*> rated;
  for (const InstanceRecord* record : group)
    if (record->status != "generation_failed" && record->lower_bound > 0) rated.push_back(record);
  const auto ratios = [&](std::optional<double> at_ms) {
    std::vector<double> values;
    for (const InstanceRecord* record : rated) values.push_back(ratio_at(*record, at_ms));
    return values;
  };
  AnytimeSummary summary;
  summary.median_ratio_first = median(ratios(std::nullopt));
  for (const double at_ms : anytime_checkpoints(limit_ms))
    summary.checkpoints.push_back({at_ms, median(ratios(at_ms))});
  summary.p95_ratio_at_limit = percentile(ratios(limit_ms), 0.95);
  std::vector<double> iterations;
  for (const InstanceRecord* record : group)
    if (record->success()) iterations.push_back(record->refine_iterations);
  summary.median_refine_iterations = median(std::move(iterations));
  return summary;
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
  if (group.front()->anytime) summary.anytime = summarize_anytime(group, summary.limit_ms);
  return summary;
}

// A table column: its header and how a summary fills its cell; numbers are right-aligned.
struct Column {
  std::string header;
  std::function<std::string(const SuiteSummary&)> cell;
  bool left_aligned = false;
};

std::string render_table(const std::vector<Column>& columns,
                         const std::vector<SuiteSummary>& rows) {
  std::ostringstream out;
  for (const Column& column : columns) out << "| " << column.header << " ";
  out << "|\n";
  for (const Column& column : columns) out << (column.left_aligned ? "|---" : "|---:");
  out << "|\n";
  for (const SuiteSummary& row : rows) {
    for (const Column& column : columns) out << "| " << column.cell(row) << " ";
    out << "|\n";
  }
  return out.str();
}

std::vector<Column> summary_columns() {
  return {
      {"suite", [](const SuiteSummary& s) { return s.suite; }, true},
      {"n", [](const SuiteSummary& s) { return std::to_string(s.agents); }},
      {"instances", [](const SuiteSummary& s) { return std::to_string(s.instances); }},
      {"limit ms", [](const SuiteSummary& s) { return format_fixed(s.limit_ms, 0); }},
      {"success within limit", format_success},
      {"median t_first ms",
       [](const SuiteSummary& s) { return format_optional(s.median_time_to_first_ms, 1); }},
      {"p95 t_first ms",
       [](const SuiteSummary& s) { return format_optional(s.p95_time_to_first_ms, 1); }},
      {"median SoC/LB",
       [](const SuiteSummary& s) { return format_optional(s.median_cost_ratio, 3); }},
      {"invalid", [](const SuiteSummary& s) { return format_invalid(s.invalid); }},
      {"rejected", [](const SuiteSummary& s) { return format_rejected(s.rejected); }},
      {"median preprocess ms",
       [](const SuiteSummary& s) { return format_optional(s.median_preprocess_ms, 1); }},
  };
}

// Checkpoint headers come from the first row: the rows of one anytime suite share its limit.
std::vector<Column> anytime_columns(const AnytimeSummary& first_row) {
  std::vector<Column> columns = {
      {"n", [](const SuiteSummary& s) { return std::to_string(s.agents); }},
      {"instances", [](const SuiteSummary& s) { return std::to_string(s.instances); }},
      {"solved", [](const SuiteSummary& s) { return std::to_string(s.successes); }},
      {"median SoC/LB at first",
       [](const SuiteSummary& s) { return format_optional(s.anytime->median_ratio_first, 3); }},
  };
  for (std::size_t i = 0; i < first_row.checkpoints.size(); ++i)
    columns.push_back(
        {"median at " + format_ms(first_row.checkpoints[i].at_ms), [i](const SuiteSummary& s) {
           return format_optional(s.anytime->checkpoints[i].median, 3);
         }});
  const double limit_ms = first_row.checkpoints.empty() ? 0 : first_row.checkpoints.back().at_ms;
  columns.push_back({"p95 at " + format_ms(limit_ms), [](const SuiteSummary& s) {
                       return format_optional(s.anytime->p95_ratio_at_limit, 3);
                     }});
  columns.push_back({"median refine iterations", [](const SuiteSummary& s) {
                       return format_optional(s.anytime->median_refine_iterations, 0);
                     }});
  columns.push_back({"invalid", [](const SuiteSummary& s) { return format_invalid(s.invalid); }});
  return columns;
}

}  // namespace

std::string format_fixed(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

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

std::vector<double> anytime_checkpoints(double limit_ms) {
  return {limit_ms / 4, limit_ms / 2, limit_ms};
}

std::optional<int> cost_at(const std::vector<planner::CostSample>& trace, double at_ms) {
  std::optional<int> cost;
  for (const planner::CostSample& sample : trace) {
    if (sample.elapsed_ms > at_ms) break;
    cost = sample.sum_of_costs;
  }
  return cost;
}

std::string markdown_table(const std::vector<SuiteSummary>& summaries) {
  return render_table(summary_columns(), summaries);
}

std::string anytime_markdown_table(const std::vector<SuiteSummary>& summaries) {
  std::vector<SuiteSummary> rows;
  std::copy_if(summaries.begin(), summaries.end(), std::back_inserter(rows),
               [](const SuiteSummary& s) { return s.anytime.has_value(); });
  if (rows.empty()) return {};
  return render_table(anytime_columns(*rows.front().anytime), rows);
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
