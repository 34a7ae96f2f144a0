# Larger poses for scaling runs: every pose subdivided by the same Loop
# filter, so they keep sharing connectivity (point i of one is point i of the
# others). Writes binary PLY, one out_prefix-<suffix>.ply per pose.
#   pvpython subdivide.py levels out_prefix suffix=pose.ply [suffix=pose.ply ...]
import sys

from vtkmodules.vtkFiltersModeling import vtkLoopSubdivisionFilter
from vtkmodules.vtkIOPLY import vtkPLYReader, vtkPLYWriter

levels, prefix = int(sys.argv[1]), sys.argv[2]
for pose in sys.argv[3:]:
    name, path = pose.split("=", 1)
    reader = vtkPLYReader()
    reader.SetFileName(path)
    loop = vtkLoopSubdivisionFilter()
    loop.SetInputConnection(reader.GetOutputPort())
    loop.SetNumberOfSubdivisions(levels)
    writer = vtkPLYWriter()
    writer.SetInputConnection(loop.GetOutputPort())
    writer.SetFileTypeToBinary()
    writer.SetFileName("%s-%s.ply" % (prefix, name))
    writer.Write()
    print(name, loop.GetOutput().GetNumberOfCells(), "triangles")
