#!/usr/bin/env bash
# Set up, build and run every test (unit and integration) with CTest; then the API, storage,
# server and DDS tests again under ASan+UBSan and the server's concurrency tests under TSan
# (scripts/sanitize.sh --ci), and each fuzz target for 60 s (scripts/fuzz.sh). LF_TEST_QUICK=1
# stops after the first part. Each part's time is printed at the end.
set -euo pipefail
cd "$(dirname "$0")/.."
times=()
# part NAME COMMAND...: runs it and records how long it took.
part() {
  local name="$1" start=$SECONDS
  shift
  "$@"
  times+=("$name $((SECONDS - start)) s")
}
part setup scripts/setup.sh
part build scripts/build.sh
part tests ctest --test-dir build --output-on-failure -j"$(nproc)"
if [[ "${LF_TEST_QUICK:-}" != 1 ]]; then
  part sanitizers scripts/sanitize.sh all --ci
  part fuzzing scripts/fuzz.sh --seconds 60
fi
printf 'test: %s\n' "${times[@]}"
