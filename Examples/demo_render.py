# Renders the morph of the bundled horse poses with the plugin: for each of
# t = 0, 0.25, 0.5, 0.75, 1 one PNG with the default (refined) morph (left) beside
# the linear blend of the aligned poses (right), both coloured by the
# relative edge-length deviation from the interpolated lengths.
#   pvpython demo_render.py IsometricMorph.so DataDir OutDir
import sys

from paraview.simple import *

from demo_view import demo_view

plugin, data, out = sys.argv[1:4]
LoadPlugin(plugin, remote=False, ns=globals())

source = PLYReader(FileNames=[data + "/horse-gallop-0001.ply"])
target = PLYReader(FileNames=[data + "/horse-gallop-0020.ply"])
shape = IsometricMorph(Input=source, Target=target)
linear = IsometricMorph(Input=source, Target=target, Method="Linear")

view = demo_view([1400, 600], [0.78, 0.82, 0.88])

shape.UpdatePipeline(0.0)
bounds = shape.GetDataInformation().GetBounds()
# The horse stands along +y and gallops along z: seen from its side (+x),
# the two copies stand one behind the other along z.
offset = 1.1 * (bounds[5] - bounds[4])

lut = GetColorTransferFunction("EdgeLengthDeviation")
lut.ApplyPreset("Reds", True)
# Light where the morph keeps the lengths, dark red where it does not.
lut.InvertTransferFunction()
lut.AutomaticRescaleRangeMode = "Never"
for proxy, dx in ((shape, 0.0), (linear, offset)):
    display = Show(proxy, view)
    ColorBy(display, ("CELLS", "EdgeLengthDeviation"))
    display.LookupTable = lut
    display.Position = [0.0, 0.0, -dx]
    display.Specular = 0.3
lut.RescaleTransferFunction(0.0, 0.3)
bar = GetScalarBar(lut, view)
bar.Title = "edge-length deviation"
bar.ComponentTitle = ""
bar.Visibility = 1
bar.TitleColor = bar.LabelColor = [0.1, 0.1, 0.1]

labels = []
for text, x in (("isometric morph (default)", 0.08), ("linear blend", 0.66)):
    label = Text(Text=text)
    rep = Show(label, view)
    rep.WindowLocation = "Any Location"
    rep.Position = [x, 0.9]
    rep.FontSize = 22
    rep.Color = [0.1, 0.1, 0.1]
    labels.append(label)
stamp = Text(Text="")
stamp_rep = Show(stamp, view)
stamp_rep.WindowLocation = "Lower Left Corner"
stamp_rep.Color = [0.1, 0.1, 0.1]

# A fixed camera for every frame: resetting it per frame would hide the motion.
view.CameraPosition = [10.0, 0.7, -0.9]
view.CameraFocalPoint = [0.0, 0.7, -0.9]
view.CameraViewUp = [0.0, 1.0, 0.0]
view.CameraParallelProjection = 1
view.ResetCamera(False)
GetActiveCamera().SetParallelScale(0.8)

for t in (0.0, 0.25, 0.5, 0.75, 1.0):
    stamp.Text = "t = %.2f" % t
    view.ViewTime = t
    Render(view)
    SaveScreenshot("%s/horse_t%.2f.png" % (out, t), view, ImageResolution=[1400, 600])
print("rendered 5 frames into", out)
