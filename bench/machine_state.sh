#!/usr/bin/env bash
# What a 2-thread run can expect of this machine right now, sampled every INTERVAL seconds: the first
# two cores' cache-line round trip, the one-thread kernel benchmark pinned to each of them, and the
# two-thread benchmark. A slow core alone means the host gives it less (the thread governor's case);
# both cores fast alone but two threads slow, with a round trip of a few hundred ns, means the cores
# sit apart and share lines slowly (prefer a campaign's jobs to threads then).
#   bench/machine_state.sh [DEMCAL] [SAMPLES] [INTERVAL] [N]   (default build/app/demcal, 10, 30, 50000)
# DEMCAL_CPUS="A B" picks the two CPUs (default "0 1"); DEMCAL_BENCH_CACHE=DIR keeps the bed.
set -euo pipefail
demcal=${1:-build/app/demcal}
samples=${2:-10}
interval=${3:-30}
n=${4:-50000}
cache=${DEMCAL_BENCH_CACHE:-.demcal-bench}
read -r first second <<< "${DEMCAL_CPUS:-0 1}"  # the two CPUs to compare
# rate THREADS COMMAND...: M particle-steps per second of `COMMAND bench` on the settled bed.
rate() {
  local threads=$1
  shift
  "$@" bench --n "$n" --threads "$threads" --steps 300 --cache "$cache" --json | tail -1 |
    sed 's/.*"particle_steps_per_second":\([0-9.e+]*\).*/\1/'
}
printf '%-9s %-14s %-12s %-12s %s\n' time round_trip_ns "cpu$first M/s" "cpu$second M/s" "2 threads M/s"
for ((k = 1; k <= samples; k++)); do
  trip=$("$demcal" bench --core-to-core --rounds 1 --json | sed 's/.*"round_trip_ns":\([0-9.e+]*\).*/\1/')
  a=$(rate 1 env OMP_NUM_THREADS=1 taskset -c "$first" "$demcal")
  b=$(rate 1 env OMP_NUM_THREADS=1 taskset -c "$second" "$demcal")
  two=$(rate 2 "$demcal")
  awk -v t="$(date +%T)" -v r="$trip" -v a="$a" -v b="$b" -v c="$two" \
    'BEGIN { printf "%-9s %-14.0f %-12.2f %-12.2f %.2f\n", t, r, a / 1e6, b / 1e6, c / 1e6 }'
  [ "$k" -lt "$samples" ] && sleep "$interval"
done
