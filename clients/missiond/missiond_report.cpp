#include "clients/missiond/missiond_report.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "clients/missiond/sync_mission.hpp"

namespace lf::missions {
namespace {

using nlohmann::ordered_json;

std::string fixed(double value, int digits = 1) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

// Three decimals are millimetres and milliseconds: enough, and the file stays readable.
double rounded(double value) {
  return std::round(value * 1000) / 1000;
}

ordered_json point_json(const Vec3& p) {
  return ordered_json::array({rounded(p.x()), rounded(p.y()), rounded(p.z())});
}

ordered_json distribution_json(const Distribution& d) {
  return {{"count", d.count},
          {"median", rounded(d.median)},
          {"mean", rounded(d.mean)},
          {"min", rounded(d.min)},
          {"max", rounded(d.max)}};
}

std::int64_t lost_goals(const GoalCounts& counts) {
  return counts.failed + counts.cancelled + counts.refused;
}

ordered_json settings_json(const MissiondOptions& options) {
  ordered_json settings = {
      {"server", std::string(options.host).append(":").append(std::to_string(options.port))},
      {"fleet", options.fleet_file},
      {"mode", to_string(options.mode)},
      {"robots", options.robots},
      {"region",
       {{"min", point_json(options.region.min)}, {"max", point_json(options.region.max)}}},
      {"seed", options.seed},
      {"duration_s", options.duration_s ? ordered_json(*options.duration_s) : ordered_json()},
      {"goals", options.goals ? ordered_json(*options.goals) : ordered_json()}};
  if (options.goal_disc)
    settings["goal_disc"] = {{"centre", point_json(options.region.centre())},
                             {"radius", options.goal_disc->radius}};
  if (options.mode == MissionMode::follow) {
    settings["target_speed"] = options.target_speed;
    settings["follow_radius"] = options.follow_radius;
    settings["target"] = options.target.empty() ? ordered_json() : ordered_json(options.target);
    if (!options.target.empty()) settings["target_lead_s"] = options.target_lead_s;
  }
  return settings;
}

ordered_json counts_json(const GoalCounts& counts) {
  return {{"sent", counts.sent},       {"reached", counts.reached},
          {"failed", counts.failed},   {"cancelled", counts.cancelled},
          {"refused", counts.refused}, {"superseded", counts.superseded},
          {"resent", counts.resent},   {"unplaceable", counts.unplaceable}};
}

ordered_json goals_json(const std::vector<ReachedGoal>& goals) {
  ordered_json records = ordered_json::array();
  for (const ReachedGoal& goal : goals)
    records.push_back({{"robot", goal.robot},
                       {"goal_id", goal.goal_id},
                       {"assigned_s", rounded(goal.assigned_s)},
                       {"reached_s", rounded(goal.reached_s)},
                       {"duration_s", rounded(goal.duration_s())},
                       {"distance_m", rounded(goal.distance_m)},
                       {"waited_s", rounded(goal.waited_s)}});
  return records;
}

}  // namespace

std::string progress_line(const Mission& mission, Seconds now) {
  const MissionStatistics& stats = mission.statistics();
  const GoalCounts& counts = stats.counts();
  return fixed(stats.elapsed(now))
      .append(" s: reached ")
      .append(std::to_string(counts.reached))
      .append(", ")
      .append(fixed(stats.goals_per_minute(now)))
      .append(" goals/min (")
      .append(fixed(stats.recent_goals_per_minute(now)))
      .append(" over the last ")
      .append(fixed(stats.window(), 0))
      .append(" s), in flight ")
      .append(std::to_string(mission.book().in_flight()))
      .append(", failed ")
      .append(std::to_string(lost_goals(counts)));
}

std::string waiting_line(const std::vector<std::string>& missing, std::size_t robots, Seconds now) {
  std::string names;
  for (const std::string& id : missing) names.append(names.empty() ? "" : ", ").append(id);
  return fixed(now)
      .append(" s: waiting for robots ")
      .append(names)
      .append(" (")
      .append(std::to_string(robots - missing.size()))
      .append(" of ")
      .append(std::to_string(robots))
      .append(" appeared)");
}

ordered_json summary_json(const MissiondOptions& options, const Mission& mission, Seconds now,
                          const RunFacts& facts) {
  const MissionStatistics& stats = mission.statistics();
  ordered_json summary = {{"settings", settings_json(options)},
                          {"ended_by", facts.ended_by},
                          {"elapsed_s", rounded(facts.elapsed_s)},
                          {"mission_s", rounded(stats.elapsed(now))},
                          {"counts", counts_json(stats.counts())},
                          {"goals_per_minute", rounded(stats.goals_per_minute(now))},
                          {"recent_goals_per_minute", rounded(stats.recent_goals_per_minute(now))},
                          {"window_s", stats.window()},
                          {"reconnections", facts.reconnections},
                          {"dropped_events", facts.dropped_events}};
  if (const auto* sync = dynamic_cast<const SyncMission*>(&mission))
    summary["rounds"] = sync->rounds();
  summary["waits_s"] = distribution_json(stats.waits());
  summary["distances_m"] = distribution_json(stats.distances());
  summary["durations_s"] = distribution_json(stats.durations());
  summary["goals"] = goals_json(stats.reached());
  return summary;
}

std::string summary_text(const ordered_json& summary) {
  const auto& counts = summary["counts"];
  const auto median = [&](const char* key) {
    return fixed(summary[key]["median"].get<double>(), 2);
  };
  std::ostringstream text;
  text << "lf-missiond summary (" << summary["settings"]["mode"].get<std::string>() << ", "
       << summary["settings"]["robots"].size() << " robots, ended by "
       << summary["ended_by"].get<std::string>() << ")\n"
       << "  mission time     " << fixed(summary["mission_s"].get<double>()) << " s\n"
       << "  goals            sent " << counts["sent"] << ", reached " << counts["reached"]
       << ", failed " << counts["failed"] << ", cancelled " << counts["cancelled"] << ", refused "
       << counts["refused"] << ", superseded " << counts["superseded"] << ", resent "
       << counts["resent"] << "\n"
       << "  goals per minute " << fixed(summary["goals_per_minute"].get<double>()) << " (last "
       << fixed(summary["window_s"].get<double>(), 0)
       << " s: " << fixed(summary["recent_goals_per_minute"].get<double>()) << ")\n"
       << "  median           time to goal " << median("durations_s") << " s, distance "
       << median("distances_m") << " m, wait " << median("waits_s") << " s\n"
       << "  reconnections    " << summary["reconnections"] << "\n";
  return text.str();
}

}  // namespace lf::missions
