#!/bin/sh
# One fuzzer for a fixed time (the tests of tests/fuzz/CMakeLists.txt; `make fuzz` sets FUZZ_SECONDS): new inputs are
# kept in CORPUS, a finding (crash, leak, undefined behaviour, an input over 10 s, over 2 GB) is written to
# ARTIFACTS and fails the run; the SEEDS folders are only read.
#   run.sh FUZZER SECONDS CORPUS ARTIFACTS SEEDS...
set -e
fuzzer=$1 seconds=${FUZZ_SECONDS:-$2} corpus=$3 artifacts=$4
shift 4
mkdir -p "$corpus" "$artifacts"
exec "$fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
  -artifact_prefix="$artifacts/$(basename "$fuzzer")-" "$corpus" "$@"
