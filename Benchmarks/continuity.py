"""Continuity of each method in its poses (issue 17, Metrics/Continuity.h):
MeasureContinuity on every real pair, its lines collected in continuity.csv,
and the report's section and targets written from them.

Noise of k mean edge lengths on the target, k = 0.001, 0.01, 0.05, the worst
of seeds 1 to 5: the RMS output change over the RMS noise (the linear blend
gives 0.5) and the largest move of one point, in mean edge lengths.
"""
import csv
import os
import subprocess

from csv_append import appending

# The methods measured, as MeasureContinuity names them, with their labels.
METHODS = [("Refined", "Refined (default)"), ("RefinedPlain", "Refined, its iterations not accelerated"),
           ("RefinedPlain30", "Refined, 30 iterations not accelerated"),
           ("RefinedPlain100", "Refined, 100 iterations not accelerated"),
           ("Refined:3:5:8", "Refined, 3 iterations from the middle frame (8)"),
           ("Refined:4:5:12", "Refined, 4 iterations from the middle frame (12)"),
           ("DeformationGradient", "DeformationGradient"),
           ("LeastSquares", "ShapeSpace, the paper's tree"),
           ("LeastSquaresStableTree", "ShapeSpace, the stable tree"), ("Linear", "Linear")]
FIELDS = ["mesh", "method", "k", "ratio", "max_point_change", "worst_seed", "rms_length", "noisy",
          "pose_growth", "output_growth", "odd_ratio", "even_ratio", "rms_radius", "moved_point", "stretch",
          "stretch_99"]
# Targets: the default and DeformationGradient at every k; the stable tree at the smallest.
BOUND = 0.8
MOVE_BOUND = 0.2
TREE_BOUND = 2.0


def measure(build, out_csv, pairs, run):
    """pairs: (mesh, source, target); run: the driver's subprocess runner.
    Appends one row per mesh, method and k."""
    with appending(out_csv, FIELDS) as (f, w):
        for mesh, source, target in pairs:
            out = run([os.path.join(build, "bin", "MeasureContinuity"), mesh, source, target] +
                      [m for m, _ in METHODS], stdout=subprocess.PIPE, text=True).stdout
            accuracy, radius, stretch_99 = {}, "", ""
            for line in out.splitlines():
                p = line.split()
                if p and p[0] == "pose":
                    pose = dict(zip(p[2::2], p[3::2]))
                    radius, stretch_99 = pose["rms_radius"], pose["stretch_99"]
                if p and p[0] == "accuracy":
                    accuracy[p[2]] = p[4]
                if p and p[0] in ("continuity", "source_continuity"):
                    v = dict(zip(p[4::2], p[5::2]))  # the "name value" pairs after the k
                    target = p[0] == "continuity"
                    w.writerow(dict(zip(FIELDS, [
                        p[1], p[2], p[3], v["ratio"], v["max_point_change"], v["worst_seed"], accuracy.get(p[2], ""),
                        "target" if target else "source", v.get("pose_growth", ""), v.get("output_growth", ""),
                        v.get("odd_ratio", ""), v.get("even_ratio", ""), radius if target else "",
                        v["moved_point"], v["stretch"], stretch_99])))
            f.flush()


def read(path):
    with open(path) as f:
        return [dict(r, k=float(r["k"]), ratio=float(r["ratio"]), max_point_change=float(r["max_point_change"]),
                     noisy=r.get("noisy") or "target")
                for r in csv.DictReader(f)]


def measure_cells(at, mesh, method, ks):
    """Per k, "ratio (largest move)" of the row at (mesh, method, k), or "-"."""
    return [("%.3g (%.3g)" % (at[mesh, method, k]["ratio"], at[mesh, method, k]["max_point_change"])
             if (mesh, method, k) in at else "-") for k in ks]


