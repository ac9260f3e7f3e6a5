#!/usr/bin/env bash
# The LF paper's navigation study ("Navigation Performance", figure fig:navigation_performance)
# with lf-bench-fleet (bench/README.md, "Navigation study"): the real lf-server, lf-agent, lf-sim
# (real time) and lf-missiond on loopback, synchronous missions (the team's next goals when every
# robot has arrived), goals uniform in the horizontal disc of radius 2 m round the arena's centre
# at 1 m (lf-missiond --goal-disc 3,3,1,2), replanning at 5 Hz, at 10 Hz, and one-shot
# (lf-server --trigger one_shot: each goal set planned once and flown without replanning, the
# agents' safety filter still on). Rows:
#   a-c: 10 multirotors (examples/nav10.json) with four poles that move slowly (0.1 m/s, each on
#        a square of its own in the disc; examples/nav_obstacles4.json), 120 s each:
#        a one-shot, b 5 Hz (the paper's setting), c 10 Hz
#   d-f: 5 multirotors (examples/nav5.json), no obstacles, 60 s each: d one-shot, e 5 Hz, f 10 Hz
# Measured time at DURATION_SCALE=1: 3 x 120 + 3 x 60 = 540 s in 6 runs, and about 20 s more per
# run to start and stop it.
# Writes bench/results/navigation.{md,json} (every row: goals per minute, closest approaches,
# collisions, the tracking error distribution), navigation.svg (the tracking error distributions
# of a-c) and navigation_5.svg (of d-f); every run's full output stays in $WORK_DIR/<row>.
# Environment: BUILD_DIR (default build), BUILD_TYPE (Release), DURATION_SCALE (default 1; e.g.
# 0.1 for a quick try), SEED (default 1), WORK_DIR (default out/navigation-bench),
# LF_BENCH_DOMAIN (DDS domain, default 198), LF_BENCH_PORT (the server's TCP port, default 7798),
# RESULTS_DIR (default bench/results), RUNS (default "a b c d e f": the rows to do; the tables take
# the others from the reports an earlier run left in WORK_DIR).
# Extra arguments go to every run. Exit status 3 when a run failed (the others still run and are
# reported), 2 for a bad RUNS or SEED.
set -euo pipefail
cd "$(dirname "$0")/.."
build="${BUILD_DIR:-build}"
work="${WORK_DIR:-out/navigation-bench}"
scale="${DURATION_SCALE:-1}"
seed="${SEED:-1}"
all_rows="a b c d e f"
selected="${RUNS:-$all_rows}"
domain="${LF_BENCH_DOMAIN:-198}"
port="${LF_BENCH_PORT:-7798}"
results="${RESULTS_DIR:-bench/results}"
if [[ ! "$seed" =~ ^[0-9]+$ ]]; then
  echo "run_navigation_bench: SEED: expected 0, 1, 2, ..., got '$seed'" >&2
  exit 2
fi
script=run_navigation_bench
# shellcheck source=bench/fleet_bench_common.sh
source bench/fleet_bench_common.sh
check_rows
build_bench_fleet

status=0
ten=()   # --combine NAME=DIR of the 10-robot rows
five=()  # and of the 5-robot rows
extra=("$@")
# combined NAME: its report goes into the tables (d-f are the 5-robot rows).
combined() {
  if [[ "${1%%-*}" =~ ^[def]$ ]]; then
    five+=(--combine "$1=$work/$1")
  else
    ten+=(--combine "$1=$work/$1")
  fi
}

# run NAME SECONDS [lf-bench-fleet flags...]: one run, in $work/NAME.
run() {
  local name="$1" duration
  duration="$(seconds "$2")"
  shift 2
  if [[ " $selected " != *" ${name%%-*} "* ]]; then
    if [[ -f "$work/$name/report.json" ]]; then
      echo "run_navigation_bench: $name not in RUNS, its earlier report is used" >&2
      combined "$name"
    fi
    return 0
  fi
  echo "run_navigation_bench: $name ($duration s, seed $seed): $*" >&2
  if ! "$bench" --duration-s "$duration" --seed "$seed" --domain "$domain" --port "$port" \
    --out "$work/$name" --pedestrians 0 --mode sync --missiond-flag --goal-disc=3,3,1,2 \
    "$@" "${extra[@]}"; then
    echo "run_navigation_bench: $name failed (see $work/$name)" >&2
    status=3
  fi
  [[ -f "$work/$name/report.json" ]] && combined "$name"
  return 0
}

# The one-shot plan of a goal set is tried again at this rate until it is solved, each attempt
# with 90 % of the period (180 ms).
one_shot=(--rate-hz 5 --server-flag --trigger=one_shot)
moving=(--fleet examples/nav10.json --pedestrian-file examples/nav_obstacles4.json)
run a-nav10-obst4-one-shot 120 "${moving[@]}" "${one_shot[@]}"
run b-nav10-obst4-5hz 120 "${moving[@]}" --rate-hz 5
run c-nav10-obst4-10hz 120 "${moving[@]}" --rate-hz 10
run d-nav5-one-shot 60 --fleet examples/nav5.json "${one_shot[@]}"
run e-nav5-5hz 60 --fleet examples/nav5.json --rate-hz 5
run f-nav5-10hz 60 --fleet examples/nav5.json --rate-hz 10

mkdir -p "$results"
if [[ $((${#ten[@]} + ${#five[@]})) -gt 0 ]]; then
  "$bench" "${ten[@]}" "${five[@]}" --out-md "$results/navigation.md" \
    --out-json "$results/navigation.json"
fi
[[ ${#ten[@]} -gt 0 ]] && "$bench" "${ten[@]}" --out-tracking-svg "$results/navigation.svg"
[[ ${#five[@]} -gt 0 ]] && "$bench" "${five[@]}" --out-tracking-svg "$results/navigation_5.svg"
ls -l "$results"/navigation* >&2
exit "$status"
