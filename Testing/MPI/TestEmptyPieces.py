# The filters under MPI with serial readers: rank 0 reads both poses (or
# every keyframe) and the other ranks get empty pieces, which is the normal
# state of a rank. Run once serially ("serial": saves the output points as
# the reference) and once under mpiexec ("compare": the gathered output must
# equal the reference bit for bit; the test also fails on any error line).
#   pvpython|pvbatch TestEmptyPieces.py <plugin> <data> <reference dir> serial|compare
import os
import sys

import numpy
from paraview import servermanager
from paraview.simple import *
from paraview.vtk.util.numpy_support import vtk_to_numpy

plugin, data, folder, mode = sys.argv[1:5]
LoadPlugin(plugin, remote=True, ns=globals())

a = PLYReader(FileNames=[data + "/horse-gallop-0001.ply"])
b = PLYReader(FileNames=[data + "/horse-gallop-0020.ply"])
pair = IsometricMorph(Input=a, Target=b)
series = PLYReader(FileNames=[data + "/horse-gallop-%04d.ply" % k for k in (1, 10, 20)])
play = IsometricTemporalInterpolator(Input=series, ResampleFactor=2)

frames = {"pair-0.5": (pair, 0.5)}
for time in play.TimestepValues:
    frames["series-%g" % time] = (play, time)

failures = 0
for name, (proxy, time) in sorted(frames.items()):
    proxy.UpdatePipeline(time)
    points = vtk_to_numpy(servermanager.Fetch(proxy).GetPoints().GetData())
    path = os.path.join(folder, name + ".npy")
    if mode == "serial":
        os.makedirs(folder, exist_ok=True)
        numpy.save(path, points)
    elif not numpy.array_equal(numpy.load(path), points):
        print("FAILED: %s differs from the serial output" % name)
        failures += 1
if mode == "serial":
    # Each pose also as a partitioned .pvtp of two pieces (its triangles on
    # either side of a plane, inline binary data) for the split-poses test:
    # the XML partitioned reader gives each rank a piece.
    for frame in (1, 10, 20):
        pose = PLYReader(FileNames=[data + "/horse-gallop-%04d.ply" % frame])
        pieces = []
        for piece in (0, 1):
            cut = Clip(Input=pose, ClipType="Plane", Crinkleclip=1, Invert=piece)
            cut.ClipType.Normal = [0.0, 0.0, 1.0]
            half = ExtractSurface(Input=cut)
            name = "horse-%d-piece%d.vtp" % (frame, piece)
            SaveData(os.path.join(folder, name), proxy=half, DataMode="Binary")
            pieces.append('    <Piece Source="%s"/>' % name)
        with open(os.path.join(folder, "horse-%d.pvtp" % frame), "w") as pvtp:
            pvtp.write('<?xml version="1.0"?>\n<VTKFile type="PPolyData" version="0.1">\n'
                       '  <PPolyData GhostLevel="0">\n    <PPoints><PDataArray type="Float32" '
                       'NumberOfComponents="3"/></PPoints>\n' + "\n".join(pieces) +
                       '\n  </PPolyData>\n</VTKFile>\n')
    print("saved %d serial frames" % len(frames))
elif failures == 0:
    print("%d frames match the serial output" % len(frames))
# Only a failure exits early: under pvbatch, leaving the script normally is
# what lets the other ranks finish.
if failures:
    sys.exit(1)
