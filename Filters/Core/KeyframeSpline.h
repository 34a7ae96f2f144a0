// SPDX-License-Identifier: BSD-3-Clause
// Smooth (C1) frames through a series of keyframes, built from the
// segments' own morphs (each set up on its pair of keyframes, in their
// places). The piecewise morph is continuous but its velocity jumps at every
// keyframe; here each keyframe gets one velocity, the mean of the two
// segments' there weighted as Catmull-Rom's tangent weighs the neighbouring
// chords (by the other segment's duration), and the lengths follow
// Catmull-Rom's spline of the keyframes' lengths (Barry and Goldman's
// pyramid, with the keyframes' times as knots):
// - a surface: the segment's frame A(u) plus the Hermite terms that turn its
//   end velocities into the keyframes' (h10(u) and h11(u) times half the
//   jump there: zero at both keyframes, so they stay where they are), then
//   pulled toward the spline's lengths by the method's reconstruction (the
//   refinement's iterations from there);
// - a skeleton: Catmull-Rom in Barry and Goldman's pyramid form, with each
//   straight line replaced by the skeleton shape space's interpolation (the
//   segments continued past their keyframes, then blended level by level:
//   root and lengths linearly, directions by SLERP), so that every bone has
//   exactly its spline length.
// At the ends of the series the missing neighbour is the segment itself,
// which keeps the curve C1 at every interior keyframe.
#ifndef imorph_KeyframeSpline_h
#define imorph_KeyframeSpline_h

#include "IsometricMorphCore.h"

namespace imorph
{
/// The durations of the segments before, at and after the one evaluated
/// (the keyframes' time differences; those of missing segments unused).
struct SegmentDurations
{
  double Before = 1.0, Here = 1.0, After = 1.0;
};

/// Barry and Goldman's pyramid at local time u of the middle segment: the
/// lines of the three segments (continued past their keyframes) blended
/// level by level. `line(s, t)` is segment s's (-1, 0, +1) line at its
/// local time t; `blend(a, b, w)` is a + w (b - a) for the type's own idea of
/// a straight line. Missing segments are left out, the middle's line
/// standing in for theirs.
template <typename T, typename Line, typename Blend>
T Pyramid(double u, bool before, bool after, const SegmentDurations& d, Line&& line, Blend&& blend)
{
  const T here = line(0, u);
  const T b1 = before ? blend(line(-1, 1.0 + u * d.Here / d.Before), here, (d.Before + u * d.Here) / (d.Before + d.Here))
                      : here;
  const T b2 = after ? blend(here, line(+1, (u - 1.0) * d.Here / d.After), u * d.Here / (d.Here + d.After)) : here;
  return blend(b1, b2, u);
}

/// One segment of the smooth curve: what it needs of its neighbours (their
/// velocities at the shared keyframes and their far keyframes' lengths) is
/// taken once, at setup; a frame then costs one frame of the segment's
/// morph and the pull toward the spline's lengths.
class SmoothSegment
{
public:
  /// `here` morphs keyframes k and k + 1; `before` (k - 1 to k) and `after`
  /// (k + 1 to k + 2) are null at the ends of the series. The cores must
  /// stay set up, and in place, for as long as this is evaluated.
  void Setup(IsometricMorphCore* before, IsometricMorphCore& here, IsometricMorphCore* after,
    const SegmentDurations& durations = {});
  /// The smooth frame at the segment's local time u, in the keyframes'
  /// places; deviations measured against the spline's lengths.
  MorphFrame Evaluate(double u, const ProgressCallback& progress = {});

private:
  Eigen::VectorXd SplineLengths(double u) const;

  // The neighbours' cores live in the caller's cache; the caller looks them
  // up (setting them up if needed) before every Evaluate and calls Setup
  // again whenever one of them was set up again.
  IsometricMorphCore* Before = nullptr;
  IsometricMorphCore* Here = nullptr;
  IsometricMorphCore* After = nullptr;
  SegmentDurations Durations;
  /// Keyframes k - 1 .. k + 2's lengths on this segment's edges or bones.
  Eigen::VectorXd L0, L1, L2, L3;
  /// What the velocity of this segment's morph lacks of the keyframe's, at
  /// keyframes k and k + 1, in the segment's local time (surfaces).
  Points Turn0, Turn1;
};
}

#endif
