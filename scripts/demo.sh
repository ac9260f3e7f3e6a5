#!/usr/bin/env bash
# The demo: set up, build, then fly the shipped 16-multirotor arena in real time with a person
# walking through it and lifelong asynchronous goals, under a live status board. Ctrl-C stops the
# fleet in order with a summary; the mission history stays in out/demo.db (the summary prints the
# lfctl command that reads it) and the processes' logs in out/demo/. The live web view is at
# http://127.0.0.1:${LF_WEB_PORT:-8080}/ (docs/web.md). Extra arguments go to lf-fleet (e.g.
# --duration-s 120, --logs).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
mkdir -p out
web="127.0.0.1:${LF_WEB_PORT:-8080}"
echo "demo: the live web view is at http://$web/ (open it in a browser)"
exec build/launcher/lf-fleet --fleet examples/arena16.json --pedestrians 1 --mode async \
  --duration-s 0 --live --db out/demo.db --out out/demo --server-flag="--http=$web" "$@"
