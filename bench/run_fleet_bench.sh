#!/usr/bin/env bash
# The fleet load test of the issue, with lf-bench-fleet (bench/README.md): the real lf-server,
# lf-agent, lf-sim (real time) and lf-missiond on loopback. Rows with people run once per seed of
# SEEDS (a row each, named ...-s<seed>); rows without people run once, with seed 1.
#   a: 16 multirotors (examples/arena16.json), 4 pedestrians, async goals, 10 Hz, 600 s
#   b: 32 multirotors (a generated 6 x 6 x 2 m arena, 5 poles; the seed draws it), 4 pedestrians,
#      async, 5 Hz, 300 s
#   c, d: synchronous and asynchronous goals, 16 multirotors, no pedestrians, 10 Hz, 300 s each
#   e: as a, 300 s, with pedestrians who turn back at full speed at once (--pedestrian-accel 0;
#      people slow down to turn, at 1.5 m/s^2 in the other runs): the harder, older test
#   f: 8 ground robots (examples/planar8.json), 2 pedestrians, async, 10 Hz, 300 s
#   g: as b without pedestrians (the issue's "32 multirotors at 5 Hz" read without people)
#   Faults (issue 26's safety filter under them), each as a for 300 s:
#   h: people faster than the robots (--pedestrian-speed 1.5; the robots fly at 1 m/s)
#   i: 50 ms motion-capture latency (--pose-latency-ms 50; lf-sim's default is 10)
#   j: cf05 loses motion capture for 2 s (--lose-tracking cf05:60:62, seconds since lf-sim
#      started, shortly before the window opens; the start is scaled with the duration)
#   k: 10 % of the pose samples lost, each on its own (--pose-loss 0.1)
#   l: the LF paper's real-robot setting: 15 multirotors (examples/arena15.json, arena16 without
#      cf16), 1 pedestrian, async, 10 Hz, 600 s
#   m: as f without pedestrians (ground robots' tracking without people, issue 27), 300 s
#   n: target following (the LF paper's ground-robot demonstration): 4 ground robots
#      (examples/follow4.json) in a circle of 1 m round a robot lf-sim drives on a figure-eight at
#      0.3 m/s (examples/follow4_target.json, reported to the server as a moving obstacle),
#      lf-missiond --mode follow --target leader, 10 Hz, the target predicted 1 s ahead
#      (--prediction-horizon 1: a robot driven at 0.3 m/s, not a person) and new plans taking
#      over 0.2 s after the deadline (--commit-ahead 0.2, not the planar 0.5), 300 s; its follow table
#      (slot error after 10 s of settling, radius error, closest approach to the target) goes into
#      fleet.md too
# Measured time at DURATION_SCALE=1 with the default 3 seeds: 3 x (600 + 300 x 7 + 600) s for the
# 9 rows with people plus 5 x 300 s without: 11400 s = 3 h 10 min in 32 runs, and a few minutes
# more to start and stop them. One seed: 4800 s = 1 h 20 min in 14 runs.
# Writes bench/results/fleet.{md,json} (every row), fleet_<row>.svg (tracking error and solve time
# over the first seed's run; fleet_<row>_s<seed>.svg for the other seeds) and fleet_sync_async.svg
# (time waited against distance, c against d); every run's full output (report, recording, logs,
# database) stays in $WORK_DIR/<run>.
# Environment: BUILD_DIR (default build), BUILD_TYPE (Release), DURATION_SCALE (default 1; e.g.
# 0.1 for a quick try), SEEDS (default "1 2 3"), WORK_DIR (default out/fleet-bench),
# LF_BENCH_DOMAIN (DDS domain, default 199), LF_BENCH_PORT (the server's TCP port, default 7799),
# RESULTS_DIR (default bench/results), RUNS (default every row, "a b c d e f g h i j k l m n": the
# rows to do; the table takes the others from the reports an earlier run left in WORK_DIR, e.g.
# RUNS="h i" after a change that only the faults see).
# Extra arguments go to every run (not --seed: SEEDS gives it).
# Exit status 3 when a run failed (the others still run and are reported), 2 for a bad SEEDS or
# RUNS.
set -euo pipefail
cd "$(dirname "$0")/.."
build="${BUILD_DIR:-build}"
work="${WORK_DIR:-out/fleet-bench}"
scale="${DURATION_SCALE:-1}"
seeds="${SEEDS:-1 2 3}"
all_rows="a b c d e f g h i j k l m n"
selected="${RUNS:-$all_rows}"
domain="${LF_BENCH_DOMAIN:-199}"
port="${LF_BENCH_PORT:-7799}"
results="${RESULTS_DIR:-bench/results}"
for seed in $seeds; do
  if [[ ! "$seed" =~ ^[0-9]+$ ]]; then
    echo "run_fleet_bench: SEEDS: expected seeds 0, 1, 2, ..., got '$seed'" >&2
    exit 2
  fi
done
[[ -n "${seeds// /}" ]] || { echo "run_fleet_bench: SEEDS: no seed given" >&2; exit 2; }
script=run_fleet_bench
# shellcheck source=bench/fleet_bench_common.sh
source bench/fleet_bench_common.sh
check_rows
build_bench_fleet

