// What the launcher shows while the fleet runs: a status board redrawn in place (--live) or a
// one-line progress report, both from the monitor's live numbers and the processes' usage.
#pragma once

#include <string>
#include <vector>

#include "launcher/fleet_monitor.hpp"
#include "launcher/fleet_proc_sampler.hpp"

namespace lf::launcher {

struct BoardContext {
  std::string mode;  // async | sync
  double rate_hz = 0;
  double duration_s = 0;               // 0: until Ctrl-C
  std::string footer;                  // the last line: what Ctrl-C does, where the logs are
  std::vector<std::string> log_lines;  // shown under the board (--logs), each without '\n'
};

// The board's lines, each ended by '\n'.
std::string status_board(const LiveStatus& status, const std::vector<ProcessUsage>& usage,
                         const BoardContext& context);
// The board again in place: the cursor moves up over the `previous_lines` drawn last time and
// each line is cleared before it is rewritten.
std::string redraw(const std::string& board, int previous_lines);
// One line (with '\n') for the progress report every ~10 s, "TOOL: 00:10: ...".
std::string progress_line(const std::string& tool, const LiveStatus& status);
// "02:31" or "1:02:31".
std::string clock_text(double seconds);

}  // namespace lf::launcher
