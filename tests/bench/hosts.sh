#!/usr/bin/env bash
# Benchmark of a run over hosts (issue 15, docs/deployment.md; not a timed test): three test hosts of
# tests/integration/test-network as in deploy/deployments/three_hosts.yaml — the plant on host 1, the atmosphere on
# host 2, the autopilot and the recorder with the orchestrator on host 3, so that each of a frame's three hops crosses
# the veths — in one run on this machine: (1) the DDS round trip between hosts 1 and 3 with their hosts' profiles (the
# floor), (2) one vehicle, 150 s at 100 Hz: real-time factor and frame time, as a ratio to the floor times the hops.
# Usage: tests/bench/hosts.sh BUILD [SECONDS=150] — a shorter flight (the test of make test) only keeps it running.
set -euo pipefail
build=$(realpath "${1:-build}")
seconds=${2:-150}
bin=$build/bin
src=$(cd "$(dirname "$0")/../.." && pwd)
network=$src/tests/integration/test-network
deployment=$src/deploy/deployments/three_hosts.yaml
if [ "$(id -u)" != 0 ] || ! command -v fast-discovery-server > /dev/null; then
  echo "hosts.sh: needs root (network namespaces) and fast-discovery-server (deploy/install-deps): not measured"
  exit 0
fi
work=$(mktemp -d)
name=lb$(($$ % 1000000))
"$network" up "$name" 3 --owner $$ 2> /dev/null
trap '"$network" down "$name"; rm -rf "$work"' EXIT
on() { local i=$1; shift; ip netns exec "$name-$i" "$@"; }

# (1) The floor: a ping from host 3 to a pong on host 1, through the primary discovery server on host 2.
for h in plant_host crew_host; do "$bin/landsim" host "$deployment" --host $h --profile > "$work/$h.xml"; done
on 2 "$bin/landsim" host "$deployment" --host world_host --logs "$work/servers" > "$work/world.txt" 2>&1 &
sleep 1
LANDSIM_DDS_PROFILE=$work/plant_host.xml on 1 "$bin/landsim-dds-ping" pong 0 > "$work/pong.txt" 2>&1 &
ping=$(LANDSIM_DDS_PROFILE=$work/crew_host.xml on 3 "$bin/landsim-dds-ping" ping 0 3000)
kill %2 %1 2> /dev/null || true
wait 2> /dev/null || true
echo "between hosts 1 and 3: $ping"
p50=$(echo "$ping" | awk '{print $3}')

# (2) One vehicle, as in distributed.sh: the default approach flown level on the holds, so that it lasts.
sed -e "s|aircraft: ../aircraft/|aircraft: $src/deploy/aircraft/|" -e "s|time: 150 s|time: $seconds s|" \
    -e 's|flight_path: -3 deg|flight_path: 0 deg|' "$src/deploy/scenarios/default.yaml" > "$work/one.yaml"
printf 'autopilot: {altitude: 300 m, airspeed: 72 m/s, heading: 0 deg}\n' >> "$work/one.yaml"
for i in 1 2; do
  host=$([ $i = 1 ] && echo plant_host || echo world_host)
  on $i "$bin/landsim" host "$deployment" --host $host --scenario "$work/one.yaml" --out "$work/run" \
    > "$work/host-$i.txt" 2>&1 &
done
line=$(on 3 "$bin/landsim" run "$work/one.yaml" --deployment "$deployment" --out "$work/run" --quiet | grep "s wall")
wait
wall=$(echo "$line" | sed -nE 's/.* ([0-9.]+) s wall.*/\1/p')
frames=$((seconds * 100))
awk -v w="$wall" -v f=$frames -v p="$p50" -v t="$seconds" 'BEGIN {
  ft = w / f * 1e6; floor = p / 2 * 3;
  printf "one vehicle over three hosts: %d s in %.2f s wall: real-time factor %.1fx\n", t, w, t / w;
  printf "frame time %.0f us; floor %.0f us (one-way %.0f us x 3 hops between hosts): ratio %.2f\n", ft, floor, p / 2, ft / floor }'
