// SPDX-License-Identifier: BSD-3-Clause
// Both filters take polydata or a tree of blocks (multiblock, partitioned
// dataset collections). This walks the two poses' trees together: every
// surface or skeleton leaf is morphed on its own, through the morph kept for
// it; any other leaf (a point cloud, a volume mesh) is blended linearly and
// named in a warning, so a mixed scene still plays.
#ifndef imorph_CompositeMorph_h
#define imorph_CompositeMorph_h

#include "KeyframeSpline.h"
#include "PolyDataMorph.h"

#include <functional>
#include <set>
#include <string>
#include <vector>

class vtkDataObject;

namespace imorph
{
/// A smooth segment kept for one leaf, and the set-ups it was made from.
struct SmoothState
{
  SmoothSegment Segment;
  long long Serials[3] = { -1, -1, -1 };
  SegmentDurations Durations;
};

/// One frame asked of a pair of poses.
struct MorphRequest
{
  double T = 0.0;
  MorphOptions Options;
  FramePlacement Placement;
  PoseNames Names;
  /// The morph kept for the leaf of this flat index (0 for plain polydata)
  /// and the segment at this offset from the pair's (-1, 0, +1).
  std::function<PolyDataMorph&(unsigned int leaf, int offset)> MorphFor;
  ProgressCallback Progress;
  /// Smooth through keyframes: the keyframes before the source and after
  /// the target (null at the ends of the series), and the smooth segment
  /// kept for each leaf.
  bool Smooth = false;
  vtkDataObject* Before = nullptr;
  vtkDataObject* After = nullptr;
  std::string BeforeName, AfterName;
  SegmentDurations Durations;
  std::function<SmoothState&(unsigned int leaf)> SmoothFor;
};

/// What a frame cost and what the user should hear about.
struct MorphReport
{
  int Setups = 0;
  std::vector<std::string> Warnings;
};

/// `output` (of `source`'s type) is `source` morphed toward `target` at
/// request.T. Plain polydata must be a surface or a skeleton (InputError
/// naming the pose otherwise); in a tree, other leaves, and leaves the morph
/// refuses, are blended linearly with a warning naming the block. Throws
/// Aborted when progress asks to stop.
MorphReport MorphDataObjects(vtkDataObject* source, vtkDataObject* target, const MorphRequest& request,
  vtkDataObject* output);

/// `output` is the keyframe `pose` as the output at its own time: its points
/// and arrays exactly, with zero deviations so that colouring stays on.
void WriteKeyframes(vtkDataObject* pose, vtkDataObject* output);

/// The warnings not in `given` yet, joined into one message ("" if none);
/// they are added to `given`, so that each is said once.
std::string NewWarnings(const std::vector<std::string>& warnings, std::set<std::string>& given);

/// Whether a pose is what the filters take: polydata or a tree of blocks.
bool IsPoseData(vtkDataObject* pose);
}

#endif
