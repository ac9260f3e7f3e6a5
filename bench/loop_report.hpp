// The closed-loop benchmark's outputs as text: the Markdown report (targets, tables, the
// comparison of modes, problems) and the JSON results with every cycle of every run.
#pragma once

#include <string>
#include <vector>

#include "bench/loop_run.hpp"
#include "bench/loop_summary.hpp"

namespace lf::bench {

// Where and how a set of runs was produced.
struct Provenance {
  std::string machine, date, commit, command;
  // /proc/loadavg's 1-minute figure before and after the runs: the deadlines are wall-clock, so
  // other work on the machine shows up as misses.
  std::string load_before, load_after;
};

// Targets, timing and execution tables, goals per minute by mode, then problems, loudly.
std::string loop_markdown_report(const std::vector<LoopRun>& runs,
                                 const std::vector<LoopSummary>& summaries);
// The report under a heading with the provenance line and the settings.
std::string loop_markdown_document(const Provenance& provenance, const std::string& report,
                                   const std::vector<LoopRun>& runs);
std::string loop_results_json(const Provenance& provenance, const std::vector<LoopRun>& runs,
                              const std::vector<LoopSummary>& summaries);
// Lines naming every bug (invalid plan) and target shortfall; empty when there is none.
std::string loop_problem_report(const std::vector<LoopRun>& runs,
                                const std::vector<LoopSummary>& summaries);

}  // namespace lf::bench
