#!/usr/bin/python3
"""Runs the benchmark (one MorphBenchmark process per mesh and method, so each
peak memory is its own), collects the CSV rows and writes the report
(Markdown tables and PNG plots).

    benchmark.py --build build --shared ../shared/data --report Documentation/benchmark
    benchmark.py --build build --quick --out /tmp/bench   # small meshes, few frames

--report-only CSV regenerates the report from an existing results file (and
the scaling rounds, frames in parallel, continuity, cost rounds and the
accelerations and the coarse starts compared from scaling.csv,
parallel.csv, continuity.csv, cost.csv, accelerations.csv and coarse.csv
beside it, when present). --parallel-frames
reruns only the frames in parallel (parallel_frames.py), --continuity only
the continuity measures (continuity.py), --cost only the adjacent rounds of
the default's cost against plain N = 5 (cost_rounds.py), --accelerations
only Anderson against quasi-Newton steps (accelerations.py), --coarse only
the coarse-to-fine starts (coarse_start.py), and regenerates the report with
them.
--refined-variants N:H:W[:M],... measures only those Refined variants on the real
pairs and puts their rows in place of the same variants' in results.csv.

The exit code is 1 when a target in the report is missed (each one printed;
in quick mode they are printed only).
"""
import argparse
import csv
import math
import os
import platform
import shutil
import subprocess
import sys

import accelerations
import coarse_start
import continuity
import cost_rounds
import parallel_frames
import timing_rows

METHODS = ["Linear", "LeastSquares", "DeformationGradient", "Paper", "Refined"]
# The refined method's quality/time curves: (iterations, Anderson history,
# normal pull). History 0 is the plain local/global iteration; the product's
# default (DEFAULT_ITERATIONS, DEFAULT_ACCELERATION) is measured with the
# methods. Other histories at the default iterations show what they lose.
PLAIN_SWEEP = [1, 3, 5, 10, 30, 100]
ACCELERATED_SWEEP = [3, 5, 8, 15, 20, 30]
DEFAULT_ITERATIONS = 10
DEFAULT_ACCELERATION = 5
SWEEP = ([(n, 0, 0.0) for n in PLAIN_SWEEP] + [(n, 5, 0.0) for n in ACCELERATED_SWEEP] +
         [(10, 2, 0.0), (10, 3, 0.0), (10, 8, 0.0)])
# The best setting: 30 accelerated iterations, pulled toward the normals'
# SLERP (NormalWeight, relative to the start's residual). Accelerated steps
# alone keep normals further from their SLERP than plain steps at the same
# error; the pull brings them closer. Other weights show its trade-off.
BEST_ITERATIONS = 30
BEST_NORMAL_WEIGHT = 0.2
SWEEP += [(BEST_ITERATIONS, 5, w) for w in (0.1, BEST_NORMAL_WEIGHT, 0.5, 1.0)] + [(10, 5, BEST_NORMAL_WEIGHT)]
# On the real pairs the plain iteration also runs to N = 300: the best
# setting's error lies beyond plain N = 100's, and its normals are compared
# with the plain iteration's at the same error, which needs plain points on
# both sides of it (else the nearest, at a larger error, is all there is).
REAL_SWEEP = SWEEP + [(300, 0, 0.0)]
# The middle-frame start (opt-in): (N, history, pull, middle-frame iterations).
MIDDLE_SWEEP = [(3, 5, 0.0, 8), (4, 5, 0.0, 12), (5, 5, 0.0, 10), (30, 5, 0.0, 30)]
REAL_SWEEP += MIDDLE_SWEEP
# The best optimisation-based method we know, GOAST's NRIC (Sassen et al.
# 2020: edge lengths and dihedral angles blended linearly, then Gauss-Newton),
# as measured for issue 15 on an earlier machine of this kind: RMS edge
# error at t = 0.5, and seconds per frame. A reference line, not a run of this benchmark.
NRIC = {"horse": (0.0036, 12.0), "elephant": (0.0012, 234.0), "hand": (0.0020, 1.9), "cactus": (3.8e-5, 3.0)}
# The best setting must be this many times faster than NRIC (30 on the cactus).
NRIC_SPEEDUP = {"horse": 100, "elephant": 100, "hand": 100, "cactus": 30}
QUICK_SWEEP = [(1, 0, 0.0), (30, 0, 0.0), (5, 5, 0.0), (10, 5, BEST_NORMAL_WEIGHT), (3, 5, 0.0, 6)]
# Real pairs (source, target) under the shared data folder.
REAL = [
    ("hand", "hand/hand-0.ply", "hand/hand-20.ply"),
    ("cactus", "cactus/cactus-0.ply", "cactus/cactus-18.ply"),
    ("horse", "horse/horse-gallop-0001.ply", "horse/horse-gallop-0020.ply"),
    ("elephant", "elephant/elephant-pose-reference.ply", "elephant/elephant-pose-2.ply"),
    ("camel", "camel/camel-01.ply", "camel/camel-02.ply"),
]
QUICK = [("hand", "hand-0.ply", "hand-20.ply"), ("cactus", "cactus-0.ply", "cactus-18.ply")]
SUBDIVIDED = [("elephant-x1", 1), ("elephant-x2", 2)]
# The ShapeSpace growth target compares two sizes. Measured in processes
# minutes apart, the ratio mostly measured this VM's drift, so the two sizes
# are also timed in adjacent pairs, round after round (scaling.csv).
SCALING_ROUNDS = 5
FIELDS_REQUIRED = ["mesh", "method", "triangles", "backend", "solver", "normals_s", "setup_s",
                   "frame_s", "peak_MB", "q_ratio", "endpoint_error", "rms_length@0.5"]


# The product as users run it: vtkSMPTools' default (Sequential) backend for
# VTK, CHOLMOD with OpenBLAS's default threads. OPENBLAS_NUM_THREADS=1 in the
# environment makes every figure single-threaded (the report says which).
ENV = dict(os.environ)
HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


def run(cmd, env=None, **kw):
    print("+", " ".join(cmd), flush=True)
    return subprocess.run(cmd, check=True, env=env or ENV, **kw)


def measure(build, out_csv, mesh, source, target, method, frames, solver=None, iterations=None,
            normal_weight=None, acceleration=None, middle=None):
    cmd = [os.path.join(build, "bin", "MorphBenchmark"), "--mesh", mesh, source, target,
           "--method", method, "--frames", str(frames), "--csv", out_csv]
    if solver:
        cmd += ["--solver", solver]
    if iterations is not None:
        cmd += ["--iterations", str(iterations)]
    if acceleration is not None:
        cmd += ["--acceleration", str(acceleration)]
    if normal_weight:
        cmd += ["--normal-weight", str(normal_weight)]
    if middle:
        cmd += ["--middle-iterations", str(middle)]
    run(cmd)


def scaling_rounds(build, out_csv, small, large, rounds, frames):
    """Times LeastSquares on the small and then the large pair, `rounds` times."""
    for _ in range(rounds):
        for mesh, source, target in (small, large):
            run([os.path.join(build, "bin", "MorphBenchmark"), "--mesh", mesh, source, target,
                 "--method", "LeastSquares", "--frames", str(frames), "--csv", out_csv, "--timing-only"])


