#!/usr/bin/env bash
# What two cores of this machine give a memory-bound run at all: the kernel benchmark on one thread
# alone, then two copies of it started together (each with its own bed in memory), for each size.
# Their summed rate over the solo rate is the ceiling for any two-thread speed-up of the same bed.
#   bench/two_core_ceiling.sh [DEMCAL] [ROUNDS] [N ...]      (default: build/app/demcal, 2, 50000 200000)
set -euo pipefail
demcal=${1:-build/app/demcal}
rounds=${2:-2}
shift $(( $# > 2 ? 2 : $# )) || true
sizes=("$@")
[ ${#sizes[@]} -gt 0 ] || sizes=(50000 200000)
export OMP_NUM_THREADS=1 OMP_WAIT_POLICY=passive
rate() { "$demcal" bench --n "$1" --threads 1 --steps "$2" --json | tail -1 | sed 's/.*"particle_steps_per_second":\([0-9.e+]*\).*/\1/'; }
printf '%-8s %-6s %-10s %-10s %-10s %s\n' N round solo_Mps pair_a pair_b ceiling
for ((r = 1; r <= rounds; r++)); do
  for n in "${sizes[@]}"; do
    steps=$(( n >= 100000 ? 300 : 1000 ))
    solo=$(rate "$n" "$steps")
    tmp=$(mktemp)
    rate "$n" "$steps" > "$tmp" &
    b=$(rate "$n" "$steps")
    wait
    a=$(cat "$tmp"); rm -f "$tmp"
    awk -v n="$n" -v r="$r" -v s="$solo" -v a="$a" -v b="$b" \
      'BEGIN { printf "%-8d %-6d %-10.3f %-10.3f %-10.3f %.2f\n", n, r, s / 1e6, a / 1e6, b / 1e6, (a + b) / s }'
  done
done
