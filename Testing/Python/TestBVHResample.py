# A motion-capture clip resampled in pvpython: walk.bvh opened with
# OpenDataFile (the plugin's BVH reader is chosen by the extension), played
# 4 times slower through the Isometric Temporal Interpolator. Every 4th step
# is the clip's frame, bit for bit, and the steps between move on from it;
# every bone of every output step keeps its length to 1e-9 relative
# (zero-length bones: 1e-9 of the longest bone), while the linear blend's
# bones dip.
#   pvpython TestBVHResample.py IsometricMorph.so walk.bvh
import sys

import numpy as np
from paraview.simple import *
from vtk.util.numpy_support import vtk_to_numpy

from checks import expect, failures

plugin, clip = sys.argv[1:3]
LoadPlugin(plugin, remote=False, ns=globals())


reader = OpenDataFile(clip)
expect(reader.GetXMLName() == "BVHReader", "OpenDataFile chose %s, not the BVH reader" % reader.GetXMLName())
frames = list(reader.TimestepValues)
expect(len(frames) == 1064, "1064 frames, got %d" % len(frames))
expect(all(abs(t - i * 0.008333) < 1e-12 for i, t in enumerate(frames)), "frames 0.008333 s apart")


def points(proxy, t):
    proxy.UpdatePipeline(t)
    data = proxy.GetClientSideObject().GetOutputDataObject(0)
    return vtk_to_numpy(data.GetPoints().GetData()).copy(), data


def bone_lengths(proxy, t):
    x, data = points(proxy, t)
    bones = vtk_to_numpy(data.GetLines().GetConnectivityArray()).reshape(-1, 2)
    return np.linalg.norm(x[bones[:, 1]] - x[bones[:, 0]], axis=1)


def worst_deviation(proxy, steps, rest):
    """The largest relative change of a bone's length over the steps, and which bone and step."""
    scale = np.where(rest > 0.0, rest, rest.max())
    worst = (0.0, -1, -1)
    for k, t in enumerate(steps):
        d = np.abs(bone_lengths(proxy, t) - rest) / scale
        b = int(np.argmax(d))
        if d[b] > worst[0]:
            worst = (float(d[b]), b, k)
    return worst


rest = bone_lengths(reader, frames[0])
skeleton = reader.GetClientSideObject().GetOutputDataObject(0)
names = skeleton.GetPointData().GetAbstractArray("JointName")
children = vtk_to_numpy(skeleton.GetLines().GetConnectivityArray()).reshape(-1, 2)[:, 1]
morph = IsometricTemporalInterpolator(Input=reader, ResampleFactor=4)
steps = list(morph.TimestepValues)
expect(len(steps) == 4 * 1063 + 1, "4 steps per frame, 4253 in all, got %d" % len(steps))
# The keyframes where they were, the in-betweens between them.
clip_frames = [points(reader, t)[0] for t in frames]
off_keyframe = [k for k in range(len(frames)) if not np.array_equal(points(morph, steps[4 * k])[0], clip_frames[k])]
expect(not off_keyframe, "%d steps 4k differ from frame k (the first: k = %s)" % (len(off_keyframe), off_keyframe[:1]))
stuck = 0
for k in range(len(frames) - 1):
    if np.abs(clip_frames[k + 1] - clip_frames[k]).max() > 1e-6:
        middle = points(morph, steps[4 * k + 2])[0]
        if min(np.abs(middle - clip_frames[k]).max(), np.abs(middle - clip_frames[k + 1]).max()) < 1e-9:
            stuck += 1
expect(stuck == 0, "%d in-betweens equal a neighbouring frame" % stuck)

worst, bone, step = worst_deviation(morph, steps, rest)
print("isometric: worst relative bone-length change %.3g over %d steps" % (worst, len(steps)))
expect(worst <= 1e-9, "a bone changed length by %.3g relative at step %d" % (worst, step))

linear = IsometricTemporalInterpolator(Input=reader, ResampleFactor=4, Method="Linear")
lworst, lbone, lstep = worst_deviation(linear, steps, rest)
child = names.GetValue(int(children[lbone]))
print("linear blend: worst relative bone-length change %.3g (the bone to %s, at time %.6g)" % (lworst, child, steps[lstep]))
expect(lworst > 1e-3, "the linear blend's bones should dip, worst %.3g" % lworst)

if failures:
    sys.exit(1)
print("%d resampled steps, every bone exact" % len(steps))
