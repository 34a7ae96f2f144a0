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
  int MovedPoint = -1;         // the point of the largest move
  /// Mean over the seeds of the growth of the total edge length, of the
  /// noisy pose over the pose and of the output over the clean output:
  /// noise lengthens nearly every edge (by about 2 sigma^2 / length), and a
  /// morph that keeps to the interpolated lengths grows with it.
  double PoseLengthGrowth = 0.0, OutputLengthGrowth = 0.0;
  /// Only when the opposite noise is run too (ContinuitySplit::Antithetic):
  /// the change split into its part odd in the noise, (change(n) -
  /// change(-n)) / 2, first order in it, where a jump shows; and its even
  /// part, (change(n) + change(-n)) / 2, second order: the morph's response
  /// to what the noise does on average, such as that growth. Each over the
  /// RMS noise, the worst seed's; -1 when not run.
  double OddRatio = -1.0, EvenRatio = -1.0;
};

enum class ContinuitySplit
{
  None,
  Antithetic ///< also the noise's opposite, for OddRatio and EvenRatio
};

/// Mean edge length of x on the cells' edges.
double MeanEdgeLength(const MeshTopology& topo, const Points& x);

/// The measure over seeds 1..seeds of noise of size k (times its mean edge
/// length) on `pose`, for `morph`, which maps that pose, noisy or not, to
/// the points compared. Every figure is infinite when a frame fails (not
/// finite); fewer than one seed throws std::invalid_argument.
ContinuityMeasure MeasureContinuityOf(const std::function<Points(const Points& pose)>& morph,
  const Points& pose, const Triangles& cells, double k, int seeds, ContinuitySplit split = ContinuitySplit::None);

/// The measure over seeds 1..seeds of noise of size k on the target, for
/// the morph at t with `options`.
ContinuityMeasure MeasureContinuity(const Points& source, const Points& target, const Triangles& cells,
  const MorphOptions& options, double k, int seeds, double t = 0.5, ContinuitySplit split = ContinuitySplit::None);

/// The same with the noise on the source instead (k times the source's mean
/// edge length): in a series of poses each is the source of a segment.
ContinuityMeasure MeasureSourceContinuity(const Points& source, const Points& target, const Triangles& cells,
  const MorphOptions& options, double k, int seeds, double t = 0.5, ContinuitySplit split = ContinuitySplit::None);

/// RMS distance of the points from their centroid, in mean edge lengths: how
/// far a uniform growth of the lengths moves them.
double RmsRadiusInEdges(const Points& x, const Triangles& cells);
}

#endif
