#!/usr/bin/env python3
"""The lining twin with packings averaged on both sides: the target is the mean of K packings at the
truth (a lab's K repeated tests), the model the mean of R packings at each grid point (a campaign's
replicates), and the estimate of mu and epsilon is read from the grid (docs/lining.md, "Averaging
packings on both sides").

  bench/lining_averaged_twin.py GRID_STORE --out DIR [--truth-packings K] [--scale S] [--demcal BIN] [--jobs J]

GRID_STORE is a store of studies/lining_twin_noisy_grid.json (5 x 5 levels of mu and epsilon, four
packings under common random numbers). The script runs studies/scenes/lining_twin_packings.json at the
truth (mu 0.5, epsilon 0.6) on packing seeds 101 ... 100 + K (default 8), at gravel x S where the
store is of a copy at another scale (bench/lining_noisy_twin.py --studies-at-scale S), keeps their markers in
DIR (a later call reuses them), and then, for K and R of 1, 2 and 4, estimates mu and epsilon from
every choice of K truth packings and R grid packings:

  grid    the grid point whose replicate mean is nearest the target (seed 002's eq. 21, mm^2)
  surface each marker component fitted by a quadratic in (mu, epsilon) over the grid's 25 points
          (replicate means), and the (mu, epsilon) in 0.1-0.7 nearest the target on that surface

It prints, per (K, R), the mean estimate, the scatter between choices and the rms miss against the
truth. Choices share packings, so the scatter is not an independent standard error; the rms miss is
what a user with K tests and R replicates should expect.
"""
import argparse
import itertools
import json
import math
import os
import sqlite3
import statistics
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from lining_noisy_twin import ROOT, TRUTH, truth_scene  # noqa: E402  (the same scene and truth)

NAMES = [f"markers.{k}.{c}" for k in range(1, 13) for c in ("dx", "dy")]


def truth_markers(demcal, seed, scale, out):
    """The 24 marker components [m] of the twin scene at the truth on packing `seed`, gravel x `scale`
    (None: the scene's), cached in out; None where the lining was lost."""
    cached = os.path.join(out, f"truth_seed{seed}.json")
    if os.path.exists(cached):
        return json.load(open(cached))
    scene = truth_scene(scale, seed)
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "scene.json")
        json.dump(scene, open(path, "w"))
        env = dict(os.environ, OMP_WAIT_POLICY="passive")
        done = subprocess.run([demcal, "simulate", path], capture_output=True, text=True, env=env, cwd=tmp)
    if "{" not in done.stdout:
        sys.exit(f"packing {seed}: demcal simulate printed no result: {done.stderr.strip()}")
    result = json.loads(done.stdout[done.stdout.index("{"):])
    markers = None
    if result.get("status") == "complete":
        m = result["measurements"]["markers"]
        markers = {f"markers.{k}.{c}": m[str(k)][c] for k in range(1, 13) for c in ("dx", "dy")}
    json.dump(markers, open(cached, "w"))
    return markers


def read_grid(store):
    """points {id: (mu, epsilon)} and markers {(point, replicate): [24 components]} of the complete trials."""
    db = sqlite3.connect(f"file:{store}?mode=ro", uri=True)
    points = {pid: json.loads(p) for pid, p in db.execute("select id, parameters from points")}
    points = {pid: (p["mu"], p["epsilon"]) for pid, p in points.items()}
    markers = {}
    for tid, pid, rep in db.execute("select id, point_id, replicate from trials where status = 'complete'"):
        values = dict(db.execute("select name, value from measurements where trial_id = ? and name like 'markers.%'",
                                 (tid,)).fetchall())
        if all(n in values for n in NAMES):
            markers[(pid, rep)] = [values[n] for n in NAMES]
    return points, markers


def mean(rows):
    return [statistics.fmean(column) for column in zip(*rows)]


def misfit(values, target):
    """Seed 002's eq. 21: the sum of squared differences [mm^2]."""
    return sum(((v - t) * 1e3) ** 2 for v, t in zip(values, target))


def model_means(points, markers, reps):
    """Per point, the mean of the chosen replicates that completed there (a campaign averages the rest)."""
    means = {}
    for pid in points:
        rows = [markers[(pid, r)] for r in reps if (pid, r) in markers]
        if rows:
            means[pid] = mean(rows)
    return means


def grid_estimate(points, means, target):
    return points[min(means, key=lambda p: misfit(means[p], target))]


def quadratic_terms(mu, eps):
    return [1.0, mu, eps, mu * mu, mu * eps, eps * eps]


