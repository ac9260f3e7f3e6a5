#!/usr/bin/env bash
# Builds LF with AddressSanitizer plus UndefinedBehaviorSanitizer (build-asan/), and separately
# with ThreadSanitizer (build-tsan/), and runs tests under each; any finding fails the run.
#   scripts/sanitize.sh [asan|tsan|all] [--ci]
# Without --ci: every test (ctest). With --ci (scripts/test.sh, so CI): the API, storage, server
# and DDS tests under ASan+UBSan, the server's concurrency tests under TSan (the lists below).
set -euo pipefail
cd "$(dirname "$0")/.."
which="${1:-all}"
ci=""
[[ "${2:-}" == "--ci" || "${1:-}" == "--ci" ]] && ci=1
[[ "$which" == "--ci" ]] && which=all

# What CI runs of each (test executables, tests/NAME.cpp); the full runs take every test.
asan_ci=(api_access_test api_docs_test api_line_splitter_test api_parse_test api_reply_test
         storage_batch_writer_test storage_crash_test storage_goals_test storage_history_reader_test
         storage_history_test storage_restore_test storage_schema_test storage_telemetry_test
         storage_validation_test server_api_test server_api_integration_test
         server_cli_integration_test server_fleet_model_test server_heartbeat_integration_test
         server_heartbeat_obstacles_test server_history_server_test server_plan_json_test
         server_plan_parts_test server_planning_loop_test server_static_files_test
         server_token_attempts_test dds_conversion_test dds_fork_test dds_network_config_test
         dds_pubsub_test dds_security_integration_test dds_write_batching_test)
tsan_ci=(server_api_test server_planning_loop_test server_heartbeat_obstacles_test
         server_token_attempts_test server_history_server_test storage_batch_writer_test
         worker_pool_test)

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:halt_on_error=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$PWD/scripts/tsan.supp"

# build DIR SANITIZERS TARGET...: configures and builds, at -O1 with line tables: what the
# sanitizers' authors advise, and half the compile time of -O2 -g. In CI, UBSan leaves out its
# vptr check (dynamic types of polymorphic objects, which LF barely has): a third of the compile.
build() {
  local dir="$1" sanitizers="$2" extra=""
  shift 2
  [[ -n "$ci" && "$sanitizers" == *undefined* ]] && extra="-fno-sanitize=vptr"
  [[ "$sanitizers" == thread ]] && extra="-Wno-tsan"  # GCC: Asio's fences, which TSan ignores
  cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLF_SANITIZE="$sanitizers" \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG $extra" \
    -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" >/dev/null
  echo "sanitize: building $dir ($sanitizers)"
  cmake --build "$dir" -j"$(nproc)" ${1:+--target "$@"}
}

# run DIR [EXECUTABLE...]: the tests of those executables (every test without), with CTest in
# parallel as CI runs them; a finding fails the test that makes it.
run() {
  local dir="$1"
  shift
  local labels=()
  if [[ $# -gt 0 ]]; then
    local joined
    joined="$(IFS='|'; echo "$*")"
    labels=(-L "^(${joined})\$")
  fi
  echo "sanitize: testing $dir${1:+ ($# executables)}"
  ctest --test-dir "$dir" --output-on-failure -j"$(nproc)" "${labels[@]}"
}

status=0
if [[ "$which" == asan || "$which" == all ]]; then
  if [[ -n "$ci" ]]; then
    build build-asan address,undefined "${asan_ci[@]}" && run build-asan "${asan_ci[@]}" || status=1
  else
    build build-asan address,undefined && run build-asan || status=1
  fi
fi
if [[ "$which" == tsan || "$which" == all ]]; then
  if [[ -n "$ci" ]]; then
    build build-tsan thread "${tsan_ci[@]}" && run build-tsan "${tsan_ci[@]}" || status=1
  else
    build build-tsan thread && run build-tsan || status=1
  fi
fi
exit $status
