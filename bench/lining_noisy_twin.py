#!/usr/bin/env python3
"""The lining twin experiment with packing noise: targets computed on one packing, the identification
run on others (docs/lining.md, "Twin experiment with packing noise").

  bench/lining_noisy_twin.py --write-targets [--scale S] [--out CSV]
      runs studies/scenes/lining_twin_packings.json at the truth (mu 0.5, epsilon 0.6) on its own
      packing (seed 1), gravel x S (default: the scene's), and writes the marker targets
  bench/lining_noisy_twin.py --studies-at-scale S --out DIR [--replicates R]
      writes DIR/targets.csv (as --write-targets at gravel x S) and DIR/noisy_grid.json,
      DIR/noisy_ceres.json: the two noisy twin studies at gravel x S, ranked against those targets
  bench/lining_noisy_twin.py --signal-study-at-scale S --out DIR [--replicates R]
      writes DIR/signal.json: mu = 0.25 and 0.7 at epsilon = 0.55 (two of the grid's points) on R
      packings (default 3) at gravel x S, common random numbers: what --signal-noise reads
  bench/lining_noisy_twin.py --signal-noise STORE
      the markers' change from mu = 0.25 to 0.7 (epsilon 0.55) on each packing (the signal) against
      the difference between packings at the same mu and epsilon (the noise), rms over the 24
      components; reads a grid store too
  bench/lining_noisy_twin.py --grid STORE [--targets CSV]
      a store of studies/lining_twin_noisy_grid.json (or a copy at another scale): under common random
      numbers each replicate is a whole grid on its own packing, so it prints every packing's best
      point by eq. 20 and eq. 21 beside the best of the replicate means, and their spread
  bench/lining_noisy_twin.py --ceres STORE
      a store of studies/lining_twin_noisy_ceres.json: the estimate, its three standard errors and
      the twin's error (one packing's variance times 1 + 1/R: the target is one packing's draw, the
      fit the mean of R others) against the truth
"""
import argparse
import copy
import json
import math
import os
import sqlite3
import statistics
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENE = os.path.join(ROOT, "studies", "scenes", "lining_twin_packings.json")
TARGETS = os.path.join(ROOT, "studies", "lining_twin_packings_targets.csv")
TRUTH = {"mu": 0.5, "epsilon": 0.6}

HEADER = """# TWIN EXPERIMENT WITH PACKING NOISE, NOT LAB DATA. Marker displacements [m] computed by demcal with
#   bench/lining_noisy_twin.py --write-targets{scale_arg}   (demcal simulate studies/scenes/lining_twin_packings.json, 1 thread)
# at the gravel's mu = 0.5, epsilon = 0.6 on packing seed 1 (the scene's own seed), prepared at mu = epsilon = 0.55{scale_text}.
# The noisy twin studies (lining_twin_noisy_ceres.json, lining_twin_noisy_grid.json) identify mu and epsilon on other packings.
"""


def read_targets(path):
    targets = {}
    for line in open(path):
        if line.startswith("#") or line.startswith("marker"):
            continue
        k, dx, dy = line.strip().split(",")
        targets[f"markers.{k}.dx"] = float(dx)
        targets[f"markers.{k}.dy"] = float(dy)
    return targets


def truth_scene(scale=None, seed=None):
    """The twin scene at the truth on one thread, at gravel x `scale` and packing `seed` (None: the scene's)."""
    scene = json.load(open(SCENE))
    scene["threads"] = 1
    scene["interactions"][0]["friction"] = TRUTH["mu"]
    scene["interactions"][0]["rolling_friction"] = TRUTH["epsilon"]
    if scale is not None:
        scene["soil"]["diameter_scale"] = scale
    if seed is not None:
        scene["seed"] = seed
    return scene


