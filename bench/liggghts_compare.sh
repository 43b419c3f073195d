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
theirs="$work/liggghts.txt"
# DEMCAL_BENCH_REPEAT=R runs every measurement R times, the two codes interleaved, and reports the best
# run of each: on a machine shared with other jobs a single run can be 30 % slow for either code.
repeat=${DEMCAL_BENCH_REPEAT:-1}
for ((rep = 1; rep <= repeat; rep++)); do
  for n in "${sizes[@]}"; do
    "$demcal" bench --n "$n" --steps "$steps" --json --cache "${DEMCAL_BENCH_CACHE:-.demcal-bench}" --liggghts-dir "$work/liggghts" >> "$ours"
    dir="$work/liggghts/n$n"
    for ranks in 1 2; do
      timing=(/usr/bin/time -f '%e %U %S' -o "time$ranks.txt")
      if [ "$ranks" = 1 ]; then (cd "$dir" && "${timing[@]}" liggghts -in in.bench > log$ranks.txt 2>&1)
      else (cd "$dir" && "${timing[@]}" mpirun --allow-run-as-root -np 2 liggghts -in in.bench > log$ranks.txt 2>&1); fi
      # "Loop time of T on P procs for S steps with N atoms": the last one is the measured run.
      loop=$(grep "Loop time" "$dir/log$ranks.txt" | tail -1 | awk '{print $4}')
      awk -v n="$n" -v r="$ranks" -v s="$steps" -v t="$loop" '{u = ($2 + $3) / $1; printf "%d %d %.6f %.6f\n", n, r, n * s / t / 1e6, n * s / (t * u) / 1e6}' \
        "$dir/time$ranks.txt" >> "$theirs"
    done
  done
done
python3 - "$ours" "$theirs" "$repeat" <<'PY'
import json, sys
ours, theirs, repeat = sys.argv[1], sys.argv[2], int(sys.argv[3])
best = {}
def keep(key, wall, cpu):
    w, c = best.get(key, (0.0, 0.0))
    best[key] = (max(w, wall), max(c, cpu))
for line in open(ours):
    r = json.loads(line)
    keep(("demcal", r["n"], r["threads"]), r["particle_steps_per_second"] / 1e6, r["particle_steps_per_cpu_second"] / 1e6)
for line in open(theirs):
    n, ranks, wall, cpu = line.split()
    keep(("liggghts", int(n), int(ranks)), float(wall), float(cpu))
print(f"best of {repeat} run(s) each, M particle-steps per second")
print("%-8s %-8s %11s %13s %7s %11s %13s %7s" % ("N", "threads", "demcal_Mps", "liggghts_Mps", "ratio", "demcal_Mpcs", "liggghts_Mpcs", "ratio"))
for n in sorted({k[1] for k in best}):
    for t in (1, 2):
        if ("demcal", n, t) not in best or ("liggghts", n, t) not in best:
            continue
        (mw, mc), (tw, tc) = best[("demcal", n, t)], best[("liggghts", n, t)]
        print("%-8d %-8d %11.3f %13.3f %7.2f %11.3f %13.3f %7.2f" % (n, t, mw, tw, mw / tw, mc, tc, mc / tc))
PY
echo "logs and inputs: $work" >&2
