# Poses split over the ranks (partitioned .pvtp files, a piece per rank)
# cannot be morphed yet: every rank must refuse with a clear error, the
# output must be empty, and no rank may hang waiting for another.
# (RedistributeDataSet, the usual way to split, itself fails on an
# up-to-date Debian 12: its pieces travel as XML with appended data, which
# this expat cannot read back.)
#   mpiexec -n N pvbatch TestSplitPoses.py <plugin> <folder of the .pvtp files>
import sys

from paraview import servermanager
from paraview.simple import *

plugin, folder = sys.argv[1:3]
LoadPlugin(plugin, remote=True, ns=globals())

a = XMLPartitionedPolydataReader(FileName=[folder + "/horse-1.pvtp"])
b = XMLPartitionedPolydataReader(FileName=[folder + "/horse-20.pvtp"])
pair = IsometricMorph(Input=a, Target=b)
series = XMLPartitionedPolydataReader(FileName=[folder + "/horse-%d.pvtp" % k for k in (1, 10, 20)])
play = IsometricTemporalInterpolator(Input=series)

empty = True
for proxy, time in ((pair, 0.5), (play, 0.5), (play, 1.5)):
    proxy.UpdatePipeline(time)
    n = servermanager.Fetch(proxy).GetNumberOfPoints()
    if n:
        print("FAILED: %s at time %g gave %d points" % (proxy.GetXMLName(), time, n))
        empty = False
if not empty:
    sys.exit(1)
print("split poses refused, outputs empty")
