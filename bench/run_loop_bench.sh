#!/usr/bin/env bash
# Builds lf-bench-loop and runs the closed-loop targets (32 robots at 20 Hz, 64 at 10 Hz, 2000
# replans each) in every mode (full, no-reuse, no-refine) with the kinematic executor, writing
# bench/results/loop.{md,json,svg} and the executed trajectories of the first run (full, 32 at
# 20 Hz) to loop_record_32.json; then the same targets in full mode with the filtered executor
# (double integrators behind the agents' safety filter), writing loop_filtered.{md,json,svg}.
# Takes about 20 minutes. Extra arguments go to both runs, e.g. --cycles 200 for a quick look.
set -euo pipefail
cd "$(dirname "$0")/.."
if [[ ! -f build/CMakeCache.txt ]]; then
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-Release}" >/dev/null
fi
cmake --build build --target lf-bench-loop
mkdir -p bench/results
# Exit status 2 (a bug) or 3 (a target missed) comes after every output is written; the worse of
# the two runs' is passed on so that CI notices.
status=0
./build/bench/lf-bench-loop --n 32,64 --rate-hz 20,10 --cycles 2000 --mode all \
  --out-md bench/results/loop.md --out-json bench/results/loop.json \
  --out-svg bench/results/loop.svg --record bench/results/loop_record_32.json "$@" || status=$?
filtered_status=0
./build/bench/lf-bench-loop --n 32,64 --rate-hz 20,10 --cycles 2000 --mode full \
  --executor filtered --out-md bench/results/loop_filtered.md \
  --out-json bench/results/loop_filtered.json --out-svg bench/results/loop_filtered.svg "$@" ||
  filtered_status=$?
ls -l bench/results/loop.md bench/results/loop.json bench/results/loop.svg \
  bench/results/loop_record_32.json bench/results/loop_filtered.md \
  bench/results/loop_filtered.json bench/results/loop_filtered.svg >&2
exit "$(( status == 2 || filtered_status == 2 ? 2 : (status > filtered_status ? status : filtered_status) ))"
