#!/usr/bin/env bash
# The demo: set up, build, then fly the shipped 16-multirotor arena in real time with a person
# walking through it and lifelong asynchronous goals, under a live status board. Ctrl-C ends it
# with a summary; the mission history stays in out/demo.db (the summary prints the lfctl command
# that reads it). Extra arguments go to lf-bench-fleet (e.g. --duration-s 120).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
mkdir -p out
exec build/bench/lf-bench-fleet --fleet examples/arena16.json --pedestrians 1 --mode async \
  --duration-s 0 --live --db out/demo.db --out out/demo "$@"
