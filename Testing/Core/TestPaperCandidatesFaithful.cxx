// SPDX-License-Identifier: BSD-3-Clause
// The bounded candidate representation against the paper's rule applied
// literally (every candidate stored): equal on the hand, where the literal
// multisets fit; and bounded, finite and close when the budget is forced low.
#include "LiteralPaperRule.h"
#include "TestHelpers.h"

using namespace imorph;

int main()
{
  const PlyMesh a = ReadPly(test::DataFile("hand-0.ply"));
  const PlyMesh b = ReadPly(test::DataFile("hand-20.ply"));
  MorphOptions options;
  options.MorphReconstruction = Reconstruction::Paper;
  IsometricMorphCore core;
  core.Setup(a.X, b.X, a.Cells, options);
  const double diag = BoundingBoxDiagonal(core.Source());
  // The literal rule walks the same dual tree and shape-space segment.
  const DualTree tree = DualTree::Build(core.Topology(), core.Source(), core.AlignedTarget(), options.ArcWeighting);
  const ShapeSpaceSegment segment(core.Topology(), tree, core.Source(), core.AlignedTarget());
  const std::vector<int> third = ThirdPointIndices(core.Topology(), tree);
  for (double t : { 0.25, 0.5, 0.75 })
  {
    double literalMax = 0.0;
    const Points literal = LiteralPaperReconstruction(core.Topology(), tree, third,
      segment.Interpolate(t), (1.0 - t) * core.Source() + t * core.AlignedTarget(), literalMax);
    const MorphFrame f = core.Evaluate(t);
    const std::string at = " at t = " + test::Num(t);
    test::CheckAtMost((f.Positions - literal).colwise().norm().maxCoeff() / diag, 1e-9, "bounded vs literal candidates, max distance / diagonal" + at);
    test::Check(f.Statistic("MaxCandidatesPerPoint") == literalMax,
      "max candidates per point: literal " + test::Num(literalMax) + ", reported " +
        test::Num(f.Statistic("MaxCandidatesPerPoint")) + at);
    test::Check(literalMax > 1000, "the hand really compounds candidates (" + test::Num(literalMax) + ")");
    std::cout << "t = " << t << ": max candidates per point " << f.Statistic("MaxCandidatesPerPoint")
              << ", total " << f.Statistic("TotalCandidates") << ", stored "
              << f.Statistic("StoredCandidates") << "\n";

    // A budget far below the literal total: the memory bound holds, the
    // counts are still the literal ones, and the result stays close.
    MorphOptions tight = options;
    tight.CandidateBudget = 20000;
    IsometricMorphCore bounded;
    bounded.Setup(a.X, b.X, a.Cells, tight);
    const MorphFrame g = bounded.Evaluate(t);
    test::Check(g.Statistic("CandidatesMerged") == 1.0, "the tight budget forces merging" + at);
    test::CheckAtMost(g.Statistic("StoredCandidates"),
      20000.0 + PaperReconstruction::PointFloor * a.X.cols(), "stored representatives" + at);
    test::Check(g.Statistic("MaxCandidatesPerPoint") == literalMax, "tight budget keeps literal counts" + at);
    test::Check(g.Positions.allFinite(), "tight budget: finite points" + at);
    test::CheckAtMost((g.Positions - literal).colwise().norm().maxCoeff() / diag, 1e-2,
      "tight budget vs literal, max distance / diagonal" + at);
  }
  return test::Finish("TestPaperCandidatesFaithful");
}
