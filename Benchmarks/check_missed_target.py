#!/usr/bin/python3
"""Checks that the benchmark fails on a missed target and names it: copies a
results file with the cost rounds and scaling rounds beside it, regenerates
the report from the copy as it is and then with the default refined frame on
the 338k-triangle mesh made ten times slower (in results.csv and in every
cost round). Exits 0 only when the untouched report does not name that
target and the slowed one exits 1 and names it.

    check_missed_target.py <results.csv> <work dir>
"""
import csv
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from benchmark import DEFAULT_ACCELERATION, DEFAULT_ITERATIONS  # noqa: E402

MESH = "elephant-x1"
TARGET = "target missed: %s Refined (default) frame / plain N = 5 frame" % MESH
DEFAULT_LABEL = "Refined-N%d-AA%d" % (DEFAULT_ITERATIONS, DEFAULT_ACCELERATION)


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def write(path, rows):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()), lineterminator="\n")
        w.writeheader()
        w.writerows(rows)


def report(folder):
    done = subprocess.run([sys.executable, os.path.join(HERE, "benchmark.py"), "--report-only",
                           os.path.join(folder, "results.csv"), "--report", os.path.join(folder, "report")],
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
    return done.returncode, done.stdout


def main(results, work):
    beside = os.path.dirname(os.path.abspath(results))
    untouched, slowed = os.path.join(work, "untouched"), os.path.join(work, "slowed")
    for folder in (untouched, slowed):
        os.makedirs(folder, exist_ok=True)
        for name in ("results.csv", "cost.csv", "scaling.csv"):
            source = results if name == "results.csv" else os.path.join(beside, name)
            if os.path.exists(source):
                shutil.copy(source, os.path.join(folder, name))
    rows = read(results)
    hits = 0
    for r in rows:
        if r["mesh"] == MESH and r["method"] == "Refined" and int(r["iterations"]) == DEFAULT_ITERATIONS \
                and int(r.get("acceleration", 0)) == DEFAULT_ACCELERATION and float(r["normal_weight"]) == 0.0 \
                and int(r.get("middle_iterations", 0)) == 0:
            r["frame_s"] = repr(10 * float(r["frame_s"]))
            hits += 1
    if hits != 1:
        print("expected one default Refined row at %s, found %d" % (MESH, hits))
        return 2
    write(os.path.join(slowed, "results.csv"), rows)
    cost = os.path.join(slowed, "cost.csv")
    if os.path.exists(cost):
        rounds = read(cost)
        for r in rounds:
            if r["mesh"] == MESH and r["method"] == DEFAULT_LABEL:
                r["frame_s"] = repr(10 * float(r["frame_s"]))
        write(cost, rounds)
    code, out = report(untouched)
    if TARGET in out:
        print(out, end="")
        print("the untouched report already names the target, so slowing it proves nothing")
        return 1
    code, out = report(slowed)
    print(out, end="")
    named = TARGET in out
    print("the report exited with %d and %s the slowed target" % (code, "named" if named else "did not name"))
    return 0 if code == 1 and named else 1


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:3]))
