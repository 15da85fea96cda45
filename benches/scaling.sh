#!/bin/sh
# Whole-process CPU time (user, /usr/bin/time) of `amdm solve` on the paper's
# rocket (cone α = 1/4, free-free) against digits (3 modes) and modes (6, 12,
# 24 at 20 digits; 24 is the command line's cap): the median of
# REPS runs per point, as CSV on stdout (binary, digits, modes, seconds).
# Usage: benches/scaling.sh [BINARY] [REPS]
bin=${1:-target/release/amdm}
reps=${2:-3}
echo "binary,digits,modes,seconds"
point() {
  for i in $(seq "$reps"); do
    /usr/bin/time -f "%U" "$bin" solve --digits "$1" --modes "$2" 2>&1 >/dev/null | tail -1
  done | sort -n | awk -v n="$reps" '{a[NR]=$1} END {print a[int((n + 1) / 2)]}'
}
for d in 10 20 50 100 200 300; do
  echo "$(basename "$bin"),$d,3,$(point "$d" 3)"
done
for m in 6 12 24; do
  echo "$(basename "$bin"),20,$m,$(point 20 "$m")"
done
