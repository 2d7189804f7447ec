#!/usr/bin/env bash
# The workbench's throughput: the 1,000-run Latin-hypercube sweep of bench/sweeps/lhs_nine_1000.yaml
# (a 60 s latched scenario over the nine boom parameters) on one and on two local Dask workers,
# wall time from the command's start to its end (start-up, the runs, sweep.csv, sweep.json and the
# plots). Usage: scripts/bench-sweep.sh [SWEEP.yaml] (after scripts/build.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
sweep="${1:-bench/sweeps/lhs_nine_1000.yaml}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
declare -A wall_ns
for workers in 1 2; do
  start=$(date +%s%N)
  build/boomsim sweep "$sweep" --out "$tmp/w$workers" --workers "$workers" --quiet
  wall_ns[$workers]=$(($(date +%s%N) - start))
  runs=$(($(wc -l < "$tmp/w$workers/sweep.csv") - 1))
  awk -v w="$workers" -v n="$runs" -v ns="${wall_ns[$workers]}" \
    'BEGIN { printf "%d worker(s): %d runs in %.1f s (%.1f runs/s)\n", w, n, ns / 1e9, n / (ns / 1e9) }'
  /usr/bin/python3 -c 'import json, sys
j = json.load(open(sys.argv[1]))
print("  phases [s]:", ", ".join(f"{k[:-2]} {v:.1f}" for k, v in j["phase_wall_time_s"].items()),
      "| a run: median %.1f ms" % (1e3 * j["run_wall_time_s"]["median"]))' "$tmp/w$workers/sweep.json"
done
if cmp -s "$tmp/w1/sweep.csv" "$tmp/w2/sweep.csv"; then
  echo "sweep.csv: the same bytes on 1 and 2 workers"
else
  echo "sweep.csv: DIFFERS between 1 and 2 workers" >&2
  exit 1
fi
awk -v a="${wall_ns[1]}" -v b="${wall_ns[2]}" \
  'BEGIN { printf "two workers: %.2fx the throughput of one\n", a / b }'