def read_scaling(path):
    """The rounds of scaling.csv as (small row, large row) pairs, in order;
    raises ValueError on anything malformed."""
    pairs = timing_rows.read_pairs(path)
    for small, large in pairs:
        if small["mesh"] != pairs[0][0]["mesh"] or large["mesh"] != pairs[0][1]["mesh"]:
            raise ValueError("%s: rounds do not alternate the same two meshes" % path)
    return pairs


def median(values):
    v = sorted(values)
    return 0.5 * (v[(len(v) - 1) // 2] + v[len(v) // 2])


def sweep(build, out_csv, mesh, source, target, frames, variants=SWEEP):
    for v in variants:
        n, h, w = v[:3]
        # The slowest points need fewer frames for a stable median.
        measure(build, out_csv, mesh, source, target, "Refined", frames if n < 100 else max(3, frames // 4),
                iterations=n, normal_weight=w, acceleration=h, middle=v[3] if len(v) > 3 else 0)


def subdivide_poses(levels, prefix, poses):
    """Writes prefix-<suffix>.ply for each {suffix: pose}, Loop-subdivided."""
    os.makedirs(os.path.dirname(prefix), exist_ok=True)
    run(["pvpython", os.path.join(HERE, "subdivide.py"), str(levels), prefix] +
        ["%s=%s" % item for item in poses.items()])


def subdivide(shared, out, name, levels):
    prefix = os.path.join(out, "meshes", name)
    src, tgt = prefix + "-source.ply", prefix + "-target.ply"
    if not (os.path.exists(src) and os.path.exists(tgt)):
        subdivide_poses(levels, prefix, {"source": os.path.join(shared, "elephant/elephant-pose-reference.ply"),
                                         "target": os.path.join(shared, "elephant/elephant-pose-2.ply")})
    return src, tgt


def read_rows(path):
    """Parses the benchmark's CSV; raises ValueError on anything malformed."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise ValueError("%s: no rows" % path)
    for i, row in enumerate(rows):
        for key in FIELDS_REQUIRED:
            if key not in row or row[key] == "":
                raise ValueError("%s row %d: missing %s" % (path, i + 1, key))
        for key, value in row.items():
            if key in ("mesh", "method", "backend", "solver"):
                continue
            number = float(value)
            if not math.isfinite(number):
                raise ValueError("%s row %d: %s is not finite (%s)" % (path, i + 1, key, value))
            row[key] = number
        row.setdefault("acceleration", 0.0)  # results from before the acceleration were plain
        row.setdefault("middle_iterations", 0.0)  # and before the middle frame, from the gradient's frame
    return rows


def find(rows, mesh, method, solver=None, iterations=None, normal_weight=0.0, acceleration=None, middle=0):
    """The row of a mesh and method; Refined rows default to the product's
    default (DEFAULT_ITERATIONS, DEFAULT_ACCELERATION, no normal pull, no
    middle frame)."""
    if method == "Refined" and iterations is None:
        iterations = DEFAULT_ITERATIONS
    if method == "Refined" and acceleration is None:
        acceleration = DEFAULT_ACCELERATION
    for r in rows:
        if r["mesh"] != mesh or r["method"] != method:
            continue
        if solver is not None and r["solver"] != solver:
            continue
        if method == "Refined" and (r["iterations"] != iterations or r["normal_weight"] != normal_weight or
                                    r["acceleration"] != acceleration or r["middle_iterations"] != middle):
            continue
        if method != "Refined" and solver is None and r["solver"] == "ldlt":
            continue
        return r
    return None


def variant_label(r):
    if r["method"] != "Refined":
        return r["method"]
    return "Refined N=%d %s%s%s" % (r["iterations"], "AA%d" % r["acceleration"] if r["acceleration"] else "plain",
                                    " pull %g" % r["normal_weight"] if r["normal_weight"] else "",
                                    " middle %d" % r["middle_iterations"] if r["middle_iterations"] else "")


def fmt(x, digits=4):
    if x is None:
        return "-"
    if x == 0:
        return "0"
    if abs(x) >= 100:
        return "%.0f" % x
    return "%.*g" % (digits, x)


def machine():
    cpu = platform.processor() or "unknown CPU"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return "%s, %d cores" % (cpu, os.cpu_count() or 1)


def blas():
    """The BLAS that CHOLMOD loads here: the library libblas.so.3 resolves to
    (Debian's alternatives pick OpenBLAS when it is installed)."""
    for folder in ("/usr/lib/x86_64-linux-gnu", "/usr/lib64", "/usr/lib"):
        path = os.path.join(folder, "libblas.so.3")
        if os.path.exists(path):
            real = os.path.realpath(path)
            if "openblas" in real:
                return "OpenBLAS"
            return "the reference BLAS" if os.sep + "blas" + os.sep in real else real
    return "not found"


# The two subdivided sizes the speed targets compare (338k and 1.35M triangles).
BIG = ("elephant-x1", "elephant-x2")


def least_squares_at(rows, mesh):
    """The ShapeSpace (LeastSquares) row of a mesh with the build's solver, if any."""
    return next((r for r in rows if r["mesh"] == mesh and r["method"] == "LeastSquares"
                 and r["solver"] != "ldlt"), None)


def growth_ratios(rounds):
    """Per adjacent scaling round, the large mesh's frame over the small one's."""
    return [b["frame_s"] / a["frame_s"] for a, b in rounds or []]


def quality_sections(rows, meshes, real):
    """The report's quality tables: every metric per method and pair, the refined sweep."""
    lines = []
    lines += ["## Edge-length fidelity on real pairs (t = 0.5)", "",
              "Relative RMS edge-length error against the linearly interpolated lengths (lower is better),",
              "and the shape-space least-squares error as a fraction of the linear blend's.", "",
              "| mesh | triangles | Linear | LeastSquares | DeformationGradient | Paper | Refined (default) | LeastSquares / Linear |",
              "|---|---|---|---|---|---|---|---|"]
    for m in real:
        cells = [find(rows, m, meth) for meth in METHODS]
        lin, ls = cells[0], cells[1]
        ratio = ls["rms_length@0.5"] / lin["rms_length@0.5"] if lin and ls else None
        tri = next(c for c in cells if c)["triangles"]
        lines.append("| %s | %d | %s | %s |" % (m, tri, " | ".join(
            fmt(c["rms_length@0.5"]) if c else "-" for c in cells), fmt(ratio, 3)))
    lines += ["", "Q/Q* over 11 frames (1 is the most isometric possible):", "",
              "| mesh | Linear | LeastSquares | DeformationGradient | Paper | Refined (default) |", "|---|---|---|---|---|---|"]
    for m in real:
        lines.append("| %s | %s |" % (m, " | ".join(
            fmt(c["q_ratio"], 4) if c else "-" for c in (find(rows, m, meth) for meth in METHODS))))

    # The refined method: every metric per pair, the sweeps over iterations.
    lines += ["", "## The refined morph (the default): iterations, acceleration, normal pull", "",
              "From the deformation gradient's morph, its rotations pooled (N = 0 is DeformationGradient with",
              "the refinement's uniform weights), N as-rigid-as-possible local/global iterations toward the",
              "triangles with the interpolated lengths. \"AA5\" combines each step after the first with the last",
              "5 by Anderson acceleration, over-relaxed by 1.8 (with the safeguard that rejects a combination raising the",
              "energy); \"plain\" is the classic iteration; \"pull W\" adds the soft pull of each normal toward",
              "its SLERP, W times the start's residual relative to the target lengths (NormalWeight). The default",
              "is N = %d, AA%d; the best setting N = %d, AA5, pull %g." % (
                  DEFAULT_ITERATIONS, DEFAULT_ACCELERATION, BEST_ITERATIONS, BEST_NORMAL_WEIGHT), "",
              "| mesh | variant | RMS | 99th pct | max | Q/Q* | mean normal (deg) | area drift | volume drift | frame (ms) | frame / normals |",
              "|---|---|---|---|---|---|---|---|---|---|---|"]
    for m in meshes:
        refined = sorted((r for r in rows if r["mesh"] == m and r["method"] == "Refined"),
                         key=lambda r: (r["middle_iterations"] != 0, r["normal_weight"], r["acceleration"] != 0,
                                        r["acceleration"], r["iterations"]))
        for r in refined:
            lines.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                m, variant_label(r), fmt(r["rms_length@0.5"]), fmt(r["p99_length@0.5"]), fmt(r["max_length@0.5"]),
                fmt(r["q_ratio"], 4), fmt(r["mean_normal_deg@0.5"]), fmt(r["area_drift@0.5"]),
                fmt(r["volume_drift@0.5"]), fmt(1000 * r["frame_s"]), fmt(r["frame_s"] / r["normals_s"], 3)))
    lines += convergence_section(rows, real)
    lines += middle_frame_section(rows, real)
    lines += ["", "## LeastSquares against DeformationGradient, metric by metric (t = 0.5)", "",
              "| mesh | metric | LeastSquares | DeformationGradient | better |", "|---|---|---|---|---|"]
    metrics = [("rms_length@0.5", "RMS edge-length error"), ("max_length@0.5", "max edge-length error"),
               ("q_ratio", "Q/Q*"), ("mean_normal_deg@0.5", "mean normal angle to SLERP (deg)"),
               ("max_normal_deg@0.5", "max normal angle (deg)"), ("area_drift@0.5", "area drift"),
               ("volume_drift@0.5", "volume drift"), ("frame_s", "time per frame (s)")]
    wins = {"LeastSquares": 0, "DeformationGradient": 0}
    for m in real:
        ls, dg = find(rows, m, "LeastSquares"), find(rows, m, "DeformationGradient")
        if not ls or not dg:
            continue
        for key, label in metrics:
            a, b = ls[key], dg[key]
            if key == "q_ratio":
                a, b = abs(a - 1), abs(b - 1)
            better = "LeastSquares" if a < b else "DeformationGradient"
            wins[better] += 1
            lines.append("| %s | %s | %s | %s | %s |" % (m, label, fmt(ls[key]), fmt(dg[key]), better))
    lines += ["", "Counted over the table: LeastSquares better in %d entries, DeformationGradient in %d." % (
        wins["LeastSquares"], wins["DeformationGradient"]), "",
        "Why: the shape-space reconstruction places every triangle rigidly along its spanning-tree path",
        "from the interpolated lengths and normals, then averages the copies; errors accumulate along",
        "long tree paths and concentrate at the seams where branches of the tree meet, which is why its",
        "maximum errors sit at extremities. The deformation gradient interpolates each triangle's own",
        "rotation and stretch and solves one Poisson system, so it has no path dependence and no seams;",
        "its weakness is the triangles that turn by nearly 180 degrees (handled by the breadth-first",
        "unwrapping) and normals that follow the rotation field rather than the SLERP of the normals,",
        "which the shape space interpolates exactly per triangle (its mean normal angle is the smaller",
        "one where the tree placement is accurate). Both are far more isometric than the linear blend.", ""]

    return lines

def refined_plainly(r):
    """Whether r is a Refined row on its own: from the gradient's frame (no
    middle frame) and with no normal pull, the rows the curves compare."""
    return r["method"] == "Refined" and not r["normal_weight"] and not r["middle_iterations"]


def plain_at(rows, mesh, n):
    return find(rows, mesh, "Refined", iterations=n, acceleration=0)


def plain_normal_at(rows, mesh, error):
    """The plain iteration's mean normal deviation at the RMS error `error`:
    interpolated (in log error) between the plain points around it, or the
    plain point nearest in error when none lies on its far side."""
    pts = sorted((r["rms_length@0.5"], r["mean_normal_deg@0.5"]) for r in rows
                 if r["mesh"] == mesh and refined_plainly(r) and r["acceleration"] == 0)
    if not pts:
        return None
    for (e0, n0), (e1, n1) in zip(pts, pts[1:]):
        if e0 <= error <= e1 and e1 > e0:
            w = (math.log(error) - math.log(e0)) / (math.log(e1) - math.log(e0))
            return n0 + w * (n1 - n0)
    return min(pts, key=lambda p: abs(math.log(p[0]) - math.log(error)))[1]


def middle_frame_section(rows, real):
    """The middle-frame start (opt-in) against the default, per pair and t."""
    variants = sorted({(int(r["iterations"]), int(r["acceleration"]), r["normal_weight"], int(r["middle_iterations"]))
                       for r in rows if r["method"] == "Refined" and r["middle_iterations"]})
    if not variants:
        return []
    lines = ["", "## The middle-frame start (opt-in): accuracy for continuity", "",
             "`MiddleFrameIterations` M refines the middle frame (t = 1/2) once at set-up with M accelerated",
             "iterations; every frame then starts from the deformation gradient's frame with each triangle moved by",
             "what the middle frame's differs by, turned along with its rotation and weighted 4 t (1 - t), and runs",
             "its N iterations from there. RMS edge error at t = 0.25 / 0.5 / 0.75, Q/Q*, set-up and frame times",
             "against the default (N = %d, no middle frame):" % DEFAULT_ITERATIONS, "",
             "| mesh | variant | RMS t = 0.25 / 0.5 / 0.75 | Q/Q* | set-up (ms) | frame (ms) |", "|---|---|---|---|---|---|"]
    for m in real:
        for r in [find(rows, m, "Refined")] + [find(rows, m, "Refined", iterations=n, acceleration=h, normal_weight=w,
                                                    middle=k) for n, h, w, k in variants]:
            if r:
                lines.append("| %s | %s | %s / %s / %s | %s | %s | %s |" % (
                    m, variant_label(r), fmt(r["rms_length@0.25"]), fmt(r["rms_length@0.5"]), fmt(r["rms_length@0.75"]),
                    fmt(r["q_ratio"], 4), fmt(1000 * r["setup_s"]), fmt(1000 * r["frame_s"])))
    lines += ["", "Its error varies less with t than the default's (whose error peaks near t = 0.4, where the",
              "gradient's frame is furthest from isometric), so Q/Q* is lower at the same error at t = 0.5; and a",
              "frame of N = 4 from a middle frame of 12 costs under three quarters of the default's. But the more isometric a frame, the less continuous the",
              "morph is in the poses (the continuity section): it follows the noise of the interpolated lengths",
              "further, where the surface is nearly flat. The refinement's own convergence shows the same (the",
              "plain iteration's rows in the continuity section, and `MeasureContinuity MESH SOURCE TARGET",
              "Refined:300:0:0` for 300 of them). No setting measured met both the",
              "accuracy target (the default's error at most plain N = 30's) and the continuity targets on the",
              "camel: N = 3 from a middle frame of 8 keeps the camel's largest move at k = 0.01 under 0.2 and the",
              "horse's Q/Q* under 1.015, but its error at t = 0.5 exceeds plain N = 30's on the horse, the camel and",
              "the cactus.",
              "Hence off by default: a choice for accuracy at speed, where the poses are clean."]
    return lines


def convergence_section(rows, real):
    """Anderson-accelerated against plain iterations, per pair, with the
    reference lines (plain N = 100, NRIC) and what the other histories lose."""
    lines = ["", "## Convergence: accelerated against plain iterations", "",
             "Per pair, RMS edge error at t = 0.5 and frame time for each iteration count N, plain and",
             "accelerated (AA5); the plain N = 100 figure and NRIC's (GOAST, measured for issue 15 on an",
             "earlier machine of this project's kind, whose speed this run's may not share: compare the",
             "normals passes of the runs; not rerun here) are the reference lines of the plot `convergence.png`.", "",
             "| mesh | N | plain RMS | plain frame (ms) | AA5 RMS | AA5 frame (ms) |", "|---|---|---|---|---|---|"]
    for m in real:
        counts = sorted({int(r["iterations"]) for r in rows if r["mesh"] == m and refined_plainly(r)
                         and r["acceleration"] in (0, DEFAULT_ACCELERATION)})
        for n in counts:
            p, a = plain_at(rows, m, n), find(rows, m, "Refined", iterations=n)
            if not p and not a:
                continue
            lines.append("| %s | %d | %s | %s | %s | %s |" % (
                m, n, fmt(p["rms_length@0.5"]) if p else "-", fmt(1000 * p["frame_s"]) if p else "-",
                fmt(a["rms_length@0.5"]) if a else "-", fmt(1000 * a["frame_s"]) if a else "-"))
        if m in NRIC:
            lines.append("| %s | NRIC | %s | %s | | |" % (m, fmt(NRIC[m][0]), fmt(1000 * NRIC[m][1])))
    # What the other histories give at the default iterations.
    histories = sorted({int(r["acceleration"]) for r in rows if refined_plainly(r)
                        and r["iterations"] == DEFAULT_ITERATIONS})
    if len(histories) > 1:
        lines += ["", "Anderson history at N = %d (RMS error; frame in ms):" % DEFAULT_ITERATIONS, "",
                  "| mesh | " + " | ".join("history %d" % h for h in histories) + " |",
                  "|---|" + "---|" * len(histories)]
        for m in real:
            cells = []
            for h in histories:
                r = find(rows, m, "Refined", iterations=DEFAULT_ITERATIONS, acceleration=h)
                cells.append("%s (%s)" % (fmt(r["rms_length@0.5"]), fmt(1000 * r["frame_s"])) if r else "-")
            lines.append("| %s | %s |" % (m, " | ".join(cells)))
    lines += pull_table(rows, real)
    return lines + [""]


def pull_table(rows, real):
    """The normal pull at the best setting's iterations: what each weight
    gives in length error and in normals, against the plain iteration's
    normals at the same error (the normals target) and NRIC's error."""
    weights = sorted({r["normal_weight"] for r in rows if r["method"] == "Refined" and
                      r["iterations"] == BEST_ITERATIONS and r["acceleration"] == 5 and not r["middle_iterations"]})
    if len(weights) < 2:
        return []
    lines = ["", "The normal pull at N = %d, AA5 (NormalWeight W, relative to the start's residual; the best" %
             BEST_ITERATIONS,
             "setting is W = %g): RMS error at t = 0.5, mean normal deviation from the SLERP, the plain" %
             BEST_NORMAL_WEIGHT,
             "iteration's at the same error (interpolated in log error) and their ratio, and the frame time. W = 0 is",
             "the acceleration alone.", "",
             "| mesh | W | RMS | / NRIC's | mean normal (deg) | plain's at that error | ratio | frame (ms) | frame / normals |",
             "|---|---|---|---|---|---|---|---|---|"]
    for m in real:
        for w in weights:
            r = find(rows, m, "Refined", iterations=BEST_ITERATIONS, acceleration=5, normal_weight=w)
            if not r:
                continue
            plain = plain_normal_at(rows, m, r["rms_length@0.5"])
            lines.append("| %s | %g | %s | %s | %s | %s | %s | %s | %s |" % (
                m, w, fmt(r["rms_length@0.5"]),
                fmt(r["rms_length@0.5"] / NRIC[m][0]) if m in NRIC else "-", fmt(r["mean_normal_deg@0.5"], 4),
                fmt(plain, 4) if plain else "-", fmt(r["mean_normal_deg@0.5"] / plain, 4) if plain else "-",
                fmt(1000 * r["frame_s"]), fmt(r["frame_s"] / r["normals_s"])))
    return lines


def speed_sections(rows, meshes, rounds):
    """The report's speed tables: frame and setup times per size, the growth rounds."""
    lines = []
    lines += ["## Speed against size", "",
              "Every frame-time ratio is to the bare vtkPolyDataNormals pass (splitting and consistency off)",
              "on the same mesh, measured in the same process with the same backend.", "",
              "| mesh | triangles | method | solver | setup (s) | setup / normals | frame (s) | frame / normals | peak (MB) | KB per triangle |",
              "|---|---|---|---|---|---|---|---|---|---|"]
    for m in meshes:
        for r in rows:
            if r["mesh"] != m:
                continue
            lines.append("| %s | %d | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                m, r["triangles"], variant_label(r), r["solver"], fmt(r["setup_s"]),
                fmt(r["setup_s"] / r["normals_s"], 3), fmt(r["frame_s"]),
                fmt(r["frame_s"] / r["normals_s"], 3), fmt(r["peak_MB"]),
                fmt(r["peak_MB"] * 1024 / r["triangles"], 3)))

    ls1, ls2 = least_squares_at(rows, BIG[0]), least_squares_at(rows, BIG[1])
    # The growth per adjacent round: the section below lists it, the targets check its median.
    ratios = growth_ratios(rounds)
    if rounds:
        small, large = rounds[0][0], rounds[0][1]
        lines += ["", "## Growth of the ShapeSpace frame with size", "",
                  "How the LeastSquares frame grows from %s (%d triangles) to %s (%d triangles), %.2f times" % (
                      small["mesh"], small["triangles"], large["mesh"], large["triangles"],
                      large["triangles"] / small["triangles"]),
                  "the triangles. This virtual machine's speed drifts by tens of percent within minutes, so two",
                  "processes run minutes apart (the table above) compare the machine as much as the code. The",
                  "benchmark therefore also times the two sizes in adjacent pairs, %d rounds of one process each" % len(rounds),
                  "(as many frames as above, the normals passes interleaved the same way, metrics skipped), and the target",
                  "is checked on the median of the rounds' ratios. For control, the same rounds' normals passes:",
                  "vtkPolyDataNormals does a fixed amount of work per triangle, so its ratio is what linear",
                  "growth looks like on this machine.", "",
                  "| round | %s frame (s) | %s frame (s) | frame ratio | normals pass ratio |" % (
                      small["mesh"], large["mesh"]),
                  "|---|---|---|---|---|"]
        controls = [b["normals_s"] / a["normals_s"] for a, b in rounds]
        for k, ((a, b), q, c) in enumerate(zip(rounds, ratios, controls)):
            lines.append("| %d | %s | %s | %s | %s |" % (k + 1, fmt(a["frame_s"]), fmt(b["frame_s"]),
                                                        fmt(q, 3), fmt(c, 3)))
        lines += ["", "Median frame ratio %s (range %s to %s); median normals pass ratio %s (range %s to %s)." % (
            fmt(median(ratios), 3), fmt(min(ratios), 3), fmt(max(ratios), 3),
            fmt(median(controls), 3), fmt(min(controls), 3), fmt(max(controls), 3))]
        if ls1 and ls2:
            lines[-1] += " The single pair of the table above gives a frame ratio of %s." % fmt(
                ls2["frame_s"] / ls1["frame_s"], 3)
    return lines


def target_section(rows, real, rounds, extra=(), cost=None):
    """The targets table, and the targets it marks as missed; `extra`: more
    (label, value, bound) to check; `cost`: the adjacent rounds of the
    default against plain N = 5 (cost_rounds), per mesh."""
    lines = []
    big1, big2 = BIG
    ls1 = least_squares_at(rows, big1)
    ratios = growth_ratios(rounds)
    checks, missed = [], []

    def check(label, value, bound):
        if value is not None:
            checks.append("| %s | %s | %s | %s |" % (label, fmt(value, 4), fmt(bound, 4),
                                                    "yes" if value <= bound else "**no**"))
            if not value <= bound:
                missed.append("%s: %s, bound %s" % (label, fmt(value, 4), fmt(bound, 4)))

    dg1 = find(rows, big1, "DeformationGradient")
    if rounds:
        check("ShapeSpace frame time %s / %s (median of %d adjacent rounds)" % (
            rounds[0][1]["mesh"], rounds[0][0]["mesh"], len(rounds)),
            median(ratios), 4.5)
    if ls1:
        check("ShapeSpace frame / normals pass at 338k", ls1["frame_s"] / ls1["normals_s"], 1.0)
        check("ShapeSpace setup / normals pass at 338k", ls1["setup_s"] / ls1["normals_s"], 10.0)
    if dg1:
        check("DeformationGradient frame / normals pass at 338k", dg1["frame_s"] / dg1["normals_s"], 0.5)
    for r in rows:
        if r["mesh"] == big2 and r["solver"] != "ldlt":
            check("%s peak KB per triangle at 1.35M" % r["method"], r["peak_MB"] * 1024 / r["triangles"], 1.5)
    for m in real:
        lin, ls = find(rows, m, "Linear"), find(rows, m, "LeastSquares")
        if lin and ls:
            check("%s LeastSquares / Linear RMS error" % m, ls["rms_length@0.5"] / lin["rms_length@0.5"], 0.35)
    for m in real:
        lin, ref = find(rows, m, "Linear"), find(rows, m, "Refined")
        ls, dg = find(rows, m, "LeastSquares"), find(rows, m, "DeformationGradient")
        if lin and ref:
            check("%s Refined (default) / Linear RMS error" % m, ref["rms_length@0.5"] / lin["rms_length@0.5"], 0.1)
        if ref and ls and dg:
            for key, name in (("rms_length@0.5", "RMS"), ("p99_length@0.5", "99th percentile")):
                check("%s Refined %s / best of ShapeSpace and DeformationGradient" % (m, name),
                      ref[key] / min(ls[key], dg[key]), 1.0)
            check("%s Refined (Q/Q* - 1) / best of the two" % m,
                  (ref["q_ratio"] - 1) / max(1e-12, min(ls["q_ratio"], dg["q_ratio"]) - 1), 1.0)
    # The default against the plain iteration: N = 30's error at most, at
    # most twice the plain N = 5's frame time (the default before the
    # acceleration), in the same run, at every size.
    for m in real:
        ref, p30 = find(rows, m, "Refined"), plain_at(rows, m, 30)
        if ref and p30:
            check("%s Refined (default) RMS / plain N = 30" % m, ref["rms_length@0.5"] / p30["rms_length@0.5"], 1.0)
        if ref:
            check("%s Refined (default) Q/Q*" % m, ref["q_ratio"], 1.015)
    cost_ratios = cost_rounds.ratios(cost) if cost else {}
    for m in sorted({r["mesh"] for r in rows}):
        ref, p5 = find(rows, m, "Refined"), plain_at(rows, m, 5)
        if m in cost_ratios:
            check("%s Refined (default) frame / plain N = 5 frame (median of %d adjacent rounds)" % (
                m, len(cost_ratios[m])), median(cost_ratios[m]), 2.0)
        elif ref and p5:
            check("%s Refined (default) frame / plain N = 5 frame" % m, ref["frame_s"] / p5["frame_s"], 2.0)
    # The best setting against NRIC: its error at most, 100 times faster (30 on the cactus).
    for m, (error, seconds) in NRIC.items():
        best = find(rows, m, "Refined", iterations=BEST_ITERATIONS, normal_weight=BEST_NORMAL_WEIGHT)
        label = "%s Refined N = %d, pull %g" % (m, BEST_ITERATIONS, BEST_NORMAL_WEIGHT)
        if not best:
            # Where the real pair's sweep ran (its plain N = 300 row), a
            # missing best setting is a missed target, not a skipped one.
            if plain_at(rows, m, 300):
                check("%s measured (1: no row)" % label, 1.0, 0.0)
            continue
        check("%s RMS / NRIC's" % label, best["rms_length@0.5"] / error, 1.0)
        check("%s frame (s), bound NRIC's / %d" % (label, NRIC_SPEEDUP[m]), best["frame_s"], seconds / NRIC_SPEEDUP[m])
        normal = plain_normal_at(rows, m, best["rms_length@0.5"])
        if normal:
            check("%s mean normal / plain's at the same error" % label, best["mean_normal_deg@0.5"] / normal, 1.0)
    for label, value, bound in extra:
        check(label, value, bound)
    if checks:
        lines += ["", "## Targets", "", "| target | measured | bound | met |", "|---|---|---|---|"] + checks

    return lines, missed


def solver_section(rows):
    """The two sparse solvers compared."""
    lines = []
    solver_rows = [r for r in rows if r["method"] == "LeastSquares" and r["solver"] in ("ldlt", "cholmod")]
    pairs = sorted({r["mesh"] for r in solver_rows if r["solver"] == "ldlt"})
    if pairs:
        lines += ["", "## Sparse solver", "",
                  "The normal matrix is factorised once per input (setup) and back-substituted every frame.",
                  "CHOLMOD (SuiteSparse's supernodal factorisation, with the product's own back-substitution",
                  "on that factor, `Filters/Core/SupernodalSolve.cxx`) against Eigen's SimplicialLDLT, both on",
                  "the LeastSquares reconstruction:", "",
                  "| mesh | triangles | LDLT setup (s) | CHOLMOD setup (s) | LDLT frame (s) | CHOLMOD frame (s) |",
                  "|---|---|---|---|---|---|"]
        for m in pairs:
            a = find(rows, m, "LeastSquares", "ldlt")
            b = find(rows, m, "LeastSquares", "cholmod")
            if a and b:
                lines.append("| %s | %d | %s | %s | %s | %s |" % (m, a["triangles"], fmt(a["setup_s"]),
                             fmt(b["setup_s"]), fmt(a["frame_s"]), fmt(b["frame_s"])))
        lines += ["", "The product uses CHOLMOD when the build finds it (the default on Debian with",
                  "libsuitesparse-dev) and SimplicialLDLT otherwise; `ISOMETRICMORPH_SOLVER=ldlt` forces the latter.",
                  "A frame solves for three right-hand sides only. CHOLMOD's own solve calls BLAS once per",
                  "supernode and OpenBLAS repacks each diagonal block on every call; in a profile (perf) at",
                  "338k triangles that bookkeeping, not the arithmetic, took most of the solve. The product's",
                  "back-substitution walks the same supernodes with plain loops, x, y and z of a point together,",
                  "and splits the elimination forest once into two halves for two threads (same factor, same",
                  "solution to 1e-9: `Core.TestSupernodalSolve`). CHOLMOD's METIS and NESDIS orderings were",
                  "also tried: fewer factor entries, but about twice the factorisation time, so setup keeps",
                  "CHOLMOD's default (AMD)."]

    return lines


def draw_plots(rows, meshes, real, report_dir):
    """frame_time.png (each method at its default), convergence.png, errors.png."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    # Each method at its defaults: the sweep's other iteration counts belong to the quality/time plot.
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    for meth in METHODS:
        pts = sorted((r["triangles"], r["frame_s"]) for r in rows
                     if r["method"] == meth and r["solver"] != "ldlt" and
                     (meth != "Refined" or (refined_plainly(r) and r["iterations"] == DEFAULT_ITERATIONS
                                            and r["acceleration"] == DEFAULT_ACCELERATION)))
        if pts:
            ax.loglog([p[0] for p in pts], [p[1] for p in pts], "o-", label=meth)
    pts = sorted({(r["triangles"], r["normals_s"]) for r in rows if r["method"] == "Linear"})
    if pts:
        ax.loglog([p[0] for p in pts], [p[1] for p in pts], "k--", label="vtkPolyDataNormals pass")
    ax.set_xlabel("triangles")
    ax.set_ylabel("time per frame (s)")
    ax.set_title("Time per frame against size")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(report_dir, "frame_time.png"), dpi=110)
    plt.close(fig)

    # Quality against time for the refined morph, plain and accelerated, per pair.
    shown = [m for m in real if any(r["mesh"] == m and r["method"] == "Refined" for r in rows)]
    if shown:
        cols = min(3, len(shown))
        fig, axes = plt.subplots((len(shown) + cols - 1) // cols, cols, figsize=(4.3 * cols, 3.6 * ((len(shown) + cols - 1) // cols)),
                                 squeeze=False)
        for ax, m in zip(axes.flat, shown):
            for h, style, name in ((0, "s--", "plain"), (DEFAULT_ACCELERATION, "o-", "AA%d" % DEFAULT_ACCELERATION)):
                pts = sorted((r["frame_s"] * 1000, r["rms_length@0.5"], r["iterations"]) for r in rows
                             if r["mesh"] == m and refined_plainly(r) and r["acceleration"] == h)
                if pts:
                    ax.loglog([p[0] for p in pts], [p[1] for p in pts], style, label=name, markersize=4)
                    for p in pts:
                        ax.annotate("%d" % p[2], (p[0], p[1]), fontsize=7, xytext=(3, 3), textcoords="offset points")
            hundred = plain_at(rows, m, 100)
            if hundred:
                ax.axhline(hundred["rms_length@0.5"], color="gray", lw=0.8, ls=":", label="plain N = 100")
            if m in NRIC:
                ax.axhline(NRIC[m][0], color="crimson", lw=0.8, ls="-.", label="NRIC error")
                ax.plot([NRIC[m][1] * 1000], [NRIC[m][0]], "x", color="crimson", label="NRIC")
            ax.set_title(m, fontsize=10)
            ax.set_xlabel("time per frame (ms)", fontsize=8)
            ax.set_ylabel("RMS edge error, t = 0.5", fontsize=8)
            ax.grid(True, which="both", alpha=0.3)
            ax.legend(fontsize=6)
        for ax in list(axes.flat)[len(shown):]:
            ax.axis("off")
        fig.suptitle("Refined morph: quality against time (labels: iterations)", fontsize=10)
        fig.tight_layout()
        fig.savefig(os.path.join(report_dir, "convergence.png"), dpi=110)
        plt.close(fig)

    fig, axes = plt.subplots(1, 3, figsize=(12, 4))
    for ax, (key, label) in zip(axes, [("rms_length@0.5", "RMS edge-length error (t = 0.5)"),
                                       ("q_ratio", "Q/Q* - 1"),
                                       ("mean_normal_deg@0.5", "mean normal angle (deg)")]):
        width = 0.8 / len(METHODS)
        for k, meth in enumerate(METHODS):
            vals = []
            for m in real:
                r = find(rows, m, meth)
                v = r[key] if r else float("nan")
                vals.append(v - 1 if key == "q_ratio" else v)
            ax.bar([i + k * width for i in range(len(real))], vals, width, label=meth)
        ax.set_xticks([i + 0.4 - width / 2 for i in range(len(real))])
        ax.set_xticklabels(real, rotation=30)
        ax.set_yscale("log")
        ax.set_title(label)
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(report_dir, "errors.png"), dpi=110)
    plt.close(fig)


def write_report(rows, report_dir, command, rounds=None, parallel=None, continuity_rows=None, cost=None,
                 acceleration_rows=None, coarse_rows=None):
    """Writes REPORT.md and its plots from the rows; returns the targets missed."""
    os.makedirs(report_dir, exist_ok=True)
    meshes = []
    for r in rows:
        if r["mesh"] not in meshes:
            meshes.append(r["mesh"])
    real = [m for m in meshes if not m.startswith("elephant-x")]
    lines = ["# Benchmark: quality and speed of every method", "",
             "Regenerated by `%s`; every figure below is read from `results.csv` beside this file" % command,
             "(the growth rounds from `scaling.csv`).",
             "Machine: %s. vtkSMPTools backend: %s; CHOLMOD's BLAS: %s, with %s threads." % (
                 machine(), rows[0]["backend"], blas(), os.environ.get("OPENBLAS_NUM_THREADS", "its default")),
             "The vtkPolyDataNormals yardstick runs on that backend, one thread; the morph's per-frame",
             "loops and its back-substitution use every core (plain std::thread, %d here)." % (os.cpu_count() or 1),
             "Times are wall-clock on a shared virtual machine (repeat runs vary by 10 to 50%), Release build;",
             "frame time is the median over the frames measured, spread over t; peak memory is the",
             "whole benchmark process (one process per mesh and method).", ""]
    lines += quality_sections(rows, meshes, real)
    if acceleration_rows:
        lines += accelerations.section(acceleration_rows)
    if coarse_rows:
        lines += coarse_start.section(coarse_rows)
    continuity_targets = []
    if continuity_rows:
        continuity_lines, continuity_targets = continuity.section(continuity_rows)
        lines += continuity_lines
    lines += speed_sections(rows, meshes, rounds)
    if cost:
        lines += cost_rounds.section(cost[0], cost[1], median)
    targets, missed = target_section(rows, real, rounds, continuity_targets, cost[0] if cost else None)
    lines += targets
    lines += solver_section(rows)
    if parallel:
        lines += parallel_frames.section(parallel, os.cpu_count() or 1)
    draw_plots(rows, meshes, real, report_dir)
    lines += ["", "## Plots", "", "![Time per frame against size](frame_time.png)", "",
              "![Error metrics per method and mesh](errors.png)", "",
              "![Quality against time of the refined morph, plain and accelerated](convergence.png)", ""]
    with open(os.path.join(report_dir, "REPORT.md"), "w") as f:
        f.write("\n".join(lines))
    print("wrote", os.path.join(report_dir, "REPORT.md"))
    return missed


def report_targets(missed):
    """Prints the targets the report marks as missed; the exit code for them."""
    for target in missed:
        print("target missed:", target)
    return 1 if missed else 0


def optional(read, path):
    """read(path) when the file exists, else None."""
    return read(path) if os.path.exists(path) else None


def merge_rows(results, added):
    """Replaces the rows of `results` that `added` measured again (same mesh,
    method and Refined variant) by the new ones, then removes `added`. The
    merged rows go to a new file that replaces `results` only when complete."""
    def key(row):
        return tuple(row.get(k, "0") for k in ("mesh", "method", "iterations", "acceleration", "normal_weight",
                                                "middle_iterations", "solver"))
    with open(results, newline="") as f:
        reader = csv.DictReader(f)
        fields, rows = reader.fieldnames, list(reader)
    with open(added, newline="") as f:
        reader = csv.DictReader(f)
        if not set(fields) <= set(reader.fieldnames):
            raise ValueError("%s: columns differ from %s" % (added, results))
        # Columns added since `results` was measured: its rows had them at 0.
        for r in rows:
            for k in reader.fieldnames:
                r.setdefault(k, "0")
        fields = reader.fieldnames
        fresh = list(reader)
    replaced = {key(r) for r in fresh}
    merged = results + ".merging"
    with open(merged, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=fields, lineterminator="\n")
        writer.writeheader()
        writer.writerows([r for r in rows if key(r) not in replaced] + fresh)
    os.replace(merged, results)
    os.remove(added)


def parse_variant(text):
    """N:H:W or N:H:W:M (iterations, Anderson history, normal pull, middle-frame iterations)."""
    v = text.split(":")
    if len(v) not in (3, 4):
        raise ValueError(text)
    return (int(v[0]), int(v[1]), float(v[2])) + tuple(int(x) for x in v[3:])


def cost_pairs(shared, out, real_pairs):
    """The pairs of the cost rounds: the real ones (20 frames) and the
    subdivided elephants (10: their frames take seconds)."""
    return ([(m, s, t, 20) for m, s, t in real_pairs] +
            [(m, *subdivide(shared, out, m, levels), 10) for m, levels in SUBDIVIDED])


def rerun_part(out, report, name, measure_into):
    """One part of the benchmark measured again into OUT/name (measure_into
    writes it), then copied beside the report, which is regenerated after."""
    os.makedirs(out, exist_ok=True)
    fresh = os.path.join(out, name)
    if os.path.exists(fresh):
        os.remove(fresh)
    measure_into(fresh)
    shutil.copy(fresh, os.path.join(report, name))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--build", default="build")
    p.add_argument("--shared", default=os.path.join("..", "shared", "data"))
    p.add_argument("--data", default="Data", help="the bundled poses (quick mode)")
    p.add_argument("--out", default=os.path.join("out", "bench"))
    p.add_argument("--report", help="where REPORT.md and the plots go (default: OUT)")
    p.add_argument("--quick", action="store_true", help="small meshes, few frames (a test)")
    p.add_argument("--report-only", metavar="CSV")
    p.add_argument("--parallel-frames", action="store_true",
                   help="only the frames-in-parallel runs; the rest of the report from REPORT's results.csv")
    p.add_argument("--continuity", action="store_true",
                   help="only the continuity measures; the rest of the report from REPORT's results.csv")
    p.add_argument("--cost", action="store_true",
                   help="only the adjacent rounds of the default's cost; the rest of the report from REPORT's results.csv")
    p.add_argument("--accelerations", action="store_true",
                   help="only Anderson acceleration against quasi-Newton steps; the rest of the report from REPORT's "
                        "results.csv")
    p.add_argument("--coarse", action="store_true",
                   help="only the coarse-to-fine starts against the default's; the rest of the report from REPORT's "
                        "results.csv")
    p.add_argument("--refined-variants", metavar="N:H:W[:M],...",
                   help="only these Refined variants (iterations, Anderson history, normal pull, middle-frame "
                        "iterations) on the real pairs; "
                        "their rows replace those of the same variant in REPORT's results.csv")
    a = p.parse_args()
    report = a.report or a.out
    real_pairs = [(m, os.path.join(a.shared, s), os.path.join(a.shared, t)) for m, s, t in REAL]
    if (a.report_only or a.parallel_frames or a.continuity or a.cost or a.accelerations or a.coarse
            or a.refined_variants):
        csv_dir = os.path.dirname(os.path.abspath(a.report_only)) if a.report_only else report
        if a.refined_variants:
            if not os.path.exists(os.path.join(report, "results.csv")):
                p.error("--refined-variants: no results.csv in %s to put the rows in" % report)
            try:
                variants = [parse_variant(item) for item in a.refined_variants.split(",")]
            except ValueError:
                p.error("--refined-variants: expected N:H:W[:M],... such as 300:0:0, got %s" % a.refined_variants)
            rerun_part(a.out, report, "variants.csv", lambda csv_path: [
                sweep(a.build, csv_path, mesh, source, target, 20, variants) for mesh, source, target in real_pairs])
            merge_rows(os.path.join(report, "results.csv"), os.path.join(report, "variants.csv"))
        if a.parallel_frames:
            rerun_part(a.out, report, "parallel.csv", lambda csv: parallel_frames.measure(
                a.build, ROOT, csv, parallel_frames.keyframes(a.shared, a.out, subdivide_poses), ENV, run))
        if a.continuity:
            rerun_part(a.out, report, "continuity.csv", lambda csv: continuity.measure(a.build, csv, real_pairs, run))
        if a.accelerations:
            rerun_part(a.out, report, "accelerations.csv",
                       lambda csv: accelerations.measure(a.build, csv, real_pairs, run))
        if a.coarse:
            rerun_part(a.out, report, "coarse.csv", lambda csv: coarse_start.measure(a.build, csv, real_pairs, run))
        if a.cost:
            rerun_part(a.out, report, "cost.csv",
                       lambda csv: cost_rounds.measure(a.build, csv, cost_pairs(a.shared, a.out, real_pairs), run))
        rows = read_rows(a.report_only or os.path.join(csv_dir, "results.csv"))
        return report_targets(write_report(rows, report, "./run.sh bench",
                                           optional(read_scaling, os.path.join(csv_dir, "scaling.csv")),
                                           optional(parallel_frames.read, os.path.join(csv_dir, "parallel.csv")),
                                           optional(continuity.read, os.path.join(csv_dir, "continuity.csv")),
                                           optional(cost_rounds.read, os.path.join(csv_dir, "cost.csv")),
                                           optional(accelerations.read, os.path.join(csv_dir, "accelerations.csv")),
                                           optional(coarse_start.read, os.path.join(csv_dir, "coarse.csv"))))
    os.makedirs(a.out, exist_ok=True)
    results = os.path.join(a.out, "results.csv")
    scaling = os.path.join(a.out, "scaling.csv")
    parallel = os.path.join(a.out, "parallel.csv")
    smooth = os.path.join(a.out, "continuity.csv")
    cost = os.path.join(a.out, "cost.csv")
    accelerated = os.path.join(a.out, "accelerations.csv")
    coarse = os.path.join(a.out, "coarse.csv")
    for stale in (results, scaling, parallel, smooth, cost, accelerated, coarse):
        if os.path.exists(stale):
            os.remove(stale)
    if a.quick:
        for mesh, s, t in QUICK:
            for meth in METHODS:
                measure(a.build, results, mesh, os.path.join(a.data, s), os.path.join(a.data, t), meth, 3)
        sweep(a.build, results, "hand", os.path.join(a.data, "hand-0.ply"), os.path.join(a.data, "hand-20.ply"), 3,
              QUICK_SWEEP)
        measure(a.build, results, "hand", os.path.join(a.data, "hand-0.ply"),
                os.path.join(a.data, "hand-20.ply"), "LeastSquares", 3, solver="ldlt")
        # Two rounds on the two bundled pairs: only that the rounds run and parse.
        scaling_rounds(a.build, scaling, *[(m, os.path.join(a.data, s), os.path.join(a.data, t))
                                           for m, s, t in QUICK], 2, 3)
        continuity.measure(a.build, smooth, [(m, os.path.join(a.data, s), os.path.join(a.data, t))
                                             for m, s, t in QUICK[:1]], run)
        cost_rounds.measure(a.build, cost, [(m, os.path.join(a.data, s), os.path.join(a.data, t), 3)
                                            for m, s, t in QUICK[:1]], run, rounds=2)
        accelerations.measure(a.build, accelerated, [(m, os.path.join(a.data, s), os.path.join(a.data, t))
                                                     for m, s, t in QUICK[:1]], run)
        coarse_start.measure(a.build, coarse, [(m, os.path.join(a.data, s), os.path.join(a.data, t))
                                               for m, s, t in QUICK[:1]], run)
    else:
        for mesh, source, target in real_pairs:
            for meth in METHODS:
                measure(a.build, results, mesh, source, target, meth, 20)
            sweep(a.build, results, mesh, source, target, 20, REAL_SWEEP)
        measure(a.build, results, *real_pairs[3], "LeastSquares", 20, solver="ldlt")  # the elephant
        for mesh, levels in SUBDIVIDED:
            src, tgt = subdivide(a.shared, a.out, mesh, levels)
            for meth in ["Linear", "LeastSquares", "DeformationGradient", "Refined"]:
                measure(a.build, results, mesh, src, tgt, meth, 20)
            if mesh == "elephant-x1":
                sweep(a.build, results, mesh, src, tgt, 20)
            else:
                # Today's plain N = 5, the yardstick of the default's cost, at every size.
                sweep(a.build, results, mesh, src, tgt, 20, [(5, 0, 0.0)])
            measure(a.build, results, mesh, src, tgt, "LeastSquares", 20, solver="ldlt")
        scaling_rounds(a.build, scaling, *[(m, *subdivide(a.shared, a.out, m, levels))
                                           for m, levels in SUBDIVIDED], SCALING_ROUNDS, 20)
        parallel_frames.measure(a.build, ROOT, parallel, parallel_frames.keyframes(a.shared, a.out, subdivide_poses),
                                ENV, run)
        continuity.measure(a.build, smooth, real_pairs, run)
        cost_rounds.measure(a.build, cost, cost_pairs(a.shared, a.out, real_pairs), run)
        accelerations.measure(a.build, accelerated, real_pairs, run)
        coarse_start.measure(a.build, coarse, real_pairs, run)
    rows = read_rows(results)
    expected = {(m, meth) for m, _, _ in (QUICK if a.quick else REAL) for meth in METHODS}
    missing = expected - {(r["mesh"], r["method"]) for r in rows}
    if missing:
        print("missing results:", sorted(missing))
        return 1
    rounds = read_scaling(scaling)
    smooth_rows = optional(continuity.read, smooth) or []
    cost_read = cost_rounds.read(cost)
    acceleration_rows = accelerations.read(accelerated)
    coarse_rows = coarse_start.read(coarse)
    missed = write_report(rows, report, "./run.sh bench", rounds, optional(parallel_frames.read, parallel), smooth_rows,
                          cost_read, acceleration_rows, coarse_rows)
    if not a.quick:
        for done in (results, scaling, parallel, smooth, cost, accelerated, coarse):
            shutil.copy(done, os.path.join(report, os.path.basename(done)))
    print("benchmark: %d results parsed, %d scaling rounds, %d continuity rows, %d cost rounds, %d acceleration rows, "
          "%d coarse-start rows, %d targets missed" % (
              len(rows), len(rounds), len(smooth_rows), sum(len(v) for v in cost_read[0].values()),
              len(acceleration_rows), len(coarse_rows), len(missed)))
    if a.quick:
        # Three frames of small meshes on a loaded machine: the targets are
        # printed, but only the full run is held to them.
        report_targets(missed)
        return 0
    return report_targets(missed)


if __name__ == "__main__":
    sys.exit(main())
