# The frames Examples/frames_in_parallel.py wrote over several ranks must be
# the serial output (saved by MPI.SerialReference as series-<time>.npy), bit
# for bit, and the .pvd must list every time step once, in order.
#   pvpython CompareFrames.py <frames dir> <reference dir>
import os
import sys
import xml.etree.ElementTree as ElementTree

import numpy
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

frames, reference = sys.argv[1:3]
entries = ElementTree.parse(os.path.join(frames, "frames.pvd")).getroot().find("Collection")
times = [float(e.get("timestep")) for e in entries]
expected = sorted(float(f[len("series-"):-len(".npy")]) for f in os.listdir(reference) if f.startswith("series-"))
failures = 0
if times != expected:
    print("FAILED: frames.pvd lists times %s, the serial output has %s" % (times, expected))
    failures += 1
for e in entries:
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join(frames, e.get("file")))
    reader.Update()
    points = reader.GetOutput().GetPoints()
    name = "series-%g.npy" % float(e.get("timestep"))
    if points is None or not numpy.array_equal(vtk_to_numpy(points.GetData()), numpy.load(os.path.join(reference, name))):
        print("FAILED: %s differs from the serial %s" % (e.get("file"), name))
        failures += 1
if failures:
    sys.exit(1)
print("%d frames written in parallel match the serial output" % len(times))
