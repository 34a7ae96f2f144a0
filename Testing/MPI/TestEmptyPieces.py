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
play = IsometricTemporalInterpolator(Input=series, ResampleFactor=2)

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
    # Each pose also as a partitioned .pvtp of two pieces for the split-poses
    # test (the XML partitioned reader gives each rank a piece): each piece
    # holds half of the triangles and their points, once without global ids,
    # once with those Generate Global Ids gives. Inline binary data.
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
    from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

    for frame, ids in ((f, i) for f in (1, 10, 20) for i in ("", "-ids")):
        pose = PLYReader(FileNames=[data + "/horse-gallop-%04d.ply" % frame])
        whole = servermanager.Fetch(GenerateGlobalIds(Input=pose) if ids else pose)
        n = whole.GetNumberOfCells()
        triangles = vtk_to_numpy(whole.GetPolys().GetConnectivityArray()).reshape(-1, 3)
        unused = numpy.setdiff1d(numpy.arange(whole.GetNumberOfPoints()), triangles)
        pieces = []
        for piece, (begin, end) in enumerate(((0, n // 2), (n // 2, n))):
            # The piece's own points (the first piece also those on no
            # triangle), in reverse order, so that gathering must map them.
            mine = numpy.union1d(triangles[begin:end], unused if piece == 0 else [])[::-1].astype(numpy.int64)
            local = numpy.full(whole.GetNumberOfPoints(), -1, dtype=numpy.int64)
            local[mine] = numpy.arange(len(mine))
            half = vtkPolyData()
            half.SetPoints(vtkPoints())
            half.GetPoints().SetData(numpy_to_vtk(vtk_to_numpy(whole.GetPoints().GetData())[mine].copy(), deep=1))
            for k in range(whole.GetPointData().GetNumberOfArrays()):
                a = whole.GetPointData().GetArray(k)
                rows = numpy_to_vtk(vtk_to_numpy(a)[mine].copy(), deep=1, array_type=a.GetDataType())
                rows.SetName(a.GetName())
                half.GetPointData().AddArray(rows)
            polys = vtkCellArray()
            for tri in local[triangles[begin:end]]:
                polys.InsertNextCell(3, [int(i) for i in tri])
            half.SetPolys(polys)
            for k in range(whole.GetCellData().GetNumberOfArrays()):
                a = whole.GetCellData().GetArray(k)
                rows = numpy_to_vtk(vtk_to_numpy(a)[begin:end].copy(), deep=1, array_type=a.GetDataType())
                rows.SetName(a.GetName())
                half.GetCellData().AddArray(rows)
            name = "horse-%d%s-piece%d.vtp" % (frame, ids, piece)
            writer = vtkXMLPolyDataWriter()
            writer.SetDataModeToBinary()
            writer.SetInputData(half)
            writer.SetFileName(os.path.join(folder, name))
            writer.Write()
            pieces.append('    <Piece Source="%s"/>' % name)
        with open(os.path.join(folder, "horse-%d%s.pvtp" % (frame, ids)), "w") as pvtp:
            arrays = ('    <PPointData GlobalIds="GlobalPointIds"><PDataArray type="Int64" Name="GlobalPointIds"/>'
                      '</PPointData>\n    <PCellData GlobalIds="GlobalCellIds"><PDataArray type="Int64" '
                      'Name="GlobalCellIds"/></PCellData>\n') if ids else ""
            pvtp.write('<?xml version="1.0"?>\n<VTKFile type="PPolyData" version="0.1">\n'
                       '  <PPolyData GhostLevel="0">\n' + arrays + '    <PPoints><PDataArray type="Float32" '
                       'NumberOfComponents="3"/></PPoints>\n' + "\n".join(pieces) +
                       '\n  </PPolyData>\n</VTKFile>\n')
    # The walk skeleton split the same way: half of its bones per piece. Its
    # global ids are the joints' numbers: Generate Global Ids would merge the
    # end sites that sit on their joints (zero-length bones) into one point.
    for frame in (0, 240):
        whole = servermanager.Fetch(XMLPolyDataReader(FileName=[data + "/skeleton-walk-%04d.vtp" % frame]))
        for attributes, count, name in ((whole.GetPointData(), whole.GetNumberOfPoints(), "GlobalPointIds"),
                                        (whole.GetCellData(), whole.GetNumberOfCells(), "GlobalCellIds")):
            numbers = numpy_to_vtk(numpy.arange(count, dtype=numpy.int64), deep=1, array_type=12)  # VTK_ID_TYPE
            numbers.SetName(name)
            attributes.SetGlobalIds(numbers)
        n = whole.GetNumberOfCells()
        pieces = []
        for piece, (begin, end) in enumerate(((0, n // 2), (n // 2, n))):
            half = vtkPolyData()
            half.SetPoints(whole.GetPoints())
            half.GetPointData().ShallowCopy(whole.GetPointData())
            lines = vtkCellArray()
            for c in range(begin, end):
                lines.InsertNextCell(whole.GetCell(c).GetPointIds())
            half.SetLines(lines)
            for k in range(whole.GetCellData().GetNumberOfArrays()):
                a = whole.GetCellData().GetArray(k)
                rows = numpy_to_vtk(vtk_to_numpy(a)[begin:end].copy(), deep=1, array_type=a.GetDataType())
                rows.SetName(a.GetName())
                half.GetCellData().AddArray(rows)
            name = "walk-%d-piece%d.vtp" % (frame, piece)
            writer = vtkXMLPolyDataWriter()
            writer.SetDataModeToBinary()
            writer.SetInputData(half)
            writer.SetFileName(os.path.join(folder, name))
            writer.Write()
            pieces.append('    <Piece Source="%s"/>' % name)
        kind = "Float32" if whole.GetPoints().GetData().GetDataTypeAsString() == "float" else "Float64"
        with open(os.path.join(folder, "walk-%d.pvtp" % frame), "w") as pvtp:
            pvtp.write('<?xml version="1.0"?>\n<VTKFile type="PPolyData" version="0.1">\n'
                       '  <PPolyData GhostLevel="0">\n    <PPointData GlobalIds="GlobalPointIds"><PDataArray '
                       'type="Int64" Name="GlobalPointIds"/></PPointData>\n    <PCellData GlobalIds="GlobalCellIds">'
                       '<PDataArray type="Int64" Name="GlobalCellIds"/></PCellData>\n    <PPoints><PDataArray '
                       'type="%s" NumberOfComponents="3"/></PPoints>\n' % kind +
                       "\n".join(pieces) + '\n  </PPolyData>\n</VTKFile>\n')
    print("saved %d serial frames" % len(frames))
elif failures == 0:
    print("%d frames match the serial output" % len(frames))
# Only a failure exits early: under pvbatch, leaving the script normally is
# what lets the other ranks finish.
if failures:
    sys.exit(1)
