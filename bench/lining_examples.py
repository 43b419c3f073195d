#!/usr/bin/env python3
"""Runs every lining example (studies/*lining*.json, studies/scenes/lining*.json) and checks what its
comment and docs/lining.md claim, printing the figures the docs quote. The cheap claim (the twin scene
itself) is also checked by the test suite (LiningExamples.*); this script adds the long ones.

  bench/lining_examples.py                       # everything (about 20 minutes on 2 shared cores)
  bench/lining_examples.py --only twin margin    # parts: twin margin packings ceres grid seed002
  bench/lining_examples.py --write-targets       # regenerate studies/lining_twin_targets.csv (twin only)

Claims checked:
  twin      studies/scenes/lining_twin_small.json completes (the lining holds), its markers are the
            targets file's (studies/lining_twin_targets.csv, to 1e-6 m: the file holds 10 digits of the
            same deterministic run), and 1 and 2 threads give markers within the 0.5 mm tolerance.
  margin    the twin scene at 5 times its surcharge, at the same loading rate, still completes, and on
            two other packings (seeds 5, 7) the lining holds to at least 1.5 times the twin's load.
  packings  the lining holds at the twin's load on other packings (seeds 5, 7, and seed 6 with the time
            step changed by 1e-9, which re-draws the pour's chaotic flow); the marker differences
            between them are printed as figures, not claims.
  ceres     studies/lining_twin_ceres.json recovers the truth (mu 0.5, epsilon 0.6) within 2 of its
            standard errors.
  grid      studies/lining_twin_grid.json ranks first a grid point next to the truth (mu in 0.4-0.55).
  seed002   studies/scenes/lining_seed002.json ends unstable (the lining collapses at this resolution).
Exit code: 0 every claim holds, 1 a claim does not, 2 a run failed.
"""
import argparse
import copy
import itertools
import json
import os
import sqlite3
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TWIN = os.path.join(ROOT, "studies", "scenes", "lining_twin_small.json")
TARGETS = os.path.join(ROOT, "studies", "lining_twin_targets.csv")
TRUTH = {"mu": 0.5, "epsilon": 0.6}
TOLERANCE_M = 0.0005  # the twin studies' target tolerance [m]
CSV_MATCH_M = 1e-6    # the targets file against a fresh run [m]

TARGETS_HEADER = """# TWIN EXPERIMENT, NOT LAB DATA. Marker displacements [m] computed by demcal with
#   bench/lining_examples.py --write-targets   (demcal simulate studies/scenes/lining_twin_small.json, 1 thread)
# at the gravel's mu = 0.5, epsilon = 0.6 (its interactions[0]) on the bed prepared at mu = epsilon = 0.55, seed 6.
# The identification studies (lining_twin_ceres.json, lining_twin_grid.json) should recover mu = 0.5, epsilon = 0.6.
"""

failures = []


def claim(ok, text):
    print(("  ok    " if ok else "  FAIL  ") + text, flush=True)
    if not ok:
        failures.append(text)


def env():
    return dict(os.environ, OMP_WAIT_POLICY="passive")


def simulate(demcal, scene, name, threads=1):
    """Runs a scene (a dict) with `threads` threads and no file output; returns the result and wall time."""
    run = copy.deepcopy(scene)
    run["threads"] = threads
    run.pop("output", None)
    with tempfile.NamedTemporaryFile("w", suffix=".json", dir=os.path.dirname(TWIN), prefix="." + name,
                                     delete=False) as f:
        json.dump(run, f)
        path = f.name
    try:
        start = time.time()
        done = subprocess.run([demcal, "simulate", path], capture_output=True, text=True, env=env())
        wall = time.time() - start
    finally:
        os.remove(path)
    try:
        return json.loads(done.stdout), wall
    except json.JSONDecodeError:
        sys.stderr.write(f"{name}: demcal simulate exited {done.returncode} without a result:\n{done.stderr}")
        sys.exit(2)


def markers(result):
    m = result.get("measurements", {}).get("markers", {})
    return {(int(k), c): m[k][c] for k in m for c in ("dx", "dy")}


def max_difference(a, b):
    return max(abs(a[k] - b[k]) for k in a) if a and b and a.keys() == b.keys() else float("inf")


def read_targets():
    out = {}
    with open(TARGETS) as f:
        for line in f:
            if line.startswith("#") or line.startswith("marker") or not line.strip():
                continue
            k, dx, dy = line.strip().split(",")
            out[(int(k), "dx")], out[(int(k), "dy")] = float(dx), float(dy)
    return out


