# Regression image of the plugin in pvpython: the horse morph built with
# paraview.simple, the animation time set to 0.5, the render view (fixed
# size and camera) compared with its baseline.
#   pvpython TestPluginImage.py <plugin> -D <data> -V <baseline.png> -T <dir> --threshold <t>
import sys

from paraview import smtesting
from paraview.simple import *

smtesting.ProcessCommandLineArguments()
LoadPlugin(sys.argv[1], remote=False, ns=globals())

source = PLYReader(FileNames=[smtesting.DataDir + "/horse-gallop-0001.ply"])
target = PLYReader(FileNames=[smtesting.DataDir + "/horse-gallop-0020.ply"])
morph = IsometricMorph(Input=source, Target=target)

view = CreateRenderView()
view.ViewSize = [400, 300]
view.OrientationAxesVisibility = 0
view.Background = [0.82, 0.85, 0.9]
try:
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass
display = Show(morph, view)
ColorBy(display, ("CELLS", "EdgeLengthDeviation"))
lut = GetColorTransferFunction("EdgeLengthDeviation")
lut.ApplyPreset("Reds", True)
lut.InvertTransferFunction()
lut.AutomaticRescaleRangeMode = "Never"
# The range of the default method's own deviations, so that a change of them shows.
lut.RescaleTransferFunction(0.0, 0.02)

scene = GetAnimationScene()
scene.UpdateAnimationUsingDataTimeSteps()
scene.AnimationTime = 0.5
view.CameraPosition = [4.2, 0.9, -0.3]
view.CameraFocalPoint = [0.0, 0.7, -0.3]
view.CameraViewUp = [0.0, 1.0, 0.0]
view.CameraViewAngle = 30.0
Render(view)

if view.ViewTime != 0.5:
    print("FAILED: the view shows time %g, not 0.5" % view.ViewTime)
    sys.exit(1)
if not smtesting.DoRegressionTesting(view.SMProxy):
    sys.exit(1)
print("TestPluginImage: image matches its baseline")
