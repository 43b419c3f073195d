#!/usr/bin/env bash
# Runs the kernel benchmark and LIGGGHTS 3.8 (Debian package `liggghts`) on the same settled beds, in
# one run on one machine, and prints particle-steps per second of both and their ratio.
#   bench/liggghts_compare.sh [BUILD_DIR] [STEPS] [N ...]
# Needs: apt-get install --no-install-recommends liggghts  (mpirun from openmpi-bin for 2 ranks)
set -euo pipefail
build=${1:-build}
steps=${2:-500}
shift $(( $# > 2 ? 2 : $# )) || true
sizes=("$@")
[ ${#sizes[@]} -gt 0 ] || sizes=(10000 50000 200000)
command -v liggghts >/dev/null || { echo "liggghts is not installed: apt-get install --no-install-recommends liggghts" >&2; exit 2; }
demcal=$(realpath "$build/app/demcal")
work=$(mktemp -d)
ours="$work/demcal.jsonl"
for n in "${sizes[@]}"; do
  "$demcal" bench --n "$n" --steps "$steps" --json --liggghts-dir "$work/liggghts" >> "$ours"
done
printf '%-8s %-8s %14s %14s %7s\n' N threads demcal_Mps liggghts_Mps ratio
for n in "${sizes[@]}"; do
  dir="$work/liggghts/n$n"
  for ranks in 1 2; do
    if [ "$ranks" = 1 ]; then (cd "$dir" && liggghts -in in.bench > log$ranks.txt 2>&1)
    else (cd "$dir" && mpirun --allow-run-as-root -np 2 liggghts -in in.bench > log$ranks.txt 2>&1); fi
    # "Loop time of T on P procs for S steps with N atoms": the last one is the measured run.
    loop=$(grep "Loop time" "$dir/log$ranks.txt" | tail -1 | awk '{print $4}')
    theirs=$(awk -v n="$n" -v s="$steps" -v t="$loop" 'BEGIN {printf "%.3f", n * s / t / 1e6}')
    mine=$(python3 -c "import json,sys
for l in open('$ours'):
    r=json.loads(l)
    if r['n']==$n and r['threads']==$ranks: print('%.3f' % (r['particle_steps_per_second']/1e6))")
    printf '%-8s %-8s %14s %14s %7s\n' "$n" "$ranks" "$mine" "$theirs" "$(awk -v a="$mine" -v b="$theirs" 'BEGIN {printf "%.2f", a / b}')"
  done
done
echo "logs and inputs: $work" >&2
