#!/usr/bin/env python3
"""Seed 001's contact-model table from a store of studies/seed001_fast.json or seed001_overnight.json.

One row per ranked point of the stage (default: 'table', each combination's calibrated point run on
several packings; a draft stage lists every point its searches evaluated): its rank in the stage,
the soil's sliding and rolling friction, the soil-steel friction and the adhesion parameter, the friction angle and
the plow forces as mean +- the 95 % t-interval half-width over the replicates, seed 001's angles,
the scores passed, and the errors of Rx, Ry, Rz against the soil channel's 612.71, 182.075 and
125.78 N (Rz is negative in demcal's axes: the body is drawn down). Reads the store read-only, so it
can run while the campaign writes.

  bench/seed001_table.py seed001_fast.sqlite                  # a Markdown table
  bench/seed001_table.py seed001_fast.sqlite --stage draft_jkr --csv
"""
import argparse
import json
import math
import sqlite3
import statistics
import sys

MEASURED = {"Rx": 612.71, "Ry": 182.075, "Rz": -125.78}
NUMBER = {"linear_spring_dashpot": 1, "hysteretic_linear_spring": 2, "hertz": 3,
          "linear_spring_coulomb": 1, "coulomb": 2, "mindlin_deresiewicz": 3,
          "none": 1, "linear_cohesion": 2, "jkr": 3}

# Two-sided 95 % Student t quantiles by degrees of freedom (1-10); the normal's beyond.
T95 = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228]


def interval(values):
    """Mean and the 95 % t-interval half-width (None with fewer than two values)."""
    if not values:
        return None, None
    mean = statistics.fmean(values)
    if len(values) < 2:
        return mean, None
    t = T95[len(values) - 2] if len(values) - 1 <= len(T95) else 1.96
    return mean, t * statistics.stdev(values) / math.sqrt(len(values))


def text(mean, half, digits=0):
    if mean is None:
        return "-"
    s = f"{mean:.{digits}f}"
    return s + (f" ± {half:.{digits}f}" if half is not None else "")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("db")
    ap.add_argument("--stage", default="table")
    ap.add_argument("--csv", action="store_true")
    args = ap.parse_args()
    try:
        con = sqlite3.connect(f"file:{args.db}?mode=ro", uri=True)
        rows = con.execute(
            "SELECT stage_rank, point_id, normal, tangential, adhesion, parameters, criteria_passed, criteria_total "
            "FROM stage_ranking WHERE stage = ? ORDER BY stage_rank", (args.stage,)).fetchall()
    except sqlite3.Error as e:
        sys.exit(f"{args.db}: {e}")
    if not rows:
        sys.exit(f"{args.db}: no ranked point of stage '{args.stage}' yet")
    head = ["rank", "combination", "friction", "rolling", "steel friction", "adhesion parameter", "phi_peak [deg]", "Rx [N]", "Ry [N]",
            "Rz [N]", "upsilon", "psi", "xi", "passed", "Rx error", "Ry error", "Rz error", "replicates"]
    out = []
    for rank, point, normal, tangential, adhesion, parameters, passed, total in rows:
        p = json.loads(parameters)
        values = {}
        for name, value in con.execute(
                "SELECT m.name, m.value FROM measurements AS m JOIN trials AS t ON t.id = m.trial_id "
                "WHERE t.point_id = ? AND t.status = 'complete' AND m.value IS NOT NULL", (point,)):
            values.setdefault(name, []).append(value)
        stats = {k: interval(values.get(k, [])) for k in
                 ["shear.phi_peak_deg", "plow.Rx.mean", "plow.Ry.mean", "plow.Rz.mean"]}
        means = {k: stats["plow." + k + ".mean"][0] for k in MEASURED}
        angles = ["-"] * 3
        if None not in means.values() and means["Rx"]:
            rx, ry, rz = means["Rx"], means["Ry"], -means["Rz"]
            angles = [f"{math.degrees(math.atan(ry / rx)):.1f}", f"{math.degrees(math.atan(rz / rx)):.1f}",
                      f"{math.degrees(math.atan(rz / ry)):.1f}" if ry else "-"]
        adhesion_value = {"linear_cohesion": p.get("cohesion_energy_density"), "jkr": p.get("surface_energy")}.get(adhesion)
        adhesion_text = "-" if adhesion_value is None else (
            f"{adhesion_value:.3g} J/m3" if adhesion == "linear_cohesion" else f"{adhesion_value:.3g} J/m2")
        errors = [f"{100 * (means[k] - v) / abs(v):+.0f} %" if means[k] is not None else "-" for k, v in MEASURED.items()]
        number = ".".join(str(NUMBER[m]) for m in (normal, tangential, adhesion))
        out.append([str(rank), f"{number} {normal} + {tangential} + {adhesion}", f"{p.get('friction', float('nan')):.3f}",
                    f"{p.get('rolling_friction', float('nan')):.3f}", f"{p.get('steel_friction', float('nan')):.3f}",
                    adhesion_text,
                    text(*stats["shear.phi_peak_deg"], 1), text(*stats["plow.Rx.mean"]), text(*stats["plow.Ry.mean"]),
                    text(*stats["plow.Rz.mean"]), *angles, f"{passed}/{total}", *errors,
                    str(len(values.get("plow.Rx.mean", [])))])
    if args.csv:
        print(",".join(head))
        for r in out:
            print(",".join('"' + c + '"' if "," in c else c for c in r))
        return
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for r in out:
        print("| " + " | ".join(r) + " |")


if __name__ == "__main__":
    main()
