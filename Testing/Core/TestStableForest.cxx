// SPDX-License-Identifier: BSD-3-Clause
// The stable spanning forest (DualTree::ArcWeights::Stable): taken from the
// connectivity alone, so no pose can change it; every triangle of a cyclic
// dual graph its own root at one level per patch, one breadth-first tree
// from the centre at none; and the stable shape-space morph, whose roots turn
// by the fit to their edges, still ends on both poses.
#include "SyntheticMeshes.h"
#include "TestHelpers.h"

using namespace imorph;

namespace
{
bool SameForest(const DualTree& a, const DualTree& b)
{
  if (a.NumberOfComponents() != b.NumberOfComponents() || a.Parents() != b.Parents() ||
    a.DepthFirstOrder() != b.DepthFirstOrder())
    return false;
  for (int k = 0; k < a.NumberOfComponents(); ++k)
  {
    if (a.RootTriangle(k) != b.RootTriangle(k))
      return false;
  }
  return true;
}

// The most levels any triangle lies below its tree's root.
int DeepestLevel(const DualTree& tree)
{
  std::vector<int> level(tree.Parents().size(), 0);
  int deepest = 0;
  for (int g : tree.DepthFirstOrder())
  {
    const int f = tree.Parents()[g];
    level[g] = f < 0 ? 0 : level[f] + 1;
    deepest = std::max(deepest, level[g]);
  }
  return deepest;
}
}

int main()
{
  const test::PosePair tube = test::TwistedTube(1.0);
  const MeshTopology topo = MeshTopology::Build(static_cast<int>(tube.Source.cols()), tube.Cells);
  const int m = static_cast<int>(topo.Cells.size());
  const auto stable = DualTree::ArcWeights::Stable;

  // 1. Nothing of the poses enters: other poses, or noise on them, give the
  //    same forest, at every patch depth.
  const test::PosePair other = test::TwistedTube(2.5);
  Points noisy = tube.Target;
  for (Eigen::Index i = 0; i < noisy.size(); ++i)
  {
    noisy.data()[i] += 1e-3 * std::sin(7.0 * static_cast<double>(i));
  }
  for (int depth : { 0, 1, 3 })
  {
    const DualTree t = DualTree::Build(topo, tube.Source, tube.Target, stable, depth);
    const std::string at = "depth " + std::to_string(depth);
    test::Check(SameForest(t, DualTree::Build(topo, tube.Source, other.Target, stable, depth)),
      at + ": the same forest for another target");
    test::Check(SameForest(t, DualTree::Build(topo, tube.Source, noisy, stable, depth)),
      at + ": the same forest for a noisy target");
    test::Check(SameForest(t, DualTree::Build(topo, noisy, other.Target, stable, depth)),
      at + ": the same forest for another source");
  }
  // The paper's tree does depend on the target (the case is not trivial).
  test::Check(!SameForest(DualTree::Build(topo, tube.Source, tube.Target),
                DualTree::Build(topo, tube.Source, other.Target)),
    "the paper's tree changes with the target");

  // 2. One level per patch on a tube (its dual graph has cycles): every
  //    triangle is a root. No patches: one tree, spanning, from the centre.
  const DualTree single = DualTree::Build(topo, tube.Source, tube.Target, stable, 1);
  test::Check(single.NumberOfComponents() == m && single.NumberOfTreeArcs() == 0,
    "depth 1: every triangle its own root (" + std::to_string(single.NumberOfComponents()) + " roots)");
  const DualTree whole = DualTree::Build(topo, tube.Source, tube.Target, stable, 0);
  test::Check(whole.NumberOfComponents() == 1 && whole.NumberOfTreeArcs() == m - 1, "depth 0: one spanning tree");
  // The tube is 40 rings of 48 triangles: a root at an end would be some 80
  // levels from the far end; from the centre about half of that.
  test::CheckAtMost(DeepestLevel(whole), 50, "depth 0: levels below the centre");
  const int deepestPatch = DeepestLevel(DualTree::Build(topo, tube.Source, tube.Target, stable, 3));
  test::Check(deepestPatch == 2, "depth 3: patches of three levels (deepest " + std::to_string(deepestPatch) + ")");

  // 3. The stable shape-space morph ends on both poses, both reconstructions.
  for (Reconstruction r : { Reconstruction::LeastSquares, Reconstruction::Paper })
  {
    MorphOptions options;
    options.MorphMethod = Method::ShapeSpace;
    options.MorphReconstruction = r;
    options.ArcWeighting = stable;
    IsometricMorphCore core;
    core.Setup(tube.Source, tube.Target, tube.Cells, options);
    const std::string name = std::string(test::Name(r)) + ", stable tree";
    test::CheckAtMost(RelativeMaxDistance(core.Evaluate(0.0).Positions, core.Source()), 1e-9, name + ": S(0) = S0");
    test::CheckAtMost(
      RelativeMaxDistance(core.Evaluate(1.0).Positions, core.AlignedTarget()), 1e-9, name + ": S(1) = aligned S1");
  }
  return test::Finish("TestStableForest");
}
