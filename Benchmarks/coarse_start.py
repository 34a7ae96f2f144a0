"""Issue 15's coarse-to-fine candidate: CompareCoarseStart on every real
pair, its lines collected in coarse.csv, and the report's section written
from them.

Two questions, both at t = 0.5 and the default's 10 accelerated iterations:
which scales of the start's error are slow to remove (the start corrected by
the converged frame's difference smoothed over s edge lengths, an oracle),
and whether a coarse mesh's refined morph, extended to the fine mesh, pays
for its time (against the default given that time in further iterations).
"""
import csv
import math
import os

from csv_append import collect_tool_lines

FIELDS = ["mesh", "start", "accelerator", "iterations", "rms", "start_ms", "fine_ms", "points", "triangles",
          "setup_ms"]
SCALES = [1, 2, 4, 8, 16]
DEFAULT_ITERATIONS = 10


def measure(build, out_csv, pairs, run):
    """pairs: (mesh, source, target); run: the driver's subprocess runner.
    Appends one row per mesh, start, accelerator and iteration count."""
    collect_tool_lines(out_csv, FIELDS, os.path.join(build, "bin", "CompareCoarseStart"), pairs, run,
                       "coarse", 4)


def read(path):
    """The rows, numbers parsed; raises ValueError on a malformed row."""
    with open(path) as f:
        rows = [dict(r, iterations=int(r["iterations"]), points=int(r["points"]), triangles=int(r["triangles"]),
                     **{k: float(r[k]) for k in ("rms", "start_ms", "fine_ms", "setup_ms")})
                for r in csv.DictReader(f)]
    for r in rows:
        if r["accelerator"] not in ("AA5", "plain"):
            raise ValueError("%s: unknown accelerator %s" % (path, r["accelerator"]))
    return rows


def equal_time_rms(curve, ms_per_iteration, extra_ms):
    """The default start's RMS after DEFAULT_ITERATIONS plus as many
    iterations as extra_ms buys, interpolated between whole counts (log
    scale); None past the curve's end."""
    n = DEFAULT_ITERATIONS + extra_ms / ms_per_iteration
    below, above = int(math.floor(n)), int(math.ceil(n))
    if above not in curve:
        return None, n
    f = n - below
    return math.exp((1 - f) * math.log(curve[below]) + f * math.log(curve[above])), n


