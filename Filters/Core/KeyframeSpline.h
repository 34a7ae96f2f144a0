// SPDX-License-Identifier: BSD-3-Clause
// Smooth (C1) frames through a series of keyframes, built from the
// segments' own morphs (each set up on its pair of keyframes, in their
// places). The piecewise morph is continuous but its velocity jumps at every
// keyframe; here each keyframe gets one velocity, the mean of the two
// segments' there (as Catmull-Rom's tangent is the mean of the neighbouring
// chords), and the lengths follow Catmull-Rom's spline of the keyframes'
// lengths:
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
/// The pyramid's weights of the lines of the segments before, at and after
/// the one the time u lies in (they sum to 1); `before`/`after`: whether
/// those segments exist. They also give Catmull-Rom's spline of a length.
struct SplineWeights
{
  double Before = 0.0, Here = 1.0, After = 0.0;
};
SplineWeights CatmullRomWeights(double u, bool before, bool after);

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
  void Setup(IsometricMorphCore* before, IsometricMorphCore& here, IsometricMorphCore* after);
  /// The smooth frame at the segment's local time u, in the keyframes'
  /// places; deviations measured against the spline's lengths.
  MorphFrame Evaluate(double u, const ProgressCallback& progress = {});

private:
  Eigen::VectorXd SplineLengths(double u) const;

  IsometricMorphCore* Before = nullptr;
  IsometricMorphCore* Here = nullptr;
  IsometricMorphCore* After = nullptr;
  /// Keyframes k - 1 .. k + 2's lengths on this segment's edges or bones.
  Eigen::VectorXd L0, L1, L2, L3;
  /// Half the velocity jump at keyframes k and k + 1 (surfaces).
  Points Turn0, Turn1;
};
}

#endif
