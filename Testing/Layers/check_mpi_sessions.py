"""Every test of the build starts MPI (if it does) in a session base of its
own (isometricmorph_isolate_mpi_sessions, CMake/IsometricMorphTesting.cmake):
two tests run side by side must not share Open MPI's session directory.

  check_mpi_sessions.py CTEST BUILD_DIR

Reads the tests from `ctest --show-only=json-v1` in BUILD_DIR and names
every test without a base of its own, or sharing one.
"""
import collections
import json
import subprocess
import sys

VARIABLE = "OMPI_MCA_orte_tmpdir_base="


def main(ctest, build):
    listing = subprocess.run([ctest, "--show-only=json-v1"], cwd=build, stdout=subprocess.PIPE, text=True, check=True)
    tests = json.loads(listing.stdout)["tests"]
    bases = collections.defaultdict(list)
    problems = []
    for test in tests:
        environment = next((p["value"] for p in test.get("properties", []) if p["name"] == "ENVIRONMENT"), [])
        mine = [e[len(VARIABLE):] for e in environment if e.startswith(VARIABLE)]
        if len(mine) != 1:
            problems.append("%s: %d session bases (%s) instead of one" % (test["name"], len(mine), ", ".join(mine)))
        else:
            bases[mine[0]].append(test["name"])
    for base, names in sorted(bases.items()):
        if len(names) > 1:
            problems.append("%s shared by %s" % (base, ", ".join(names)))
    for p in problems:
        print("problem: " + p)
    print("mpi sessions: %d tests, %d problems" % (len(tests), len(problems)))
    return 1 if problems or not tests else 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1], sys.argv[2]))
