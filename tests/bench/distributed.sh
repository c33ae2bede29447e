#!/usr/bin/env bash
# Benchmark of the distributed runtime (issues 11, 14; not a timed test): in one run on this machine,
# (1) the DDS round trip between two processes with the run's runtime (the latency floor), (2) one vehicle,
# 150 s at 100 Hz, all services as processes: real-time factor and frame time, as a ratio to the floor times
# the hops of a frame, and each process's CPU time and wake-ups per frame (summary.json "processes"), (3) eight
# vehicles in one world: real-time factor, (4) `make demo`'s scenario: real-time factor; (2) and (3) again under
# `--secure` (DDS Security, docs/security.md): the security cost per frame.
# Usage: tests/bench/distributed.sh BUILD [SECONDS=150] — a shorter flight (the test of make test) only keeps it running.
set -euo pipefail
build=${1:-build}
seconds=${2:-150}
bin=$build/bin
src=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d)
trap 'kill $pong 2>/dev/null || true; rm -rf "$work"' EXIT

# The wall time of `landsim run FILE --out DIR ARGS…` (its line "… (distributed, …, 1.23 s wall, …").
wall_of() {
  local file=$1 out=$2
  shift 2
  "$bin/landsim" run "$file" --out "$out" --quiet "$@" | sed -nE 's/.* ([0-9.]+) s wall.*/\1/p'
}
LANDSIM=$bin/landsim "$src/deploy/make-certificates" "$work/certificates" > /dev/null
# The secure run's wall time against the plain one's: seconds, ratio and extra time per frame.
secure_cost() {
  awk -v w="$1" -v s="$2" -v f="$3" -v what="$4" 'BEGIN {
    printf "%s under --secure: %.2f s wall against %.2f s: ratio %.2f, %+.0f us per frame\n", what, s, w, s / w, (s - w) / f * 1e6 }'
}

# The ping's domain: a free one, held by the lock the orchestrators take (docs/runtime.md "Start, readiness, shutdown").
for d in $(seq $((200 + $$ % 20)) 229) $(seq 200 229); do
  exec 9> "/tmp/landsim-domain-$d.lock"
  if flock -n 9; then domain=$d; break; fi
  exec 9>&-
done
[ -n "${domain:-}" ] || { echo "distributed.sh: no free DDS domain in 200…229" >&2; exit 1; }
"$bin/landsim-dds-ping" pong $domain & pong=$!
ping=$("$bin/landsim-dds-ping" ping $domain 3000)
kill $pong; wait $pong 2>/dev/null || true
echo "$ping"
p50=$(echo "$ping" | awk '{print $3}')

# Per process of the run in DIR: CPU µs and voluntary context switches (its waits for data) per frame of FRAMES.
per_frame() {
  /usr/bin/python3 - "$1/summary.json" "$2" <<'PY'
import json, sys
processes = json.load(open(sys.argv[1]))["processes"]
frames = float(sys.argv[2])
cells = [f"{name} {p['cpu_s'] / frames * 1e6:.0f} us {p['voluntary_switches'] / frames:.1f} wake-ups"
         for name, p in processes.items()]
total = sum(p["cpu_s"] for p in processes.values()) / frames * 1e6
print("  per frame, CPU and wake-ups (start-up included): " + ", ".join(cells) + f"; all {total:.0f} us")
PY
}

# One vehicle, 150 s: the default approach, flown level on the holds so that it lasts the 150 s.
sed -e "s|aircraft: ../aircraft/|aircraft: $src/deploy/aircraft/|" -e "s|time: 150 s|time: $seconds s|" \
    -e 's|flight_path: -3 deg|flight_path: 0 deg|' "$src/deploy/scenarios/default.yaml" > "$work/one.yaml"
printf 'autopilot: {altitude: 300 m, airspeed: 72 m/s, heading: 0 deg}\n' >> "$work/one.yaml"
wall=$(wall_of "$work/one.yaml" "$work/one")
frames=$((seconds * 100))
hops=3  # plant -> atmosphere -> autopilot -> plant
awk -v w="$wall" -v f=$frames -v p="$p50" -v h=$hops 'BEGIN {
  ft = w / f * 1e6; floor = p / 2 * h;
  printf "one vehicle: %d s in %.2f s wall: real-time factor %.1fx (goal >= 50x)\n", f / 100, w, f / 100 / w;
  printf "frame time %.0f us; DDS floor %.0f us (one-way %.0f us x %d hops): ratio %.2f (goal <= 1.5)\n", ft, floor, p / 2, h, ft / floor }'
per_frame "$work/one" $frames
secure_cost "$wall" "$(wall_of "$work/one.yaml" "$work/one-secure" --secure "$work/certificates")" $frames "one vehicle"

# Eight vehicles in one world, 150 s.
/usr/bin/python3 - "$src/deploy/scenarios/shared_world.yaml" "$work/eight.yaml" "$src" "$seconds" <<'PY'
import sys
text = open(sys.argv[1]).read().replace("aircraft: ../aircraft/", "aircraft: " + sys.argv[3] + "/deploy/aircraft/")
head, rest = text.split("vehicles:\n", 1)
body, tail = rest.split("end:\n", 1)
entries = ["  - " + e for e in body.split("  - ")[1:]]
out = []
for copy in range(2):
    for e in entries:
        e = e.replace("name: ", f"name: {copy + 1}/", 1)
        e = e.replace("x: -5", f"x: -{5 + 2 * copy}", 1)
        out.append(e)
open(sys.argv[2], "w").write(head + "vehicles:\n" + "".join(out) + "end:\n" + tail.replace("time: 60 s", f"time: {sys.argv[4]} s"))
PY
wall8=$(wall_of "$work/eight.yaml" "$work/eight")
awk -v w="$wall8" -v t="$seconds" 'BEGIN { printf "eight vehicles: %d s in %.2f s wall: real-time factor %.1fx (goal >= 20x)\n", t, w, t / w }'
per_frame "$work/eight" $frames
secure_cost "$wall8" "$(wall_of "$work/eight.yaml" "$work/eight-secure" --secure "$work/certificates")" $frames "eight vehicles"

# `make demo`: its scenario, whole (four vehicles to touchdown, two desired trajectories solved by trajopt first).
sed -e "s|aircraft: ../aircraft/|aircraft: $src/deploy/aircraft/|" "$src/deploy/scenarios/demo.yaml" > "$work/demo.yaml"
[ "$seconds" -lt 150 ] && sed -i "s|end: {time: 300 s|end: {time: $seconds s|" "$work/demo.yaml"
begin=$EPOCHREALTIME
wall_demo=$(wall_of "$work/demo.yaml" "$work/demo")
whole=$(awk -v s="$begin" -v e="$EPOCHREALTIME" 'BEGIN { print e - s }')
sim_demo=$(/usr/bin/python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["sim_time_s"])' "$work/demo/summary.json")
awk -v w="$wall_demo" -v c="$whole" -v t="$sim_demo" 'BEGIN {
  printf "make demo: %.1f s flown; the whole command %.2f s: real-time factor %.1fx (goal >= 20x)\n", t, c, t / c
  printf "  of which start-up (services ready, desired trajectories solved) %.2f s; from the first grant %.2f s: %.1fx\n", c - w, w, t / w }'
