#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz with clang-16 (build-fuzz/), seeds each corpus from
# the docs' examples (scripts/fuzz_seeds.py), and runs every target (or those named) for a while.
#   scripts/fuzz.sh [--seconds S] [--jobs J] [--out-md FILE] [TARGET...]
# S: seconds per target (60); J: targets at once (the cores). A crash, a leak, undefined
# behaviour, a broken promise (tests/fuzz/fuzz_check.hpp) or a hang (10 s) fails the run; the
# input is kept in build-fuzz/fuzz/TARGET/ and its log printed. --out-md writes the table.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=60
jobs="$(nproc)"
out_md=""
targets=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --seconds) seconds="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --out-md) out_md="$2"; shift 2 ;;
    -h|--help) sed -n 2,7p "$0"; exit 0 ;;
    -*) echo "fuzz.sh: unknown flag $1 (see --help)" >&2; exit 2 ;;
    *) targets+=("$1"); shift ;;
  esac
done
[[ "$seconds" =~ ^[1-9][0-9]*$ ]] || { echo "fuzz.sh: --seconds: expected a whole number > 0, got '$seconds'" >&2; exit 2; }
[[ "$jobs" =~ ^[1-9][0-9]*$ ]] || { echo "fuzz.sh: --jobs: expected a whole number > 0, got '$jobs'" >&2; exit 2; }
all=(api_lines token_file instance_file fleet_file pedestrian_file wire_plan octomap_file)
[[ ${#targets[@]} -eq 0 ]] && targets=("${all[@]}")
for t in "${targets[@]}"; do
  [[ " ${all[*]} " == *" $t "* ]] || { echo "fuzz.sh: unknown target '$t' (one of: ${all[*]})" >&2; exit 2; }
done

command -v clang++-16 >/dev/null || { echo "fuzz.sh: clang++-16 is missing (scripts/setup.sh installs it)" >&2; exit 2; }
CC=clang-16 CXX=clang++-16 cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DLF_FUZZ=ON -DBUILD_TESTING=OFF >/dev/null
echo "fuzz: building build-fuzz"
cmake --build build-fuzz -j"$(nproc)" --target lf_fuzz_targets
python3 scripts/fuzz_seeds.py build-fuzz/fuzz/seeds >/dev/null

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"

# run TARGET: fuzzes it for $seconds into build-fuzz/fuzz/TARGET/ (corpus/, crash-*, log).
run() {
  local t="$1" dir="build-fuzz/fuzz/$1" max_len=4096
  [[ "$t" == wire_plan ]] && max_len=131072   # up to PLAN_MAX_WAYPOINTS waypoints
  [[ "$t" == octomap_file ]] && max_len=65536
  mkdir -p "$dir/corpus"
  rm -f "$dir"/crash-* "$dir"/leak-* "$dir"/timeout-* "$dir"/oom-*
  local TIMEFORMAT="%U %S"  # the CPU it had: targets at once share the cores
  { time "build-fuzz/tests/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=10 \
      -rss_limit_mb=2048 -max_len="$max_len" -print_final_stats=1 -artifact_prefix="$dir/" \
      "$dir/corpus" "build-fuzz/fuzz/seeds/$t" >"$dir/log" 2>&1 || true; } 2>"$dir/cpu"
}

echo "fuzz: ${#targets[@]} targets, ${seconds} s each, ${jobs} at once"
running=0
for t in "${targets[@]}"; do
  run "$t" &
  running=$((running + 1))
  if [[ $running -ge $jobs ]]; then wait -n; running=$((running - 1)); fi
done
wait

# One row per target from its final stats; the run fails on any kept input.
status=0
rows=()
for t in "${targets[@]}"; do
  dir="build-fuzz/fuzz/$t"
  stat() { grep -m1 "^stat::$1:" "$dir/log" | awk '{print $2}'; }
  done_line="$(grep -E '^#[0-9]+[[:space:]]+(DONE|pulse|NEW|REDUCE)' "$dir/log" | tail -1)"
  cov="$(sed -nE 's/.* cov: ([0-9]+).*/\1/p' <<<"$done_line")"
  ft="$(sed -nE 's/.* ft: ([0-9]+).*/\1/p' <<<"$done_line")"
  corpus="$(find "$dir/corpus" -type f | wc -l)"
  found="$(find "$dir" -maxdepth 1 -name 'crash-*' -o -maxdepth 1 -name 'leak-*' \
            -o -maxdepth 1 -name 'timeout-*' -o -maxdepth 1 -name 'oom-*' | wc -l)"
  execs="$(stat number_of_executed_units)"
  cpu="$(awk '{printf "%.0f", $1 + $2}' "$dir/cpu")"
  rows+=("| $t | $seconds | $cpu | ${execs:-0} | $(stat average_exec_per_sec) | ${cov:-?} | ${ft:-?} | $corpus | $found |")
  echo "fuzz: $t: ${execs:-0} executions, coverage ${cov:-?} edges, ${ft:-?} features, corpus $corpus, $found found"
  if [[ "$found" -gt 0 || -z "$execs" ]]; then
    status=1
    echo "fuzz: $t failed; its log ($dir/log) ends:" >&2
    tail -n 40 "$dir/log" >&2
  fi
done

if [[ -n "$out_md" ]]; then
  {
    echo "# Fuzzing: each target for ${seconds} s"
    echo
    echo "\`scripts/fuzz.sh --seconds $seconds --jobs $jobs --out-md $out_md\`, commit" \
         "$(git rev-parse --short HEAD)$(git diff --quiet HEAD -- . ':!bench/results' || echo ' (modified)'), $(date -u +%Y-%m-%d)," \
         "$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //') ($(nproc) cores), clang-16 libFuzzer with ASan and UBSan." \
         "CPU s: the CPU time the target had (targets at once share the cores). Coverage: edges (cov) and features (ft) libFuzzer reached; corpus: inputs kept; found: crashes, leaks, hangs and broken promises."
    echo
    echo "| target | seconds | CPU s | executions | executions/s | coverage (edges) | features | corpus | found |"
    echo "|---|---|---|---|---|---|---|---|---|"
    printf '%s\n' "${rows[@]}"
  } >"$out_md"
  echo "fuzz: wrote $out_md"
fi
exit $status
