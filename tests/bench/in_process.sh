#!/usr/bin/env bash
# The in-process benchmark (issue 14, docs/performance.md "In one process"): the whole command
# `landsim run deploy/scenarios/turbulence.yaml --in-process` — 150 s of level flight at 100 Hz in moderate Dryden
# turbulence with a 10 kt crosswind, its default output (a CSV row a frame) — against JSBSim's 737 on the same flight
# (../shared/bench/jsbsim, its README), the two timed in turn in the same run: the machine is shared and noisy, so
# the figure is the ratio of the medians. JSBSim is a yardstick, never a dependency: without it the benchmark times
# landsim alone and says so. Usage: tests/bench/in_process.sh BUILD [ROUNDS=7] [JSBSIM_DIR]
set -euo pipefail
build=${1:-build}
rounds=${2:-7}
src=$(cd "$(dirname "$0")/../.." && pwd)
jsbsim=${3:-$src/../shared/bench/jsbsim}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

seconds() {  # wall seconds of the command "$@", its output dropped (bash's clock: no process of its own)
  local s=$EPOCHREALTIME
  "$@" > /dev/null 2>&1
  local e=$EPOCHREALTIME
  awk -v s="$s" -v e="$e" 'BEGIN { printf "%.4f\n", e - s }'
}
median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2) }'; }

have_jsbsim=0
[ -x "$jsbsim/JSBSim" ] && [ -f "$jsbsim/scripts/737_turb150.xml" ] && have_jsbsim=1
for _ in $(seq "$rounds"); do
  seconds "$build/bin/landsim" run "$src/deploy/scenarios/turbulence.yaml" --in-process --out "$work/run" --force \
    --quiet >> "$work/landsim.txt"
  if [ $have_jsbsim = 1 ]; then
    (cd "$jsbsim" && seconds ./JSBSim --script=scripts/737_turb150.xml --root=.) >> "$work/jsbsim.txt"
  fi
done
# The run's output must be the complete one: a row a frame, 15001 frames and the header.
rows=$(wc -l < "$work/run/vehicle_1.csv")
[ "$rows" -eq 15002 ] || { echo "in_process.sh: vehicle_1.csv has $rows lines, not 15002" >&2; exit 1; }
ours=$(median < "$work/landsim.txt")
echo "landsim run turbulence.yaml --in-process: median $ours s of $rounds ($(du -h "$work/run/vehicle_1.csv" | cut -f1) of CSV)"
if [ $have_jsbsim = 1 ]; then
  theirs=$(median < "$work/jsbsim.txt")
  awk -v o="$ours" -v t="$theirs" -v n="$rounds" 'BEGIN {
    printf "JSBSim 737_turb150.xml: median %s s of %d\n", t, n
    printf "JSBSim / landsim: %.2f (goal >= 3)\n", t / o }'
else
  echo "JSBSim not found at $jsbsim (../shared/bench/jsbsim): landsim timed alone, no ratio"
fi