def write_targets(demcal, scale, out):
    scene = truth_scene(scale)
    with tempfile.TemporaryDirectory() as tmp:
        scene["output"] = {"csv": "targets.csv"}
        path = os.path.join(tmp, "scene.json")
        json.dump(scene, open(path, "w"))
        env = dict(os.environ, OMP_WAIT_POLICY="passive")
        done = subprocess.run([demcal, "simulate", path], capture_output=True, text=True, env=env, cwd=tmp)
        result = json.loads(done.stdout[done.stdout.index("{"):])
        if result.get("status") != "complete":
            sys.exit(f"the target run ended {result.get('status')}: {result.get('reason', '')}")
        rows = open(os.path.join(tmp, "targets.csv")).read()
    scale_arg = f" --scale {scale:g}" if scale is not None else ""
    scale_text = f", gravel x {scale:g}" if scale is not None else ""
    open(out, "w").write(HEADER.format(scale_arg=scale_arg, scale_text=scale_text) + rows)
    print(f"wrote {out}: {result['cost']['particles']} discs, ovalisation {result['measurements']['ovalisation']:.4f}, "
          f"crown settlement {result['measurements']['markers']['1']['dy'] * 1e3:.2f} mm")


def studies_at_scale(demcal, scale, out, replicates):
    os.makedirs(out, exist_ok=True)
    targets = os.path.join(out, "targets.csv")
    write_targets(demcal, scale, targets)
    for name in ("lining_twin_noisy_grid", "lining_twin_noisy_ceres"):
        study = json.load(open(os.path.join(ROOT, "studies", name + ".json")))
        study["name"] = f"{name}_x{scale:g}"
        study["comment"] = f"{name}.json at gravel x {scale:g} (bench/lining_noisy_twin.py --studies-at-scale {scale:g})"
        study["tests"] = [{"scene": SCENE}]
        study["parameters"]["gravel_scale"] = {"path": "/soil/diameter_scale", "value": scale}
        study["targets"][0]["csv"] = os.path.abspath(targets)
        if replicates:
            study["replicates"] = replicates
        path = os.path.join(out, name.replace("lining_twin_", "") + ".json")
        json.dump(study, open(path, "w"), indent=2)
        print("wrote", path)


SIGNAL_POINTS = [{"mu": 0.25, "epsilon": 0.55}, {"mu": 0.7, "epsilon": 0.55}]


def signal_study_at_scale(scale, out, replicates):
    os.makedirs(out, exist_ok=True)
    study = json.load(open(os.path.join(ROOT, "studies", "lining_twin_noisy_grid.json")))
    study["name"] = f"lining_twin_signal_x{scale:g}"
    study["comment"] = f"signal against packing noise at gravel x {scale:g} (bench/lining_noisy_twin.py --signal-study-at-scale {scale:g})"
    study["tests"] = [{"scene": SCENE}]
    study["parameters"]["gravel_scale"] = {"path": "/soil/diameter_scale", "value": scale}
    study["design"] = {"type": "list", "points": SIGNAL_POINTS}
    study["replicates"] = replicates or 3
    for key in ("targets", "objective", "ranking"):
        study.pop(key, None)
    path = os.path.join(out, "signal.json")
    json.dump(study, open(path, "w"), indent=2)
    print("wrote", path)


def rms_mm(a, b):
    names = [n for n in a if n in b]
    return math.sqrt(sum((a[n] - b[n]) ** 2 for n in names) / len(names)) * 1e3


