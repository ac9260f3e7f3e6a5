// lf-bench-fleet --combine: finished runs' report.json files into one results table (Markdown
// and JSON), the wait-against-distance scatter of every run with per-goal records, and the
// tracking error distributions of every run.
#include "bench/fleet_combine.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "bench/fleet_plot.hpp"
#include "bench/follow_metrics.hpp"
#include "bench/json_cells.hpp"
#include "bench/markdown_table.hpp"
#include "planner/io/instance_json.hpp"

namespace lf::bench {
namespace {

using nlohmann::json;

json read_report(const std::string& dir) {
  const std::filesystem::path file = std::filesystem::path(dir) / "report.json";
  std::ifstream stream(file);
  try {
    return json::parse(stream);
  } catch (const json::exception& error) {
    throw std::runtime_error(file.string().append(": not a report: ").append(error.what()));
  }
}

std::string processes_table(const std::vector<std::pair<std::string, json>>& reports) {
  std::ostringstream out;
  out << "| run | process | CPU mean % | CPU max % | RSS mean MB | RSS max MB |\n"
      << "|---|---|---:|---:|---:|---:|\n";
  const auto cell = [](const json& p, const char* key) {
    const json value = p.value(key, json());
    return value.is_number() ? fixed_decimals(value.get<double>(), 1) : std::string("-");
  };
  for (const auto& [name, report] : reports)
    for (const json& p : report["processes"])
      out << "| " << name << " | " << p["name"].get<std::string>() << " | "
          << cell(p, "cpu_mean_percent") << " | " << cell(p, "cpu_max_percent") << " | "
          << cell(p, "rss_mean_mb") << " | " << cell(p, "rss_max_mb") << " |\n";
  return out.str();
}

// The tracking error distribution of each run that has one (lf-sim's quantiles), in cm.
std::string tracking_table(const std::vector<std::pair<std::string, json>>& reports) {
  using Row = std::pair<std::string, json>;
  std::vector<Row> rows;
  for (const Row& report : reports)
    if (report.second["tracking"].contains("quantiles_m")) rows.push_back(report);
  if (rows.empty()) return "";
  const auto field = [](const char* key) {
    return [key](const Row& r) { return cell(r.second["tracking"].value(key, json()), 1, 100); };
  };
  const std::vector<TableColumn<Row>> columns = {
      {"run", [](const Row& r) { return r.first; }, true},
      {"samples", [](const Row& r) { return cell(r.second["tracking"]["samples"], 0); }},
      {"tracking p50 cm", field("p50_m")},
      {"p95 cm", field("p95_m")},
      {"p99 cm", field("p99_m")},
      {"max cm", field("max_m")}};
  return render_markdown_table(columns, rows);
}

}  // namespace

void combine_fleet_reports(const FleetBenchOptions& options, const FleetProvenance& provenance) {
  std::vector<std::pair<std::string, json>> reports;
  for (const auto& [name, dir] : options.combine) reports.emplace_back(name, read_report(dir));
  if (!options.out_md.empty()) {
    std::ostringstream md;
    md << "Machine: " << provenance.machine << " | Date (UTC): " << provenance.date_utc
       << " | Commit: " << provenance.commit << " | Command: `" << provenance.command << "`\n\n"
       << fleet_runs_table(reports) << "\n";
    if (const std::string tracking = tracking_table(reports); !tracking.empty())
      md << "Tracking error distribution (lf-sim, every robot and sample):\n\n" << tracking << "\n";
    if (const std::string follow = follow_table(reports); !follow.empty())
      md << "Target following (lf-sim's recording, after the settling time):\n\n" << follow << "\n";
    md << processes_table(reports) << "\nEach run's own command, machine and date are in its "
       << "report (the JSON's `runs[i].provenance`).\n";
    planner::write_text_file(options.out_md, md.str());
  }
  if (!options.out_json.empty()) {
    json runs = json::array();
    for (const auto& [name, report] : reports) {
      json entry = report;
      entry.erase("missiond");  // per-goal records stay in each run's directory
      runs.push_back({{"name", name}, {"report", entry}});
    }
    const json document = {{"provenance",
                            {{"machine", provenance.machine},
                             {"date_utc", provenance.date_utc},
                             {"commit", provenance.commit},
                             {"command", provenance.command}}},
                           {"runs", runs}};
    planner::write_text_file(options.out_json, document.dump(2));
  }
  if (!options.out_svg.empty()) {
    std::vector<ScatterSeries> series;
    for (const auto& [name, report] : reports) {
      auto points = wait_against_distance(report.value("missiond", json()));
      if (!points.empty()) series.push_back({name, std::move(points)});
    }
    planner::write_text_file(
        options.out_svg,
        wait_distance_scatter_svg(series, "lf-bench-fleet: sync against async goals"));
  }
  if (!options.out_tracking_svg.empty()) {
    std::vector<DistributionSeries> series;
    for (const auto& [name, report] : reports)
      series.push_back(tracking_distribution(name, report));
    planner::write_text_file(
        options.out_tracking_svg,
        tracking_distribution_svg(series, "lf-bench-fleet: tracking error distributions"));
  }
}

}  // namespace lf::bench
