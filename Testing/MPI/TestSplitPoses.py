# Poses split over the ranks (partitioned .pvtp files, a piece per rank,
# pieces sharing the cells along their cut). With the global ids of Generate
# Global Ids they are gathered whole: every output point equals the serial
# output's point of the same global id, bit for bit, for the two-input
# filter on the horse and on the walk skeleton (whose bones stay exact) and
# every time step of the temporal one; also a split source with a target
# read whole on one rank, and double points asked for. Without global ids every
# rank refuses them with a clear error and an empty output, and none hangs.
# (RedistributeDataSet, the usual way to split: TestRedistributed.py.)
#   mpiexec -n N pvbatch TestSplitPoses.py <plugin> <folder of the serial test's files> <data>
import os
import sys

import numpy
from paraview import servermanager
from paraview.simple import *
from paraview.vtk.util.numpy_support import vtk_to_numpy

from by_id import equal_by_id

plugin, folder, data = sys.argv[1:4]
LoadPlugin(plugin, remote=True, ns=globals())


def read(frames, ids):
    return XMLPartitionedPolydataReader(FileName=[folder + "/horse-%d%s.pvtp" % (k, ids) for k in frames])


failures = []
# Without global ids: refused.
pair = IsometricMorph(Input=read([1], ""), Target=read([20], ""))
play = IsometricTemporalInterpolator(Input=read([1, 10, 20], ""), ResampleFactor=4)
for proxy, time in ((pair, 0.5), (play, 0.5)):
    proxy.UpdatePipeline(time)
    if servermanager.Fetch(proxy).GetNumberOfPoints():
        failures.append("%s without global ids gave points" % proxy.GetXMLName())

# With global ids: gathered, equal to the serial output.
pair = IsometricMorph(Input=read([1], "-ids"), Target=read([20], "-ids"))
play = IsometricTemporalInterpolator(Input=read([1, 10, 20], "-ids"), ResampleFactor=4)
walk = IsometricMorph(Input=XMLPartitionedPolydataReader(FileName=[folder + "/walk-0.pvtp"]),
                      Target=XMLPartitionedPolydataReader(FileName=[folder + "/walk-240.pvtp"]))
frames = {"pair-0.5": (pair, 0.5), "walk-0.5": (walk, 0.5)}
for time in play.TimestepValues:
    frames["series-%g" % time] = (play, time)
# A split source with a target read whole by a serial reader (rank 0 alone,
# no global ids needed): gathered all the same.
frames["mixed pair-0.5"] = (IsometricMorph(Input=read([1], "-ids"), Target=PLYReader(
    FileNames=[os.path.join(data, "horse-gallop-0020.ply")])), 0.5)
# Asked for double points, split poses give double points (rounding to the
# serial float output).
frames["double pair-0.5"] = (IsometricMorph(Input=read([1], "-ids"), Target=read([20], "-ids"),
                                            OutputPointsPrecision="Double"), 0.5)
for name, (proxy, time) in sorted(frames.items()):
    proxy.UpdatePipeline(time)
    output = servermanager.Fetch(proxy)
    points = vtk_to_numpy(output.GetPoints().GetData())
    if name.startswith("double"):
        if points.dtype != numpy.float64:
            failures.append("%s: %s points, not double" % (name, points.dtype))
        points = points.astype(numpy.float32)
    name = name.split(" ")[-1]
    ids = vtk_to_numpy(output.GetPointData().GetArray("GlobalPointIds"))
    if not equal_by_id(points, ids, numpy.load(os.path.join(folder, name + ".npy"))):
        failures.append("%s differs from the serial output" % name)
    if name.startswith("walk"):
        # Every bone keeps its interpolated length: the skeleton morph is exact.
        worst = vtk_to_numpy(output.GetCellData().GetArray("EdgeLengthDeviation")).max()
        if not worst < 1e-9:
            failures.append("the split skeleton's bones deviate by %g" % worst)
for f in failures:
    print("FAILED:", f)
if failures:
    sys.exit(1)
print("split poses without global ids refused; with them %d frames match the serial output" % len(frames))
