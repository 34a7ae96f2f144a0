# Regression image of the plugin in pvpython: the horse morph built with
# paraview.simple, the animation time set to 0.5, the render view (fixed
# size and camera) compared with its baseline.
#   pvpython TestPluginImage.py <plugin> -D <data> -V <baseline.png> -T <dir> --threshold <t>
import sys

from paraview import smtesting
from paraview.simple import *

from horse_view import horse_view

smtesting.ProcessCommandLineArguments()
LoadPlugin(sys.argv[1], remote=False, ns=globals())

source = PLYReader(FileNames=[smtesting.DataDir + "/horse-gallop-0001.ply"])
target = PLYReader(FileNames=[smtesting.DataDir + "/horse-gallop-0020.ply"])
morph = IsometricMorph(Input=source, Target=target)

view = horse_view(morph, 0.5)

if view.ViewTime != 0.5:
    print("FAILED: the view shows time %g, not 0.5" % view.ViewTime)
    sys.exit(1)
if not smtesting.DoRegressionTesting(view.SMProxy):
    sys.exit(1)
print("TestPluginImage: image matches its baseline")
