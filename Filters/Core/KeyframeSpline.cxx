// SPDX-License-Identifier: BSD-3-Clause
#include "KeyframeSpline.h"

#include "SkeletonShapeSpace.h"

namespace imorph
{
namespace
{
// A segment's frame at its local time t, in its keyframes' places.
MorphFrame PlacedFrame(IsometricMorphCore& core, double t)
{
  MorphFrame frame = core.Evaluate(t);
  core.Placement().Apply(t, frame.Positions);
  return frame;
}

// A segment's velocity at t = 0 or t = 1 (one-sided differences inside the
// segment, where its morph is smooth).
Points EndVelocity(IsometricMorphCore& core, double end)
{
  constexpr double h = 1e-4;
  const double inside = end == 0.0 ? h : 1.0 - h;
  const Points d = PlacedFrame(core, end).Positions - PlacedFrame(core, inside).Positions;
  return end == 0.0 ? Points(-d / h) : Points(d / h);
}

// The skeleton shape space's interpolation between two poses as they are
// (no alignment): root and lengths linearly, directions by SLERP.
Points SkeletonBlend(const Points& a, const Points& b, double s, const std::vector<Bone>& bones, long long root)
{
  SkeletonMorph blend;
  blend.Setup(a, b, bones, false, root);
  return blend.Evaluate(s);
}
}

SplineWeights CatmullRomWeights(double u, bool before, bool after)
{
  // The pyramid: B1 = lerp(A1, A2, (1 + u) / 2), B2 = lerp(A2, A3, u / 2),
  // C = lerp(B1, B2, u), with A2 standing in for a missing A1 or A3.
  SplineWeights w;
  w.Before = before ? 0.5 * (1.0 - u) * (1.0 - u) : 0.0;
  w.After = after ? 0.5 * u * u : 0.0;
  w.Here = 1.0 - w.Before - w.After;
  return w;
}

void SmoothSegment::Setup(IsometricMorphCore* before, IsometricMorphCore& here, IsometricMorphCore* after)
{
  this->Before = before;
  this->Here = &here;
  this->After = after;
  this->L1 = here.LengthsOf(here.Source());
  this->L2 = here.LengthsOf(here.AlignedTarget());
  this->L0 = before ? here.LengthsOf(before->Source()) : this->L1;
  this->L3 = after ? here.LengthsOf(after->AlignedTarget()) : this->L2;
  this->Turn0.resize(3, 0);
  this->Turn1.resize(3, 0);
  if (!here.IsSkeleton())
  {
    // Each keyframe's velocity is the mean of its two segments'; this
    // segment's frames get half the difference, at each end.
    if (before)
    {
      this->Turn0 = 0.5 * (EndVelocity(*before, 1.0) - EndVelocity(here, 0.0));
    }
    if (after)
    {
      this->Turn1 = 0.5 * (EndVelocity(*after, 0.0) - EndVelocity(here, 1.0));
    }
  }
}

Eigen::VectorXd SmoothSegment::SplineLengths(double u) const
{
  const SplineWeights w = CatmullRomWeights(u, this->Before != nullptr, this->After != nullptr);
  Eigen::VectorXd lengths = w.Here * InterpolatedLengths(this->L1, this->L2, u);
  if (this->Before)
  {
    lengths += w.Before * InterpolatedLengths(this->L0, this->L1, 1.0 + u);
  }
  if (this->After)
  {
    lengths += w.After * InterpolatedLengths(this->L2, this->L3, u - 1.0);
  }
  return lengths;
}

MorphFrame SmoothSegment::Evaluate(double u, const ProgressCallback& progress)
{
  IsometricMorphCore& here = *this->Here;
  MorphFrame frame = PlacedFrame(here, u);
  if (!this->Before && !this->After)
  {
    return frame;
  }
  ReportProgress(progress, 0.5);
  const Eigen::VectorXd lengths = this->SplineLengths(u);
  Points& x = frame.Positions;
  if (here.IsSkeleton() && here.Options().MorphMethod != Method::Linear)
  {
    const std::vector<Bone>& bones = here.Bones();
    const long long root = here.Options().RootPoint;
    const Points b1 =
      this->Before ? SkeletonBlend(PlacedFrame(*this->Before, 1.0 + u).Positions, x, 0.5 * (1.0 + u), bones, root) : x;
    const Points b2 =
      this->After ? SkeletonBlend(x, PlacedFrame(*this->After, u - 1.0).Positions, 0.5 * u, bones, root) : x;
    x = SkeletonBlend(b1, b2, u, bones, root);
  }
  else
  {
    // Hermite's h10 and h11: value 0 at both ends, slope 1 at one end.
    const double h10 = u * (1.0 - u) * (1.0 - u), h11 = u * u * (u - 1.0);
    if (this->Turn0.cols() == x.cols())
    {
      x += h10 * this->Turn0;
    }
    if (this->Turn1.cols() == x.cols())
    {
      x += h11 * this->Turn1;
    }
    here.PullToward(lengths, x);
  }
  frame.PointSpread.setZero(x.cols());
  here.Measure(lengths, u, frame);
  ReportProgress(progress, 1.0);
  return frame;
}
}
