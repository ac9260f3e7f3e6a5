#include "fleet_api/api_streams.hpp"

#include "fleet_api/api_names.hpp"

namespace lf::api {
namespace {

constexpr detail::NameTable<Stream, 5> kStreamNames{{
    {Stream::plans, "plans"},
    {Stream::robot_states, "robot_states"},
    {Stream::goal_events, "goal_events"},
    {Stream::obstacle_changes, "obstacle_changes"},
    {Stream::server_events, "server_events"},
}};

}  // namespace

std::string_view to_string(Stream stream) {
  return detail::name_in(kStreamNames, stream);
}

std::optional<Stream> parse_stream(std::string_view name) {
  return detail::value_in(kStreamNames, name);
}

std::string stream_names() {
  return detail::names_of(kStreamNames);
}

Backpressure backpressure_of(Stream stream) {
  switch (stream) {
    case Stream::plans:
      return Backpressure::keep_latest;
    case Stream::robot_states:
      return Backpressure::keep_latest_per_robot;
    case Stream::goal_events:
    case Stream::obstacle_changes:
    case Stream::server_events:
      break;
  }
  return Backpressure::bounded_queue;
}

bool takes_robot_filter(Stream stream) {
  return stream == Stream::plans || stream == Stream::robot_states || stream == Stream::goal_events;
}

bool takes_rate(Stream stream) {
  return stream == Stream::robot_states;
}

}  // namespace lf::api
