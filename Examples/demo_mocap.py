# Motion capture resampled in ParaView: the walk clip read by the plugin's
# BVH reader at 30 frames per second (every 4th of its 120), played 4 times
# as finely through the Isometric Temporal Interpolator, once with the exact
# skeleton morph (the default) and once with the linear blend of the joint
# positions. The plot shows every bone's length over time, relative to its
# length in the clip: flat for the morph, dipping wherever the blend cuts a
# turning bone short.
#   pvpython demo_mocap.py IsometricMorph.so walk.bvh OutDir
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from paraview.simple import *
from vtk.util.numpy_support import vtk_to_numpy

plugin, clip, out = sys.argv[1:4]
LoadPlugin(plugin, remote=False, ns=globals())

reader = BVHReader(FileName=clip, FrameStride=4)
keyframes = len(reader.TimestepValues)


def lengths_over(proxy):
    """Each bone's length at each output step (steps x bones), and the steps."""
    steps = list(proxy.TimestepValues)
    rows = []
    for t in steps:
        proxy.UpdatePipeline(t)
        data = proxy.GetClientSideObject().GetOutputDataObject(0)
        x = vtk_to_numpy(data.GetPoints().GetData())
        bones = vtk_to_numpy(data.GetLines().GetConnectivityArray()).reshape(-1, 2)
        rows.append(np.linalg.norm(x[bones[:, 1]] - x[bones[:, 0]], axis=1))
    return np.array(steps), np.array(rows), bones


morph = IsometricTemporalInterpolator(Input=reader, ResampleFactor=4)
blend = IsometricTemporalInterpolator(Input=reader, ResampleFactor=4, Method="Linear")
times, exact, bones = lengths_over(morph)
_, linear, _ = lengths_over(blend)
reader.UpdatePipeline(0.0)
skeleton = reader.GetClientSideObject().GetOutputDataObject(0)
names = skeleton.GetPointData().GetAbstractArray("JointName")
rest = exact[0]
real = rest > 1e-9 * rest.max()  # bones to end sites at the joint itself have no length to keep


def worst(lengths):
    change = np.abs(lengths[:, real] / rest[real] - 1.0)
    step, bone = np.unravel_index(np.argmax(change), change.shape)
    child = int(bones[np.flatnonzero(real)[bone], 1])
    return change[step, bone], names.GetValue(child), times[step]


fig, axes = plt.subplots(2, 1, figsize=(10, 6), sharex=True, sharey=True)
for ax, lengths, title in ((axes[0], exact, "Isometric Temporal Interpolator (exact skeleton morph)"),
                           (axes[1], linear, "linear blend of the joint positions")):
    ax.plot(times, 100.0 * (lengths[:, real] / rest[real] - 1.0), linewidth=0.8)
    e, bone, t = worst(lengths)
    ax.set_title("%s: worst bone %.3g%% (%s at %.2f s)" % (title, 100.0 * e, bone, t), fontsize=10)
    ax.set_ylabel("bone length change (%)")
    ax.grid(True, alpha=0.3)
axes[1].set_xlabel("time (s): walk.bvh at 30 frames/s, resampled 4x (%d keyframes, %d steps)" % (keyframes, len(times)))
fig.tight_layout()
fig.savefig(os.path.join(out, "mocap_bones.png"), dpi=100)
e_exact, _, _ = worst(exact)
e_linear, bone, t = worst(linear)
print("worst relative bone-length change over %d steps: isometric %.3g, linear blend %.3g (the bone to %s at %.3f s)"
      % (len(times), e_exact, e_linear, bone, t))
print("wrote mocap_bones.png into %s" % out)
