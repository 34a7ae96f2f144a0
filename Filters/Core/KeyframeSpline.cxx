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

void SmoothSegment::Setup(IsometricMorphCore* before, IsometricMorphCore& here, IsometricMorphCore* after,
  const SegmentDurations& durations)
{
  this->Before = before;
  this->Here = &here;
  this->After = after;
  this->Durations = durations;
  this->L1 = here.LengthsOf(here.Source());
  this->L2 = here.LengthsOf(here.AlignedTarget());
  this->L0 = before ? here.LengthsOf(before->Source()) : this->L1;
  this->L3 = after ? here.LengthsOf(after->AlignedTarget()) : this->L2;
  this->Turn0.resize(3, 0);
  this->Turn1.resize(3, 0);
  if (!here.IsSkeleton())
  {
    // The keyframe's velocity (in time) is the weighted mean of its two
    // segments'; this segment's frames get what theirs lacks of it, in the
    // segment's local time.
    const SegmentDurations& d = durations;
    if (before)
    {
      const Points left = EndVelocity(*before, 1.0) / d.Before, right = EndVelocity(here, 0.0) / d.Here;
      const Points wanted = (d.Here * left + d.Before * right) / (d.Before + d.Here);
      this->Turn0 = d.Here * (wanted - right);
    }
    if (after)
    {
      const Points left = EndVelocity(here, 1.0) / d.Here, right = EndVelocity(*after, 0.0) / d.After;
      const Points wanted = (d.After * left + d.Here * right) / (d.Here + d.After);
      this->Turn1 = d.Here * (wanted - left);
    }
  }
}

Eigen::VectorXd SmoothSegment::SplineLengths(double u) const
{
  const Eigen::VectorXd* ends[3][2] = { { &this->L0, &this->L1 }, { &this->L1, &this->L2 }, { &this->L2, &this->L3 } };
  return Pyramid<Eigen::VectorXd>(
    u, this->Before != nullptr, this->After != nullptr, this->Durations,
    [&](int s, double t) { return InterpolatedLengths(*ends[s + 1][0], *ends[s + 1][1], t); },
    [](const Eigen::VectorXd& a, const Eigen::VectorXd& b, double w) { return Eigen::VectorXd((1.0 - w) * a + w * b); });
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
    IsometricMorphCore* segments[3] = { this->Before, &here, this->After };
    const Points mid = x;
    x = Pyramid<Points>(
      u, this->Before != nullptr, this->After != nullptr, this->Durations,
      [&](int s, double t) { return s == 0 ? mid : PlacedFrame(*segments[s + 1], t).Positions; },
      [&](const Points& a, const Points& b, double w) { return SkeletonBlend(a, b, w, bones, root); });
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
