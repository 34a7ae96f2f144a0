# A long keyframe series computed faster over N MPI ranks: every rank reads
# the keyframes whole and computes its own contiguous share of the output
# time steps, so each segment is set up only on the ranks whose share it
# touches (about segments / N + 1 per rank, never every segment on every
# rank). Each frame is written as a .vtp; rank 0 writes the .pvd listing them
# all once every rank is done. The output is the serial output, bit for bit.
#
#   mpiexec -n N pvbatch --symmetric frames_in_parallel.py IsometricMorph.so OutDir
#       [--resample K] [--smooth] keyframe0 keyframe1 ...
#
# --symmetric runs the script on every rank. Each rank asks its filter for
# piece 0 of 1 (the whole pose), which the filters take as a rank working on
# its own: they neither split the poses nor wait for the other ranks. One
# thread per rank: VTK_SMP_MAX_THREADS=1 OMP_NUM_THREADS=1 in the environment
# (the plugin honours VTK's variable; CHOLMOD's OpenMP the other). The
# keyframes are any files ParaView opens as a series of one mesh or skeleton.
import argparse
import os
import time

from paraview.simple import *
from vtkmodules.vtkCommonCore import vtkDoubleArray
from vtkmodules.vtkIOXML import vtkXMLMultiBlockDataWriter, vtkXMLPolyDataWriter
from vtkmodules.vtkParallelCore import vtkCommunicator, vtkMultiProcessController

p = argparse.ArgumentParser()
p.add_argument("plugin")
p.add_argument("out")
p.add_argument("keyframes", nargs="+")
p.add_argument("--resample", type=int, default=10, help="output time steps per segment")
p.add_argument("--smooth", action="store_true", help="a velocity continuous at the keyframes")
a = p.parse_args()

controller = vtkMultiProcessController.GetGlobalController()
rank, ranks = controller.GetLocalProcessId(), controller.GetNumberOfProcesses()
if ranks > 1 and not servermanager.vtkProcessModule.GetProcessModule().GetSymmetricMPIMode():
    raise SystemExit("run this script with pvbatch --symmetric, so that every rank computes its share")
LoadPlugin(a.plugin, remote=False, ns=globals())
os.makedirs(a.out, exist_ok=True)

keyframes = OpenDataFile(a.keyframes)
play = IsometricTemporalInterpolator(Input=keyframes, ResampleFactor=a.resample,
                                     Interpolation="Smooth" if a.smooth else "Piecewise")
play.UpdatePipelineInformation()
times = list(play.TimestepValues)
if len(times) < ranks:
    raise SystemExit("%d time steps cannot be shared by %d ranks" % (len(times), ranks))
# Contiguous shares: neighbouring frames share their segment's setup.
begin, end = rank * len(times) // ranks, (rank + 1) * len(times) // ranks

start = time.perf_counter()
filter_here = play.GetClientSideObject()
for step in range(begin, end):
    filter_here.UpdateTimeStep(times[step], 0, 1)
    frame = filter_here.GetOutputDataObject(0)
    polydata = frame.IsA("vtkPolyData")
    ext = "vtp" if polydata else "vtm"
    writer = vtkXMLPolyDataWriter() if polydata else vtkXMLMultiBlockDataWriter()
    writer.SetInputData(frame)
    writer.SetFileName(os.path.join(a.out, "frame_%04d.%s" % (step, ext)))
    writer.SetDataModeToBinary()  # inline: Debian 12's expat cannot read appended data back
    writer.SetCompressorTypeToZLib()
    writer.Write()
play.UpdatePropertyInformation()
mine = vtkDoubleArray()
mine.InsertNextValue(time.perf_counter() - start)
mine.InsertNextValue(play.GetPropertyValue("NumberOfSegmentSetups"))
slowest, setups = vtkDoubleArray(), vtkDoubleArray()
controller.AllReduce(mine, slowest, vtkCommunicator.MAX_OP)
controller.AllReduce(mine, setups, vtkCommunicator.SUM_OP)
print("rank %d: frames %d to %d in %.2f s, %d segment setups" % (
    rank, begin, end - 1, mine.GetValue(0), mine.GetValue(1)), flush=True)

if rank == 0:  # its share is never empty, so ext is its frames' kind
    with open(os.path.join(a.out, "frames.pvd"), "w") as pvd:
        pvd.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n  <Collection>\n')
        for step, t in enumerate(times):
            pvd.write('    <DataSet timestep="%.17g" part="0" file="frame_%04d.%s"/>\n' % (t, step, ext))
        pvd.write("  </Collection>\n</VTKFile>\n")
    seconds = slowest.GetValue(0)
    print("wrote %d frames on %d ranks (%d segment setups in all) in %.2f s: %.3f frames/s" % (
        len(times), ranks, setups.GetValue(1), seconds, len(times) / seconds), flush=True)
