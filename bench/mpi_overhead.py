#!/usr/bin/env python3
"""What `mpirun -np N demcal run` costs over `demcal run` on a study of short trials.

Writes studies/quickstart.json with LEVELS friction levels (2 x LEVELS trials of the 192-bead
blade, about 0.1 s each; a combination the kernel refuses is skipped) into a scratch directory, then runs it ROUNDS times each way, interleaved:
locally (2 jobs) and under `mpirun --oversubscribe -np RANKS` (RANKS - 1 worker ranks), and the same
pair on a one-level study of 2 trials for the fixed cost of starting and ending MPI. Also times
`demcal trial` on an empty request: starting one trial process, what every MPI trial pays.
Prints the best wall time of each (the machine may be shared: best of ROUNDS) and the load average.

  bench/mpi_overhead.py [--demcal build/app/demcal] [--levels 50] [--ranks 3] [--rounds 3] [--normal MODEL]

--normal replaces the study's normal model (hertz): linear_spring_dashpot has no per-process
memo of its damping to recompute in every trial process, as hertz's restitution-to-damping has.
"""
import argparse
import json
import sqlite3
import os
import pathlib
import subprocess
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent


def mpirun(ranks):
    words = ["mpirun", "--oversubscribe", "-np", str(ranks)]
    if os.geteuid() == 0:
        words.insert(1, "--allow-run-as-root")
    return words


def timed(cmd, **kw):
    start = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, **kw)
    return time.perf_counter() - start


def study_file(directory, levels, normal):
    study = json.loads((ROOT / "studies" / "quickstart.json").read_text())
    if normal:
        study["models"]["normal"] = [normal]
    study["name"] = f"mpi_overhead_{levels}"
    study["tests"] = [{"scene": str(ROOT / "studies" / "scenes" / "custom_blade.json")}]
    study["design"]["levels"] = levels
    study.pop("budget", None)
    path = pathlib.Path(directory) / f"overhead_{levels}.json"
    path.write_text(json.dumps(study))
    return path


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--demcal", default=str(ROOT / "build" / "app" / "demcal"))
    ap.add_argument("--levels", type=int, default=50)
    ap.add_argument("--ranks", type=int, default=3)
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--normal", default="")
    a = ap.parse_args()
    exe = str(pathlib.Path(a.demcal).resolve())
    load_before = os.getloadavg()[0]
    with tempfile.TemporaryDirectory() as d:
        best = {}
        for levels in (1, a.levels):
            study = study_file(d, levels, a.normal)
            for r in range(a.rounds):
                for way in ("local", "mpi"):
                    db = pathlib.Path(d) / f"{way}_{levels}_{r}.sqlite"
                    cmd = ([exe] if way == "local" else mpirun(a.ranks) + [exe]) + ["run", str(study), "--db", str(db)]
                    t = timed(cmd)
                    if levels == a.levels and r == 0:
                        trials = sqlite3.connect(db).execute("select count(*) from trials").fetchone()[0]
                    best[(way, levels)] = min(best.get((way, levels), t), t)
        spawn = min(timed([exe, "trial"], input=b'{"threads": 1, "tests": []}') for _ in range(20))
    n = trials
    fixed = best[("mpi", 1)] - best[("local", 1)]
    extra = best[("mpi", a.levels)] - best[("local", a.levels)]
    print(f"load average (1 min) before {load_before:.2f}, after {os.getloadavg()[0]:.2f}")
    print(f"{n} trials: local (2 jobs) {best[('local', a.levels)]:.2f} s, mpirun -np {a.ranks} {best[('mpi', a.levels)]:.2f} s")
    print(f"one level: local {best[('local', 1)]:.2f} s, mpirun -np {a.ranks} {best[('mpi', 1)]:.2f} s "
          f"(starting and ending MPI: {fixed:.2f} s)")
    print(f"extra campaign wall time per trial beyond that: {(extra - fixed) / n * 1000:.1f} ms "
          f"({a.ranks - 1} worker rank(s) against 2 jobs; a local trial takes {best[('local', a.levels)] / n * 2 * 1000:.0f} ms of wall time)")
    print(f"starting one trial process (demcal trial, empty request): {spawn * 1000:.1f} ms")


if __name__ == "__main__":
    main()
