#!/bin/sh
# A broken toy solver for the audit tests: writes text that is no plan in any format.
# Usage: garbage.sh HOCBS MAP SCEN K OUT
printf 'Segmentation fault? No: just garbage ### %s\n' "$4" > "$5"
