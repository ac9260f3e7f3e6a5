#!/usr/bin/env bash
# The main job: set up, build, then plan the shipped 16-multirotor arena and print a summary.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
mkdir -p out
build/planner/lf-plan examples/arena16.json --summary -o out/arena16-solution.json \
  --svg out/arena16.svg
echo "solution: out/arena16-solution.json   picture: out/arena16.svg"
