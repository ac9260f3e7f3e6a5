#!/usr/bin/env bash
# The fleet load test of the issue, with lf-bench-fleet (bench/README.md): the real lf-server,
# lf-agent, lf-sim (real time) and lf-missiond on loopback.
#   a: 16 multirotors (examples/arena16.json), 4 pedestrians, async goals, 10 Hz, 600 s
#   b: 32 multirotors (a generated 6 x 6 x 2 m arena, 5 poles), 4 pedestrians, async, 5 Hz, 300 s
#   c, d: synchronous and asynchronous goals, 16 multirotors, no pedestrians, 10 Hz, 300 s each
#   e: as a, 300 s, with pedestrians who turn back at full speed at once (--pedestrian-accel 0;
#      people slow down to turn, at 1.5 m/s^2 in the other runs): the harder, older test
#   f: 8 ground robots (examples/planar8.json), 2 pedestrians, async, 10 Hz, 300 s
#   g: as b without pedestrians (the issue's "32 multirotors at 5 Hz" read without people)
# Writes bench/results/fleet.{md,json}, fleet_<run>.svg (tracking error and solve time over each
# run) and fleet_sync_async.svg (time waited against distance, c against d); every run's full
# output (report, recording, logs, database) stays in $WORK_DIR/<run>. About 40 minutes.
# Environment: BUILD_DIR (default build), BUILD_TYPE (Release), DURATION_SCALE (default 1; e.g.
# 0.1 for a quick try), WORK_DIR (default out/fleet-bench), LF_BENCH_DOMAIN (DDS domain, default
# 199), LF_BENCH_PORT (the server's TCP port, default 7799), RESULTS_DIR (default bench/results),
# RUNS (default "a b c d e f g": the runs to do; the table takes the others from the reports an
# earlier run left in WORK_DIR, e.g. RUNS="a b e f" after a change that only people see).
# Extra arguments go to every run.
# Exit status 3 when a run failed (the others still run and are reported).
set -euo pipefail
cd "$(dirname "$0")/.."
build="${BUILD_DIR:-build}"
work="${WORK_DIR:-out/fleet-bench}"
scale="${DURATION_SCALE:-1}"
domain="${LF_BENCH_DOMAIN:-199}"
port="${LF_BENCH_PORT:-7799}"
results="${RESULTS_DIR:-bench/results}"
if [[ ! -f "$build/CMakeCache.txt" ]]; then
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-Release}" >/dev/null
fi
cmake --build "$build" --parallel 2 --target lf-bench-fleet
bench="$build/bench/lf-bench-fleet"

# seconds S: S times DURATION_SCALE, rounded, at least 10.
seconds() {
  awk -v s="$1" -v k="$scale" 'BEGIN { d = int(s * k + 0.5); if (d < 10) d = 10; print d }'
}

status=0
runs=()
# run NAME SECONDS [lf-bench-fleet flags...]
run() {
  local name="$1" duration
  duration="$(seconds "$2")"
  shift 2
  if [[ " ${RUNS:-a b c d e f g} " != *" ${name%%-*} "* ]]; then
    if [[ -f "$work/$name/report.json" ]]; then
      echo "run_fleet_bench: $name not in RUNS, its earlier report is used" >&2
      runs+=(--combine "$name=$work/$name")
    fi
    return 0
  fi
  echo "run_fleet_bench: $name ($duration s): $*" >&2
  if "$bench" --duration-s "$duration" --domain "$domain" --port "$port" --out "$work/$name" \
    "$@" "${extra[@]}"; then
    runs+=(--combine "$name=$work/$name")
  else
    echo "run_fleet_bench: $name failed (see $work/$name)" >&2
    status=3
    [[ -f "$work/$name/report.json" ]] && runs+=(--combine "$name=$work/$name")
  fi
}

extra=("$@")
run a-16-peds4-async-10hz 600 --fleet examples/arena16.json --pedestrians 4 --mode async --rate-hz 10
run b-32-peds4-async-5hz 300 --robots 32 --pedestrians 4 --mode async --rate-hz 5
run c-16-sync-10hz 300 --fleet examples/arena16.json --pedestrians 0 --mode sync --rate-hz 10
run d-16-async-10hz 300 --fleet examples/arena16.json --pedestrians 0 --mode async --rate-hz 10
run e-16-peds4-instant-turns 300 --fleet examples/arena16.json --pedestrians 4 \
  --pedestrian-accel 0 --mode async --rate-hz 10
run f-planar8-peds2-async-10hz 300 --fleet examples/planar8.json --pedestrians 2 --mode async \
  --rate-hz 10
run g-32-async-5hz 300 --robots 32 --pedestrians 0 --mode async --rate-hz 5

mkdir -p "$results"
if [[ ${#runs[@]} -gt 0 ]]; then
  "$bench" "${runs[@]}" --out-md "$results/fleet.md" --out-json "$results/fleet.json"
fi
for name in a-16-peds4-async-10hz b-32-peds4-async-5hz c-16-sync-10hz d-16-async-10hz \
  e-16-peds4-instant-turns f-planar8-peds2-async-10hz g-32-async-5hz; do
  [[ -f "$work/$name/plot.svg" ]] && cp "$work/$name/plot.svg" "$results/fleet_${name%%-*}.svg"
done
# The plot needs the per-goal records of both runs' reports (fleet.json leaves them out).
if grep -qs '"missiond"' "$work/c-16-sync-10hz/report.json" &&
  grep -qs '"missiond"' "$work/d-16-async-10hz/report.json"; then
  "$bench" --combine "sync=$work/c-16-sync-10hz" --combine "async=$work/d-16-async-10hz" \
    --out-svg "$results/fleet_sync_async.svg"
fi
ls -l "$results"/fleet* >&2
exit "$status"
