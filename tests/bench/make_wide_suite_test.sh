#!/usr/bin/env bash
# scripts/make-wide-suite with a stand-in for CBSH2-RTC, on a scratch benchmark folder
# and a scratch calibration cache (the clone's build/wide-calibration is not touched):
#   * k rises per map in its step and stops at the first k with none solved;
#   * a scen-random scen unsolved at some k is not run at the larger ones;
#   * a map with only the CBS papers' scen-cbs2018 files uses the k for which files
#     1..5 are all there, and runs all five at each k (no skipping);
#   * a second run measures nothing (everything is in the cache) and writes the same suite;
#   * a map without scens, an unknown map and a bad option exit 2 with a message.
#   make_wide_suite_test.sh SCRIPT SCRATCH HOCBS
set -uo pipefail
script=${1:?make_wide_suite_test.sh SCRIPT SCRATCH HOCBS} scratch=${2:?} hocbs=${3:?}
rm -rf "$scratch" && mkdir -p "$scratch/bench/movingai/maps" "$scratch/bench/movingai/scen-random" \
  "$scratch/bench/movingai/scen-cbs2018"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
check() { local what=$1; shift; if "$@"; then echo "ok: $what"; else fail "$what"; fi; }

map() {  # map NAME HEIGHT WIDTH
  { echo "type octile"; echo "height $2"; echo "width $3"; echo "map"
    for _ in $(seq "$2"); do printf '%*s\n' "$3" '' | tr ' ' '.'; done; } > "$scratch/bench/movingai/maps/$1.map"
}
scen() {  # scen FILE ROWS
  { echo "version 1"; for r in $(seq "$2"); do echo "0	x.map	8	8	0	$r	7	$r	7"; done; } > "$1"
}
# tiny-a: 8x8 (step 4), 12 rows: k = 4, 8, 12.
map tiny-a 8 8
for i in 1 2 3 4 5; do scen "$scratch/bench/movingai/scen-random/tiny-a-random-$i.scen" 12; done
# tiny-b: scen-cbs2018 files only, for k = 2 and 4 (1..5), and 6 (1..4: not used).
map tiny-b 8 8
for k in 2 4; do for i in 1 2 3 4 5; do scen "$scratch/bench/movingai/scen-cbs2018/tiny-bmap-${k}agents-$i.scen" "$k"; done; done
for i in 1 2 3 4; do scen "$scratch/bench/movingai/scen-cbs2018/tiny-bmap-6agents-$i.scen" 6; done
# tiny-c: no scens at all.
map tiny-c 8 8

# The stand-in: solves scen i of tiny-a when k + i <= 10 (k=4: all five; k=8: 1, 2;
# k=12: none), tiny-b when k <= 2; logs every call.
fake=$scratch/fake-cbs.sh
cat > "$fake" <<'FAKE'
#!/bin/sh
while [ $# -gt 0 ]; do case "$1" in -a) scen=$2; shift 2 ;; -k) k=$2; shift 2 ;; *) shift ;; esac; done
echo "$(basename "$scen") $k" >> "$FAKE_LOG"
case "$scen" in
  *tiny-a-random-*) i=${scen##*-random-}; i=${i%.scen}; [ $((k + i)) -le 10 ] && ok=1 ;;
  *tiny-bmap-*) [ "$k" -le 2 ] && ok=1 ;;
esac
if [ -n "${ok:-}" ]; then echo "WDG+GR+GC+T+BP with AStar : Optimal,10,0.01,3,3,10,"; else echo "WDG+GR+GC+T+BP with AStar : Timeout,-1,1,3,3,10,"; fi
FAKE
chmod +x "$fake"
export FAKE_LOG=$scratch/calls.txt HOCBS_BENCHMARKS=$scratch/bench
cache=$scratch/cache

HOCBS_BENCHMARKS=$scratch/bench "$script" --cbsh2rtc "$fake" -t 1 --maps "tiny-a tiny-b" \
  --cache "$cache" -o "$scratch/wide.json" > "$scratch/out1.txt" 2>&1
check "the first run exits 0" test $? -eq 0
cat "$scratch/out1.txt"
check "tiny-a: 5, 2, then 0 of 5" grep -q "tiny-a k=4: CBSH2-RTC solves 5 of 5" "$scratch/out1.txt"
check "tiny-a k=8: 2 of 5" grep -q "tiny-a k=8: CBSH2-RTC solves 2 of 5" "$scratch/out1.txt"
check "tiny-a k=12: 0 of 5" grep -q "tiny-a k=12: CBSH2-RTC solves 0 of 5" "$scratch/out1.txt"
check "tiny-b: 5 at k=2, 0 at k=4" grep -q "tiny-b k=4: CBSH2-RTC solves 0 of 5" "$scratch/out1.txt"
check "tiny-a k=12 ran only the scens solved at k=8 (1, 2)" \
  test "$(grep ' 12$' "$FAKE_LOG" | sort | tr '\n' ' ')" = "tiny-a-random-1.scen 12 tiny-a-random-2.scen 12 "
