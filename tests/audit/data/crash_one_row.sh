#!/bin/sh
# A broken toy solver for the audit tests: hocbs solve, except that it dies of a
# segmentation fault on maps with a single row.
# Usage: crash_one_row.sh HOCBS MAP SCEN K OUT
if grep -q '^height 1$' "$2"; then kill -SEGV $$; fi
exec "$1" solve -m "$2" -a "$3" -k "$4" --solver ICBS --node-limit 1000 --paths "$5" --format json -q
