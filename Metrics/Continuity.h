// SPDX-License-Identifier: BSD-3-Clause
// Continuity of a morph in its poses (issue 17, Documentation/metrics.md):
// Gaussian noise added to the target pose (independent per coordinate,
// sigma = k times the target's mean edge length), the morph at t evaluated
// in place as the filter outputs it, and the RMS change of its points
// divided by the RMS of the noise. The linear blend gives 1 - t exactly; a
// continuous morph stays near it for small k, a jump shows as a large ratio
// and as a large largest move of one point (in mean edge lengths).
#ifndef imorph_Continuity_h
#define imorph_Continuity_h

#include "IsometricMorphCore.h"

#include <functional>

namespace imorph
{
struct ContinuityMeasure
{
  double Ratio = 0.0;          // RMS output change / RMS noise, the worst seed's
  double MaxPointChange = 0.0; // the largest move of one point over the seeds, in mean edge lengths
  int WorstSeed = 0;           // the seed of the worst ratio
};

/// Mean edge length of x on the cells' edges.
double MeanEdgeLength(const MeshTopology& topo, const Points& x);

/// The measure over seeds 1..seeds of noise of size k (times its mean edge
/// length) on `pose`, for `morph`, which maps that pose, noisy or not, to
/// the points compared.
ContinuityMeasure MeasureContinuityOf(const std::function<Points(const Points& pose)>& morph,
  const Points& pose, const Triangles& cells, double k, int seeds);

/// The measure over seeds 1..seeds of noise of size k on the target, for
/// the morph at t with `options`.
ContinuityMeasure MeasureContinuity(const Points& source, const Points& target, const Triangles& cells,
  const MorphOptions& options, double k, int seeds, double t = 0.5);

/// The same with the noise on the source instead (k times the source's mean
/// edge length): in a series of poses each is the source of a segment.
ContinuityMeasure MeasureSourceContinuity(const Points& source, const Points& target, const Triangles& cells,
  const MorphOptions& options, double k, int seeds, double t = 0.5);
}

#endif
