#!/bin/sh
# A broken toy solver for the audit tests: hocbs solve, but when that finds no plan
# (infeasible, or a limit) it still writes one: every agent stays at its start.
# Usage: plan_for_infeasible.sh HOCBS MAP SCEN K OUT
hocbs=$1 map=$2 scen=$3 k=$4 out=$5
if "$hocbs" solve -m "$map" -a "$scen" -k "$k" --solver ICBS --node-limit 1000 --paths "$out" --format cbsh -q; then
  exit 0
fi
# CBSH2-RTC paths, (row,column): the scen's columns 5 and 6 are x and y.
awk -v k="$k" 'NR > 1 && NR <= k + 1 { printf "Agent %d: (%d,%d)->\n", NR - 2, $6, $5 }' "$scen" > "$out"
