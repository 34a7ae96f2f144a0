// SPDX-License-Identifier: BSD-3-Clause
// Theorem 3.1 on the paper's Fig. 2 example (test::SineStrip). The dual
// graph is a tree, so both reconstructions, along the paper's tree and the
// stable one (which keeps an acyclic dual graph whole), must give every edge
// exactly its interpolated length and Q/Q* = 1, and extrapolated past the
// poses every edge keeps its extrapolated length.
#include "SyntheticMeshes.h"
#include "TestHelpers.h"

using namespace imorph;

int main()
{
  const test::PosePair strip = test::SineStrip();
  const Points& x0 = strip.Source;
  const Points& x1 = strip.Target;
  const Triangles& cells = strip.Cells;

  // Both shape-space reconstructions, and the default refined morph (which
  // starts from the shape space where the dual graph is a tree).
  for (int variant = 0; variant < 6; ++variant)
  {
    const bool stable = variant >= 3;
    const Reconstruction r = variant % 3 == 1 ? Reconstruction::Paper : Reconstruction::LeastSquares;
    for (bool align : { true, false })
    {
      MorphOptions options;
      options.MorphReconstruction = r;
      options.MorphMethod = variant % 3 == 2 ? Method::Refined : Method::ShapeSpace;
      options.ArcWeighting = stable ? DualTree::ArcWeights::Stable : DualTree::ArcWeights::DihedralChange;
      options.Align = align;
      IsometricMorphCore core;
      core.Setup(x0, x1, cells, options);
      const std::string name = std::string(variant % 3 == 2 ? "Refined" : test::Name(r)) +
        (stable ? ", stable tree" : "") + (align ? " aligned" : " unaligned");
      test::Check(DualTree::Build(core.Topology(), core.Source(), core.AlignedTarget(), options.ArcWeighting,
                    DualTree::StablePatchDepth)
          .NumberOfComponents() == 1,
        name + ": the strip's dual graph is one tree");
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
        test::Check(f.Statistic("ClampedPlacements") == 0, name + ": no clamped placement");
      }
      // Extrapolated, the polygon stays exact to the extrapolated lengths
      // (which stay positive and triangular this close to the poses).
      for (double t : { -0.3, 1.25 })
      {
        const MorphFrame f = core.Evaluate(t);
        const double dev = test::MaxRelativeLengthDeviation(core.Topology(), f.Positions, (1.0 - t) * l0 + t * l1);
        test::CheckAtMost(dev, 1e-9, name + ": max relative edge-length error extrapolated to t = " + test::Num(t));
        test::Check(f.Statistic("ClampedPlacements") == 0, name + ": no clamped placement at t = " + test::Num(t));
        test::CheckAtMost(f.CellLengthDeviation.maxCoeff(), 1e-9, name + ": the core's own deviation at t = " + test::Num(t));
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
