// CPU and memory of the fleet's processes from /proc: utime + stime of /proc/PID/stat as a share
// of one core between samples, and VmRSS of /proc/PID/status; mean and max per process.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "launcher/fleet_proc_stat.hpp"

namespace lf::launcher {

struct ProcessUsage {
  std::string name;
  pid_t pid = 0;
  int samples = 0;  // CPU samples (an interval each); memory has one more
  double cpu_mean_percent = 0;
  double cpu_max_percent = 0;
  double rss_mean_mb = 0;
  double rss_max_mb = 0;
  double cpu_now_percent = 0;  // the latest interval
  double rss_now_mb = 0;       // the latest reading
};

class ProcSampler {
 public:
  ProcSampler();  // reads the clock tick rate
  void add(const std::string& name, pid_t pid);
  // Reads every process once at `wall_s` (seconds on any monotonic clock); a process that has
  // exited is skipped.
  void sample(double wall_s);
  std::vector<ProcessUsage> usage() const;

 private:
  struct Tracked {
    ProcessUsage usage;
    std::optional<std::uint64_t> last_ticks;
    double last_wall_s = 0;
    double cpu_sum = 0;
    double rss_sum_mb = 0;
    int rss_samples = 0;
  };
  double ticks_per_s_ = 100;
  std::vector<Tracked> tracked_;
};

}  // namespace lf::launcher
