// SPDX-License-Identifier: BSD-3-Clause
// Theorem 3.1 on the paper's Fig. 2 example: a triangulated 3D strip (points
// along y = sin x at two heights, zig-zag triangles) morphed to its mirror
// y = -sin x, its second row of points raised from height 1.5 to 2.2 and
// stretched along x so that the poses are not isometric (Q* > 0). The dual
// graph is a tree, so both reconstructions must give every edge exactly its
// interpolated length and Q/Q* = 1.
#include "TestHelpers.h"

using namespace imorph;

int main()
{
  const int columns = 40;
  Points x0(3, 2 * columns), x1(3, 2 * columns);
  for (int i = 0; i < columns; ++i)
  {
    const double x = 0.25 * i;
    for (int h = 0; h < 2; ++h)
    {
      x0.col(2 * i + h) = Vec3(x, std::sin(x), 1.5 * h);
      x1.col(2 * i + h) = Vec3((1.0 + 0.2 * h) * x, -std::sin(x), 2.2 * h);
    }
  }
  Triangles cells;
  for (int i = 0; i + 1 < columns; ++i)
  {
    cells.push_back({ 2 * i, 2 * i + 2, 2 * i + 1 });
    cells.push_back({ 2 * i + 1, 2 * i + 2, 2 * i + 3 });
  }

  for (Reconstruction r : { Reconstruction::LeastSquares, Reconstruction::Paper })
  {
    for (bool align : { true, false })
    {
      MorphOptions options;
      options.MorphReconstruction = r;
      options.Align = align;
      IsometricMorphCore core;
      core.Setup(x0, x1, cells, options);
      const std::string name = std::string(test::Name(r)) + (align ? " aligned" : " unaligned");
      test::Check(core.Tree().NumberOfComponents() == 1, name + ": the strip's dual graph is one tree");
      const Eigen::VectorXd l0 = EdgeLengths(core.Topology(), core.Source());
      const Eigen::VectorXd l1 = EdgeLengths(core.Topology(), core.AlignedTarget());
      std::vector<Points> frames;
      for (int k = 0; k <= 10; ++k)
      {
        const double t = k / 10.0;
        const MorphFrame f = core.Evaluate(t);
        frames.push_back(f.Positions);
        const double dev =
          test::MaxRelativeLengthDeviation(core.Topology(), f.Positions, (1.0 - t) * l0 + t * l1);
        test::CheckAtMost(dev, 1e-9, name + ": max relative edge-length error at t = " + test::Num(t));
        test::Check(f.ClampedPlacements == 0, name + ": no clamped placement");
      }
      const double q = IsometryRatio(core.Topology(), frames);
      test::CheckAtMost(std::abs(q - 1.0), 1e-9, name + ": |Q/Q* - 1| over 11 frames");
      test::CheckAtMost(RelativeMaxDistance(frames.front(), core.Source()), 1e-9, name + ": S(0) = S0");
      test::CheckAtMost(
        RelativeMaxDistance(frames.back(), core.AlignedTarget()), 1e-9, name + ": S(1) = aligned S1");
    }
  }
  return test::Finish("TestPolygonExactness");
}
