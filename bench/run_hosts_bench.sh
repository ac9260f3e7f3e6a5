#!/usr/bin/env bash
# The fleet across hosts (issue 29, item 5): lf-bench-hosts over ROBOTS and SEEDS on a LAN of
# network namespaces, then the participant limit; writes bench/results/hosts.{md,json} (or
# NAME.{md,json} for RESULTS_NAME). Needs root.
# Environment: BUILD_DIR (default build), ROBOTS (default 16,64,128), SEEDS (default 1,2,3),
# WINDOW_S (default 20), MONITOR_S (default 10), LIMITS (default 9,20), WORK_DIR (default
# out/bench-hosts), RESULTS_DIR (default bench/results), RESULTS_NAME (default hosts).
set -euo pipefail
cd "$(dirname "$0")/.."
build="${BUILD_DIR:-build}"
results="${RESULTS_DIR:-bench/results}"
name="${RESULTS_NAME:-hosts}"
[[ "$name" =~ ^[A-Za-z0-9_-]+$ ]] ||
  { echo "run_hosts_bench: RESULTS_NAME: expected letters, digits, - and _, got '$name'" >&2; exit 2; }
if [[ ! -f "$build/CMakeCache.txt" ]]; then
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-Release}" >/dev/null
fi
cmake --build "$build" --parallel 2 --target lf-bench-hosts
mkdir -p "$results"
"$build/bench/lf-bench-hosts" --robots "${ROBOTS:-16,64,128}" --seeds "${SEEDS:-1,2,3}" \
  --window-s "${WINDOW_S:-20}" --monitor-s "${MONITOR_S:-10}" \
  --participant-limits "${LIMITS:-9,20}" --out "${WORK_DIR:-out/bench-hosts}" \
  --out-md "$results/$name.md" --out-json "$results/$name.json"
