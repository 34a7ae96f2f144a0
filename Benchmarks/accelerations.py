"""The refinement's accelerations side by side (issue 15's candidates):
CompareAccelerations on every real pair, its lines collected in
accelerations.csv, and the report's section written from them.

Anderson acceleration (the default) against quasi-Newton (L-BFGS) steps
preconditioned by the global solve, at the same history (5) and iteration
counts, with the plain iteration for reference: the RMS edge error at
t = 0.5, the final energy, the steps the safeguard rejected, and the median
frame time, all in one process per pair so that the times compare.
"""
import os

from csv_append import collect_tool_lines, read_checked

FIELDS = ["mesh", "accelerator", "iterations", "rms", "energy", "rejected", "frame_ms"]
ACCELERATORS = [("plain", "plain"), ("anderson", "Anderson"), ("quasi-newton", "quasi-Newton")]


def measure(build, out_csv, pairs, run):
    """pairs: (mesh, source, target); run: the driver's subprocess runner.
    Appends one row per mesh, accelerator and iteration count."""
    collect_tool_lines(out_csv, FIELDS, os.path.join(build, "bin", "CompareAccelerations"), pairs, run,
                       "acceleration", 3)


def read(path):
    """The rows, numbers parsed; raises ValueError on a malformed row."""
    rows = read_checked(path, FIELDS, {"iterations": int, "rms": float, "energy": float, "rejected": float,
                                       "frame_ms": float})
    names = {a for a, _ in ACCELERATORS}
    for r in rows:
        if r["accelerator"] not in names:
            raise ValueError("%s: unknown accelerator %s" % (path, r["accelerator"]))
    return rows


def section(rows):
    """The report's lines: per pair and N, each accelerator's RMS and frame
    time, and quasi-Newton's RMS and time over Anderson's."""
    at = {(r["mesh"], r["accelerator"], r["iterations"]): r for r in rows}
    meshes = list(dict.fromkeys(r["mesh"] for r in rows))
    counts = sorted({r["iterations"] for r in rows})
    lines = ["", "## Quasi-Newton steps against Anderson acceleration", "",
             "Issue 15's candidates for a faster refinement included Newton-type steps that reuse the",
             "factorisation. The quasi-Newton candidate (`AccelerationMethod::QuasiNewton`,",
             "`QuasiNewtonAcceleration`) takes L-BFGS steps on the refinement's energy with the global",
             "solve as the initial inverse Hessian (Liu, Bouaziz and Kavan 2017), five curvature pairs and",
             "the same safeguard as Anderson's, against Anderson acceleration (history 5, the default's).",
             "Its products with the global matrix run on one thread, Anderson's passes on every core.",
             "`CompareAccelerations` runs each pair in one process: RMS edge error at t = 0.5 and the",
             "median frame time of five frames, in ms, plain / Anderson / quasi-Newton, and quasi-Newton's",
             "over Anderson's.", "",
             "| mesh | N | RMS plain / AA / QN | frame ms plain / AA / QN | QN / AA: RMS | QN / AA: time |",
             "|---|---|---|---|---|---|"]
    for m in meshes:
        for n in counts:
            got = [at.get((m, a, n)) for a, _ in ACCELERATORS]
            if None in got:
                continue
            plain, anderson, quasi = got
            lines.append("| %s | %d | %.4g / %.4g / %.4g | %.3g / %.3g / %.3g | %.3f | %.3f |" % (
                m, n, plain["rms"], anderson["rms"], quasi["rms"], plain["frame_ms"], anderson["frame_ms"],
                quasi["frame_ms"], quasi["rms"] / anderson["rms"], quasi["frame_ms"] / anderson["frame_ms"]))
    def ratios(n):
        return [at[m, "quasi-newton", n]["rms"] / at[m, "anderson", n]["rms"] for m in meshes
                if (m, "quasi-newton", n) in at and (m, "anderson", n) in at]
    at10, at30 = ratios(10), ratios(30)
    if at10:
        verdict = ("Anderson stays the default." if max(at10) > 1.0 else
                   "quasi-Newton is at least as accurate there: it would be a candidate for the default.")
        lines += ["", "At the default's 10 iterations quasi-Newton's error is %.2f to %.2f times Anderson's, and each" % (
                      min(at10), max(at10)),
                  "of its steps costs more (two products with the global matrix beside the solve; the frame",
                  "times are medians of five frames, within about 15%): " + verdict]
    if at30:
        lines.append("At 30 iterations its error is %.2f to %.2f times Anderson's." % (min(at30), max(at30)))
    return lines
