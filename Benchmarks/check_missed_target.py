#!/usr/bin/python3
"""Checks that the benchmark fails on a missed target and names it: copies a
results file (and its scaling.csv), makes the default refined frame on the
338k-triangle mesh ten times slower, and regenerates the report from the
copy. Exits 0 only when the report then exits 1 and names that target.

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


def main(results, work):
    os.makedirs(work, exist_ok=True)
    with open(results, newline="") as f:
        rows = list(csv.DictReader(f))
    slowed = 0
    for r in rows:
        if r["mesh"] == "elephant-x1" and r["method"] == "Refined" and int(r["iterations"]) == DEFAULT_ITERATIONS \
                and int(r.get("acceleration", 0)) == DEFAULT_ACCELERATION and float(r["normal_weight"]) == 0.0:
            r["frame_s"] = repr(10 * float(r["frame_s"]))
            slowed += 1
    if slowed != 1:
        print("expected one default Refined row at elephant-x1, found", slowed)
        return 2
    tampered = os.path.join(work, "results.csv")
    with open(tampered, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    scaling = os.path.join(os.path.dirname(os.path.abspath(results)), "scaling.csv")
    if os.path.exists(scaling):
        shutil.copy(scaling, os.path.join(work, "scaling.csv"))
    done = subprocess.run([sys.executable, os.path.join(HERE, "benchmark.py"), "--report-only", tampered,
                           "--report", os.path.join(work, "report")], stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, universal_newlines=True)
    print(done.stdout, end="")
    named = "target missed: elephant-x1 Refined (default) frame / plain N = 5 frame" in done.stdout
    print("the report exited with %d and %s the slowed target" % (done.returncode, "named" if named else "did not name"))
    return 0 if done.returncode == 1 and named else 1


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:3]))
