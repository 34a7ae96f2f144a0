# Poses balanced over the ranks the usual way: each read by a serial reader,
# numbered (Generate Global Ids; the skeleton's joints by their own numbers,
# since Generate Global Ids merges its coincident end sites), spread by
# RedistributeDataSet and turned back into surfaces by Extract Surface. Run
# once serially ("serial": saves the output points, by global id, as the
# reference; the same pipeline, whose pieces come out with double points)
# and under mpiexec ("compare"): every output point must equal the serial
# one of the same global id, bit for bit, for the two-input filter on the
# horse pair and on the walk skeleton (whose bones stay exact) and every time
# step of the temporal one on three keyframes; so must the blended point and
# cell arrays, by global point and cell id. RedistributeDataSet needs
# ExpatNoDeferral preloaded on this Debian (see that file).
#   [mpiexec -n N] pvbatch TestRedistributed.py <plugin> <data> <reference dir> serial|compare
import os
import sys

import numpy
from paraview import servermanager
from paraview.simple import *
from paraview.vtk.util.numpy_support import vtk_to_numpy

from by_id import equal_by_id

plugin, data, folder, mode = sys.argv[1:5]
LoadPlugin(plugin, remote=True, ns=globals())
ranks = servermanager.ActiveConnection.GetNumberOfDataPartitions()

failures = []


# On several ranks RedistributeDataSet's pieces come back with double
# points; the poses are made double first, so that the serial run's are too
# and the outputs compare bit for bit. Each pose also gets a float point
# array and a double cell array of its own, which the morph blends.
DOUBLE_POINTS = """
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkFloatArray, vtkPoints
output = self.GetOutputDataObject(0)
output.ShallowCopy(self.GetInputDataObject(0, 0))
points = vtkPoints()
points.SetDataTypeToDouble()
points.DeepCopy(output.GetPoints())
output.SetPoints(points)
height = vtkFloatArray()
height.SetName("Height")
for i in range(output.GetNumberOfPoints()):
    height.InsertNextValue(output.GetPoint(i)[1])
output.GetPointData().AddArray(height)
first = vtkDoubleArray()
first.SetName("FirstPointHeight")
for c in range(output.GetNumberOfCells()):
    first.InsertNextValue(output.GetPoint(output.GetCell(c).GetPointId(0))[1])
output.GetCellData().AddArray(first)
"""
# The joints' and bones' own numbers as the global ids. RedistributeDataSet
# merges the coincident points of pieces by position unless they carry
# global ids, and Generate Global Ids merges them itself, so a skeleton with
# zero-length bones (end sites on their joints) needs its own numbers.
OWN_NUMBERS = DOUBLE_POINTS + """
from vtkmodules.vtkCommonCore import vtkIdTypeArray
for data, count, name in ((output.GetPointData(), output.GetNumberOfPoints(), "GlobalPointIds"),
                          (output.GetCellData(), output.GetNumberOfCells(), "GlobalCellIds")):
    ids = vtkIdTypeArray()
    ids.SetName(name)
    ids.SetNumberOfValues(count)
    for i in range(count):
        ids.SetValue(i, i)
    data.SetGlobalIds(ids)
"""


def balanced(reader, name, points, own_numbers=False):
    """The reader's pose spread over the ranks, checked to be split."""
    numbered = (ProgrammableFilter(Input=reader, Script=OWN_NUMBERS) if own_numbers
                else GenerateGlobalIds(Input=ProgrammableFilter(Input=reader, Script=DOUBLE_POINTS)))
    surface = ExtractSurface(Input=RedistributeDataSet(Input=numbered))
    surface.UpdatePipeline(reader.TimestepValues[0] if reader.TimestepValues else 0.0)
    info = surface.GetDataInformation()
    # Pieces share the points along their cuts: a split pose has more.
    if mode == "compare" and not info.GetNumberOfPoints() > points:
        failures.append("%s is not split over the ranks (%d points in all)" % (name, info.GetNumberOfPoints()))
    return surface


horse = [data + "/horse-gallop-%04d.ply" % k for k in (1, 10, 20)]
walk = [data + "/skeleton-walk-%04d.vtp" % k for k in (0, 240)]
sizes = {path: servermanager.Fetch(OpenDataFile(path)).GetNumberOfPoints() for path in horse + walk}
pair = IsometricMorph(Input=balanced(PLYReader(FileNames=[horse[0]]), "horse 1", sizes[horse[0]]),
                      Target=balanced(PLYReader(FileNames=[horse[2]]), "horse 20", sizes[horse[2]]))
skeleton = IsometricMorph(
    Input=balanced(XMLPolyDataReader(FileName=[walk[0]]), "walk 0", sizes[walk[0]], True),
    Target=balanced(XMLPolyDataReader(FileName=[walk[1]]), "walk 240", sizes[walk[1]], True))
play = IsometricTemporalInterpolator(Input=balanced(PLYReader(FileNames=horse), "the horse series", sizes[horse[0]]),
                                     ResampleFactor=4)
frames = {"pair-0.5": (pair, 0.5), "walk-0.5": (skeleton, 0.5)}
for time in play.TimestepValues:
    frames["series-%g" % time] = (play, time)
for name, (proxy, time) in sorted(frames.items()):
    proxy.UpdatePipeline(time)
    output = servermanager.Fetch(proxy)
    if not output.GetNumberOfPoints():
        failures.append("%s is empty" % name)
        continue
    points = vtk_to_numpy(output.GetPoints().GetData())
    ids = vtk_to_numpy(output.GetPointData().GetArray("GlobalPointIds"))
    cell_ids = vtk_to_numpy(output.GetCellData().GetArray("GlobalCellIds"))
    # The points, and the blended arrays, by global point and cell id.
    values = {"points": (points, ids), "Height": (vtk_to_numpy(output.GetPointData().GetArray("Height")), ids),
              "FirstPointHeight": (vtk_to_numpy(output.GetCellData().GetArray("FirstPointHeight")), cell_ids)}
    for what, (value, by) in values.items():
        path = os.path.join(folder, "redistributed-%s-%s.npy" % (name, what))
        if mode == "serial":
            os.makedirs(folder, exist_ok=True)
            if not numpy.array_equal(numpy.sort(by), numpy.arange(len(by))):
                failures.append("%s: the serial output's global ids are not 0 .. N - 1" % name)
            by_id = numpy.empty_like(value)
            by_id[by] = value
            numpy.save(path, by_id)
            continue
        serial = numpy.load(path)
        if value.dtype != serial.dtype:
            failures.append("%s: %s are %s, not %s as serially" % (name, what, value.dtype, serial.dtype))
        if not equal_by_id(value, by, serial):
            failures.append("%s: %s differ from the serial output" % (name, what))
    if mode == "serial":
        continue
    if name.startswith("walk"):
        worst = vtk_to_numpy(output.GetCellData().GetArray("EdgeLengthDeviation")).max()
        if not worst < 1e-9:
            failures.append("the redistributed skeleton's bones deviate by %g" % worst)
for f in failures:
    print("FAILED:", f)
if failures:
    sys.exit(1)
if mode == "serial":
    print("saved %d serial frames of redistributed poses" % len(frames))
else:
    print("poses spread by RedistributeDataSet over %d ranks: %d frames match the serial output" % (ranks, len(frames)))
