"""Issue 15's coarse-to-fine candidate: CompareCoarseStart on every real
pair, its lines collected in coarse.csv, and the report's section written
from them.

Two questions, both at t = 0.5 and the default's 10 accelerated iterations:
which scales of the start's error are slow to remove (the start corrected by
the converged frame's difference smoothed with width s edge lengths, an
oracle),
and whether a coarse mesh's refined morph, extended to the fine mesh, pays
for its time (against the default given that time in further iterations).
"""
import math
import os

from csv_append import collect_tool_lines, read_checked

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
    rows = read_checked(path, FIELDS, {"iterations": int, "points": int, "triangles": int, "rms": float,
                                       "start_ms": float, "fine_ms": float, "setup_ms": float})
    for r in rows:
        if r["accelerator"] not in ("AA5", "plain"):
            raise ValueError("%s: unknown accelerator %s" % (path, r["accelerator"]))
    return rows


def ms_per_iteration(rows, mesh):
    """The default's time per iteration: the least-squares slope of its
    frame time over the iteration counts from 5 on (None where there are
    fewer than two, or the slope is not positive)."""
    points = [(r["iterations"], r["fine_ms"]) for r in rows if r["mesh"] == mesh and r["start"] == "gradient"
              and r["accelerator"] == "AA5" and r["iterations"] >= 5]
    if len(points) < 2:
        return None
    mean_n = sum(n for n, _ in points) / len(points)
    mean_ms = sum(ms for _, ms in points) / len(points)
    spread = sum((n - mean_n) ** 2 for n, _ in points)
    slope = sum((n - mean_n) * (ms - mean_ms) for n, ms in points) / spread if spread > 0 else 0.0
    return slope if slope > 0 else None


def equal_time_rms(curve, ms_per_iteration, extra_ms):
    """The default start's RMS after DEFAULT_ITERATIONS plus as many
    iterations as extra_ms buys, interpolated between whole counts (log
    scale); None past the curve's end."""
    n = DEFAULT_ITERATIONS + extra_ms / ms_per_iteration
    below, above = int(math.floor(n)), int(math.ceil(n))
    if below not in curve or above not in curve:
        return None, n
    f = n - below
    return math.exp((1 - f) * math.log(curve[below]) + f * math.log(curve[above])), n


def span(values):
    return "%.2f to %.2f" % (min(values), max(values))


def section(rows):
    """The report's lines: the oracle's scales, then the coarse starts
    against the default at equal time."""
    meshes = list(dict.fromkeys(r["mesh"] for r in rows))
    at = {(r["mesh"], r["start"], r["accelerator"], r["iterations"]): r for r in rows}
    lines = ["", "## Coarse-to-fine starts against the deformation-gradient start", "",
             "Issue 15's last candidate: a coarse-to-fine treatment of the smooth error, which",
             "local/global iterations are known to remove slowly. `CompareCoarseStart` asks first which",
             "scales of the start's error are slow here. Its oracle corrects the default's start by the",
             "converged frame's difference from it (300 iterations; its RMS, the oracles' floor, in the",
             "column \"converged\"), smoothed with width s edge lengths ((I + s^2 L)^-1, L the graph Laplacian, which",
             "halves a wave of about 8 s edge lengths), and runs the default's 10 iterations from there.",
             "The table gives the RMS edge error at t = 0.5 over the default's (Anderson's, and plain",
             "iterations' over plain ones): a ratio near 1 means that the iterations remove the scales",
             "the smoothing keeps by themselves.", "",
             "| mesh | default RMS (AA5 / plain, N = 10) | converged | " +
             " | ".join("s = %d" % s for s in SCALES) + " |",
             "|---|---|---|" + "---|" * len(SCALES)]
    smooth_ratio = {}
    for m in meshes:
        aa, plain = at.get((m, "gradient", "AA5", DEFAULT_ITERATIONS)), at.get((m, "gradient", "plain",
                                                                              DEFAULT_ITERATIONS))
        floor = at.get((m, "converged", "AA5", 300))
        if not aa or not plain or not floor:
            continue
        cells = []
        for s in SCALES:
            a, p = at.get((m, "smoothed-%d" % s, "AA5", DEFAULT_ITERATIONS)), at.get(
                (m, "smoothed-%d" % s, "plain", DEFAULT_ITERATIONS))
            cells.append("%.2f / %.2f" % (a["rms"] / aa["rms"], p["rms"] / plain["rms"]) if a and p else "")
            if a and p:
                smooth_ratio.setdefault(s, ([], []))
                smooth_ratio[s][0].append(a["rms"] / aa["rms"])
                smooth_ratio[s][1].append(p["rms"] / plain["rms"])
        lines.append("| %s | %.4g / %.4g | %.4g | %s |" % (m, aa["rms"], plain["rms"], floor["rms"], " | ".join(cells)))
    if all(s in smooth_ratio for s in (1, 4, 8)):
        lines += ["", "The start corrected at every scale but those under width 8 leaves the default's error at",
                  "%s of itself (plain iterations: %s)," % (span(smooth_ratio[8][0]), span(smooth_ratio[8][1])),
                  "width 4 at %s (%s), width 1 at %s (%s): the error the" % (
                      span(smooth_ratio[4][0]), span(smooth_ratio[4][1]), span(smooth_ratio[1][0]),
                      span(smooth_ratio[1][1])),
                  "iterations are slow to remove lies mostly within a few edge lengths, more so for",
                  "accelerated iterations than for plain ones."]
    lines += ["", "The candidate: the source decimated (vtkDecimatePro, points kept in place, so both poses",
              "restrict to it), the coarse mesh's refined morph (Nc iterations), fitted rigidly onto the",
              "default's start at its points, and its displacement from that start extended harmonically",
              "to the fine mesh (a solve with the graph Laplacian), then the default's 10 iterations. The",
              "oracle row puts the converged frame at the coarse points instead: the most that level gives",
              "with this extension. Against it, the default given the coarse start's time in further",
              "iterations (at the slope of its frame time over N = 5 to 20 in the same process; times are",
              "medians of five runs; the set-up per pair is not counted, in the candidate's favour).", "",
              "| mesh | coarse points (triangles) | start | RMS at N = 10 | start ms | default at equal time | ratio |",
              "|---|---|---|---|---|---|---|"]
    ratios = []
    for m in meshes:
        curve = {r["iterations"]: r["rms"] for r in rows
                 if r["mesh"] == m and r["start"] == "gradient" and r["accelerator"] == "AA5"}
        per_iteration = ms_per_iteration(rows, m)
        if DEFAULT_ITERATIONS not in curve or per_iteration is None:
            continue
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
        if min(ratios) > 1.03:
            verdict = "Every coarse start loses to the default given its time: the deformation-gradient start stays."
        elif min(ratios) >= 0.97:
            verdict = ("No coarse start is more accurate than the default given its time by more than the timings' "
                       "noise (3%): the deformation-gradient start stays.")
        else:
            verdict = "Some coarse start beats the default given its time: a candidate for the default."
        lines += ["", "The coarse start's error over the default's at equal time: %s." % span(ratios), verdict,
                  "The coarse morph is a problem of its own (its edges are chords of the fine surface, their",
                  "lengths interpolated as such): its frame at the coarse points is not the fine converged one",
                  "that the oracle rows put there, and most of what the level could give is lost."]
    return lines