def split_table(rows):
    """The lines of the table of the change at the largest k split into its
    parts odd and even in the noise, where the rows have them, with the even
    part at the next smaller split k beside it."""
    split = [r for r in rows if r.get("odd_ratio") and r.get("rms_radius")]
    if not split:
        return []
    largest = max(r["k"] for r in split)
    smaller = sorted({r["k"] for r in split if r["k"] < largest})
    below = {(r["mesh"], r["method"]): r for r in split if smaller and r["k"] == smaller[-1]}
    lines = ["", "At k = %g the morph is also run with the opposite noise: the part of the change odd in the noise," % largest,
             "(change(n) - change(-n)) / 2, is first order in it, and a jump shows there; the even part,",
             "(change(n) + change(-n)) / 2, is second order: the response to what the noise does on average.",
             "Noise lengthens nearly every edge (by about 2 sigma^2 / its length): the noisy target's total edge",
             "length grows by G. A morph that keeps to the interpolated lengths grows by G / 2 at t = 0.5, while half",
             "the noise, as the linear blend takes it, gives only G / 4. The rest, G / 4, taken as a uniform",
             "growth, moves the points by G R / 4 (R: the target's RMS distance from its centroid in mean edge",
             "lengths), which over the noise's RMS is the estimate G R / (4 sqrt(3) k) of the even part: high where",
             "the odd part exceeds 0.5 and so carries more of the growth, or where the growth is not uniform.",
             "Worst seed of 1 to 5 for each part; growths the mean over the seeds."]
    if below:
        lines += ["Since G grows as k squared, this estimate, and a second-order part, grows in proportion to k:",
                  "the even part measured at k = %g too is beside it, and the last column is the even part's" % smaller[-1],
                  "growth from that k to %g divided by k's (1 for a purely second-order part, 1 / %g for one of" % (
                      largest, largest / smaller[-1]),
                  "first order)."]
    lines += ["",
              "| mesh | method | ratio | odd part | even part | growth: output / target's | estimate of the even part |" +
              (" even part at k = %g | its growth over k's |" % smaller[-1] if below else ""),
              "|---|---|---|---|---|---|---|" + ("---|---|" if below else "")]
    for r in split:
        if r["k"] != largest:
            continue
        label = dict(METHODS).get(r["method"], r["method"])
        g, h, radius = float(r["pose_growth"]), float(r["output_growth"]), float(r["rms_radius"])
        line = "| %s | %s | %.3g | %.3g | %.3g | %.3g / %.3g | %.3g |" % (
            r["mesh"], label, r["ratio"], float(r["odd_ratio"]), float(r["even_ratio"]), h, g,
            g * radius / (4 * 3 ** 0.5 * r["k"]))
        if below:
            b = below.get((r["mesh"], r["method"]))
            if b and float(b["even_ratio"]) > 0:
                line += " %.3g | %.3g |" % (float(b["even_ratio"]),
                                            float(r["even_ratio"]) / float(b["even_ratio"]) / (largest / b["k"]))
            else:
                line += " - | - |"
        lines.append(line)
    lines += ["", "The refined rows grow by about half the target's growth, as the interpolated lengths do;",
              "DeformationGradient by about a third, the linear blend by a little more than a quarter. Where a",
              "ratio of the default or DeformationGradient exceeds 0.8 with an odd part near the linear blend's",
              "0.5, the morph does not jump: what exceeds is its response to the growth the noise gave the",
              "target's metric, which a morph keeping to that metric must follow, and which moves the points",
              "further the more edge lengths the mesh spans. Where the odd part is well above 0.5, the first-order",
              "response itself is stronger than the blend's. The paper's tree, which jumps, has an odd part well",
              "above the blend's on every pair.", ""]
    return lines


def where_moved(rows, k, methods):
    """The lines that say, at noise k, where each pair's largest move under
    `methods` lies: the point, and the largest factor by which an edge at it
    changes length between the poses against the pair's 99th percentile
    (rows measured before these columns have none)."""
    found = [r for r in rows if r["k"] == k and r["method"] in methods and r.get("stretch")]
    if not found:
        return []
    labels = dict(METHODS)
    lines = ["", "Where the largest move lies at k = %g: the point, and the largest factor by which an edge at it" % k,
             "changes length from the source to the target, against the pair's 99th percentile of that factor:", "",
             "| mesh | method | largest move | point | its edges' factor | pair's 99th percentile |",
             "|---|---|---|---|---|---|"]
    far = []
    for r in found:
        stretch, usual = float(r["stretch"]), float(r["stretch_99"])
        lines.append("| %s | %s | %.3g | %s | %.3g | %.3g |" % (r["mesh"], labels.get(r["method"], r["method"]),
                                                               r["max_point_change"], r["moved_point"], stretch, usual))
        if r["max_point_change"] > 0.5:
            far.append(stretch > usual)
    if far:
        lines += ["", "Of the largest moves over half an edge length, %d of %d lie at points with an edge whose length" % (
                      sum(far), len(far)),
                  "changes by more than the pair's 99th percentile: where the poses are far from isometric."]
    return lines


def source_table(rows):
    """The lines of the table for noise on the source (no targets)."""
    meshes = list(dict.fromkeys(r["mesh"] for r in rows))
    ks = sorted({r["k"] for r in rows})
    at = {(r["mesh"], r["method"], r["k"]): r for r in rows}
    lines = ["", "The same with the noise on the source (sigma = k of its mean edge lengths) and the target clean:",
             "in a series of poses each one is the source of a segment. No target bounds it.", "",
             "| mesh | method | " + " | ".join("k = %g" % k for k in ks) + " |", "|---|---|" + "---|" * len(ks)]
    for mesh in meshes:
        for method, label in METHODS:
            cells = measure_cells(at, mesh, method, ks)
            if any(c != "-" for c in cells):
                lines.append("| %s | %s | %s |" % (mesh, label, " | ".join(cells)))
    return lines + where_moved(rows, 0.01, ("Refined", "DeformationGradient"))


