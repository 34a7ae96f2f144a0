# The plugin in pvpython: it loads, the filter reports the morph's time
# steps, UpdatePipeline(0.5) gives the horse's points, the morph at 0.5
# differs from the morph at 0, and the animation scene sees the time steps.
import sys

from paraview import servermanager
from paraview.simple import *

from checks import expect, failures

plugin, data = sys.argv[1], sys.argv[2]
LoadPlugin(plugin, remote=False, ns=globals())


a = PLYReader(FileNames=[data + "/horse-gallop-0001.ply"])
b = PLYReader(FileNames=[data + "/horse-gallop-0020.ply"])
morph = IsometricMorph(Input=a, Target=b)

steps = list(morph.TimestepValues)
expect(len(steps) == 21, "21 time steps, got %d" % len(steps))
expect(steps and steps[0] == 0.0 and steps[-1] == 1.0, "steps from 0 to 1, got %s" % (steps[:1] + steps[-1:]))
expect(all(abs(s - i / 20.0) < 1e-12 for i, s in enumerate(steps)), "evenly spaced steps")

morph.UpdatePipeline(0.5)
n = morph.GetDataInformation().GetNumberOfPoints()
expect(n == 8431, "8431 points at t = 0.5, got %d" % n)


def points_at(t):
    morph.UpdatePipeline(t)
    data = servermanager.Fetch(morph)
    pts = data.GetPoints()
    return [pts.GetPoint(i) for i in range(pts.GetNumberOfPoints())]


p0, p5 = points_at(0.0), points_at(0.5)
moved = max(sum((x - y) ** 2 for x, y in zip(p, q)) ** 0.5 for p, q in zip(p0, p5))
expect(moved > 0.05, "the morph at 0.5 differs from the morph at 0 (max displacement %g)" % moved)

scene = GetAnimationScene()
scene.UpdateAnimationUsingDataTimeSteps()
keeper = GetTimeKeeper()
expect(len(keeper.TimestepValues) == 21, "the time keeper sees 21 steps, got %d" % len(keeper.TimestepValues))

# The settings are reachable by name from Python.
morph.Method = "ShapeSpace"
morph.Reconstruction = "Paper"
morph.UpdatePipeline(0.5)
expect(morph.GetDataInformation().GetNumberOfPoints() == 8431, "Paper reconstruction runs")
morph.Method = "Linear"
morph.UpdatePipeline(0.5)
expect(morph.GetDataInformation().GetNumberOfPoints() == 8431, "Linear method runs")
morph.Method = "DeformationGradient"
morph.StitchingWeights = "Area"
morph.UpdatePipeline(0.5)
expect(morph.GetDataInformation().GetNumberOfPoints() == 8431, "DeformationGradient method runs")
morph.Method = "Refined"
morph.RefinementIterations = 2
morph.NormalWeight = 0.1
morph.UpdatePipeline(0.5)
expect(morph.GetDataInformation().GetNumberOfPoints() == 8431, "Refined method runs with its settings")


def energy_at(t):
    morph.UpdatePipeline(t)
    return servermanager.Fetch(morph).GetFieldData().GetArray("RefinementEnergy").GetValue(0)


# The middle-frame start reaches the filter: from the middle frame refined
# with 12 iterations, 4 a frame end at a lower energy than 4 from the
# deformation gradient's frame.
morph.NormalWeight = 0.0
morph.RefinementIterations = 4
from_gradient = energy_at(0.4)
morph.MiddleFrameIterations = 12
from_middle = energy_at(0.4)
expect(from_middle < 0.5 * from_gradient,
       "4 iterations from the middle frame: energy %g, from the gradient's frame %g" % (from_middle, from_gradient))

print("TestPluginTime: %s" % ("all checks passed" if not failures else "%d check(s) failed" % len(failures)))
sys.exit(1 if failures else 0)