def signal_noise(store):
    db = sqlite3.connect(f"file:{store}?mode=ro", uri=True)
    points = {pid: json.loads(p) for pid, p in db.execute("select id, parameters from points")}
    markers, discs = {}, []
    for tid, pid, rep, status, particles in db.execute("select id, point_id, replicate, status, particles from trials"):
        if status != "complete":
            continue
        markers[(pid, rep)] = dict(db.execute(
            "select name, value from measurements where trial_id = ? and name like 'markers.%'", (tid,)).fetchall())
        discs.append(particles)

    def at(p):
        return next((pid for pid, q in points.items()
                     if abs(q["mu"] - p["mu"]) < 1e-9 and abs(q["epsilon"] - p["epsilon"]) < 1e-9), None)

    low, high = at(SIGNAL_POINTS[0]), at(SIGNAL_POINTS[1])
    if low is None or high is None:
        sys.exit(f"{store}: no points at {SIGNAL_POINTS}")
    reps = sorted({r for (_, r) in markers})
    signal = [rms_mm(markers[(low, r)], markers[(high, r)]) for r in reps if (low, r) in markers and (high, r) in markers]
    noise = [rms_mm(markers[(pid, r)], markers[(pid, q)]) for pid in (low, high)
             for i, r in enumerate(reps) for q in reps[i + 1:] if (pid, r) in markers and (pid, q) in markers]
    print(f"{store}: {statistics.median(discs):.0f} discs, {len(reps)} packings")
    print(f"  signal, mu 0.25 -> 0.7 on one packing [mm rms]: {', '.join(f'{x:.2f}' for x in signal)}; mean {statistics.fmean(signal):.2f}")
    print(f"  noise, one packing against another [mm rms]: {', '.join(f'{x:.2f}' for x in noise)}; mean {statistics.fmean(noise):.2f}")
    print(f"  signal / noise: {statistics.fmean(signal) / statistics.fmean(noise):.2f}")


def errors(values, targets):
    """Seed 002's eq. 20 (sum of relative errors) and eq. 21 (sum of squared errors, mm^2)."""
    eq20 = sum(abs(values[n] - t) / abs(t) for n, t in targets.items())
    eq21 = sum(((values[n] - t) * 1e3) ** 2 for n, t in targets.items())
    return eq20, eq21


def grid(store, targets_path):
    targets = read_targets(targets_path)
    db = sqlite3.connect(f"file:{store}?mode=ro", uri=True)
    points = {}
    for pid, params in db.execute("select id, parameters from points"):
        points[pid] = json.loads(params)
    by_trial = {}
    for tid, pid, rep, status in db.execute("select id, point_id, replicate, status from trials"):
        by_trial[tid] = (pid, rep, status)
    values = {}
    for tid, name, value in db.execute("select trial_id, name, value from measurements where name like 'markers.%'"):
        values.setdefault(tid, {})[name] = value
    per_packing = {}  # replicate -> [(eq20, eq21, point)]
    means = {}        # point -> list of marker dicts
    unstable = {}
    for tid, (pid, rep, status) in by_trial.items():
        if status != "complete" or not all(n in values.get(tid, {}) for n in targets):
            unstable.setdefault(rep, 0)
            unstable[rep] += 1
            continue
        e20, e21 = errors(values[tid], targets)
        per_packing.setdefault(rep, []).append((e20, e21, pid))
        means.setdefault(pid, []).append(values[tid])
    reps = sorted(per_packing)
    print(f"{store}: {len(points)} points x {len(reps)} packings; unstable or incomplete trials per packing: "
          + ", ".join(f"{r}: {unstable.get(r, 0)}" for r in reps))
    best20, best21 = [], []
    print("packing | best by eq. 20 (mu, epsilon: eq20) | best by eq. 21 (mu, epsilon: eq21 mm^2)")
    for r in reps:
        b20 = min(per_packing[r])
        b21 = min(per_packing[r], key=lambda x: x[1])
        p20, p21 = points[b20[2]], points[b21[2]]
        best20.append(p20)
        best21.append(p21)
        print(f"{r} | {p20['mu']:.3g}, {p20['epsilon']:.3g}: {b20[0]:.2f} | {p21['mu']:.3g}, {p21['epsilon']:.3g}: {b21[1]:.2f}")
    # The replicate means, as the campaign ranks them (points where a packing collapsed average the rest).
    mean_rows = []
    for pid, rows in means.items():
        mean = {n: statistics.fmean(v[n] for v in rows) for n in targets}
        e20, e21 = errors(mean, targets)
        mean_rows.append((e20, e21, pid, len(rows)))
    m20 = min(mean_rows)
    m21 = min(mean_rows, key=lambda x: x[1])
    print(f"mean of the packings | {points[m20[2]]['mu']:.3g}, {points[m20[2]]['epsilon']:.3g}: {m20[0]:.2f} "
          f"({m20[3]} packings) | {points[m21[2]]['mu']:.3g}, {points[m21[2]]['epsilon']:.3g}: {m21[1]:.2f} ({m21[3]} packings)")
    for label, best in (("eq. 20", best20), ("eq. 21", best21)):
        for name in ("mu", "epsilon"):
            xs = [p[name] for p in best]
            sd = statistics.stdev(xs) if len(xs) > 1 else float("nan")
            print(f"  {label} {name}: packings' best points {', '.join(f'{x:.3g}' for x in xs)}; "
                  f"mean {statistics.fmean(xs):.3g}, sd {sd:.3g} (one packing), truth {TRUTH[name]}")


