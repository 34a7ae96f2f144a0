"""Appending the benchmark's rows to a CSV file that a part of the benchmark
fills run after run: the header only when the file is new."""
import contextlib
import csv
import os


@contextlib.contextmanager
def appending(path, fields):
    """Yields (file, csv.DictWriter over `fields`) appending to `path`; the
    caller flushes the file where a partial result must survive a failure."""
    new = not os.path.exists(path)
    with open(path, "a", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields)
        if new:
            w.writeheader()
        yield f, w