def solve(a, b):
    """x with a x = b (a square, b a list of right-hand sides), by Gaussian elimination with pivoting."""
    n = len(a)
    m = [row[:] + rhs[:] for row, rhs in zip(a, b)]
    for col in range(n):
        pivot = max(range(col, n), key=lambda r: abs(m[r][col]))
        m[col], m[pivot] = m[pivot], m[col]
        for r in range(n):
            if r != col:
                f = m[r][col] / m[col][col]
                m[r] = [x - f * y for x, y in zip(m[r], m[col])]
    return [[x / m[r][r] for x in m[r][n:]] for r in range(n)]


class Surface:
    """Each marker component as a quadratic in (mu, epsilon), least squares over the grid's points."""

    COARSE = [(0.1 + 0.01 * i, 0.1 + 0.01 * j) for i in range(61) for j in range(61)]

    def __init__(self, points, means):
        pids = sorted(means)
        rows = [quadratic_terms(*points[p]) for p in pids]
        ata = [[sum(r[i] * r[j] for r in rows) for j in range(6)] for i in range(6)]
        aty = [[sum(r[i] * means[p][c] for r, p in zip(rows, pids)) for c in range(len(NAMES))] for i in range(6)]
        self.coefficients = solve(ata, aty)  # 6 x 24
        self.coarse = [self.at(*x) for x in self.COARSE]

    def at(self, mu, eps):
        t = quadratic_terms(mu, eps)
        return [sum(t[i] * self.coefficients[i][c] for i in range(6)) for c in range(len(NAMES))]

    def estimate(self, target):
        """The (mu, epsilon) in 0.1-0.7 whose predicted markers are nearest the target: a 0.01 grid,
        refined to 0.001 round its best."""
        k = min(range(len(self.COARSE)), key=lambda i: misfit(self.coarse[i], target))
        mu, eps = self.COARSE[k]
        fine = [(mu + 0.001 * i, eps + 0.001 * j) for i in range(-10, 11) for j in range(-10, 11)]
        fine = [x for x in fine if 0.1 <= x[0] <= 0.7 and 0.1 <= x[1] <= 0.7]
        return min(fine, key=lambda x: misfit(self.at(*x), target))


def summary(label, estimates):
    out = []
    for k, name in enumerate(("mu", "epsilon")):
        xs = [e[k] for e in estimates]
        sd = statistics.stdev(xs) if len(xs) > 1 else float("nan")
        miss = math.sqrt(statistics.fmean((x - TRUTH[name]) ** 2 for x in xs))
        out.append(f"{name} {statistics.fmean(xs):.3f} (sd {sd:.3f}, rms miss {miss:.3f})")
    return f"{label}: " + "; ".join(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("store", help="a store of studies/lining_twin_noisy_grid.json")
    ap.add_argument("--out", required=True, help="where the truth packings' markers are kept")
    ap.add_argument("--truth-packings", type=int, default=8)
    ap.add_argument("--scale", type=float, help="gravel diameter scale of the store's scene (default: the scene's)")
    ap.add_argument("--demcal", default=os.path.join(ROOT, "build", "app", "demcal"))
    ap.add_argument("--jobs", type=int, default=2)
    a = ap.parse_args()
    if a.truth_packings < 4:
        ap.error("--truth-packings must be at least 4 (the largest K compared)")
    if not os.path.isfile(a.store):
        sys.exit(f"{a.store}: no such store")
    os.makedirs(a.out, exist_ok=True)
    points, markers = read_grid(a.store)
    reps = sorted({r for (_, r) in markers})
    if len(points) < 6 or len(reps) < 4:
        sys.exit(f"{a.store}: {len(points)} points and {len(reps)} packings; the comparison needs >= 6 and 4")
    seeds = list(range(101, 101 + a.truth_packings))
    with ThreadPoolExecutor(a.jobs) as pool:
        truth = dict(zip(seeds, pool.map(lambda s: truth_markers(a.demcal, s, a.scale, a.out), seeds)))
    lost = [s for s, m in truth.items() if m is None]
    truth = {s: [m[n] for n in NAMES] for s, m in truth.items() if m is not None}
    print(f"{a.store}: {len(points)} points x {len(reps)} packings; truth on {len(truth)} packings"
          + (f" (lining lost on {lost})" if lost else ""))
    for k, r in ((1, 1), (1, 4), (2, 2), (4, 4)):
        if k > len(truth):
            print(f"K = {k}: only {len(truth)} truth packings kept their lining; raise --truth-packings")
            continue
        grid, surface = [], []
        models = []
        for rs in itertools.combinations(reps, r):
            means = model_means(points, markers, rs)
            models.append((means, Surface(points, means)))
        for ts in itertools.combinations(sorted(truth), k):
            target = mean([truth[s] for s in ts])
            for means, fitted in models:
                grid.append(grid_estimate(points, means, target))
                surface.append(fitted.estimate(target))
        print(f"K = {k} truth packings, R = {r} model packings, {len(grid)} choices")
        print("  " + summary("grid", grid))
        print("  " + summary("surface", surface))


if __name__ == "__main__":
    main()