def ceres(store):
    db = sqlite3.connect(f"file:{store}?mode=ro", uri=True)
    for status, evals, result in db.execute("select status, evaluations, result from optimizer_runs"):
        r = json.loads(result)
        print(f"{store}: {status} after {evals} evaluations")
        if "best" not in r:
            print("  no estimate:", r.get("uncertainty", ""))
            continue
        reps = r.get("packing_replicates", 0)
        for name, value in r["best"].items():
            se = r.get("standard_errors", {}).get(name)
            scaled = r.get("standard_errors_from_scatter", {}).get(name)
            one = r.get("standard_errors_one_packing", {}).get(name)
            twin = one * math.sqrt(1 + 1 / reps) if one is not None and reps else None
            line = f"  {name} = {value:.4g} (truth {TRUTH[name]}, off by {value - TRUTH[name]:+.3g})"
            if se is not None:
                line += f"; standard error {se:.3g} (tolerance)"
            if scaled is not None:
                line += f", {scaled:.3g} (scaled, s = {math.sqrt(r['residual_variance']):.3g})"
            if one is not None:
                line += f", {one:.3g} (one packing, {reps} replicates); the twin's: {twin:.3g}"
                line += f" -> {abs(value - TRUTH[name]) / twin:.2f} of them off"
            print(line)
            if "uncertainty" in r:
                print("  ", r["uncertainty"])


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--write-targets", action="store_true")
    ap.add_argument("--scale", type=float, help="gravel diameter scale for --write-targets")
    ap.add_argument("--out", default=TARGETS, help="where --write-targets writes")
    ap.add_argument("--studies-at-scale", type=float, help="write the noisy twin studies at this gravel scale to --out DIR")
    ap.add_argument("--replicates", type=int, help="replicates of the studies --studies-at-scale writes")
    ap.add_argument("--signal-study-at-scale", type=float, help="write the signal-and-noise study at this gravel scale to --out DIR")
    ap.add_argument("--signal-noise", help="a store of the signal study or of a grid study")
    ap.add_argument("--grid", help="a store of the noisy grid study")
    ap.add_argument("--ceres", help="a store of the noisy Ceres study")
    ap.add_argument("--targets", default=TARGETS, help="the targets the grid store was ranked against")
    ap.add_argument("--demcal", default=os.path.join(ROOT, "build", "app", "demcal"))
    a = ap.parse_args()
    if a.signal_study_at_scale:
        if a.out == TARGETS:
            ap.error("--signal-study-at-scale needs --out DIR")
        signal_study_at_scale(a.signal_study_at_scale, a.out, a.replicates)
    if a.signal_noise:
        signal_noise(a.signal_noise)
    if a.signal_study_at_scale or a.signal_noise:
        return
    if not (a.write_targets or a.grid or a.ceres or a.studies_at_scale):
        ap.error("nothing to do: --write-targets, --studies-at-scale S, --signal-study-at-scale S, "
                 "--signal-noise STORE, --grid STORE or --ceres STORE")
    if a.studies_at_scale:
        if a.out == TARGETS:
            ap.error("--studies-at-scale needs --out DIR")
        studies_at_scale(a.demcal, a.studies_at_scale, a.out, a.replicates)
    if a.write_targets:
        write_targets(a.demcal, a.scale, a.out)
    if a.grid:
        grid(a.grid, a.targets)
    if a.ceres:
        ceres(a.ceres)


if __name__ == "__main__":
    main()
