// Provenance of a benchmark run: machine, UTC date, git commit and the exact command line, so a
// results file can be traced back to what produced it.
#pragma once

#include <string>

namespace lf::bench {

// CPU model from /proc/cpuinfo and the number of hardware threads, e.g. "Xeon ... (8 threads)".
std::string machine_description();
// Current time as ISO 8601 UTC, e.g. "2024-05-01T12:00:00Z".
std::string utc_timestamp();
// `git rev-parse --short HEAD` in source_dir, with "+dirty" when tracked files are modified;
// "unknown" when git or the repository is unavailable.
std::string git_commit(const std::string& source_dir);
// argv joined with single-quoting wherever the shell would need it, so it can be pasted back.
std::string shell_command(int argc, const char* const* argv);

}  // namespace lf::bench
