#!/usr/bin/env bash
# Benchmark of the distributed runtime (the runtime issue; not a timed test): in one run on this machine,
# (1) the DDS round trip between two processes with the run's runtime (the latency floor), (2) one vehicle,
# 150 s at 100 Hz, all services as processes: real-time factor and frame time, as a ratio to the floor times
# the hops of a frame, (3) eight vehicles in one world: real-time factor; (2) and (3) again under `--secure` (DDS
# Security, docs/security.md): the security cost per frame. Usage: tests/bench/distributed.sh BUILD
set -euo pipefail
build=${1:-build}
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

domain=$((200 + $$ % 20))
"$bin/landsim-dds-ping" pong $domain & pong=$!
ping=$("$bin/landsim-dds-ping" ping $domain 3000)
kill $pong; wait $pong 2>/dev/null || true
echo "$ping"
p50=$(echo "$ping" | awk '{print $3}')

# One vehicle, 150 s: the default approach, flown level on the holds so that it lasts the 150 s.
sed -e "s|aircraft: ../aircraft/|aircraft: $src/deploy/aircraft/|" \
    -e 's|flight_path: -3 deg|flight_path: 0 deg|' "$src/deploy/scenarios/default.yaml" > "$work/one.yaml"
printf 'autopilot: {altitude: 300 m, airspeed: 72 m/s, heading: 0 deg}\n' >> "$work/one.yaml"
wall=$(wall_of "$work/one.yaml" "$work/one")
frames=15000
hops=3  # plant -> atmosphere -> autopilot -> plant
awk -v w="$wall" -v f=$frames -v p="$p50" -v h=$hops 'BEGIN {
  ft = w / f * 1e6; floor = p / 2 * h;
  printf "one vehicle: 150 s in %.2f s wall: real-time factor %.1fx (goal >= 50x)\n", w, 150 / w;
  printf "frame time %.0f us; DDS floor %.0f us (one-way %.0f us x %d hops): ratio %.2f (goal <= 1.5)\n", ft, floor, p / 2, h, ft / floor }'
secure_cost "$wall" "$(wall_of "$work/one.yaml" "$work/one-secure" --secure "$work/certificates")" $frames "one vehicle"

# Eight vehicles in one world, 150 s.
python3 - "$src/deploy/scenarios/shared_world.yaml" "$work/eight.yaml" "$src" <<'PY'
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
open(sys.argv[2], "w").write(head + "vehicles:\n" + "".join(out) + "end:\n" + tail.replace("time: 60 s", "time: 150 s"))
PY
wall8=$(wall_of "$work/eight.yaml" "$work/eight")
awk -v w="$wall8" 'BEGIN { printf "eight vehicles: 150 s in %.2f s wall: real-time factor %.1fx (goal >= 10x)\n", w, 150 / w }'
secure_cost "$wall8" "$(wall_of "$work/eight.yaml" "$work/eight-secure" --secure "$work/certificates")" $frames "eight vehicles"
