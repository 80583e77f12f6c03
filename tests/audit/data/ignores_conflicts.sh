#!/bin/sh
# A broken toy solver for the audit tests: plans every agent alone (a shortest path
# that ignores the other agents), so plans have vertex and swap conflicts.
# Usage: ignores_conflicts.sh HOCBS MAP SCEN K OUT
hocbs=$1 map=$2 scen=$3 k=$4 out=$5
: > "$out.tmp"
i=0
while [ "$i" -lt "$k" ]; do
  { head -n 1 "$scen"; sed -n "$((i + 2))p" "$scen"; } > "$out.one.scen"
  if ! "$hocbs" solve -m "$map" -a "$out.one.scen" -k 1 --paths "$out.one" --format tracker -q; then
    rm -f "$out.tmp" "$out.one" "$out.one.scen"
    exit 4
  fi
  cat "$out.one" >> "$out.tmp"
  i=$((i + 1))
done
mv "$out.tmp" "$out"
rm -f "$out.one" "$out.one.scen"
