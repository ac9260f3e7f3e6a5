#!/usr/bin/env bash
# Builds the fleet tools and measures tracking over DDS: lf-plan solves examples/arena16.json (16
# multirotors) and examples/planar8.json (8 ground robots); lf-sim (lock-step, 1 mm pose noise),
# one lf-agent for the fleet and lf-play-plan fly each solution as separate processes on loopback.
# A third run repeats arena16 with wind, gusts and a 5 % heavier fleet; two more fly arena16 and
# planar8 without the agents' safety filter (--no-safety-filter). Writes
# bench/results/tracking.{md,svg,json}. Takes a few seconds after the build.
# Environment: BUILD_DIR (default build), BUILD_TYPE (Release), LF_BENCH_DOMAIN (first DDS domain
# id, default 195; one per run). Exit status 3 when a target is missed (outputs still written).
set -euo pipefail
cd "$(dirname "$0")/.."
build="${BUILD_DIR:-build}"
if [[ ! -f "$build/CMakeCache.txt" ]]; then
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-Release}" >/dev/null
fi
cmake --build "$build" --parallel 2 \
  --target lf-plan lf-sim lf-agent lf-play-plan lf-bench-tracking
plan="$build/planner/lf-plan"
sim="$build/sim_fleet/tools/lf-sim"
agent="$build/control_agents/tools/lf-agent"
player="$build/sim_fleet/tools/lf-play-plan"
report="$build/bench/lf-bench-tracking"

work="$(mktemp -d)"
helpers=()
cleanup() {
  for pid in "${helpers[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT

domain="${LF_BENCH_DOMAIN:-195}"
cases=()
agent_flags=()  # extra lf-agent flags of the next cases

# run_case NAME INSTANCE [lf-sim flags...]: plans (once per instance), then flies the plan.
run_case() {
  local name="$1" instance="$2"
  shift 2
  local base
  base="$(basename "$instance" .json)"
  local solution="$work/$base-solution.json"
  [[ -f "$solution" ]] || "$plan" "$instance" -o "$solution" >/dev/null
  "$agent" --fleet "$instance" --domain "$domain" --lockstep --quiet ${agent_flags[@]+"${agent_flags[@]}"} &
  local agent_pid=$!
  "$player" "$instance" "$solution" --domain "$domain" --lockstep --quiet &
  local player_pid=$!
  helpers=("$agent_pid" "$player_pid")
  timeout 300 "$sim" "$instance" --domain "$domain" --lockstep --wait-for-plans \
    --pose-noise-m 0.001 --end-after-plans-s 2 --duration-s 600 --record-period-ms 50 \
    --summary-out "$work/$name-summary.json" --record "$work/$name-record.json" --quiet \
    "$@" >/dev/null
  kill -TERM "$agent_pid" "$player_pid"
  wait "$agent_pid" "$player_pid"
  helpers=()
  cases+=(--case "$name=$instance,$solution,$work/$name-summary.json,$work/$name-record.json")
  domain=$((domain + 1))
}

run_case arena16 examples/arena16.json
run_case planar8 examples/planar8.json
run_case arena16-wind examples/arena16.json --wind 0.3,0,0 --gust-std 0.3 --mass-mismatch 0.05
# The same plans without the agents' safety filter: what the controllers alone make of them.
agent_flags=(--no-safety-filter)
run_case arena16-unfiltered examples/arena16.json
run_case planar8-unfiltered examples/planar8.json
agent_flags=()

mkdir -p bench/results
status=0
"$report" "${cases[@]}" --command "bench/run_tracking_bench.sh${*:+ $*}" \
  --out-md bench/results/tracking.md --out-svg bench/results/tracking.svg \
  --out-json bench/results/tracking.json || status=$?
ls -l bench/results/tracking.md bench/results/tracking.svg bench/results/tracking.json >&2
exit "$status"
