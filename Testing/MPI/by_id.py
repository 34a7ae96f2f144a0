# The MPI tests' one comparison: a parallel output (its pieces fetched
# together, so points on a cut come more than once) against the serial
# output, row by global id.
import numpy


def equal_by_id(value, ids, serial):
    """Whether every id of `serial`'s rows occurs in `ids` and every row of
    `value` equals the serial row of its id, bit for bit."""
    return len(numpy.unique(ids)) == len(serial) and numpy.array_equal(value, serial[ids])
