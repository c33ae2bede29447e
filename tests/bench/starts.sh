#!/usr/bin/env bash
# Start-up without a hang (issue 12, docs/runtime.md "Start, readiness, shutdown"): N consecutive distributed starts of
# shared_world.yaml (its five services and four vehicles, ended after 0.5 s), each within 90 s; prints every failure
# and the count. Usage: tests/bench/starts.sh BUILD [N=200]
set -uo pipefail
build=${1:-build}
n=${2:-200}
src=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sed -e "s|aircraft: ../aircraft/|aircraft: $src/deploy/aircraft/|" -e 's|  time: 60 s|  time: 0.5 s|' \
  "$src/deploy/scenarios/shared_world.yaml" > "$work/start.yaml"
failed=0
start=$(date +%s.%N)
for i in $(seq 1 "$n"); do
  rm -rf "$work/run"
  if ! timeout -k 5 90 "$build/bin/landsim" run "$work/start.yaml" --out "$work/run" --quiet > "$work/out.txt" 2>&1; then
    failed=$((failed + 1))
    echo "start $i failed (exit $?):"; sed 's/^/  /' "$work/out.txt" | tail -5
    for log in "$work"/run/*.log; do echo "  $(basename "$log"): $(tail -1 "$log")"; done
  fi
  [ $((i % 20)) -eq 0 ] && echo "$i starts, $failed failed"
done
awk -v n="$n" -v f="$failed" -v s="$start" -v e="$(date +%s.%N)" \
  'BEGIN { printf "%d of %d starts of shared_world.yaml finished (%d failed), %.2f s a start\n", n - f, n, f, (e - s) / n }'
[ "$failed" -eq 0 ]
