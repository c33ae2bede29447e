#!/usr/bin/env bash
# How the cost of a shared world grows with its vehicles (issue 37, docs/performance.md "Many vehicles"; not a timed
# test): shared_world.yaml's four variants copied to 1, 8, 16, 64 and 256 vehicles (tests/integration/many_vehicles.py),
# each world flown distributed and in process in turn in the same run (the machine is shared and noisy: ratios). For
# each: the real-time factor from the first grant (distributed) and of the whole command (in process), the frame's
# wall time, each process's CPU per vehicle-frame and wake-ups per frame, and the distributed frame as a ratio to the
# in-process one. The goals: 64 vehicles >= 15x and 256 >= 4x real time distributed; the distributed frame with 64
# vehicles at most 2x the in-process frame plus the one-vehicle distributed frame.
# Usage: tests/bench/many_vehicles.sh BUILD [SECONDS=60] [COUNTS="1 8 16 64 256"] [CSV] — CSV: the table, for
# docs/tools/plot_many_vehicles.py.
set -euo pipefail
build=${1:-build}
seconds=${2:-60}
counts=${3:-"1 8 16 64 256"}
csv=${4:-}
bin=$build/bin
src=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# `landsim run FILE --out DIR ARGS…`, quiet; its wall time is summary.json's (from the first grant when distributed,
# the flight when in process).
fly() {
  local file=$1 out=$2
  shift 2
  "$bin/landsim" run "$file" --out "$out" --quiet "$@" > "$out.txt" 2>&1 || { cat "$out.txt"; exit 1; }
}

frames=$(awk -v s="$seconds" 'BEGIN { print s * 100 }')
echo "vehicles,distributed_wall_s,in_process_wall_s,distributed_rtf,in_process_rtf,distributed_frame_us,in_process_frame_us,ratio,cpu_us_per_vehicle_frame,wakeups_per_frame" > "$work/table.csv"
for n in $counts; do
  /usr/bin/python3 "$src/tests/integration/many_vehicles.py" "$src" "$n" "$seconds" "$work/world_$n.yaml"
  fly "$work/world_$n.yaml" "$work/distributed_$n"
  fly "$work/world_$n.yaml" "$work/in_process_$n" --in-process
  /usr/bin/python3 - "$work/distributed_$n/summary.json" "$work/in_process_$n/summary.json" "$n" "$frames" "$seconds" >> "$work/table.csv" <<'PY'
import json, sys
summary, in_process, n, frames, seconds = sys.argv[1], sys.argv[2], int(sys.argv[3]), float(sys.argv[4]), float(sys.argv[5])
distributed = json.load(open(summary))
processes = distributed["processes"]
dist, inproc = distributed["wall_time_s"], json.load(open(in_process))["wall_time_s"]
cpu = ";".join(f"{name} {p['cpu_s'] / (frames * n) * 1e6:.1f}" for name, p in processes.items())
wake = ";".join(f"{name} {p['voluntary_switches'] / frames:.1f}" for name, p in processes.items())
print(f"{n},{dist:.3f},{inproc:.3f},{seconds / dist:.1f},{seconds / inproc:.1f},{dist / frames * 1e6:.0f},"
      f"{inproc / frames * 1e6:.0f},{dist / inproc:.2f},{cpu},{wake}")
PY
  tail -1 "$work/table.csv" | awk -F, '{
    printf "%4d vehicles: distributed %6.2f s wall, %6.1fx real time, %6d us a frame; in process %6.2f s, %6.1fx, %6d us; ratio %.2f\n", $1, $2, $4, $6, $3, $5, $7, $8
    gsub(";", ", ", $9); gsub(";", ", ", $10)
    printf "      CPU per vehicle-frame (us): %s\n      wake-ups per frame: %s\n", $9, $10 }'
done
[ -n "$csv" ] && cp "$work/table.csv" "$csv"

# The goals, from the table (the counts measured).
awk -F, 'NR > 1 { d[$1] = $6; i[$1] = $7; rtf[$1] = $4 } END {
  if (64 in rtf) printf "64 vehicles distributed: %.1fx real time (goal >= 15x)\n", rtf[64]
  if (256 in rtf) printf "256 vehicles distributed: %.1fx real time (goal >= 4x)\n", rtf[256]
  if ((64 in d) && (1 in d))
    printf "the 64-vehicle distributed frame %d us against 2 x %d us in process + %d us one vehicle distributed = %d us: %s\n",
           d[64], i[64], d[1], 2 * i[64] + d[1], d[64] <= 2 * i[64] + d[1] ? "within" : "beyond" }' "$work/table.csv"
