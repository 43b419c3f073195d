#!/usr/bin/env python3
"""Checks or regenerates the measured numbers that example scene files state in their comments.

An example's "comment" ends with a generated sentence and its "_measured" block holds the same numbers
with the result path each comes from (kernel/scenes/example_record.hpp gives the format; the test suite
checks the "ci" examples with the same rules). This script runs each example as the record is taken
(one thread, no bed cache, no file output), says which numbers are stale, and with --write rewrites
the block and the sentence from the run.

  bench/example_comments.py                    # check every example with a record (long: minutes)
  bench/example_comments.py --write            # regenerate them all
  bench/example_comments.py --run ci FILE...   # only some files, or only one run class
Exit code: 0 up to date (or written), 1 stale, 2 a run failed.
"""
import argparse
import json
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SENTENCE_START = "Measured by `demcal simulate`"


def number_text(v):
    if isinstance(v, bool) or v is None:
        return json.dumps(v)
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        return "%.3g" % v
    return json.dumps(v)


def rounded(v):
    """3 significant digits; integers (and floats with integer values) exactly."""
    if isinstance(v, float):
        if v == int(v) and abs(v) < 1e15:
            return int(v)
        return float("%.3g" % v)
    return v


def sentence(record):
    parts = []
    for v in record.get("values", []):
        text = v.get("label", "") + " " + number_text(v.get("value"))
        if v.get("unit"):
            text += " " + v["unit"]
        parts.append(text)
    return SENTENCE_START + " (1 thread, no cache): " + ", ".join(parts) + "."


def value_at(result, path):
    node = result
    for part in path.strip("/").split("/"):
        if isinstance(node, list):
            node = node[int(part)] if part.isdigit() and int(part) < len(node) else None
        elif isinstance(node, dict):
            node = node.get(part)
        else:
            node = None
        if node is None:
            return None
    return node


def run_input(scene):
    run = dict(scene)
    run["threads"] = 1
    run.pop("output", None)
    if scene.get("test") not in ("custom", "lining"):
        run["cache"] = False
    return run


def run_example(path, scene, demcal):
    # Next to the original, so paths in it (an STL) resolve as they do for the file itself.
    tmp = os.path.join(os.path.dirname(path), "." + os.path.basename(path) + ".record.json")
    with open(tmp, "w") as f:
        json.dump(run_input(scene), f)
    try:
        env = dict(os.environ, OMP_WAIT_POLICY="passive", OMP_NUM_THREADS="1")
        done = subprocess.run([demcal, "simulate", tmp], capture_output=True, text=True, env=env)
    finally:
        os.remove(tmp)
    try:
        return json.loads(done.stdout)
    except json.JSONDecodeError:
        sys.stderr.write(f"{path}: demcal simulate exited {done.returncode} without a result:\n{done.stderr}")
        return None


def stale_lines(scene, result):
    lines = []
    record = scene.get("_measured", {})
    for v in record.get("values", []):
        now = rounded(value_at(result, v["path"]))
        if now != v.get("value"):
            lines.append(f"{v.get('label', v['path'])} ({v['path']}): the comment says "
                         f"{number_text(v.get('value'))}, a run gives {number_text(now)}")
    if not scene.get("comment", "").endswith(sentence(record)):
        lines.append(f'the comment does not end with the sentence its _measured block gives: "{sentence(record)}"')
    return lines


def regenerated(scene, result):
    for v in scene["_measured"]["values"]:
        v["value"] = rounded(value_at(result, v["path"]))
    comment = scene.get("comment", "")
    at = comment.find(SENTENCE_START)
    if at >= 0:
        comment = comment[:at]
    comment = comment.rstrip(" ")
    scene["comment"] = (comment + " " if comment else "") + sentence(scene["_measured"])
    return scene


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("files", nargs="*", help="example scene files (default: studies/scenes/*.json)")
    ap.add_argument("--write", action="store_true", help="rewrite the records and sentences from the runs")
    ap.add_argument("--run", choices=["ci", "long"], help="only the examples of this run class")
    ap.add_argument("--demcal", default=os.path.join(ROOT, "build", "app", "demcal"), help="the demcal program")
    args = ap.parse_args()
    files = args.files or sorted(os.path.join(ROOT, "studies", "scenes", f)
                                 for f in os.listdir(os.path.join(ROOT, "studies", "scenes")) if f.endswith(".json"))
    status = 0
    for path in files:
        with open(path) as f:
            scene = json.load(f)
        record = scene.get("_measured")
        if record is None or (args.run and record.get("run") != args.run):
            continue
        result = run_example(path, scene, args.demcal)
        if result is None:
            status = 2
            continue
        lines = stale_lines(scene, result)
        name = os.path.relpath(path, ROOT)
        if not lines:
            print(f"{name}: up to date")
        elif args.write:
            with open(path, "w") as f:
                json.dump(regenerated(scene, result), f, indent=1, ensure_ascii=False)
                f.write("\n")
            print(f"{name}: rewritten ({len(lines)} stale)")
        else:
            status = max(status, 1)
            for line in lines:
                print(f"{name}: {line}")
    if status == 1:
        print("regenerate: bench/example_comments.py --write [FILE...]")
    return status


if __name__ == "__main__":
    sys.exit(main())
