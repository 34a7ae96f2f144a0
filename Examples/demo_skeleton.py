# The skeleton morph of the demo: walk frame 0 to frame 240 with the plugin,
# written as a .pvd series (21 frames) and rendered as a strip of frames
# t = 0, 0.25, 0.5, 0.75, 1 side by side.
#   pvpython demo_skeleton.py IsometricMorph.so DataDir OutDir
import os
import sys

from paraview.simple import *

from demo_view import demo_view

plugin, data, out = sys.argv[1:4]
LoadPlugin(plugin, remote=False, ns=globals())

source = XMLPolyDataReader(FileName=[data + "/skeleton-walk-0000.vtp"])
target = XMLPolyDataReader(FileName=[data + "/skeleton-walk-0240.vtp"])
morph = IsometricMorph(Input=source, Target=target)

# The time series: one .vtp per frame and the .pvd collection listing them.
entries = []
for i, t in enumerate(morph.TimestepValues):
    name = "skeleton_%03d.vtp" % i
    morph.UpdatePipeline(t)
    # Inline binary data: with Debian 12's current expat (2.5.0-1+deb12u5)
    # ParaView 5.11 cannot read appended data back.
    SaveData(os.path.join(out, name), proxy=morph, CompressorType="ZLib", DataMode="Binary")
    entries.append('    <DataSet timestep="%g" part="0" file="%s"/>' % (t, name))
with open(os.path.join(out, "skeleton.pvd"), "w") as pvd:
    pvd.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n  <Collection>\n')
    pvd.write("\n".join(entries) + "\n  </Collection>\n</VTKFile>\n")

# The strip: five copies of the morph at fixed times, side by side.
view = demo_view([1500, 500], [0.95, 0.95, 0.95])
times = (0.0, 0.25, 0.5, 0.75, 1.0)
for k, t in enumerate(times):
    frame = ForceTime(Input=morph, IgnorePipelineTime=1, ForcedTime=t)
    tube = Tube(Input=frame, Radius=0.6, NumberofSides=12)
    display = Show(tube, view)
    display.DiffuseColor = [0.15, 0.3 + 0.12 * k, 0.75 - 0.1 * k]
    display.AmbientColor = display.DiffuseColor
    display.Position = [60.0 * k, 0.0, 0.0]
    label = Text(Text="t = %.2f" % t)
    rep = Show(label, view)
    rep.WindowLocation = "Any Location"
    rep.Position = [0.1 + 0.2 * k - 0.03, 0.03]
    rep.Color = [0.1, 0.1, 0.1]
# A fixed camera framing the five copies (the walk spans x -28..6, y 2..62).
view.CameraPosition = [109.0, 32.0, 400.0]
view.CameraFocalPoint = [109.0, 32.0, -160.0]
view.CameraViewUp = [0.0, 1.0, 0.0]
view.CameraParallelProjection = 1
Render(view)
view.CameraParallelScale = 52.0
Render(view)
SaveScreenshot(os.path.join(out, "skeleton_strip.png"), view, ImageResolution=[1500, 500])
print("wrote skeleton.pvd (%d frames) and skeleton_strip.png into %s" % (len(entries), out))
