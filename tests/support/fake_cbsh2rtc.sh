#!/bin/sh
# A stand-in for CBSH2-RTC in the tests (`hocbs audit solver --preset cbsh2rtc --bin`
# this file, `hocbs bench --cbsh2rtc` this file). It takes CBSH2-RTC's options
# (-m -a -k -t [-o CSV] [-s N] --outputPaths=FILE), solves with hocbs ($HOCBS), writes
# CBSH2-RTC's path format and, with -o, a row of its results CSV, and prints its
# one-line summary (": Optimal," or, at its limit, ": Timeout," and no paths).
#   $FAKE_CBSH2RTC_NODE_LIMIT  CT nodes of the hocbs solve (a stop there is a timeout)
#   $FAKE_CBSH2RTC_MODE        "" solves; "timeout" reports no solution (solution cost
#                              -1); "wrong-soc" claims one more than the plan's SOC;
#                              "segv" dies by SIGSEGV
csv=""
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
name="WDG+GR+GC+T+BP with AStar"
if [ -n "$csv" ] && [ ! -f "$csv" ]; then
  echo "runtime,#high-level expanded,#high-level generated,#low-level expanded,#low-level generated,solution cost,min f value,root g value,root f value,#adopt bypasses,solver name,instance name" > "$csv"
fi
# A results row: runtime, nodes, solution cost.
row() { [ -z "$csv" ] || echo "$1,$2,15,100,120,$3,3,3,3,0,$name,$scen" >> "$csv"; }
timed_out() {
  rm -f "$out.tmp"
  row "$t" 7 -1
  echo "$name          : Timeout,-1,$t,7,15,3,"
  exit 0
}
case "$FAKE_CBSH2RTC_MODE" in
  segv) kill -SEGV $$ ;;
  timeout) timed_out ;;
esac
"$HOCBS" solve -m "$map" -a "$scen" -k "$k" -t "$t" ${FAKE_CBSH2RTC_NODE_LIMIT:+--node-limit "$FAKE_CBSH2RTC_NODE_LIMIT"} \
  --paths "$out.tmp" --format cbsh -o "$out.json" -q
case $? in
  0) ;;
  3) timed_out ;;
  *) rm -f "$out.tmp"; echo "No solutions!"; exit 0 ;;
esac
mv "$out.tmp" "$out"
soc=$(sed -n 's/.*"soc": *\([0-9]*\).*/\1/p' "$out.json" | head -n 1)
nodes=$(sed -n 's/.*"ct_expanded": *\([0-9]*\).*/\1/p' "$out.json" | head -n 1)
[ "$FAKE_CBSH2RTC_MODE" = wrong-soc ] && soc=$((soc + 1))
row 0.01 "${nodes:-0}" "$soc"
echo "$name          : Optimal,$soc,0.01,${nodes:-0},3,$soc,"
