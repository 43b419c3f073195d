#!/bin/sh
# A scene (`demcal simulate`) or a study (`demcal run`, into a fresh store each time) on a quiet machine
# and beside a process that spins on one core, with one thread and with demcal's default (all cores,
# thread governor on); best of ROUNDS, the four runs interleaved. One untimed run first fills the bed
# cache (a scene's is redirected to a temporary folder; a study's scenes use their own "cache").
#   bench/shared_machine.sh SCENE_OR_STUDY.json [ROUNDS] [DEMCAL]
set -eu
input=$1
rounds=${2:-3}
demcal=${3:-build/app/demcal}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
kind=$(python3 - "$input" "$work" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
if "tests" in s:
    print("study")
else:
    s["cache"] = {"dir": sys.argv[2] + "/cache"}
    s.pop("output", None)
    json.dump(s, open(sys.argv[2] + "/scene.json", "w"))
    print("scene")
PY
)
once() {
  if [ "$kind" = scene ]; then
    "$demcal" simulate "$work/scene.json" > "$work/out.json" || true
  else
    rm -f "$work/store.sqlite"
    "$demcal" run "$input" --db "$work/store.sqlite" > "$work/out.txt" || true
  fi
}
once  # fills the bed cache
timed() {  # timed LABEL: wall seconds of one run, appended to $work/LABEL
  start=$(date +%s.%N)
  once
  end=$(date +%s.%N)
  awk "BEGIN { print $end - $start }" >> "$work/$1"
}
for k in $(seq "$rounds"); do
  OMP_NUM_THREADS=1 timed quiet_1
  timed quiet_default
  sh -c 'while :; do :; done' & spinner=$!
  sleep 0.2
  OMP_NUM_THREADS=1 timed noisy_1
  timed noisy_default
  kill "$spinner"
done
best() { sort -g "$work/$1" | head -1; }
q1=$(best quiet_1)
echo "$kind $input, best of $rounds (wall s); noisy: one process spinning on one of $(nproc) cores"
for label in quiet_1 quiet_default noisy_1 noisy_default; do
  b=$(best "$label")
  printf '%-15s %8.2f s  %5.2f x quiet_1\n' "$label" "$b" "$(awk "BEGIN { print $b / $q1 }")"
done
