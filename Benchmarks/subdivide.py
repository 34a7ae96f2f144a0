# Larger pose pairs for scaling runs: both poses of a pair subdivided by the
# same Loop filter, so they keep sharing connectivity (point i of one is
# point i of the other). Writes binary PLY.
#   pvpython subdivide.py source.ply target.ply levels out_prefix
import sys

from vtkmodules.vtkFiltersModeling import vtkLoopSubdivisionFilter
from vtkmodules.vtkIOPLY import vtkPLYReader, vtkPLYWriter

source, target, levels, prefix = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]
for name, path in (("source", source), ("target", target)):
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
