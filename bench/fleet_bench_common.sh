# Shared by the scripts that run lf-bench-fleet row by row (run_fleet_bench.sh,
# run_navigation_bench.sh); sourced, not run. Expects `build`, `scale`, `all_rows` and `selected`
# to be set, and `script` to name the caller in its error lines.

# Exits 2 naming RUNS when a selected row is not one of all_rows.
check_rows() {
  local row
  for row in $selected; do
    if [[ " $all_rows " != *" $row "* ]]; then
      echo "$script: RUNS: unknown row '$row' (the rows are $all_rows)" >&2
      exit 2
    fi
  done
}

# Configures the build when it has never been, builds lf-bench-fleet and sets `bench` to it.
build_bench_fleet() {
  if [[ ! -f "$build/CMakeCache.txt" ]]; then
    cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-Release}" >/dev/null
  fi
  cmake --build "$build" --parallel 2 --target lf-bench-fleet
  bench="$build/bench/lf-bench-fleet"
}

# seconds S: S times DURATION_SCALE, rounded, at least 10.
seconds() {
  awk -v s="$1" -v k="$scale" 'BEGIN { d = int(s * k + 0.5); if (d < 10) d = 10; print d }'
}
