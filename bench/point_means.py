#!/usr/bin/env python3
"""Each design point's replicate mean and standard error of chosen measurements, from a results store.

  bench/point_means.py STORE [--measurements NAME,NAME,...] [--digits D]

One row per point (its parameters, sorted), the complete trials only; the default measurements are a
draft scene's Rx, Ry, Rz and the ratios n = Ry/Rx and m = Rz/Rx. The standard error is the
replicates' standard deviation over the square root of their count (blank for one replicate).
"""
import argparse
import json
import math
import os
import sqlite3
import statistics
import sys

DEFAULT = "Rx.mean,Ry.mean,Rz.mean,n,m"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("store")
    ap.add_argument("--measurements", default=DEFAULT, help=f"comma-separated measurement names (default {DEFAULT})")
    ap.add_argument("--digits", type=int, default=4, help="significant digits (default 4)")
    a = ap.parse_args()
    if not os.path.isfile(a.store):
        sys.exit(f"{a.store}: no such store")
    names = [n for n in a.measurements.split(",") if n]
    db = sqlite3.connect(f"file:{a.store}?mode=ro", uri=True)
    points = {pid: json.loads(p) for pid, p in db.execute("select id, parameters from points")}
    keys = sorted({k for p in points.values() for k in p})
    known = {n for (n,) in db.execute("select distinct name from measurements")}
    missing = [n for n in names if n not in known]
    if missing:
        sys.exit(f"{a.store}: no measurement {', '.join(missing)}; it has {', '.join(sorted(known))}")
    print(" | ".join(keys + names + ["replicates"]))
    for pid, p in sorted(points.items(), key=lambda kv: tuple(kv[1].get(k, 0.0) for k in keys)):
        rows = []
        for (tid,) in db.execute("select id from trials where point_id = ? and status = 'complete'", (pid,)):
            rows.append(dict(db.execute("select name, value from measurements where trial_id = ?", (tid,))))
        if not rows:
            continue
        cells = [f"{p[k]:.{a.digits}g}" if k in p else "" for k in keys]
        for n in names:
            xs = [r[n] for r in rows if r.get(n) is not None]
            if not xs:
                cells.append("")
            elif len(xs) == 1:
                cells.append(f"{xs[0]:.{a.digits}g}")
            else:
                se = statistics.stdev(xs) / math.sqrt(len(xs))
                cells.append(f"{statistics.fmean(xs):.{a.digits}g} ± {se:.2g}")
        print(" | ".join(cells + [str(len(rows))]))


if __name__ == "__main__":
    main()
