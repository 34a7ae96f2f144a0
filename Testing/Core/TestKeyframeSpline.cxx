// SPDX-License-Identifier: BSD-3-Clause
// Smooth frames through keyframes (SmoothSegment) against the piecewise
// morph, each segment on its own. On the horse gallop keyframes 1, 10, 20,
// 30, 40 (the default Refined method): the velocity jump at every interior
// keyframe (finite differences from the left and from the right) is at most
// a quarter of the piecewise morph's, and the RMS edge-length deviation over
// the series' in-betweens at most 1.5 times the piecewise morph's.
// On a skeleton with changing bone lengths: every bone has exactly its
// spline length, and the velocity is continuous. Prints the figures, with
// the linear blend's for scale.
#include "KeyframeSpline.h"
#include "PlyMesh.h"
#include "TestHelpers.h"

#include <Eigen/Geometry>

#include <memory>
#include <random>

using namespace imorph;

namespace
{
using Series = std::vector<std::unique_ptr<IsometricMorphCore>>;

// One core per segment of the keyframes.
template <typename Cells>
Series SetUp(const std::vector<Points>& keys, const Cells& cells, const MorphOptions& options)
{
  Series s;
  for (size_t k = 0; k + 1 < keys.size(); ++k)
  {
    s.push_back(std::make_unique<IsometricMorphCore>());
    s.back()->Setup(keys[k], keys[k + 1], cells, options);
  }
  return s;
}

// The frame of the series at segment k, local time u: smooth or piecewise.
MorphFrame At(Series& s, int k, double u, bool smooth)
{
  if (smooth)
  {
    IsometricMorphCore* before = k > 0 ? s[k - 1].get() : nullptr;
    IsometricMorphCore* after = k + 1 < static_cast<int>(s.size()) ? s[k + 1].get() : nullptr;
    SmoothSegment segment;
    segment.Setup(before, *s[k], after);
    return segment.Evaluate(u);
  }
  MorphFrame f = s[k]->Evaluate(u);
  s[k]->Placement().Apply(u, f.Positions);
  return f;
}

double Rms(const Points& d)
{
  return std::sqrt(d.colwise().squaredNorm().mean());
}

// The jump of the velocity at keyframe k (between segments k - 1 and k),
// relative to the speed there.
double VelocityJump(Series& s, int k, bool smooth)
{
  const double h = 1e-3;
  const Points left = (At(s, k - 1, 1.0, smooth).Positions - At(s, k - 1, 1.0 - h, smooth).Positions) / h;
  const Points right = (At(s, k, h, smooth).Positions - At(s, k, 0.0, smooth).Positions) / h;
  return Rms(right - left) / Rms(0.5 * (right + left));
}

double RmsDeviation(const MorphFrame& f)
{
  return std::sqrt(f.CellLengthDeviation.squaredNorm() / f.CellLengthDeviation.size());
}
}

