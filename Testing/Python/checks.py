"""The pvpython tests' assertions: a failed check is printed and kept in
`failures`, which the test turns into its exit code at the end."""
failures = []


def expect(ok, what):
    """Records `what` as a failure unless `ok`."""
    if not ok:
        failures.append(what)
        print("FAILED:", what)
