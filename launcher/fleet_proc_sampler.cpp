// CPU and memory of the fleet's processes from /proc: utime + stime of /proc/PID/stat as a share
// of one core between samples, and VmRSS of /proc/PID/status; mean and max per process.
#include "launcher/fleet_proc_sampler.hpp"

#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <sstream>

namespace lf::launcher {
namespace {

std::optional<std::string> read_proc(pid_t pid, const char* file) {
  std::ifstream stream(std::string("/proc/").append(std::to_string(pid)).append("/").append(file));
  if (!stream) return std::nullopt;
  std::ostringstream text;
  text << stream.rdbuf();
  return text.str();
}

}  // namespace

ProcSampler::ProcSampler() {
  const long ticks = sysconf(_SC_CLK_TCK);
  if (ticks > 0) ticks_per_s_ = static_cast<double>(ticks);
}

void ProcSampler::add(const std::string& name, pid_t pid) {
  Tracked tracked;
  tracked.usage.name = name;
  tracked.usage.pid = pid;
  tracked_.push_back(tracked);
}

void ProcSampler::sample(double wall_s) {
  for (Tracked& process : tracked_) {
    const auto stat = read_proc(process.usage.pid, "stat");
    const auto status = read_proc(process.usage.pid, "status");
    if (!stat || !status) continue;
    const auto ticks = parse_cpu_ticks(*stat);
    const auto rss_kb = parse_vm_rss_kb(*status);
    if (!ticks || !rss_kb) continue;  // a zombie has no VmRSS
    if (process.last_ticks) {
      const double cpu =
          cpu_percent(*process.last_ticks, *ticks, ticks_per_s_, wall_s - process.last_wall_s);
      process.cpu_sum += cpu;
      process.usage.cpu_max_percent = std::max(process.usage.cpu_max_percent, cpu);
      process.usage.cpu_now_percent = cpu;
      ++process.usage.samples;
    }
    process.last_ticks = ticks;
    process.last_wall_s = wall_s;
    const double rss_mb = static_cast<double>(*rss_kb) / 1024.0;
    process.rss_sum_mb += rss_mb;
    process.usage.rss_max_mb = std::max(process.usage.rss_max_mb, rss_mb);
    process.usage.rss_now_mb = rss_mb;
    ++process.rss_samples;
  }
}

std::vector<ProcessUsage> ProcSampler::usage() const {
  std::vector<ProcessUsage> result;
  for (const Tracked& process : tracked_) {
    ProcessUsage usage = process.usage;
    if (usage.samples > 0) usage.cpu_mean_percent = process.cpu_sum / usage.samples;
    if (process.rss_samples > 0) usage.rss_mean_mb = process.rss_sum_mb / process.rss_samples;
    result.push_back(usage);
  }
  return result;
}

}  // namespace lf::launcher
