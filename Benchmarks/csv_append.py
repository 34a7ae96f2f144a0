"""Appending the benchmark's rows to a CSV file that a part of the benchmark
fills run after run (the header only when the file is new), and the rows of
the measuring tools that print one line per result."""
import contextlib
import csv
import os
import subprocess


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


def collect_tool_lines(out_csv, fields, tool, pairs, run, tag, positional):
    """Runs `tool` MESH SOURCE TARGET per pair (through `run`, the driver's
    subprocess runner) and appends a row per output line that starts with
    `tag`: its next `positional` words are the first fields, and the
    "name value" pairs after them give the rest."""
    with appending(out_csv, fields) as (f, w):
        for mesh, source, target in pairs:
            out = run([tool, mesh, source, target], stdout=subprocess.PIPE, text=True).stdout
            for line in out.splitlines():
                p = line.split()
                if p and p[0] == tag:
                    v = dict(zip(p[1 + positional::2], p[2 + positional::2]))
                    w.writerow(dict(zip(fields, p[1:1 + positional] + [v[k] for k in fields[positional:]])))
            f.flush()


def read_checked(path, fields, numbers):
    """The rows of `path` with the columns in `numbers` (name -> int or
    float) parsed; raises ValueError when a column of `fields` is missing, a
    row is short, or a number does not parse."""
    with open(path) as f:
        reader = csv.DictReader(f)
        missing = [k for k in fields if k not in (reader.fieldnames or [])]
        if missing:
            raise ValueError("%s: no column %s" % (path, ", ".join(missing)))
        rows = []
        for row in reader:
            if any(row[k] is None for k in fields):
                raise ValueError("%s: line %d is short" % (path, reader.line_num))
            try:
                rows.append(dict(row, **{k: parse(row[k]) for k, parse in numbers.items()}))
            except ValueError as e:
                raise ValueError("%s: line %d: %s" % (path, reader.line_num, e))
    return rows
