// The numeric limits of the TCP API: line length, list lengths, id lengths and value ranges.
// Implements the bounds docs/api.md documents; parsers and the server read them from here.
#pragma once

#include <cstddef>
#include <cstdint>

namespace lf::api {

// The protocol version this library speaks; hello must name it.
inline constexpr std::int64_t kProtocolVersion = 1;

// One request per line; a line (without its '\n') is at most 1 MiB.
inline constexpr std::size_t kMaxLineBytes = std::size_t{1} << 20;
// Deepest nesting of arrays and objects in a request (the deepest valid request needs 5).
inline constexpr std::size_t kMaxJsonDepth = 32;

// Every list in a request (goals, obstacles, robots, ids, streams) has 1 to this many entries.
inline constexpr std::size_t kMaxListEntries = 10000;

// Robot ids: 1 to 32 characters of A-Z a-z 0-9 _ . - (the DDS key is a string<32>).
inline constexpr std::size_t kMaxRobotIdLength = 32;
// Obstacle ids: 1 to 64 characters of the same alphabet. (Goal ids are the server's integers.)
inline constexpr std::size_t kMaxObjectIdLength = 64;
// Request ids given as strings: 1 to 128 bytes, any characters.
inline constexpr std::size_t kMaxRequestIdLength = 128;
inline constexpr std::size_t kMaxTokenLength = 256;
// Tokens in the server's token file must be at least this long (wire tokens are just compared).
inline constexpr std::size_t kMinConfiguredTokenLength = 16;
inline constexpr std::size_t kMaxClientNameLength = 64;
inline constexpr std::size_t kMaxCursorLength = 256;

// get_map_slice: at most this many cells in a reply (about 0.4 MB of JSON), the rest left out
// and the reply marked truncated.
inline constexpr std::size_t kMaxMapSliceCells = 20000;

// get_history page size.
inline constexpr std::int64_t kDefaultHistoryLimit = 100;
inline constexpr std::int64_t kMaxHistoryLimit = 1000;

// robot_states stream rate.
inline constexpr double kDefaultStateRateHz = 10.0;
inline constexpr double kMinStateRateHz = 0.1;
inline constexpr double kMaxStateRateHz = 100.0;

// Planner settings.
inline constexpr double kMinPlannerRateHz = 0.1;
inline constexpr double kMaxPlannerRateHz = 50.0;
inline constexpr std::int64_t kMinPlannerTimeLimitMs = 0;  // 0: automatic
inline constexpr std::int64_t kMaxPlannerTimeLimitMs = 60000;
// The time limit (0: automatic) may not be longer than the period, 1000 / rate_hz ms.
inline constexpr bool time_limit_fits_period(std::int64_t time_limit_ms, double rate_hz) {
  return static_cast<double>(time_limit_ms) * rate_hz <= 1000.0 * (1 + 1e-12);
}
inline constexpr double kMaxCommitAheadS = 2.0;  // from 0
inline constexpr double kMaxRobotMarginM = 1.0;  // from 0

// Obstacle time to live: 1 ms to one day.
inline constexpr std::int64_t kMaxObstacleTtlMs = 24LL * 60 * 60 * 1000;

// Slow subscribers: at most this many queued events per non-coalesced stream and connection.
inline constexpr std::size_t kMaxQueuedEventsPerStream = 1024;

}  // namespace lf::api
