// Parsing the /proc files the fleet launcher samples: utime + stime of /proc/PID/stat and VmRSS
// of /proc/PID/status (proc(5)), and CPU time between two readings as a share of one core.
#pragma once

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace lf::launcher {
namespace proc_detail {

inline std::optional<std::uint64_t> to_uint(std::string_view text) {
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

// The fields after the command name's closing parenthesis, split at spaces.
inline std::vector<std::string_view> fields_after_command(std::string_view stat) {
  std::vector<std::string_view> fields;
  const auto close = stat.rfind(')');
  if (close == std::string_view::npos) return fields;
  std::string_view rest = stat.substr(close + 1);
  while (!rest.empty()) {
    const auto start = rest.find_first_not_of(" \n");
    if (start == std::string_view::npos) break;
    rest.remove_prefix(start);
    const auto end = rest.find_first_of(" \n");
    fields.push_back(rest.substr(0, end));
    if (end == std::string_view::npos) break;
    rest.remove_prefix(end);
  }
  return fields;
}

}  // namespace proc_detail

// utime + stime in clock ticks, from the text of /proc/PID/stat (fields 14 and 15; the command
// name in field 2 may hold spaces and parentheses). Empty when the text is not such a line.
inline std::optional<std::uint64_t> parse_cpu_ticks(std::string_view stat) {
  // Field 3 (state) is the first after the command; utime and stime are fields 14 and 15.
  const std::vector<std::string_view> fields = proc_detail::fields_after_command(stat);
  if (fields.size() < 13) return std::nullopt;
  const auto utime = proc_detail::to_uint(fields[11]), stime = proc_detail::to_uint(fields[12]);
  if (!utime || !stime) return std::nullopt;
  return *utime + *stime;
}

// VmRSS in kB from the text of /proc/PID/status; empty without that line.
inline std::optional<std::uint64_t> parse_vm_rss_kb(std::string_view status) {
  constexpr std::string_view key = "VmRSS:";
  std::size_t at = 0;
  while (at < status.size()) {
    const auto end = std::min(status.find('\n', at), status.size());
    std::string_view line = status.substr(at, end - at);
    at = end + 1;
    if (line.substr(0, key.size()) != key) continue;
    line.remove_prefix(key.size());
    const auto start = line.find_first_not_of(" \t");
    if (start == std::string_view::npos) return std::nullopt;
    line.remove_prefix(start);
    return proc_detail::to_uint(line.substr(0, line.find_first_of(" \t")));
  }
  return std::nullopt;
}

// CPU % of one core from two readings `wall_s` apart: 100 * ticks / ticks_per_s / wall_s.
inline double cpu_percent(std::uint64_t ticks_before, std::uint64_t ticks_after, double ticks_per_s,
                          double wall_s) {
  if (wall_s <= 0 || ticks_after < ticks_before) return 0;
  return 100.0 * static_cast<double>(ticks_after - ticks_before) / ticks_per_s / wall_s;
}

}  // namespace lf::launcher