status=0
runs=()   # --combine NAME=DIR for the table
plots=()  # NAME=FILE: the plot of a run, and the results file it goes to
# run NAME SEED PLOT SECONDS [lf-bench-fleet flags...]: one run, in $work/NAME.
run() {
  local name="$1" seed="$2" plot="$3" duration
  duration="$(seconds "$4")"
  shift 4
  if [[ " $selected " != *" ${name%%-*} "* ]]; then
    if [[ -f "$work/$name/report.json" ]]; then
      echo "run_fleet_bench: $name not in RUNS, its earlier report is used" >&2
      runs+=(--combine "$name=$work/$name")
      plots+=("$name=$plot")
    fi
    return 0
  fi
  echo "run_fleet_bench: $name ($duration s, seed $seed): $*" >&2
  if "$bench" --duration-s "$duration" --seed "$seed" --domain "$domain" --port "$port" \
    --out "$work/$name" "$@" "${extra[@]}"; then
    runs+=(--combine "$name=$work/$name")
  else
    echo "run_fleet_bench: $name failed (see $work/$name)" >&2
    status=3
    [[ -f "$work/$name/report.json" ]] && runs+=(--combine "$name=$work/$name")
  fi
  plots+=("$name=$plot")
}

# once NAME SECONDS [flags...]: a row without people, seed 1.
once() {
  local name="$1"
  shift
  run "$name" 1 "fleet_${name%%-*}.svg" "$@"
}

# over_seeds NAME SECONDS [flags...]: a row with people, a run per seed, NAME-s<seed>.
over_seeds() {
  local name="$1" first=1 plot
  shift
  for seed in $seeds; do
    plot="fleet_${name%%-*}.svg"
    [[ $first == 1 ]] || plot="fleet_${name%%-*}_s$seed.svg"
    first=0
    run "$name-s$seed" "$seed" "$plot" "$@"
  done
}

extra=("$@")
# j's outage: 60 s after lf-sim starts at scale 1, scaled like the durations (so at least 10 s:
# inside a short run's window too), for 2 s whatever the scale (the agents' 0.5 s pose timeout
# does not scale).
outage_from="$(seconds 60)"
outage="cf05:$outage_from:$((outage_from + 2))"
arena16=(--fleet examples/arena16.json --pedestrians 4 --mode async --rate-hz 10)
over_seeds a-16-peds4-async-10hz 600 "${arena16[@]}"
over_seeds b-32-peds4-async-5hz 300 --robots 32 --pedestrians 4 --mode async --rate-hz 5
once c-16-sync-10hz 300 --fleet examples/arena16.json --pedestrians 0 --mode sync --rate-hz 10
once d-16-async-10hz 300 --fleet examples/arena16.json --pedestrians 0 --mode async --rate-hz 10
over_seeds e-16-peds4-instant-turns 300 "${arena16[@]}" --pedestrian-accel 0
over_seeds f-planar8-peds2-async-10hz 300 --fleet examples/planar8.json --pedestrians 2 \
  --mode async --rate-hz 10
once g-32-async-5hz 300 --robots 32 --pedestrians 0 --mode async --rate-hz 5
over_seeds h-16-peds4-fast-people 300 "${arena16[@]}" --pedestrian-speed 1.5
over_seeds i-16-peds4-latency50ms 300 "${arena16[@]}" --pose-latency-ms 50
over_seeds j-16-peds4-cf05-lost2s 300 "${arena16[@]}" --lose-tracking "$outage"
over_seeds k-16-peds4-pose-loss10 300 "${arena16[@]}" --pose-loss 0.1
over_seeds l-15-peds1-async-10hz 600 --fleet examples/arena15.json --pedestrians 1 --mode async \
  --rate-hz 10
once m-planar8-async-10hz 300 --fleet examples/planar8.json --pedestrians 0 --mode async --rate-hz 10
once n-follow4-10hz 300 --fleet examples/follow4.json --pedestrians 0 \
  --pedestrian-file examples/follow4_target.json --mode follow --target leader --rate-hz 10 \
  --commit-ahead 0.2 --server-flag --prediction-horizon=1

mkdir -p "$results"
if [[ ${#runs[@]} -gt 0 ]]; then
  "$bench" "${runs[@]}" --out-md "$results/fleet.md" --out-json "$results/fleet.json"
fi
for entry in "${plots[@]}"; do
  name="${entry%%=*}"
  [[ -f "$work/$name/plot.svg" ]] && cp "$work/$name/plot.svg" "$results/${entry#*=}"
done
# The plot needs the per-goal records of both runs' reports (fleet.json leaves them out).
if grep -qs '"missiond"' "$work/c-16-sync-10hz/report.json" &&
  grep -qs '"missiond"' "$work/d-16-async-10hz/report.json"; then
  "$bench" --combine "sync=$work/c-16-sync-10hz" --combine "async=$work/d-16-async-10hz" \
    --out-svg "$results/fleet_sync_async.svg"
fi
ls -l "$results"/fleet* >&2
exit "$status"
