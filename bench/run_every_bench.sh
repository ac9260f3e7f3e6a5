#!/usr/bin/env bash
# Regenerates every committed benchmark table at one clean commit, one benchmark after another on
# one build, so that every table in bench/results/ names the same commit (issue 28, item 8):
#   planner     bench/run_planner_bench.sh     planner.{md,json,svg}, planner_anytime.svg
#   loop        bench/run_loop_bench.sh        loop*.{md,json,svg}, loop_record_32.json
#   tracking    bench/run_tracking_bench.sh    tracking.{md,json,svg}
#   controller  lf-bench-controller            controller.md
#   api         lf-bench-api                   api.md
#   capacity    lf-bench-api --capacity        api_capacity.md
#   fleet       bench/run_fleet_bench.sh       fleet.{md,json}, fleet_*.svg
#   navigation  bench/run_navigation_bench.sh  navigation.{md,json}, navigation*.svg
#   loss        bench/run_loss_bench.sh        loss.{md,json}
#   hosts       bench/run_hosts_bench.sh       hosts.{md,json} (needs root: network namespaces)
#   web         bench/web_fps_bench.py         web.md (headless Chromium: scripts/setup.sh)
# Refuses a tree with uncommitted changes to tracked files outside bench/results (the tables would
# say "+dirty"); tables already written there are outputs, not code.
# Environment: ONLY (default every benchmark above, in that order: the ones to run),
# DURATION_SCALE (passed to the fleet and navigation benchmarks, default 1), SEEDS (the fleet
# benchmark's, default "1 2 3"). The machine should be otherwise idle: the planner's deadlines are
# wall-clock. Prints each benchmark's start, end, duration and exit status, and a summary; exits
# with the highest status of any benchmark (0 when every one met its targets).
set -euo pipefail
cd "$(dirname "$0")/.."
every="planner loop tracking controller api capacity fleet navigation loss hosts web"
only="${ONLY:-$every}"
for name in $only; do
  case " $every " in
    *" $name "*) ;;
    *) echo "ONLY: unknown benchmark '$name' (expected some of: $every)" >&2; exit 2 ;;
  esac
done
if [[ -n "$(git status --porcelain --untracked-files=no -- . ':(exclude)bench/results')" ]]; then
  echo "run_every_bench: the tree has uncommitted changes; commit them first so that every table" \
    "names one clean commit" >&2
  exit 2
fi
scripts/build.sh
mkdir -p bench/results
run_one() {
  case "$1" in
    planner) bash bench/run_planner_bench.sh ;;
    loop) bash bench/run_loop_bench.sh ;;
    tracking) bash bench/run_tracking_bench.sh ;;
    controller) ./build/bench/lf-bench-controller --out-md bench/results/controller.md ;;
    api) ./build/bench/lf-bench-api --duration-s 20 --out-md bench/results/api.md ;;
    capacity)
      ./build/bench/lf-bench-api --capacity --duration-s 10 --out-md bench/results/api_capacity.md ;;
    fleet) bash bench/run_fleet_bench.sh ;;
    navigation) bash bench/run_navigation_bench.sh ;;
    loss) bash bench/run_loss_bench.sh ;;
    hosts) bash bench/run_hosts_bench.sh ;;
    web) /usr/bin/python3 bench/web_fps_bench.py --out-md bench/results/web.md ;;
  esac
}
worst=0
summary=()
for name in $only; do
  start=$(date +%s)
  echo "run_every_bench: $name started at $(date -u +%H:%M:%S) UTC" >&2
  status=0
  run_one "$name" || status=$?
  seconds=$(( $(date +%s) - start ))
  echo "run_every_bench: $name ended with status $status after ${seconds} s" >&2
  summary+=("$(printf '%-11s status %d, %5d s' "$name" "$status" "$seconds")")
  if (( status > worst )); then worst=$status; fi
done
echo "run_every_bench: at $(git rev-parse --short HEAD):" >&2
printf '  %s\n' "${summary[@]}" >&2
exit "$worst"
