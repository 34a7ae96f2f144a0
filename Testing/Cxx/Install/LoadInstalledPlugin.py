# The installed plugin, loaded by pvpython from the install prefix, morphs:
#   pvpython LoadInstalledPlugin.py <IsometricMorph.so> <data dir>
import sys

from paraview import simple

simple.LoadPlugin(sys.argv[1], remote=False, ns=globals())
source = simple.PLYReader(FileNames=[sys.argv[2] + "/hand-0.ply"])
target = simple.PLYReader(FileNames=[sys.argv[2] + "/hand-20.ply"])
morph = globals()["IsometricMorph"](Input=source, Target=target)
morph.UpdatePipeline(0.5)
n = morph.GetDataInformation().GetNumberOfPoints()
print("installed plugin morphed %d points" % n)
sys.exit(0 if n == 1515 else 1)