int main()
{
  // The pyramid on numbers is Catmull-Rom's spline: through the keyframes,
  // with the chords' weighted mean as its slope there (uneven knots).
  {
    const double p[4] = { 0.0, 1.0, 3.0, 2.0 }, tau[4] = { 0.0, 1.0, 3.0, 3.5 };
    const SegmentDurations d{ tau[1] - tau[0], tau[2] - tau[1], tau[3] - tau[2] };
    auto at = [&](double u) {
      return Pyramid<double>(
        u, true, true, d, [&](int s, double t) { return p[s + 1] + t * (p[s + 2] - p[s + 1]); },
        [](double a, double b, double w) { return a + w * (b - a); });
    };
    test::CheckAtMost(std::abs(at(0.0) - p[1]) + std::abs(at(1.0) - p[2]), 1e-15, "the pyramid passes through its keyframes");
    const double h = 1e-6;
    const double slope = (at(h) - at(0.0)) / (h * d.Here);
    const double chords = (d.Here * (p[1] - p[0]) / d.Before + d.Before * (p[2] - p[1]) / d.Here) / (d.Before + d.Here);
    test::CheckAtMost(std::abs(slope - chords), 1e-5, "its slope at a keyframe is the chords' weighted mean");
  }

  // The horse gallop.
  std::vector<Points> keys;
  Triangles cells;
  for (int frame : { 1, 10, 20, 30, 40 })
  {
    char name[64];
    std::snprintf(name, sizeof(name), "horse-gallop-%04d.ply", frame);
    const PlyMesh m = ReadPly(test::DataFile(name));
    keys.push_back(m.X);
    cells = m.Cells;
  }
  MorphOptions refined;
  refined.MorphMethod = Method::Refined;
  MorphOptions linear;
  linear.MorphMethod = Method::Linear;
  Series horse = SetUp(keys, cells, refined);
  Series blend = SetUp(keys, cells, linear);
  for (int k = 1; k < 4; ++k)
  {
    const double smooth = VelocityJump(horse, k, true);
    const double piecewise = VelocityJump(horse, k, false);
    const double lin = VelocityJump(blend, k, false);
    std::cout << "horse keyframe " << k << ": velocity jump " << smooth << " smooth, " << piecewise
              << " piecewise, " << lin << " linear blend (relative to the speed)\n";
    test::CheckAtMost(smooth, 0.25 * piecewise,
      "horse keyframe " + std::to_string(k) + ": smooth velocity jump against a quarter of the piecewise one");
  }
  // The RMS deviation over the series' in-betweens (a quarter, a half and
  // three quarters through each segment), each mode against its own lengths.
  double smoothSum = 0.0, piecewiseSum = 0.0;
  int count = 0;
  for (int k = 0; k < 4; ++k)
  {
    for (double u : { 0.25, 0.5, 0.75 })
    {
      const double smooth = RmsDeviation(At(horse, k, u, true));
      const double piecewise = RmsDeviation(At(horse, k, u, false));
      smoothSum += smooth * smooth;
      piecewiseSum += piecewise * piecewise;
      ++count;
      if (u == 0.5)
      {
        std::cout << "horse segment " << k << ": RMS edge-length deviation at u = 0.5 " << smooth << " smooth, "
                  << piecewise << " piecewise, " << RmsDeviation(At(blend, k, 0.5, false)) << " linear blend\n";
      }
    }
  }
  const double smoothRms = std::sqrt(smoothSum / count), piecewiseRms = std::sqrt(piecewiseSum / count);
  std::cout << "horse series: RMS edge-length deviation " << smoothRms << " smooth, " << piecewiseRms
            << " piecewise\n";
  test::CheckAtMost(smoothRms, 1.5 * piecewiseRms, "horse series: smooth RMS deviation against 1.5 times the piecewise one");
  // The keyframes themselves: the smooth curve passes through them.
  for (int k = 0; k < 4; ++k)
  {
    test::CheckAtMost(RelativeMaxDistance(At(horse, k, 0.0, true).Positions, keys[k]), 1e-6,
      "the smooth curve passes through keyframe " + std::to_string(k));
  }

  // A skeleton: a chain of 12 bones whose lengths and directions change
  // from keyframe to keyframe.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<Bone> bones;
  for (int b = 0; b < 12; ++b)
  {
    bones.push_back({ b, b + 1 });
  }
  std::vector<Points> poses;
  for (int k = 0; k < 5; ++k)
  {
    Points x(3, 13);
    x.col(0) = Vec3(0.3 * k, 0.1 * uniform(rng), 0.0);
    for (int b = 0; b < 12; ++b)
    {
      const Vec3 d = Vec3(1.0, 0.6 * uniform(rng), 0.6 * uniform(rng)).normalized();
      x.col(b + 1) = x.col(b) + (1.0 + 0.3 * uniform(rng)) * d;
    }
    poses.push_back(x);
  }
  MorphCells chain;
  chain.Bones = bones;
  Series skeleton = SetUp(poses, chain, MorphOptions());
  double worstLength = 0.0;
  for (int k = 0; k < 4; ++k)
  {
    for (double u : { 0.1, 0.35, 0.5, 0.8 })
    {
      const MorphFrame f = At(skeleton, k, u, true);
      worstLength = std::max(worstLength, f.CellLengthDeviation.maxCoeff());
    }
  }
  test::CheckAtMost(worstLength, 1e-12, "every bone has its spline length (largest relative deviation)");
  for (int k = 1; k < 4; ++k)
  {
    const double smooth = VelocityJump(skeleton, k, true);
    const double piecewise = VelocityJump(skeleton, k, false);
    std::cout << "skeleton keyframe " << k << ": velocity jump " << smooth << " smooth, " << piecewise
              << " piecewise\n";
    test::CheckAtMost(smooth, 0.25 * piecewise,
      "skeleton keyframe " + std::to_string(k) + ": smooth velocity jump against a quarter of the piecewise one");
  }
  return test::Finish("TestKeyframeSpline");
}