def section(rows):
    """The report's lines: the oracle's scales, then the coarse starts
    against the default at equal time."""
    meshes = list(dict.fromkeys(r["mesh"] for r in rows))
    at = {(r["mesh"], r["start"], r["accelerator"], r["iterations"]): r for r in rows}
    lines = ["", "## Coarse-to-fine starts against the deformation-gradient start", "",
             "Issue 15's last candidate: a coarse-to-fine treatment of the smooth error, which",
             "local/global iterations are known to remove slowly. `CompareCoarseStart` asks first which",
             "scales of the start's error are slow here. Its oracle corrects the default's start by the",
             "converged frame's (300 iterations) difference from it, smoothed over about s edge lengths",
             "((I + s^2 L)^-1, L the graph Laplacian), and runs the default's 10 iterations from there. The",
             "table gives the RMS edge error at t = 0.5 over the default's (Anderson, and plain iterations",
             "over plain ones): a ratio near 1 means that the iterations remove those scales of the error",
             "by themselves.", "",
             "| mesh | default RMS (AA5 / plain, N = 10) | " +
             " | ".join("s = %d" % s for s in SCALES) + " |",
             "|---|---|" + "---|" * len(SCALES)]
    smooth_ratio = {}
    for m in meshes:
        aa, plain = at.get((m, "gradient", "AA5", DEFAULT_ITERATIONS)), at.get((m, "gradient", "plain",
                                                                              DEFAULT_ITERATIONS))
        if not aa or not plain:
            continue
        cells = []
        for s in SCALES:
            a, p = at.get((m, "smoothed-%d" % s, "AA5", DEFAULT_ITERATIONS)), at.get(
                (m, "smoothed-%d" % s, "plain", DEFAULT_ITERATIONS))
            cells.append("%.2f / %.2f" % (a["rms"] / aa["rms"], p["rms"] / plain["rms"]) if a and p else "")
            if a:
                smooth_ratio.setdefault(s, []).append(a["rms"] / aa["rms"])
        lines.append("| %s | %.4g / %.4g | %s |" % (m, aa["rms"], plain["rms"], " | ".join(cells)))
    if all(s in smooth_ratio for s in (1, 4, 8)):
        span = {s: (min(v), max(v)) for s, v in smooth_ratio.items()}
        lines += ["", "Removing every scale of the start's error over 8 edge lengths leaves the default's error at",
                  "%.2f to %.2f of itself, over 4 at %.2f to %.2f, over 1 at %.2f to %.2f: the error the iterations" % (
                      span[8] + span[4] + span[1]),
                  "are slow to remove lies mostly within a few edge lengths, not in the smooth part, for plain",
                  "iterations as for accelerated ones."]
    lines += ["", "The candidate: the source decimated (vtkDecimatePro, points kept in place, so both poses",
              "restrict to it), the coarse mesh's refined morph (Nc iterations), and its displacement from the",
              "default's start at its points extended harmonically to the fine mesh (a solve with the fine",
              "Laplacian), then the default's 10 iterations. The oracle row puts the converged frame at the",
              "coarse points instead: the most that level can give. Against it, the default given the coarse",
              "start's time in further iterations (at the ms per iteration of the same process; set-up",
              "per pair not counted).", "",
              "| mesh | coarse points (triangles) | start | RMS at N = 10 | start ms | default at equal time | ratio |",
              "|---|---|---|---|---|---|---|"]
    ratios = []
    for m in meshes:
        curve = {r["iterations"]: r["rms"] for r in rows
                 if r["mesh"] == m and r["start"] == "gradient" and r["accelerator"] == "AA5"}
        if 5 not in curve or 20 not in curve:
            continue
        ms5, ms20 = at[m, "gradient", "AA5", 5]["fine_ms"], at[m, "gradient", "AA5", 20]["fine_ms"]
        per_iteration = (ms20 - ms5) / 15.0
        for r in rows:
            if r["mesh"] != m or r["iterations"] != DEFAULT_ITERATIONS or not r["start"].startswith(
                    ("oracle-", "coarse-")):
                continue
            level = "%d (%d)" % (r["points"], r["triangles"])
            if r["start"].startswith("oracle-"):
                lines.append("| %s | %s | oracle | %.4g | | %.4g | %.3f |" % (
                    m, level, r["rms"], curve[DEFAULT_ITERATIONS], r["rms"] / curve[DEFAULT_ITERATIONS]))
                continue
            reference, n = equal_time_rms(curve, per_iteration, r["start_ms"])
            nc = r["start"].rsplit("-", 1)[1]
            if reference is None:
                lines.append("| %s | %s | Nc = %s | %.4g | %.3g | (N = %.1f, past the curve) | |" % (
                    m, level, nc, r["rms"], r["start_ms"], n))
                continue
            ratios.append(r["rms"] / reference)
            lines.append("| %s | %s | Nc = %s | %.4g | %.3g | %.4g (N = %.1f) | %.3f |" % (
                m, level, nc, r["rms"], r["start_ms"], reference, n, r["rms"] / reference))
    if ratios:
        verdict = ("Every coarse start loses to the default given its time: the deformation-gradient start stays."
                   if min(ratios) > 1.0 else
                   "Some coarse start beats the default given its time: a candidate for the default.")
        lines += ["", "The coarse start's error over the default's at equal time: %.2f to %.2f. %s" % (
                      min(ratios), max(ratios), verdict),
                  "The coarse morph is a problem of its own (its edges are chords of the fine surface, their",
                  "lengths interpolated as such): its frame at the coarse points is not the fine converged one",
                  "that the oracle rows put there, and most of what the level could give is lost."]
    return lines
