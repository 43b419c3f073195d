#!/usr/bin/env bash
# Runs the kernel benchmark and LIGGGHTS 3.8 (Debian package `liggghts`) on the same settled beds, in
# one run on one machine, and prints particle-steps per second of both and their ratio.
#   bench/liggghts_compare.sh [BUILD_DIR] [STEPS] [N ...]
# DEMCAL_BENCH_CACHE=DIR keeps the settled beds there (default .demcal-bench; a 200k bed takes long to
# settle the first time). Columns: particle-steps per wall second of both (LIGGGHTS: its "Loop time" of
# the measured run), demcal's per CPU second (all threads), LIGGGHTS' per CPU second (its loop time
# times the CPU utilisation /usr/bin/time measured over the whole process), and the two ratios.
# Needs: apt-get install --no-install-recommends liggghts  (mpirun from openmpi-bin for 2 ranks)
set -euo pipefail
build=${1:-build}
steps=${2:-500}
shift $(( $# > 2 ? 2 : $# )) || true
sizes=("$@")
[ ${#sizes[@]} -gt 0 ] || sizes=(10000 50000 200000)
# OpenMP threads that wait at a barrier sleep instead of spinning: on a machine shared with other jobs
# (or running a campaign's trials side by side) a spinning thread burns the core its partner needs, and
# demcal's 2-thread figures fall to a fifth (10k spheres, load 7 on 2 cores: 0.30 M/s spinning, 3.2 M/s
# passive). Override with OMP_WAIT_POLICY=active on a dedicated machine.
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
command -v liggghts >/dev/null || { echo "liggghts is not installed: apt-get install --no-install-recommends liggghts" >&2; exit 2; }
demcal=$(realpath "$build/app/demcal")
work=$(mktemp -d)
ours="$work/demcal.jsonl"
for n in "${sizes[@]}"; do
  "$demcal" bench --n "$n" --steps "$steps" --json --cache "${DEMCAL_BENCH_CACHE:-.demcal-bench}" --liggghts-dir "$work/liggghts" >> "$ours"
done
printf '%-8s %-8s %11s %13s %7s %11s %13s %7s\n' N threads demcal_Mps liggghts_Mps ratio demcal_Mpcs liggghts_Mpcs ratio
for n in "${sizes[@]}"; do
  dir="$work/liggghts/n$n"
  for ranks in 1 2; do
    timing=(/usr/bin/time -f '%e %U %S' -o "time$ranks.txt")
    if [ "$ranks" = 1 ]; then (cd "$dir" && "${timing[@]}" liggghts -in in.bench > log$ranks.txt 2>&1)
    else (cd "$dir" && "${timing[@]}" mpirun --allow-run-as-root -np 2 liggghts -in in.bench > log$ranks.txt 2>&1); fi
    # "Loop time of T on P procs for S steps with N atoms": the last one is the measured run.
    loop=$(grep "Loop time" "$dir/log$ranks.txt" | tail -1 | awk '{print $4}')
    theirs=$(awk -v n="$n" -v s="$steps" -v t="$loop" 'BEGIN {printf "%.3f", n * s / t / 1e6}')
    theirs_cpu=$(awk -v n="$n" -v s="$steps" -v t="$loop" '{u = ($2 + $3) / $1; printf "%.3f", n * s / (t * u) / 1e6}' "$dir/time$ranks.txt")
    read -r mine mine_cpu < <(python3 -c "import json,sys
for l in open('$ours'):
    r=json.loads(l)
    if r['n']==$n and r['threads']==$ranks: print('%.3f %.3f' % (r['particle_steps_per_second']/1e6, r['particle_steps_per_cpu_second']/1e6))")
    printf '%-8s %-8s %11s %13s %7s %11s %13s %7s\n' "$n" "$ranks" "$mine" "$theirs" "$(awk -v a="$mine" -v b="$theirs" 'BEGIN {printf "%.2f", a / b}')" \
      "$mine_cpu" "$theirs_cpu" "$(awk -v a="$mine_cpu" -v b="$theirs_cpu" 'BEGIN {printf "%.2f", a / b}')"
  done
done
echo "logs and inputs: $work" >&2