def describe(name, result, wall):
    lc = result.get("series", {}).get("load_curve", {})
    ov = result.get("measurements", {}).get("ovalisation")
    print(f"  {name}: {result['status']}{' (' + result['reason'] + ')' if result.get('reason') else ''}; "
          f"ovalisation before load {result.get('ovalisation_before_load', float('nan')):.4f}, at the end "
          f"{ov if ov is not None else (lc.get('ovalisation') or [float('nan')])[-1]:.4f}; "
          f"{result['cost']['particles']} discs, {result['cost']['steps']} steps, {wall:.1f} s wall", flush=True)


def twin(demcal, write_targets):
    print("twin: studies/scenes/lining_twin_small.json")
    scene = json.load(open(TWIN))
    one, wall1 = simulate(demcal, scene, "twin1", 1)
    describe("1 thread", one, wall1)
    two, wall2 = simulate(demcal, scene, "twin2", 2)
    describe("2 threads", two, wall2)
    if write_targets and one["status"] == "complete":
        with open(TARGETS, "w") as f:
            f.write(TARGETS_HEADER + "marker,dx_m,dy_m\n")
            for k in range(1, 13):
                f.write(f"{k},{markers(one)[(k, 'dx')]:.10g},{markers(one)[(k, 'dy')]:.10g}\n")
        print(f"  wrote {os.path.relpath(TARGETS, ROOT)}")
    claim(one["status"] == "complete", "the twin scene completes (the lining holds)")
    d = max_difference(markers(one), read_targets())
    claim(d < CSV_MATCH_M, f"its markers are the targets file's (largest difference {d * 1e3:.2e} mm)")
    d = max_difference(markers(one), markers(two))
    claim(d < TOLERANCE_M, f"1 and 2 threads: markers within 0.5 mm (largest difference {d * 1e3:.4f} mm)")
    return scene, one


def margin(demcal):
    print("margin: the twin scene at 5 x its surcharge, the same loading rate, on three packings")
    scene = json.load(open(TWIN))
    force = scene["surcharge"]["force"]
    length = scene["surcharge"].get("length", 0.143)  # the scene's default lining length [m]
    for seed in (scene["preparation"]["seed"], 5, 7):
        loaded = copy.deepcopy(scene)
        loaded["preparation"]["seed"] = seed
        s = loaded["surcharge"]
        s["force"], s["ramp_time"] = 5 * force, 5 * s["ramp_time"]
        result, wall = simulate(demcal, loaded, f"margin{seed}", 1)
        describe(f"seed {seed}, {s['force']:g} N", result, wall)
        lc = result["series"]["load_curve"]
        for fraction in (0.2, 0.4, 0.6, 0.8, 1.0):
            at = [i for i, q in enumerate(lc["surcharge_per_metre"]) if q * length >= fraction * s["force"] * (1 - 1e-9)]
            if at:
                print(f"    {fraction * s['force']:6.0f} N: ovalisation {lc['ovalisation'][at[0]]:.3f}, vertical "
                      f"diameter change {lc['vertical_diameter_change'][at[0]] * 1e3:.2f} mm")
        reached = max(lc["surcharge_per_metre"]) * length
        if seed == scene["preparation"]["seed"]:
            claim(result["status"] == "complete", f"the twin's packing holds at 5 x its surcharge ({s['force']:g} N)")
        # 1.5: the least margin docs/lining.md states over the packings tried.
        claim(result["status"] == "complete" or reached >= 1.5 * force,
              f"seed {seed}: the lining holds to {reached:.0f} N, at least 1.5 x the twin's {force:g} N")


def packings(demcal, reference):
    print("packings: the twin at other packings")
    scene = json.load(open(TWIN))
    runs = {f"seed {scene['preparation']['seed']}": reference}
    for seed in (5, 7):
        other = copy.deepcopy(scene)
        other["preparation"]["seed"] = seed
        runs[f"seed {seed}"], wall = simulate(demcal, other, f"seed{seed}", 1)
        describe(f"seed {seed}", runs[f"seed {seed}"], wall)
    nudged = copy.deepcopy(scene)
    nudged["time_step"]["factor"] *= 1 + 1e-9
    runs["time step x (1 + 1e-9)"], wall = simulate(demcal, nudged, "nudged", 1)
    describe("time step x (1 + 1e-9)", runs["time step x (1 + 1e-9)"], wall)
    for name, result in runs.items():
        claim(result["status"] == "complete", f"{name}: the lining holds at the twin's surcharge on this packing")
    for (a, ra), (b, rb) in itertools.combinations(runs.items(), 2):
        ma, mb = markers(ra), markers(rb)
        if not ma or not mb:
            print(f"    {a} / {b}: not both complete")
            continue
        diffs = [abs(ma[k] - mb[k]) for k in ma]
        rms = (sum(x * x for x in diffs) / len(diffs)) ** 0.5
        print(f"    {a} / {b}: markers differ by {max(diffs) * 1e3:.2f} mm at most, {rms * 1e3:.2f} mm rms")


