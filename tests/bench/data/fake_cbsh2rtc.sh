#!/bin/sh
# A stand-in for CBSH2-RTC for the side-by-side benchmark tests (`hocbs bench
# --cbsh2rtc` this file): it takes CBSH2-RTC's options (-m -a -k -t -o CSV
# --outputPaths=FILE -s N), solves with hocbs ($HOCBS) and writes CBSH2-RTC's results
# CSV and path format. $FAKE_CBSH2RTC_MODE: "" solves; "timeout" reports no solution
# (solution cost -1, as CBSH2-RTC at its limit); "wrong-soc" claims one more than
# the plan's SOC; "segv" dies by SIGSEGV.
while [ $# -gt 0 ]; do
  case "$1" in
    -m) map=$2; shift 2 ;;
    -a) scen=$2; shift 2 ;;
    -k) k=$2; shift 2 ;;
    -t) t=$2; shift 2 ;;
    -o) csv=$2; shift 2 ;;
    -s) shift 2 ;;
    --outputPaths=*) out=${1#--outputPaths=}; shift ;;
    *) echo "fake_cbsh2rtc: unknown option $1" >&2; exit 1 ;;
  esac
done
header="runtime,#high-level expanded,#high-level generated,#low-level expanded,#low-level generated,solution cost,min f value,root g value,root f value,#adopt bypasses,solver name,instance name"
[ -f "$csv" ] || echo "$header" > "$csv"
case "$FAKE_CBSH2RTC_MODE" in
  segv) kill -SEGV $$ ;;
  timeout) echo "$t,7,15,100,120,-1,3,3,3,0,WDG+GR+GC+T+BP with AStar,$scen" >> "$csv"; exit 0 ;;
esac
"$HOCBS" solve -m "$map" -a "$scen" -k "$k" -t "$t" --paths "$out" --format cbsh -o "$out.json" -q || exit 1
soc=$(sed -n 's/.*"soc": *\([0-9]*\).*/\1/p' "$out.json" | head -n 1)
nodes=$(sed -n 's/.*"ct_expanded": *\([0-9]*\).*/\1/p' "$out.json" | head -n 1)
[ "$FAKE_CBSH2RTC_MODE" = wrong-soc ] && soc=$((soc + 1))
echo "0.01,${nodes:-0},3,100,120,$soc,$soc,$soc,$soc,0,WDG+GR+GC+T+BP with AStar,$scen" >> "$csv"
echo "WDG+GR+GC+T+BP with AStar          : Optimal,$soc,0.01,${nodes:-0},3,$soc,"
