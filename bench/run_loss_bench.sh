#!/usr/bin/env bash
# Goals per minute with and without sample loss (issue 29, fault b): the fleet benchmark's row d
# (16 multirotors of examples/arena16.json, no people, asynchronous goals, 10 Hz) with every DDS
# participant dropping LOSS_PER_MILLE of the packets it sends (Cyclone DDS's
# Internal/Test/XmitLossiness, through CYCLONEDDS_URI: this kernel has no netem), against the same
# run without loss; each seed of SEEDS runs both, one after the other, on loopback.
# Writes bench/results/loss.{md,json}; every run's output stays in $WORK_DIR/<run>.
# Environment: BUILD_DIR (default build), SEEDS (default "1 2 3"), DURATION (seconds, default 60),
# LOSS_PER_MILLE (default 100, 10 %), WORK_DIR (default out/loss-bench), LF_BENCH_DOMAIN (default
# 189), LF_BENCH_PORT (default 7789), RESULTS_DIR (default bench/results).
set -euo pipefail
cd "$(dirname "$0")/.."
build="${BUILD_DIR:-build}"
seeds="${SEEDS:-1 2 3}"
duration="${DURATION:-60}"
loss="${LOSS_PER_MILLE:-100}"
work="${WORK_DIR:-out/loss-bench}"
domain="${LF_BENCH_DOMAIN:-189}"
port="${LF_BENCH_PORT:-7789}"
results="${RESULTS_DIR:-bench/results}"
[[ "$loss" =~ ^[0-9]+$ && "$loss" -le 1000 ]] ||
  { echo "run_loss_bench: LOSS_PER_MILLE: expected 0 to 1000, got '$loss'" >&2; exit 2; }
[[ "$duration" =~ ^[1-9][0-9]*$ ]] ||
  { echo "run_loss_bench: DURATION: expected whole seconds, got '$duration'" >&2; exit 2; }
for seed in $seeds; do
  [[ "$seed" =~ ^[0-9]+$ ]] || { echo "run_loss_bench: SEEDS: expected numbers, got '$seed'" >&2; exit 2; }
done
cmake --build "$build" --parallel 2 --target lf-bench-fleet
bench="$build/bench/lf-bench-fleet"
# The loopback network every LF process uses by default (fleet_api/domain_config.hpp), with loss.
lossy="<CycloneDDS><Domain id=\"any\"><General><Interfaces><NetworkInterface name=\"lo\"/>\
</Interfaces><AllowMulticast>false</AllowMulticast></General><Discovery>\
<ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>20</MaxAutoParticipantIndex>\
<Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery><Internal><Test>\
<XmitLossiness>$loss</XmitLossiness></Test></Internal></Domain></CycloneDDS>"
runs=()
status=0
for seed in $seeds; do
  for kind in none lossy; do
    name="d-16-async-10hz-$kind-s$seed"
    echo "run_loss_bench: $name ($duration s)" >&2
    environment=()
    [[ "$kind" == lossy ]] && environment=(env "CYCLONEDDS_URI=$lossy")
    if "${environment[@]}" "$bench" --fleet examples/arena16.json --pedestrians 0 --mode async \
      --rate-hz 10 --duration-s "$duration" --seed "$seed" --domain "$domain" --port "$port" \
      --out "$work/$name" --quiet; then
      runs+=(--combine "$name=$work/$name")
    else
      echo "run_loss_bench: $name failed (see $work/$name)" >&2
      status=3
    fi
  done
done
mkdir -p "$results"
"$bench" "${runs[@]}" --out-md "$results/loss.md" --out-json "$results/loss.json"
exit "$status"
