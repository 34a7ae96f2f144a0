// SPDX-License-Identifier: BSD-3-Clause
// The tree placement's walk, split once for two threads (the path to the
// subtree nearest half the triangles, then that subtree and the rest; in the
// stable forest, the trees before the root nearest half, and the rest): at
// the source's own shape-space point every triangle's copy lands on the
// source (so every parent was placed before its children, on whichever
// part), and the two-thread soup is bit-identical to the one-thread one.
#include "TestHelpers.h"
#include "TreePlacement.h"

using namespace imorph;

namespace
{
// depth: < 0 the paper's tree, else the stable forest's patches of that many levels.
void CheckPair(const std::string& sourceFile, const std::string& targetFile, int depth)
{
  const bool stable = depth >= 0;
  const PlyMesh source = ReadPly(test::DataFile(sourceFile));
  const PlyMesh target = ReadPly(test::DataFile(targetFile));
  const MeshTopology topo = MeshTopology::Build(static_cast<int>(source.X.cols()), source.Cells);
  const Points x1 = AlignRigidly(target.X, source.X).Apply(target.X);
  const DualTree tree = stable
    ? DualTree::Build(topo, source.X, x1, DualTree::ArcWeights::Stable, depth)
    : DualTree::Build(topo, source.X, x1);
  const ShapeSpaceSegment segment(topo, tree, source.X, x1,
    stable ? ShapeSpaceSegment::RootTurn::FittedToEdges : ShapeSpaceSegment::RootTurn::Slerp);
  const std::string name = sourceFile + (stable ? ", stable patches of " + std::to_string(depth) : "");
  const TreePlacementPlan plan(topo, tree);

  // At t = 0 the copies are the source's points, up to round-off along the
  // tree paths.
  TriangleSoup soup;
  plan.Place(segment.Interpolate(0.0), soup);
  double worst = 0.0;
  for (size_t g = 0; g < topo.Cells.size(); ++g)
  {
    for (int k = 0; k < 3; ++k)
    {
      worst = std::max(worst, (soup.Copies.col(3 * g + k) - source.X.col(topo.Cells[g][k])).norm());
    }
  }
  test::CheckAtMost(worst / BoundingBoxDiagonal(source.X), 1e-8,
    name + ": largest distance of a copy to its source point at t = 0, relative to the diagonal");
  test::Check(soup.ClampedTriangles == 0, name + ": no clamped triangle at t = 0");

  for (double t : { 0.3, 0.5 })
  {
    const ShapeSpacePoint s = segment.Interpolate(t);
    TriangleSoup parallel, serial;
    plan.Place(s, parallel);
    plan.Place(s, serial, false);
    test::Check(parallel.Copies == serial.Copies && parallel.ClampedTriangles == serial.ClampedTriangles,
      name + ": two-thread and one-thread placements differ at t = " + test::Num(t));
  }
}
}

int main()
{
  // The paper's tree; the stable forest's patches of one level (every
  // triangle a root) and of three (trees with children, where a split
  // between trees that cut one would read copies not yet placed).
  for (int depth : { -1, DualTree::StablePatchDepth, 3 })
  {
    CheckPair("horse-gallop-0001.ply", "horse-gallop-0020.ply", depth);             // 16,843 triangles: one thread
    CheckPair("elephant-pose-reference.ply", "elephant-pose-2.ply", depth); // 84,638 triangles: two threads
  }
  return test::Finish("TestTreePlacement");
}