def section(all_rows):
    """The report's lines and, separately, (label, value, bound) for each target."""
    rows = [r for r in all_rows if r["noisy"] == "target"]
    meshes = list(dict.fromkeys(r["mesh"] for r in rows))
    ks = sorted({r["k"] for r in rows})
    at = {(r["mesh"], r["method"], r["k"]): r for r in rows}
    lines = ["", "## Continuity in the poses", "",
             "Gaussian noise on the target (independent per coordinate, sigma = k mean edge lengths), the morph",
             "at t = 0.5 in place, the worst of seeds 1 to 5 (`MeasureContinuity`, `Metrics/Continuity.h`): RMS",
             "change of the output points over the RMS of the noise, and in brackets the largest move of one",
             "point in mean edge lengths. The linear blend gives 0.5; a jump shows as a large ratio and move.",
             "Beside it, what the method gives without noise: its RMS relative edge-length error at t = 0.5.", "",
             "| mesh | method | RMS edge error | " + " | ".join("k = %g" % k for k in ks) + " |",
             "|---|---|---|" + "---|" * len(ks)]
    targets = []
    for mesh in meshes:
        for method, label in METHODS:
            first = at.get((mesh, method, ks[0]))
            cells = ["%.3g" % float(first["rms_length"]) if first and first.get("rms_length") else "-"]
            cells += measure_cells(at, mesh, method, ks)
            for k in ks:
                r = at.get((mesh, method, k))
                if r and method in ("Refined", "DeformationGradient"):
                    targets.append(("%s %s continuity ratio at k = %g" % (mesh, label, k), r["ratio"], BOUND))
                    if k == 0.01:
                        targets.append(("%s %s largest point move at k = 0.01" % (mesh, label),
                                        r["max_point_change"], MOVE_BOUND))
                if r and method == "LeastSquaresStableTree" and k == ks[0]:
                    targets.append(("%s %s continuity ratio at k = %g" % (mesh, label, k), r["ratio"], TREE_BOUND))
            lines.append("| %s | %s | %s |" % (mesh, label, " | ".join(cells)))
    lines += ["", "The paper's tree is the minimum spanning tree of the dual graph weighted by the dihedral-angle",
              "change between the poses: noise reorders nearly equal weights, so another tree, and with it another",
              "reconstruction, is chosen. The stable tree (`ArcWeights` Stable) depends on the connectivity alone.",
              "A tree of the whole mesh, even from its centre, is not enough: the tree placement carries the",
              "interpolated data's inconsistency down every path, and a point's move under noise grows with its",
              "depth in the tree. So the stable forest cuts it into patches of one level: every triangle is placed",
              "on its own, in the plane of its normal's SLERP, turned by the fit of its three edges to their",
              "directions' SLERPs (`ShapeSpaceSegment::RootTurn`), and the least-squares stitching joins them.",
              "Deeper patches carry one triangle's turn into the next, and where a normal's SLERP runs nearly along",
              "the edge carried in, the next triangle flips. One edge of each triangle instead of the fit can run",
              "along the normal and flip as well, and the longest of them, a choice, changes with noise on the source.",
              "A triangulated polygon keeps its one tree, and stays exact.",
              "",
              "The deformation gradient turns each triangle by the rotation of its own gradient pooled with its",
              "neighbours' (weighted by area, `DeformationGradientMorph::PoolingWeight`): a sliver's own gradient",
              "swings with the slightest noise across its short altitude, by up to a half turn when the noise",
              "folds it over (`Core.TestContinuity` shows it on a bent sheet). The refinement starts from this",
              "morph's points, stitched, not from its triangles: pooling flattens a triangle that turns unlike its",
              "neighbours, and a local step fitted to a flat triangle would turn with the noise.",
              "",
              "The refined morph minimises an energy of edge lengths alone. Its unaccelerated rows show what the",
              "iterations do to a perturbation: few of them keep it (they start from the continuous deformation",
              "gradient), many of them let it grow, because nearly isometric bendings of the mesh cost that energy",
              "almost nothing, and noise picks among them. The acceleration, which gets further in as many",
              "iterations, moves toward that sensitivity. 30 plain iterations are the accuracy the default must",
              "reach (the convergence targets); where they already miss a continuity bound (the elephant and the",
              "camel at k = 0.05, the camel's largest move at k = 0.01), this energy cannot meet both."]
    lines += split_table(rows)
    sources = [r for r in all_rows if r["noisy"] == "source"]
    if sources:
        lines += source_table(sources)
    lines.append("")
    return lines, targets
