// What lf-bench-fleet shows while it runs: a status board redrawn in place (--live) or a
// one-line progress report, both from the monitor's live numbers and the processes' usage.
#pragma once

#include <string>
#include <vector>

#include "bench/fleet_monitor.hpp"
#include "bench/fleet_proc_sampler.hpp"

namespace lf::bench {

struct BoardContext {
  std::string mode;  // async | sync
  double rate_hz = 0;
  double duration_s = 0;  // 0: until Ctrl-C
  std::string out_dir;
};

// The board's lines, each ended by '\n'.
std::string status_board(const LiveStatus& status, const std::vector<ProcessUsage>& usage,
                         const BoardContext& context);
// The board again in place: the cursor moves up over the `previous_lines` drawn last time and
// each line is cleared before it is rewritten.
std::string redraw(const std::string& board, int previous_lines);
// One line (with '\n') for the progress report every ~10 s.
std::string progress_line(const LiveStatus& status);
// "02:31" or "1:02:31".
std::string clock_text(double seconds);

}  // namespace lf::bench
