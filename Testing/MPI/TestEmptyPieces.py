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
from paraview.vtk.util.numpy_support import numpy_to_vtk, vtk_to_numpy

plugin, data, folder, mode = sys.argv[1:5]
LoadPlugin(plugin, remote=True, ns=globals())

a = PLYReader(FileNames=[data + "/horse-gallop-0001.ply"])
b = PLYReader(FileNames=[data + "/horse-gallop-0020.ply"])
pair = IsometricMorph(Input=a, Target=b)
series = PLYReader(FileNames=[data + "/horse-gallop-%04d.ply" % k for k in (1, 10, 20)])
play = IsometricTemporalInterpolator(Input=series, ResampleFactor=4)

walk = IsometricMorph(Input=XMLPolyDataReader(FileName=[data + "/skeleton-walk-0000.vtp"]),
                      Target=XMLPolyDataReader(FileName=[data + "/skeleton-walk-0240.vtp"]))
frames = {"pair-0.5": (pair, 0.5), "walk-0.5": (walk, 0.5)}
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
    from vtkmodules.vtkCommonCore import vtkIdList, vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
    from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

    def rows(array, which):
        part = numpy_to_vtk(vtk_to_numpy(array)[which].copy(), deep=1, array_type=array.GetDataType())
        part.SetName(array.GetName())
        return part

    def write_split(stem, whole):
        """`whole` as a partitioned .pvtp of two pieces, for the split-poses
        test (the XML partitioned reader gives each rank a piece): each piece
        holds half of the cells (triangles or bones) and their points, the
        first also a twentieth more (cells both pieces hold, to be taken
        once) and the points on no cell, in reverse order so that gathering
        must map them. Inline binary data."""
        n = whole.GetNumberOfCells()
        cells = [[whole.GetCell(c).GetPointId(k) for k in range(whole.GetCell(c).GetNumberOfPoints())]
                 for c in range(n)]
        unused = numpy.setdiff1d(numpy.arange(whole.GetNumberOfPoints()), [i for c in cells for i in c])
        lines = whole.GetNumberOfLines() > 0
        pieces = []
        for piece, (begin, end) in enumerate(((0, n // 2 + max(1, n // 20)), (n // 2, n))):
            used = [i for c in cells[begin:end] for i in c] + (list(unused) if piece == 0 else [])
            mine = numpy.unique(used)[::-1].astype(numpy.int64)
            local = numpy.full(whole.GetNumberOfPoints(), -1, dtype=numpy.int64)
            local[mine] = numpy.arange(len(mine))
            half = vtkPolyData()
            half.SetPoints(vtkPoints())
            half.GetPoints().SetData(rows(whole.GetPoints().GetData(), mine))
            for k in range(whole.GetPointData().GetNumberOfArrays()):
                half.GetPointData().AddArray(rows(whole.GetPointData().GetArray(k), mine))
            connectivity = vtkCellArray()
            for c in cells[begin:end]:
                ids = vtkIdList()
                for i in c:
                    ids.InsertNextId(int(local[i]))
                connectivity.InsertNextCell(ids)
            (half.SetLines if lines else half.SetPolys)(connectivity)
            for k in range(whole.GetCellData().GetNumberOfArrays()):
                half.GetCellData().AddArray(rows(whole.GetCellData().GetArray(k), slice(begin, end)))
            name = "%s-piece%d.vtp" % (stem, piece)
            writer = vtkXMLPolyDataWriter()
            writer.SetDataModeToBinary()
            writer.SetInputData(half)
            writer.SetFileName(os.path.join(folder, name))
            writer.Write()
            pieces.append('    <Piece Source="%s"/>' % name)
        ids = whole.GetPointData().GetArray("GlobalPointIds") is not None
        arrays = ('    <PPointData GlobalIds="GlobalPointIds"><PDataArray type="Int64" Name="GlobalPointIds"/>'
                  '</PPointData>\n    <PCellData GlobalIds="GlobalCellIds"><PDataArray type="Int64" '
                  'Name="GlobalCellIds"/></PCellData>\n') if ids else ""
        kind = "Float32" if whole.GetPoints().GetData().GetDataTypeAsString() == "float" else "Float64"
        with open(os.path.join(folder, stem + ".pvtp"), "w") as pvtp:
            pvtp.write('<?xml version="1.0"?>\n<VTKFile type="PPolyData" version="0.1">\n'
                       '  <PPolyData GhostLevel="0">\n' + arrays + '    <PPoints><PDataArray type="%s" '
                       'NumberOfComponents="3"/></PPoints>\n' % kind + "\n".join(pieces) +
                       '\n  </PPolyData>\n</VTKFile>\n')

    # The horse, once without global ids and once with those Generate Global Ids gives.
    for frame in (1, 10, 20):
        pose = PLYReader(FileNames=[data + "/horse-gallop-%04d.ply" % frame])
        write_split("horse-%d" % frame, servermanager.Fetch(pose))
        write_split("horse-%d-ids" % frame, servermanager.Fetch(GenerateGlobalIds(Input=pose)))
    # The walk skeleton, with the joints' numbers as global ids: Generate
    # Global Ids would merge the end sites that sit on their joints
    # (zero-length bones) into one point.
    for frame in (0, 240):
        whole = servermanager.Fetch(XMLPolyDataReader(FileName=[data + "/skeleton-walk-%04d.vtp" % frame]))
        for attributes, count, name in ((whole.GetPointData(), whole.GetNumberOfPoints(), "GlobalPointIds"),
                                        (whole.GetCellData(), whole.GetNumberOfCells(), "GlobalCellIds")):
            numbers = numpy_to_vtk(numpy.arange(count, dtype=numpy.int64), deep=1, array_type=12)  # VTK_ID_TYPE
            numbers.SetName(name)
            attributes.SetGlobalIds(numbers)
        write_split("walk-%d" % frame, whole)
    print("saved %d serial frames" % len(frames))
elif failures == 0:
    print("%d frames match the serial output" % len(frames))
# Only a failure exits early: under pvbatch, leaving the script normally is
# what lets the other ranks finish.
if failures:
    sys.exit(1)
