"""The rows MorphBenchmark --timing-only appends (scaling.csv, cost.csv), read
back in pairs of adjacent runs."""
import csv
import math

FIELDS = ["mesh", "method", "triangles", "normals_s", "setup_s", "frame_s"]
NUMBERS = ("triangles", "normals_s", "setup_s", "frame_s")


def read_pairs(path, may_be_zero=()):
    """The rows of `path`, numbers as floats, as (first, second) pairs in
    order; raises ValueError on a missing field, on a number that is not
    finite and positive (zero allowed for the fields in `may_be_zero`) or on
    an odd count."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    for i, row in enumerate(rows):
        for key in FIELDS:
            if row.get(key, "") == "":
                raise ValueError("%s row %d: missing %s" % (path, i + 1, key))
        for key in NUMBERS:
            row[key] = float(row[key])
            if not math.isfinite(row[key]) or row[key] < 0 or (row[key] == 0 and key not in may_be_zero):
                raise ValueError("%s row %d: %s is not a positive number" % (path, i + 1, key))
    if not rows or len(rows) % 2:
        raise ValueError("%s: %d rows, expected pairs of rounds" % (path, len(rows)))
    return list(zip(rows[0::2], rows[1::2]))
