# The keyframe demo: the horse gallop keyframes 1, 10, 20, 30, 40 played by
# the Isometric Temporal Interpolator, beside ParaView's linear blend (the
# Temporal Interpolator's). Writes the keyframes as keyframes.pvd (input for
# the C++ example MorphSequence) and sequence_strip.png: the in-betweens
# half-way through each segment, isometric above, linear below, coloured by
# each edge's relative length deviation.
#   pvpython demo_sequence.py IsometricMorph.so DataDir OutDir
import os
import sys

from paraview.simple import *

from demo_view import demo_view

plugin, data, out = sys.argv[1:4]
LoadPlugin(plugin, remote=False, ns=globals())

frames = [data + "/horse-gallop-%04d.ply" % k for k in (1, 10, 20, 30, 40)]
series = PLYReader(FileNames=frames)

# The keyframes as a .pvd of .vtp files.
entries = []
for k, f in enumerate(frames):
    name = "keyframe_%d.vtp" % k
    # Inline binary data: with Debian 12's current expat (2.5.0-1+deb12u5)
    # ParaView 5.11 cannot read appended data back.
    SaveData(os.path.join(out, name), proxy=PLYReader(FileNames=[f]), CompressorType="ZLib", DataMode="Binary")
    entries.append('    <DataSet timestep="%d" part="0" file="%s"/>' % (k, name))
with open(os.path.join(out, "keyframes.pvd"), "w") as pvd:
    pvd.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n  <Collection>\n')
    pvd.write("\n".join(entries) + "\n  </Collection>\n</VTKFile>\n")

isometric = IsometricTemporalInterpolator(Input=series)
linear = IsometricTemporalInterpolator(Input=series, Method="Linear")

view = demo_view([1600, 560], [1.0, 1.0, 1.0])
lut = GetColorTransferFunction("EdgeLengthDeviation")
lut.ApplyPreset("Reds", True)
lut.InvertTransferFunction()
times = (0.5, 1.5, 2.5, 3.5)
spacing = 1.7
for row, (interp, label) in enumerate(((isometric, "Isometric Temporal Interpolator"),
                                       (linear, "linear blend (Temporal Interpolator)"))):
    for k, t in enumerate(times):
        frame = ForceTime(Input=interp, IgnorePipelineTime=1, ForcedTime=t)
        display = Show(frame, view)
        ColorBy(display, ("CELLS", "EdgeLengthDeviation"))
        display.LookupTable = lut
        display.Position = [0.0, -1.45 * row, spacing * k]
        if row == 0:
            text = Show(Text(Text="time %.1f" % t), view)
            text.WindowLocation = "Any Location"
            text.Position = [0.12 + 0.2 * k, 0.93]
            text.Color = [0.1, 0.1, 0.1]
    caption = Show(Text(Text=label), view)
    caption.WindowLocation = "Any Location"
    caption.Position = [0.01, 0.5 - 0.47 * row]
    caption.Color = [0.1, 0.1, 0.1]
# One fixed range for all eight (Show and ColorBy rescale it to the data).
lut.AutomaticRescaleRangeMode = "Never"
lut.RescaleTransferFunction(0.0, 0.05)
bar = GetScalarBar(lut, view)
bar.Title = "relative edge-length deviation"
bar.ComponentTitle = ""
bar.Visibility = 1
bar.TitleColor = bar.LabelColor = [0.1, 0.1, 0.1]
# Looking along -x at copies laid out along z, the rows one above the other.
view.CameraPosition = [12.0, -0.05, 2.75]
view.CameraFocalPoint = [0.0, -0.05, 2.75]
view.CameraViewUp = [0.0, 1.0, 0.0]
view.CameraParallelProjection = 1
Render(view)
view.CameraParallelScale = 1.55
Render(view)
SaveScreenshot(os.path.join(out, "sequence_strip.png"), view, ImageResolution=[1600, 560])
print("wrote keyframes.pvd (%d keyframes) and sequence_strip.png into %s" % (len(entries), out))
