#!/bin/sh
# A broken toy solver for the audit tests: hocbs's optimal plan, delayed by one step
# (every agent first waits at its start), so the plan stays valid but costs more.
# Usage: suboptimal.sh HOCBS MAP SCEN K OUT
hocbs=$1 map=$2 scen=$3 k=$4 out=$5
"$hocbs" solve -m "$map" -a "$scen" -k "$k" --solver ICBS --node-limit 1000 --paths "$out.tmp" --format tracker -q
rc=$?
if [ "$rc" -eq 3 ]; then
  echo '{"status": "node_limit", "paths": []}' > "$out"
elif [ -s "$out.tmp" ]; then
  sed 's/^/w/' "$out.tmp" > "$out"
fi
rm -f "$out.tmp"
exit $rc
