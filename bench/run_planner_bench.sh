#!/usr/bin/env bash
# Builds lf-bench-planner and runs the full stress test, writing the tables, plots and raw records
# into bench/results/. Extra arguments go to the benchmark, e.g. --large-limit-ms 10000.
set -euo pipefail
cd "$(dirname "$0")/.."
if [[ ! -f build/CMakeCache.txt ]]; then
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-Release}" >/dev/null
fi
cmake --build build --target lf-bench-planner
mkdir -p bench/results
# The benchmark exits 2 when it finds invalid solutions; the outputs are written first, and the
# status is passed on so that CI notices.
./build/bench/lf-bench-planner --suite all \
  --out-md bench/results/planner.md \
  --out-svg bench/results/planner.svg \
  --out-anytime-svg bench/results/planner_anytime.svg \
  --out-json bench/results/planner.json "$@"
