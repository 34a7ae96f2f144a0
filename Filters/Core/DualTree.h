// SPDX-License-Identifier: BSD-3-Clause
// The spanning forest of the dual graph (a node per triangle, an arc per
// manifold edge) along which the shape-space reconstruction propagates. The
// paper's: the minimum spanning tree weighted by how much the two triangles
// bend against each other between the poses (Kruskal with the Boost Graph
// Library's disjoint sets), one tree per connected component, the most rigid
// paths. The stable one: short breadth-first patches from the connectivity
// alone (BreadthFirstPatches), continuous in the poses.
#ifndef imorph_DualTree_h
#define imorph_DualTree_h

#include "MeshTopology.h"

namespace imorph
{
class DualTree
{
public:
  enum class ArcWeights
  {
    DihedralChange, ///< |change of signed dihedral angle| (the paper)
    Stable          ///< none: breadth-first patches from the connectivity alone
  };

  /// Levels per patch of the stable forest where the reconstruction reads
  /// each copy's edges only (the least-squares stitching): one, so every
  /// triangle of a cyclic dual graph is placed from its own root edge and
  /// normal. Deeper patches carry one triangle's turn into the next, and
  /// where a normal's SLERP runs nearly along the edge carried in, the next
  /// triangle flips under noise: at k = 0.001 on the unseen hand 0 -> 10,
  /// 3.7 at one level, 7.7 at two, 13.7 at three (MeasureContinuity).
  static constexpr int StablePatchDepth = 1;

  DualTree() = default;

  /// Builds the spanning forest for the pair of poses.
  ///
  /// DihedralChange: each component's root is its lowest-numbered triangle
  /// (deterministic), rooted at that triangle's first point, its root edge
  /// the triangle's first edge.
  ///
  /// Stable: the breadth-first patches of `patchDepth` levels (0: one tree
  /// per component), each rooted at its longest edge in the source pose x0,
  /// whose direction noise turns least (a root takes its in-plane direction
  /// from that one edge; ties to the lowest corner).
  static DualTree Build(const MeshTopology& topo, const Points& x0, const Points& x1,
    ArcWeights weights = ArcWeights::DihedralChange, int patchDepth = 0);

  int NumberOfComponents() const { return static_cast<int>(this->Roots.size()); }
  int RootTriangle(int component) const { return this->Roots[component]; }
  /// The root triangle's local point the tree is rooted at: its root edge
  /// runs from this corner to the next, its third point is the one after.
  int RootCorner(int component) const { return this->Corners[component]; }
  /// Component of each triangle.
  const std::vector<int>& Components() const { return this->Component; }
  /// Parent triangle in the tree, -1 at a root.
  const std::vector<int>& Parents() const { return this->Parent; }
  /// Every triangle once, depth first from each root, parents before children.
  const std::vector<int>& DepthFirstOrder() const { return this->Order; }
  /// Number of tree arcs.
  int NumberOfTreeArcs() const { return this->TreeArcs; }

private:
  std::vector<int> Roots;
  std::vector<int> Corners;
  std::vector<int> Component;
  std::vector<int> Parent;
  std::vector<int> Order;
  int TreeArcs = 0;
};
}

#endif
