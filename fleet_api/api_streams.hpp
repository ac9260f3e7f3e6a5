// The subscription streams of the TCP API and how each treats a subscriber that reads slowly.
// Implements the stream names and the coalesce-or-drop policy of docs/api.md ("Streams").
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace lf::api {

enum class Stream {
  plans,             // each new fleet plan
  robot_states,      // robot states at the subscriber's rate
  goal_events,       // goals set, reached, cancelled, replaced
  obstacle_changes,  // obstacles upserted, removed, expired
  server_events,     // planner paused/resumed, emergency stop, robots online/offline, failures
};

inline constexpr std::array<Stream, 5> kAllStreams{Stream::plans, Stream::robot_states,
                                                   Stream::goal_events, Stream::obstacle_changes,
                                                   Stream::server_events};

std::string_view to_string(Stream stream);
std::optional<Stream> parse_stream(std::string_view name);
// "plans, robot_states, goal_events, obstacle_changes or server_events".
std::string stream_names();

// What the server does when a subscriber's pending events pile up: it never blocks on a client.
enum class Backpressure {
  // Only the newest pending event is kept: a new plan supersedes an unsent one (not a loss).
  keep_latest,
  // Only the newest pending state of each robot is kept; older ones are superseded, not lost.
  keep_latest_per_robot,
  // Up to kMaxQueuedEventsPerStream events wait; further ones are dropped and counted, and the
  // count goes out as a "dropped" line before the next event of that stream.
  bounded_queue,
};

Backpressure backpressure_of(Stream stream);

// Whether the stream takes a "robots" filter, and a "rate_hz" (robot_states only).
bool takes_robot_filter(Stream stream);
bool takes_rate(Stream stream);

}  // namespace lf::api
