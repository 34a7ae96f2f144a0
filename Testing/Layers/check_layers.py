#!/usr/bin/python3
"""Checks how the core's files stand on each other, from their #include
lines, and draws it (--write FILE: a Mermaid graph in Markdown).

The core is a fan, not a tower: shared rooms at the bottom, the methods side
by side on one floor over them, the core that chooses a method on top.
Every file belongs to one floor; it may include files of its own floor or
below, never above; no method includes another; the sparse solver depends
on the topology alone; the deformation gradient needs no shape space. A new
file fails the check until it is given a floor here.

    check_layers.py <Filters/Core> [--write Documentation/includes.md]
    check_layers.py <Filters/Core> --compare Documentation/includes.md   # the picture is current
"""
import os
import re
import sys

# Floors, bottom first; in each, the rooms (files without extension) and what they hold.
FLOORS = [
    ("plain data", {
        "MeshTypes": "points, triangles, bones, the input error",
        "ParallelBlocks": "the per-frame loops on every core",
    }),
    ("geometry and solvers", {
        "MeshTopology": "edges, dual arcs, pieces",
        "Slerp": "SLERP of directions",
        "FixedPointAccelerator": "the refinement's accelerations, one interface",
        "AndersonAcceleration": "Anderson acceleration of a fixed-point iteration",
        "QuasiNewtonAcceleration": "L-BFGS steps preconditioned by the global solve",
        "BVHMotion": "a BVH clip: hierarchy, frames, forward kinematics",
        "RigidAlignment": "Kabsch alignment",
        "SupernodalSolve": "back-substitution on CHOLMOD's factor",
        "TrianglePlacement": "one triangle from two points and lengths",
        "CandidateSet": "the paper's weighted candidates",
        "BreadthFirstPatches": "the stable forest, from the connectivity alone",
    }),
    ("shared rooms", {
        "PoseGeometry": "normals, edge lengths, dihedral angles",
        "SparseLeastSquares": "the least-squares solver, on the topology alone",
        "DualTree": "the dual graph's spanning forest, the paper's or the stable one",
        "SkeletonShapeSpace": "the skeleton shape space",
    }),
    ("shape space and Poisson", {
        "ShapeSpaceEncoding": "encoding, s(t)",
        "DeformationGradient": "Xu et al.'s per-triangle R(t) S(t) and solve",
    }),
    ("reconstructions", {
        "TreePlacement": "triangles along the dual tree, anchors",
        "PaperReconstruction": "the paper's candidates and averages",
        "IsometricRefinement": "local/global steps toward the lengths",
        "MiddleFrameStart": "frames started from the refined middle frame",
    }),
    ("the method interface", {
        "MorphMethod": "Setup(poses), Evaluate(t, frame)",
        "MorphOptions": "every setting",
    }),
    ("methods", {
        "LinearMethod": "the linear blend",
        "ShapeSpaceMethod": "shape space, least-squares stitching",
        "PaperMethod": "shape space, the paper's reconstruction",
        "DeformationGradientMethod": "Xu et al. 2005",
        "RefinedMethod": "the default",
        "SkeletonMethod": "exact skeletons",
    }),
    ("the core", {
        "IsometricMorphCore": "validation, alignment, the method chosen once, measures",
    }),
    ("series of keyframes", {
        "KeyframeSpline": "smooth frames through keyframes from segment morphs",
    }),
]
METHODS = set(FLOORS[6][1])
# Rooms that must not reach (through any chain of includes) the rooms named.
MUST_NOT_REACH = {
    "SparseLeastSquares": {"PoseGeometry", "DualTree", "ShapeSpaceEncoding", "TreePlacement", "Slerp"},
    "DeformationGradient": {"DualTree", "BreadthFirstPatches", "ShapeSpaceEncoding", "TreePlacement",
                            "PaperReconstruction"},
}


def includes(core):
    graph = {}
    for name in sorted(os.listdir(core)):
        stem, ext = os.path.splitext(name)
        if ext not in (".h", ".cxx"):
            continue
        with open(os.path.join(core, name)) as f:
            found = re.findall(r'^#include "([A-Za-z]+)\.h"', f.read(), re.M)
        graph.setdefault(stem, set()).update(i for i in found if i != stem)
    return graph


def reach(graph, start):
    seen, todo = set(), [start]
    while todo:
        for n in graph.get(todo.pop(), ()):
            if n not in seen:
                seen.add(n)
                todo.append(n)
    return seen


def check(graph):
    floor = {room: k for k, (_, rooms) in enumerate(FLOORS) for room in rooms}
    problems = []
    for room in sorted(graph):
        if room not in floor:
            problems.append("%s has no floor in check_layers.py" % room)
            continue
        for dep in sorted(graph[room]):
            if dep not in floor:
                problems.append("%s includes %s, which has no floor" % (room, dep))
            elif floor[dep] > floor[room]:
                problems.append("%s (%s) includes %s, a floor up (%s)" % (
                    room, FLOORS[floor[room]][0], dep, FLOORS[floor[dep]][0]))
            elif room in METHODS and dep in METHODS:
                problems.append("method %s includes method %s" % (room, dep))
        if room in reach(graph, room):
            problems.append("%s includes itself through a cycle" % room)
    for room, banned in MUST_NOT_REACH.items():
        for bad in sorted(reach(graph, room) & banned):
            problems.append("%s stands on %s" % (room, bad))
    return problems


def mermaid(graph):
    lines = ["# How the core's files stand on each other", "",
             "Drawn by `Testing/Layers/check_layers.py --write`, which the test `Core.IncludeLayers` runs",
             "to check that no include points a floor up. Floors top first; an arrow is an `#include`.", "",
             "```mermaid", "flowchart TB"]
    for k, (title, rooms) in reversed(list(enumerate(FLOORS))):
        lines.append('  subgraph F%d["%s"]' % (k, title))
        for room in rooms:
            lines.append('    %s["%s<br/><small>%s</small>"]' % (room, room, rooms[room]))
        lines.append("  end")
    for room in sorted(graph):
        for dep in sorted(graph[room]):
            lines.append("  %s --> %s" % (room, dep))
    lines += ["```", ""]
    return "\n".join(lines)


def main(argv):
    graph = includes(argv[1])
    problems = check(graph)
    for p in problems:
        print("layer problem:", p)
    if "--write" in argv:
        with open(argv[argv.index("--write") + 1], "w") as f:
            f.write(mermaid(graph))
    if "--compare" in argv:
        with open(argv[argv.index("--compare") + 1]) as f:
            if f.read() != mermaid(graph):
                problems.append("the picture is stale: rerun check_layers.py with --write")
                print("layer problem:", problems[-1])
    print("include layers: %d files, %d includes, %d problems" % (
        len(graph), sum(len(d) for d in graph.values()), len(problems)))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