def run_study(demcal, study, jobs=2):
    db = tempfile.mktemp(suffix=".sqlite", prefix="demcal_lining_")
    start = time.time()
    done = subprocess.run([demcal, "run", study, "--db", db, "--jobs", str(jobs)], capture_output=True, text=True,
                          env=env())
    wall = time.time() - start
    print("\n".join("    " + line for line in done.stderr.splitlines() if line.startswith("demcal run") or
                    line.startswith("  ")), flush=True)
    if done.returncode != 0:
        sys.stderr.write(f"{study}: demcal run exited {done.returncode}:\n{done.stderr}")
        sys.exit(2)
    return sqlite3.connect(db), wall


def ceres(demcal):
    print("ceres: studies/lining_twin_ceres.json")
    con, wall = run_study(demcal, os.path.join(ROOT, "studies", "lining_twin_ceres.json"))
    status, message, evaluations, result = con.execute(
        "select status, message, evaluations, result from optimizer_runs").fetchone()
    result = json.loads(result)
    counts = dict(con.execute("select status, count(*) from trials group by status").fetchall())
    print(f"  {status} after {evaluations} evaluations in {wall:.0f} s wall; trials {counts}")
    best, errors = result.get("best", {}), result.get("standard_errors", {})
    for name, truth in TRUTH.items():
        if name not in best or name not in errors:
            claim(False, f"{name}: no estimate with a standard error ({result.get('uncertainty', message)})")
            continue
        off = best[name] - truth
        claim(abs(off) <= 2 * errors[name], f"{name} = {best[name]:.3f} +- {errors[name]:.3f} (truth {truth}, "
              f"{100 * off / truth:+.1f} %): the truth within 2 standard errors")


def grid(demcal):
    print("grid: studies/lining_twin_grid.json")
    con, wall = run_study(demcal, os.path.join(ROOT, "studies", "lining_twin_grid.json"))
    counts = dict(con.execute("select status, count(*) from trials group by status").fetchall())
    print(f"  {wall:.0f} s wall; trials {counts}")
    unstable = con.execute("select p.parameters, t.reason from trials t join points p on p.id = t.point_id "
                           "where t.status != 'complete' order by p.id").fetchall()
    for parameters, reason in unstable:
        print(f"    not complete: {parameters}: {reason}")
    rows = con.execute("select rank, parameters, objective from ranking where objective is not null "
                       "order by rank limit 5").fetchall()
    for rank, parameters, objective in rows:
        print(f"    rank {rank}: {parameters}, eq. 20 error {objective:.3f}")
    best = json.loads(rows[0][1]) if rows else {}
    claim(bool(best) and 0.4 - 1e-9 <= best.get("mu", -1) <= 0.55 + 1e-9,
          f"the best-ranked grid point {best} has a mu next to the truth (0.4 or 0.55)")


def seed002(demcal):
    print("seed002: studies/scenes/lining_seed002.json")
    result, wall = simulate(demcal, json.load(open(os.path.join(ROOT, "studies", "scenes", "lining_seed002.json"))),
                            "seed002", 2)
    describe("2 threads", result, wall)
    claim(result["status"] == "unstable", "the full-load seed 002 scene at gravel x 3 loses its lining")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parts = ["twin", "margin", "packings", "ceres", "grid", "seed002"]
    ap.add_argument("--only", nargs="+", choices=parts, help="these parts only (default: all; twin with --write-targets)")
    ap.add_argument("--write-targets", action="store_true", help="rewrite the twin's targets file from its run")
    ap.add_argument("--demcal", default=os.path.join(ROOT, "build", "app", "demcal"))
    args = ap.parse_args()
    if args.only is None:
        args.only = ["twin"] if args.write_targets else parts
    reference = None
    if "twin" in args.only or "packings" in args.only or args.write_targets:
        _, reference = twin(args.demcal, args.write_targets)
    if "margin" in args.only:
        margin(args.demcal)
    if "packings" in args.only:
        packings(args.demcal, reference)
    if "ceres" in args.only:
        ceres(args.demcal)
    if "grid" in args.only:
        grid(args.demcal)
    if "seed002" in args.only:
        seed002(args.demcal)
    print(f"{len(failures)} claim(s) failed" if failures else "every claim holds")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
