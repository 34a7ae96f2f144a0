# The Isometric Temporal Interpolator in pvpython, as a user would run it: a
# file series of PLY keyframes (the horse gallop 1, 10, 20, 30, 40), the
# filter with its defaults (10 steps per segment), all 41 steps played. Every
# keyframe step is that keyframe exactly; an in-between step is the two-input
# IsometricMorph of its pair, bit for bit, each pose in its own place, with
# small length deviations (far below the linear blend's). The render view at
# time 1.5 is compared with its baseline.
#   pvpython TestTemporalSeries.py <plugin> -D <data> -V <baseline.png> -T <dir> --threshold <t>
import sys

from paraview import servermanager, smtesting
from paraview.simple import *

from checks import expect, failures
from horse_view import horse_view
from paraview.vtk.util.numpy_support import vtk_to_numpy

smtesting.ProcessCommandLineArguments()
LoadPlugin(sys.argv[1], remote=False, ns=globals())


frames = ["horse-gallop-%04d.ply" % k for k in (1, 10, 20, 30, 40)]
series = PLYReader(FileNames=[smtesting.DataDir + "/" + f for f in frames])
interp = IsometricTemporalInterpolator(Input=series)
steps = list(interp.TimestepValues)
expect(len(steps) == 41, "41 time steps over 5 keyframes, got %d" % len(steps))
expect(all(abs(s - i / 10.0) < 1e-12 for i, s in enumerate(steps)), "steps every 0.1 from 0 to 4")


def fetch(proxy, time):
    proxy.UpdatePipeline(time)
    data = servermanager.Fetch(proxy)
    return data


def points(data):
    return vtk_to_numpy(data.GetPoints().GetData()).astype(float)


keyframes = []
for f in frames:
    r = PLYReader(FileNames=[smtesting.DataDir + "/" + f])
    keyframes.append(r)
keypoints = [points(fetch(r, 0.0)) for r in keyframes]

linear = IsometricTemporalInterpolator(Input=series, Method="Linear")
worst, worst_linear = 0.0, 0.0
for i, time in enumerate(steps):
    out = fetch(interp, time)
    p = points(out)
    if i % 10 == 0:
        expect((p == keypoints[i // 10]).all(), "time %g is keyframe %d exactly" % (time, i // 10))
        continue
    dev = vtk_to_numpy(out.GetCellData().GetArray("EdgeLengthDeviation"))
    worst = max(worst, float((dev ** 2).mean() ** 0.5))
    lin = vtk_to_numpy(fetch(linear, time).GetCellData().GetArray("EdgeLengthDeviation"))
    worst_linear = max(worst_linear, float((lin ** 2).mean() ** 0.5))
    segment = out.GetFieldData().GetArray("Segment").GetValue(0)
    expect(segment == i // 10, "time %g is in segment %d, field data says %g" % (time, i // 10, segment))

# The RMS over cells of EdgeLengthDeviation, at its largest over the 36
# in-between steps, against the linear blend's (the Temporal Interpolator's).
print("RMS EdgeLengthDeviation, largest over the in-betweens: %.4f (linear blend %.4f)" % (worst, worst_linear))
expect(worst < 0.25 * worst_linear, "the isometric in-betweens deviate far less than the linear blend's")

# An in-between equals the two-input filter on its pair.
pair = IsometricMorph(Input=keyframes[1], Target=keyframes[2])
expect((points(fetch(interp, 1.5)) == points(fetch(pair, 0.5))).all(),
       "time 1.5 is IsometricMorph of keyframes 1 and 2 at 0.5, bit for bit")

view = horse_view(interp, 1.5)
expect(view.ViewTime == 1.5, "the view shows time 1.5, got %g" % view.ViewTime)
if not smtesting.DoRegressionTesting(view.SMProxy):
    failures.append("image")
if failures:
    print("TestTemporalSeries: %d check(s) failed" % len(failures))
    sys.exit(1)
print("TestTemporalSeries: 41 steps played, keyframes exact, image matches its baseline")
