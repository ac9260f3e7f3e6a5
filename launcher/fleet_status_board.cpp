// What the launcher shows while the fleet runs: a status board redrawn in place (--live) or a
// one-line progress report, both from the monitor's live numbers and the processes' usage.
#include "launcher/fleet_status_board.hpp"

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>

namespace lf::launcher {
namespace {

// "12.35" for (12.345, 2).
std::string format_fixed(double value, int decimals) {
  std::ostringstream text;
  text << std::fixed << std::setprecision(decimals) << value;
  return text.str();
}

std::string distance_text(double metres) {
  return std::isfinite(metres) ? format_fixed(metres, 2).append(" m") : std::string("-");
}

double miss_percent(const PlannerCounters& planner) {
  return planner.replans > 0 ? 100.0 * static_cast<double>(planner.deadline_misses) /
                                   static_cast<double>(planner.replans)
                             : 0;
}

std::string usage_line(const std::vector<ProcessUsage>& usage) {
  std::string line = "cpu, memory ";
  for (std::size_t i = 0; i < usage.size(); ++i)
    line.append(i ? " | " : " ")
        .append(usage[i].name)
        .append(" ")
        .append(format_fixed(usage[i].cpu_now_percent, 0))
        .append("% ")
        .append(format_fixed(usage[i].rss_now_mb, 0))
        .append(" MB");
  return line;
}

}  // namespace

std::string clock_text(double seconds) {
  const long total = std::lround(std::max(0.0, seconds));
  char buffer[32];
  if (total >= 3600)
    std::snprintf(buffer, sizeof buffer, "%ld:%02ld:%02ld", total / 3600, total / 60 % 60,
                  total % 60);
  else
    std::snprintf(buffer, sizeof buffer, "%02ld:%02ld", total / 60, total % 60);
  return buffer;
}

std::string status_board(const LiveStatus& s, const std::vector<ProcessUsage>& usage,
                         const BoardContext& context) {
  std::ostringstream out;
  const std::string of =
      context.duration_s > 0 ? std::string(" of ").append(clock_text(context.duration_s)) : "";
  out << "LF fleet     " << s.robots << " robots (" << s.robots_seen << " flying, " << s.robots_lost
      << " lost), " << context.mode << " goals, " << format_fixed(context.rate_hz, 0) << " Hz, "
      << clock_text(s.elapsed_s) << of << "\n";
  out << "goals        " << s.goals_reached << " reached, " << format_fixed(s.goals_per_minute(), 1)
      << " per minute, " << s.goals_failed << " failed\n";
  out << "planner      " << format_fixed(s.planner.achieved_rate_hz, 1)
      << " Hz achieved, last replan " << format_fixed(s.planner.last_solve_ms, 1) << " ms, "
      << s.planner.replans << " replans, " << s.planner.deadline_misses << " deadline misses ("
      << format_fixed(miss_percent(s.planner), 1) << " %)\n";
  out << "safety       closest two robots " << distance_text(s.min_distance_m) << ", "
      << s.estimated_collisions << " collisions (closer than 2r - 0.1 m; agents' estimates, "
      << "ground truth at the end)";
  if (s.collisions_reported > 0) out << ", " << s.collisions_reported << " reported to the server";
  out << "\n";
  out << "tracking     now mean " << format_fixed(s.tracking_mean_m * 100, 1) << " cm, max "
      << format_fixed(s.tracking_max_m * 100, 1) << " cm; max so far "
      << format_fixed(s.tracking_max_so_far_m * 100, 1) << " cm\n";
  out << "pedestrians  " << s.pedestrians << " on the server (" << s.obstacles << " obstacles)\n";
  out << usage_line(usage) << "\n";
  for (const std::string& line : context.log_lines) out << line << "\n";
  out << context.footer << "\n";
  return out.str();
}

std::string redraw(const std::string& board, int previous_lines) {
  std::string text;
  if (previous_lines > 0) text.append("\x1b[").append(std::to_string(previous_lines)).append("F");
  std::istringstream lines(board);
  for (std::string line; std::getline(lines, line);)
    text.append("\x1b[2K").append(line).append("\n");
  return text;
}

std::string progress_line(const std::string& tool, const LiveStatus& s) {
  std::ostringstream out;
  out << tool << ": " << clock_text(s.elapsed_s) << ": " << s.robots_seen << "/" << s.robots
      << " robots, " << s.goals_reached << " goals (" << format_fixed(s.goals_per_minute(), 1)
      << "/min), planner " << format_fixed(s.planner.achieved_rate_hz, 1) << " Hz, "
      << s.planner.deadline_misses << "/" << s.planner.replans << " misses, min distance "
      << distance_text(s.min_distance_m) << " (est.), tracking max "
      << format_fixed(s.tracking_max_m * 100, 1) << " cm\n";
  return out.str();
}

}  // namespace lf::launcher
