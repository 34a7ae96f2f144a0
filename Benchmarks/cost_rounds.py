"""The default refinement's frame cost against the plain N = 5 iteration's
(issue 15's cost target), timed in adjacent runs, round after round, into
cost.csv; the report's section and the target's figure from them.

Timed in processes minutes apart, as the results table is, the ratio of two
frame times measures this virtual machine's drift (tens of percent within
minutes) as much as the code. Here each round times the default and then
plain N = 5 on the same pair, one process each, and the target is checked on
the median of the rounds' ratios.
"""
import os

import timing_rows

ROUNDS = 3
# MorphBenchmark's label of the plain iteration at N = 5 (the yardstick).
PLAIN = "Refined-N5"


def measure(build, out_csv, pairs, run, rounds=ROUNDS):
    """pairs: (mesh, source, target, frames); run: the driver's subprocess
    runner. Appends, per pair and round, the default's row then plain N = 5's."""
    for mesh, source, target, frames in pairs:
        for _ in range(rounds):
            for variant in ([], ["--iterations", "5", "--acceleration", "0"]):
                run([os.path.join(build, "bin", "MorphBenchmark"), "--mesh", mesh, source, target,
                     "--method", "Refined", "--frames", str(frames), "--csv", out_csv, "--timing-only"] + variant)


def read(path):
    """{mesh: [(default row, plain row), ...]} in the order measured, and the
    default's label; raises ValueError on anything malformed."""
    pairs = timing_rows.read_pairs(path, may_be_zero=("triangles", "normals_s", "setup_s"))
    rounds = {}
    default = pairs[0][0]["method"]
    for d, p in pairs:
        if d["mesh"] != p["mesh"] or d["method"] != default or p["method"] != PLAIN:
            raise ValueError("%s: a round is not the default (%s) then %s on one mesh: %s %s, %s %s" % (
                path, default, PLAIN, d["mesh"], d["method"], p["mesh"], p["method"]))
        rounds.setdefault(d["mesh"], []).append((d, p))
    return rounds, default


def ratios(rounds):
    """Per mesh, the default's frame over plain N = 5's, round by round."""
    return {mesh: [d["frame_s"] / p["frame_s"] for d, p in pairs] for mesh, pairs in rounds.items()}


def section(rounds, default, median):
    """The report's lines for the rounds."""
    lines = ["", "## Cost of the default against plain N = 5, in adjacent rounds", "",
             "Per pair, %d rounds, each timing the default (%s) and then the plain iteration at" % (
                 max(len(v) for v in rounds.values()), default),
             "N = 5, one process each, frames spread over t (the median frame). The target, at most 2,",
             "is checked on the median of the rounds' ratios: these virtual machines drift by tens of",
             "percent within minutes, more than runs minutes apart can tell from the code.", "",
             "| mesh | triangles | default frame (ms) | plain N = 5 frame (ms) | ratio per round | median |",
             "|---|---|---|---|---|---|"]
    for mesh, pairs in rounds.items():
        r = [d["frame_s"] / p["frame_s"] for d, p in pairs]
        lines.append("| %s | %d | %s | %s | %s | %.3f |" % (
            mesh, pairs[0][0]["triangles"], ", ".join("%.4g" % (d["frame_s"] * 1e3) for d, _ in pairs),
            ", ".join("%.4g" % (p["frame_s"] * 1e3) for _, p in pairs), ", ".join("%.3f" % x for x in r),
            median(r)))
    return lines