check "tiny-a: 12 calls in all (5 + 5 + 2)" test "$(grep -c tiny-a "$FAKE_LOG")" -eq 12
check "tiny-b: all five at each k (10 calls), never k=6" \
  test "$(grep -c tiny-b "$FAKE_LOG")" -eq 10 -a "$(grep -c 'tiny-b.* 6$' "$FAKE_LOG")" -eq 0
check "the cache holds the count and the solved scens" \
  test "$(cat "$cache/tiny-a-k8-t1.txt" | tr '\n' '|')" = "2|1 2|"
check "the clone's cache is not touched" test ! -e "$(dirname "$script")/../build/wide-calibration/tiny-a-k4-t1.txt"
# The suite parses (hocbs bench lists its runs) and has each map's k.
"$hocbs" bench "$scratch/wide.json" --list --benchmarks "$scratch/bench" > "$scratch/list.txt" 2>&1
check "hocbs bench reads the suite" test $? -eq 0
check "25 runs: tiny-a 3 k x 5 scens, tiny-b 2 k x 5" test "$(wc -l < "$scratch/list.txt")" -eq 25
ks() { grep "^$1|$2" "$scratch/list.txt" | cut -d'|' -f3 | sort -n | uniq -c | awk '{printf "%s:%s ", $2, $1}'; }
check "tiny-a: scen-random, k = 4, 8, 12, five scens each" \
  test "$(ks tiny-a movingai/scen-random/tiny-a-random-)" = "4:5 8:5 12:5 "
check "tiny-b: scen-cbs2018, k = 2, 4, five scens each" \
  test "$(ks tiny-b movingai/scen-cbs2018/tiny-bmap-)" = "2:5 4:5 "
check "the notes record the calibration" grep -q '"tiny-a k=8: 2/5"' "$scratch/wide.json"
check "and the time limit" grep -q '"time_limit_s": 1,' "$scratch/wide.json"

# Again: everything from the cache, the same suite.
: > "$FAKE_LOG"
cp "$scratch/wide.json" "$scratch/wide-first.json"
"$script" --cbsh2rtc "$fake" -t 1 --maps "tiny-a tiny-b" --cache "$cache" -o "$scratch/wide.json" > /dev/null 2>&1
check "the second run exits 0" test $? -eq 0
check "the second run measures nothing" test ! -s "$FAKE_LOG"
check "and writes the same instances" cmp -s <(grep -v '"description"' "$scratch/wide.json") \
  <(grep -v '"description"' "$scratch/wide-first.json")

# Errors: exit 2, a message naming what is wrong, no suite written.
rm -f "$scratch/none.json"
"$script" --cbsh2rtc "$fake" -t 1 --maps tiny-c --cache "$cache" -o "$scratch/none.json" > "$scratch/err.txt" 2>&1
check "a map without scens exits 2" test $? -eq 2
check "and says so" grep -q "tiny-c: no scens" "$scratch/err.txt"
"$script" --cbsh2rtc "$fake" -t 1 --maps nosuch --cache "$cache" -o "$scratch/none.json" > "$scratch/err.txt" 2>&1
check "an unknown map exits 2 naming it" test $? -eq 2 -a -n "$(grep 'nosuch: no map' "$scratch/err.txt")"
"$script" --cbsh2rtc "$fake" -t 0 --cache "$cache" -o "$scratch/none.json" > "$scratch/err.txt" 2>&1
check "-t 0 exits 2" test $? -eq 2
"$script" --cbsh2rtc "$scratch" -o "$scratch/none.json" > "$scratch/err.txt" 2>&1
check "a folder as --cbsh2rtc exits 2" test $? -eq 2
"$script" --bogus > "$scratch/err.txt" 2>&1
check "an unknown option exits 2 with the usage" test $? -eq 2 -a -n "$(grep usage: "$scratch/err.txt")"
check "no suite was written by the failed runs" test ! -e "$scratch/none.json"

[ "$failures" -eq 0 ] || { echo "$failures check(s) failed"; exit 1; }
echo "all checks passed"
