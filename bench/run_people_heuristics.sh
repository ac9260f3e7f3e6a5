#!/usr/bin/env bash
# Issue 26, item 6: does each of lf-server's people heuristics still help now that every agent
# runs the safety filter? Runs lf-bench-fleet for each setting of SETTINGS on each seed of SEEDS,
# the settings in turn within a seed, on one build, and writes a table of the medians and totals
# per setting (bench/results/people_heuristics.md) beside every run's report in WORK_DIR.
#   ROW multirotor: examples/arena16.json, 4 pedestrians, async, 10 Hz
#   ROW ground: examples/planar8.json, 2 pedestrians, async, 10 Hz
# A setting is NAME=FLAGS, the flags lf-server flags separated by spaces ("defaults=" for none).
# Environment: ROW (default multirotor), SEEDS (default "1 2 3 4 5 6 7 8"), DURATION_S (default
# 120), SETTINGS (default: defaults and every heuristic off for the row), BUILD_DIR (build),
# WORK_DIR (out/people-heuristics), RESULTS (bench/results/people_heuristics_<row>.md),
# LF_BENCH_DOMAIN (198), LF_BENCH_PORT (7798).
# Time: seeds x settings x (DURATION_S + about 20 s); the defaults take 8 x 2 x 140 s = 37 min.
set -euo pipefail
cd "$(dirname "$0")/.."
build="${BUILD_DIR:-build}"
row="${ROW:-multirotor}"
seeds="${SEEDS:-1 2 3 4 5 6 7 8}"
duration="${DURATION_S:-120}"
work="${WORK_DIR:-out/people-heuristics}"
results="${RESULTS:-bench/results/people_heuristics_$row.md}"
domain="${LF_BENCH_DOMAIN:-198}"
port="${LF_BENCH_PORT:-7798}"
case "$row" in
  multirotor)
    row_flags=(--fleet examples/arena16.json --pedestrians 4 --mode async --rate-hz 10)
    none="--turn-back-seconds 0 --walk-back-from-sides off --refuges off"
    ;;
  ground)
    row_flags=(--fleet examples/planar8.json --pedestrians 2 --mode async --rate-hz 10)
    none="--step-aside off --turn-back-seconds 0 --walk-back-from-sides off --refuges off"
    ;;
  *)
    echo "run_people_heuristics: ROW: expected multirotor or ground, got '$row'" >&2
    exit 2
    ;;
esac
settings=()
if [[ -n "${SETTINGS:-}" ]]; then
  IFS=';' read -r -a settings <<<"$SETTINGS"
else
  settings=("defaults=" "none=$none")
fi
for seed in $seeds; do
  [[ "$seed" =~ ^[0-9]+$ ]] || { echo "run_people_heuristics: SEEDS: bad seed '$seed'" >&2; exit 2; }
done
for setting in "${settings[@]}"; do
  [[ "$setting" == *=* ]] || { echo "run_people_heuristics: SETTINGS: '$setting' is not NAME=FLAGS" >&2; exit 2; }
done
bench="$build/bench/lf-bench-fleet"
[[ -x "$bench" ]] || { echo "run_people_heuristics: $bench: not built (scripts/build.sh)" >&2; exit 2; }

status=0
for seed in $seeds; do
  for setting in "${settings[@]}"; do
    name="${setting%%=*}"
    read -r -a flags <<<"${setting#*=}"
    server_flags=()
    for ((i = 0; i + 1 < ${#flags[@]}; i += 2)); do
      server_flags+=(--server-flag "${flags[i]}=${flags[i + 1]}")
    done
    out="$work/$row-$name-s$seed"
    echo "run_people_heuristics: $row $name seed $seed ($duration s): ${flags[*]:-}" >&2
    "$bench" --quiet --duration-s "$duration" --seed "$seed" --domain "$domain" --port "$port" \
      --out "$out" "${row_flags[@]}" "${server_flags[@]}" || status=3
  done
done

mkdir -p "$(dirname "$results")"
python3 - "$work" "$row" "$duration" "$results" "$seeds" "${settings[@]}" <<'EOF'
import json, os, statistics, subprocess, sys
work, row, duration, results, seeds = sys.argv[1:6]
settings = sys.argv[6:]
seeds = seeds.split()
commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
lines = [f"# People heuristics with the safety filter on: {row}", "",
         f"`ROW={row} bash bench/run_people_heuristics.sh`: {len(seeds)} seeds ({' '.join(seeds)}), "
         f"{duration} s each, the settings in turn within each seed, at {commit} on "
         f"{os.uname().nodename}, {subprocess.run(['date', '-u', '+%Y-%m-%d'], capture_output=True, text=True).stdout.strip()}.", "",
         "| setting | lf-server flags | goals/min (median, per seed) | robot-robot + robot-static collisions | contacts | at fault | breaches | smallest person gap (m, median) |",
         "|---|---|---|---:|---:|---:|---:|---:|"]
for setting in settings:
    name, flags = setting.split("=", 1)
    rates, hard, contacts, fault, breaches, gaps = [], 0, 0, 0, 0, []
    for seed in seeds:
        path = os.path.join(work, f"{row}-{name}-s{seed}", "report.json")
        if not os.path.exists(path):
            continue
        r = json.load(open(path))
        k = r["safety"]["collisions_by_kind"]
        rates.append(r["goals"]["per_minute"])
        hard += k.get("robot_robot_collisions", 0) + k.get("robot_obstacle_collisions", 0)
        contacts += k.get("robot_moving_contacts", 0)
        fault += k.get("robot_moving_at_fault_contacts", 0)
        breaches += sum(k.get(b, 0) for b in ("robot_robot_breaches", "robot_obstacle_breaches", "robot_moving_breaches"))
        gaps.append(r["safety"]["min_pedestrian_gap_m"])
    if not rates:
        continue
    per_seed = ", ".join(f"{x:.1f}" for x in rates)
    lines.append(f"| {name} | `{flags or '(none)'}` | {statistics.median(rates):.1f} ({per_seed}) | {hard} | {contacts} | {fault} | {breaches} | {statistics.median(gaps):.3f} |")
lines += ["", "Contacts: a robot's centre within r of a person's surface; at fault: the robot approached at",
          "more than 0.1 m/s at the contact's onset. Breaches: envelope breaches of every kind."]
open(results, "w").write("\n".join(lines) + "\n")
print("\n".join(lines))
EOF
exit $status
