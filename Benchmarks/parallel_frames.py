"""Frames in parallel: the elephant's four poses, each Loop-subdivided once
(338k triangles), played by the Isometric Temporal Interpolator through
Examples/frames_in_parallel.py on 1 and 2 MPI ranks at one thread each, and
on 1 rank with every core for comparison. Each run is repeated in
alternating rounds (this virtual machine drifts between runs); the report
gives the median frames per second. Used by benchmark.py."""
import csv
import math
import os
import re
from statistics import median
import subprocess

from csv_append import appending

FIELDS = ["ranks", "threads", "frames", "setups", "seconds", "fps"]
# (ranks, threads per rank); 0 threads: every core.
SETUPS = [(1, 1), (2, 1), (1, 0)]
POSES = ["reference", "1", "2", "3"]
RESAMPLE = 10
ROUNDS = 3
DONE = re.compile(r"wrote (\d+) frames on (\d+) ranks \((\d+) segment setups in all\) in ([0-9.]+) s")


def keyframes(shared, out, subdivide):
    """The subdivided poses (written once by subdivide(levels, prefix, {suffix: path}))."""
    prefix = os.path.join(out, "meshes", "elephant-x1-pose")
    poses = {p: os.path.join(shared, "elephant", "elephant-pose-%s.ply" % p) for p in POSES}
    made = ["%s-%s.ply" % (prefix, p) for p in POSES]
    if not all(os.path.exists(f) for f in made):
        subdivide(1, prefix, poses)
    return made


def measure(build, root, out_csv, poses, env, run):
    """Runs every setup ROUNDS times, appending one row per run to out_csv."""
    plugin = os.path.join(build, "lib", "paraview-5.11", "plugins", "IsometricMorph", "IsometricMorph.so")
    example = os.path.join(root, "Examples", "frames_in_parallel.py")
    with appending(out_csv, FIELDS) as (f, w):
        for _ in range(ROUNDS):
            for ranks, threads in SETUPS:
                here = dict(env)
                for name in ("VTK_SMP_MAX_THREADS", "OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS"):
                    if threads:
                        here[name] = str(threads)
                    else:
                        here.pop(name, None)
                frames = os.path.join(os.path.dirname(out_csv), "frames")
                done = run(["mpiexec", "--allow-run-as-root", "--oversubscribe", "-n", str(ranks), "pvbatch",
                            "--symmetric", example, plugin, frames, "--resample", str(RESAMPLE)] + poses,
                           env=here, capture_output=True, text=True)
                found = DONE.search(done.stdout)
                if not found or int(found.group(2)) != ranks:
                    raise RuntimeError("frames_in_parallel.py printed no result:\n" + done.stdout + done.stderr)
                frames_n, seconds = int(found.group(1)), float(found.group(4))
                w.writerow({"ranks": ranks, "threads": threads, "frames": frames_n, "setups": found.group(3),
                            "seconds": seconds, "fps": frames_n / seconds})
                print(found.group(0), "(%s threads per rank)" % (threads or "all"), flush=True)


def read(path):
    """The rows of parallel.csv; raises ValueError on anything malformed."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    for i, r in enumerate(rows):
        for key in FIELDS:
            try:
                r[key] = float(r[key])
            except (KeyError, TypeError, ValueError):
                raise ValueError("%s row %d: %s is not a number" % (path, i + 1, key))
            if not math.isfinite(r[key]) or (r[key] <= 0 and key not in ("threads", "setups")):
                raise ValueError("%s row %d: %s is not a positive number" % (path, i + 1, key))
    if not rows:
        raise ValueError("%s: no rows" % path)
    return rows


def section(rows, cores):
    """The report's section: median frames per second per setup."""
    lines = ["", "## Frames in parallel", "",
             "`mpiexec -n N pvbatch --symmetric Examples/frames_in_parallel.py`: the elephant's four poses",
             "(reference, 1, 2, 3), each Loop-subdivided once (338,552 triangles), played by the Isometric",
             "Temporal Interpolator with ResampleFactor %d (the default Refined morph). Each rank computes a" % RESAMPLE,
             "contiguous share of the time steps and writes them (zlib-compressed .vtp); the time is the",
             "slowest rank's, from its first frame asked to its last written, set-ups included. One thread",
             "per rank is VTK_SMP_MAX_THREADS=OMP_NUM_THREADS=OPENBLAS_NUM_THREADS=1; \"all\" is the default",
             "(%d cores here). Median of the rounds, which alternate the set-ups." % cores, "",
             "| ranks | threads per rank | frames | segment set-ups (all ranks) | time (s) | frames per second | rounds |",
             "|---|---|---|---|---|---|---|"]
    base = None
    for ranks, threads in SETUPS:
        mine = [r for r in rows if r["ranks"] == ranks and r["threads"] == threads]
        if not mine:
            continue
        fps = median([r["fps"] for r in mine])
        base = fps if (ranks, threads) == SETUPS[0] else base
        lines.append("| %d | %s | %d | %d | %.3g | %.3g%s | %d |" % (
            ranks, threads or "all", mine[0]["frames"], mine[0]["setups"], median([r["seconds"] for r in mine]),
            fps, " (%.2fx)" % (fps / base) if base and (ranks, threads) != SETUPS[0] else "", len(mine)))
    return lines + [""]
