#include "sim_fleet/collision_report.hpp"

#include <cmath>

namespace lf::sim {
namespace {

using nlohmann::json;

// JSON has no infinity: a minimum over nothing is null.
json finite_or_null(double value) {
  return std::isfinite(value) ? json(value) : json(nullptr);
}

json thresholds_json(const CollisionThresholds& thresholds) {
  return {{"robot_robot_slack", thresholds.robot_robot_slack},
          {"obstacle_slack", thresholds.obstacle_slack},
          {"moving_obstacle_slack", thresholds.moving_obstacle_slack},
          {"release_margin", thresholds.release_margin},
          {"at_fault_approach_speed", thresholds.at_fault_approach_speed}};
}

json summary_json(const MonitorSummary& summary) {
  return {{"min_robot_distance", finite_or_null(summary.min_robot_distance)},
          {"min_robot_gap", finite_or_null(summary.min_robot_gap)},
          {"min_obstacle_distance", finite_or_null(summary.min_obstacle_distance)},
          {"min_obstacle_gap", finite_or_null(summary.min_obstacle_gap)},
          {"min_moving_distance", finite_or_null(summary.min_moving_distance)},
          {"min_moving_gap", finite_or_null(summary.min_moving_gap)},
          {"robot_robot_collisions", summary.robot_robot_collisions},
          {"robot_obstacle_collisions", summary.robot_obstacle_collisions},
          {"robot_moving_collisions", summary.robot_moving_collisions},
          {"robot_robot_breaches", summary.robot_robot_breaches},
          {"robot_obstacle_breaches", summary.robot_obstacle_breaches},
          {"robot_moving_breaches", summary.robot_moving_breaches},
          {"robot_moving_contacts", summary.robot_moving_contacts},
          {"robot_moving_at_fault_contacts", summary.robot_moving_at_fault_contacts}};
}

json event_json(const CollisionEvent& event) {
  return {{"kind", to_string(event.kind)},
          {"robot", event.robot},
          {"other", event.other},
          {"onset_ns", event.onset},
          {"end_ns", event.end ? json(*event.end) : json(nullptr)},
          {"distance_at_onset", event.distance_at_onset},
          {"min_distance", event.min_distance},
          {"threshold", event.threshold}};
}

json contact_json(const ContactEvent& contact) {
  return {{"robot", contact.robot},
          {"other", contact.other},
          {"onset_ns", contact.onset},
          {"end_ns", contact.end ? json(*contact.end) : json(nullptr)},
          {"approach_speed", finite_or_null(contact.approach_speed)},
          {"at_fault", contact.at_fault}};
}

}  // namespace

nlohmann::json collision_report_json(const CollisionMonitor& monitor) {
  json events = json::array();
  for (const CollisionEvent& event : monitor.events()) events.push_back(event_json(event));
  json contacts = json::array();
  for (const ContactEvent& contact : monitor.contacts()) contacts.push_back(contact_json(contact));
  return {{"thresholds", thresholds_json(monitor.thresholds())},
          {"summary", summary_json(monitor.summary())},
          {"events", std::move(events)},
          {"contacts", std::move(contacts)}};
}

}  // namespace lf::sim
