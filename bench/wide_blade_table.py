#!/usr/bin/env python3
"""The wide blade against the McKyes/Reece equation, on one DEM soil (docs/soil-mechanics.md).

Runs the soil's direct shear (peak c and phi) and its interface shear against steel (delta, c_a),
then the wide blade of studies/scenes/wide_blade_soil.json at each rake angle and depth with those
numbers in its "theory" block, and prints the table in Markdown: the DEM's draft per metre of width
over the first cut and over the steady window, the equation's, their ratios, and the cost of each run
(spheres, steps, CPU seconds of the demcal process).

  bench/wide_blade_table.py                       # rakes 45 60 75 90 deg, depths 0.04 0.06 m
  bench/wide_blade_table.py --rakes 60 --depths 0.06 --jobs-dir /tmp/wb
One thread per run (OMP_NUM_THREADS=1); the blade runs share one cached bed (in --jobs-dir).
"""
import argparse
import json
import os
import resource
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENES = os.path.join(ROOT, "studies", "scenes")


def simulate(demcal, scene, path):
    """Runs `demcal simulate` on `scene` (written to `path`); returns (result, CPU seconds)."""
    with open(path, "w") as f:
        json.dump(scene, f, indent=1)
    env = dict(os.environ, OMP_NUM_THREADS="1", OMP_WAIT_POLICY="passive")
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    out = subprocess.run([demcal, "simulate", path], env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    # A run that ends short of "complete" (a draft trace still rising: no_steady_window) exits 1 with
    # its result on stdout; only a run without a result is a failure.
    if not out.stdout.strip():
        sys.exit(f"{path}: demcal simulate failed: {out.stderr.strip()[-2000:]}")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return json.loads(out.stdout), cpu


def load(name):
    with open(os.path.join(SCENES, name)) as f:
        return json.load(f)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--demcal", default=os.path.join(ROOT, "build", "app", "demcal"))
    p.add_argument("--rakes", type=float, nargs="+", default=[45, 60, 75, 90])
    p.add_argument("--depths", type=float, nargs="+", default=[0.04, 0.06])
    p.add_argument("--jobs-dir", default="wide_blade_runs", help="scene copies, results and the bed cache")
    p.add_argument("--thickness", type=float, help="blade thickness [m] instead of the scene's")
    p.add_argument("--shear-result", help="a result of wide_blade_soil_shear.json already run (skips the run)")
    p.add_argument("--steel-result", help="a result of wide_blade_soil_steel.json already run (skips the run)")
    a = p.parse_args()
    os.makedirs(a.jobs_dir, exist_ok=True)

    rows = []
    def shear_run(result, scene, copy):
        if result:
            with open(result) as f:
                return json.load(f), float("nan")
        return simulate(a.demcal, load(scene), os.path.join(a.jobs_dir, copy))

    shear, shear_cpu = shear_run(a.shear_result, "wide_blade_soil_shear.json", "shear.json")
    steel, steel_cpu = shear_run(a.steel_result, "wide_blade_soil_steel.json", "steel.json")
    for r, cpu, what in ((shear, shear_cpu, "soil-soil"), (steel, steel_cpu, "soil-steel")):
        m = r["measurements"]
        print(f"{what} shear: status {r['status']}, phi_peak {m['phi_peak_deg']:.1f} deg, c_peak {m['cohesion_peak']:.0f} Pa, "
              f"R^2 {m['r_squared_peak']:.3f}, phi_residual {m['phi_residual_deg']:.1f} deg, porosity {m['porosity']:.3f}; "
              f"{r['bed']['particles']} spheres, {r['cost']['steps']} steps, {cpu:.0f} CPU s")
    phi = shear["measurements"]["phi_peak_deg"]
    # A cohesionless soil's fitted line may cross the axis just below zero: the equation takes c >= 0.
    c = max(0.0, shear["measurements"]["cohesion_peak"])
    delta = steel["measurements"]["phi_peak_deg"]
    c_a = max(0.0, steel["measurements"]["cohesion_peak"])
    print(f"theory inputs: phi {phi:.2f} deg, c {c:.0f} Pa, delta {delta:.2f} deg, c_a {c_a:.0f} Pa\n")

    print("| rake α [°] | depth [m] | DEM first cut [N/m] | DEM steady [N/m] | McKyes H/w [N/m] | first cut / theory | "
          "steady / theory | β [°] | status | spheres | steps | CPU s |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for depth in a.depths:
        for rake in a.rakes:
            scene = load("wide_blade_soil.json")
            scene["tool"]["rake_angle_deg"] = rake
            if a.thickness:
                scene["tool"]["thickness"] = a.thickness
            scene["depth"] = depth
            scene["theory"] = {"phi_deg": phi, "cohesion": c, "delta_deg": delta, "adhesion": c_a}
            scene["cache"] = {"dir": os.path.abspath(os.path.join(a.jobs_dir, "cache"))}
            name = f"blade_{int(rake)}_{int(round(depth * 1000))}mm_{scene['tool'].get('thickness', 0.01) * 1000:g}mm"
            r, cpu = simulate(a.demcal, scene, os.path.join(a.jobs_dir, name + ".json"))
            with open(os.path.join(a.jobs_dir, name + ".result.json"), "w") as f:
                json.dump(r, f, indent=1)
            m = r["measurements"]
            print(f"| {rake:g} | {depth:g} | {m['initial_draft_per_width']:.0f} | {m['draft_per_width']:.0f} | "
                  f"{m['theory_draft_per_width']:.0f} | {m['initial_draft_to_theory']:.2f} | {m['draft_to_theory']:.2f} | "
                  f"{m['theory_beta_deg']:.1f} | {r['status']} | {r['cost']['particles']} | {r['cost']['steps']} | {cpu:.0f} |", flush=True)
            rows.append(r)
    return 0


if __name__ == "__main__":
    sys.exit(main())
