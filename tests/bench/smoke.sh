#!/usr/bin/env bash
# Every command of `make bench` (and the benchmarks beside it) run short, so that none can rot (issue 14): the
# test Bench.EveryBenchmarkCommandRuns of make test. It asserts that each command finishes and prints its figures;
# it asserts no timing (the figures of a short run on a loaded machine mean nothing).
# Usage: tests/bench/smoke.sh BUILD
set -euo pipefail
build=${1:-build}
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

step() {  # step NAME PATTERN COMMAND…: runs COMMAND, fails unless it exits 0 and its output matches PATTERN
  local name=$1 pattern=$2
  shift 2
  echo "== $name: $*"
  # timeout runs the step in a process group of its own and stops all of it: nothing is left behind, also when
  # ctest kills this script.
  if ! timeout -k 10 300 "$@" > "$work/out.txt" 2>&1; then
    cat "$work/out.txt"
    echo "$name failed (exit status above)" >&2
    exit 1
  fi
  cat "$work/out.txt"
  grep -Eq "$pattern" "$work/out.txt" || { echo "$name printed no line matching '$pattern'" >&2; exit 1; }
}
short=(--benchmark_min_time=0.001)
step bench_plant 'BM_WindAtVehicle' "$build/tests/bench/bench_plant" "${short[@]}"
step bench_guidance 'BM_MinTimeProgram' "$build/tests/bench/bench_guidance" "${short[@]}"
step bench_optim 'BM_CaptureGradient' "$build/tests/bench/bench_optim" "${short[@]}" --benchmark_filter=BM_CaptureGradient
step bench_trajopt 'round trip' "$build/tests/bench/bench_trajopt" 20
step distributed.sh 'make demo: .* real-time factor' "$here/distributed.sh" "$build" 2
step in_process.sh 'landsim run turbulence.yaml --in-process: median' "$here/in_process.sh" "$build" 1
step campaign.sh 'per-landing cost' "$here/campaign.sh" "$build" 4 2
step starts.sh '2 of 2 starts' "$here/starts.sh" "$build" 2
step many_vehicles.sh "64 vehicles distributed: .* real time" "$here/many_vehicles.sh" "$build" 1 "1 64"
step hosts.sh 'over three hosts|not measured' "$here/hosts.sh" "$build" 2
