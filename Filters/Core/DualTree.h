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
  /// triangle of a cyclic dual graph is placed on its own as a root (turned
  /// by ShapeSpaceSegment::RootTurn::FittedToEdges). Deeper patches carry
  /// one triangle's turn into the next, and where a normal's SLERP runs
  /// nearly along the edge carried in, the next triangle flips under noise.
  static constexpr int StablePatchDepth = 1;

  DualTree() = default;

  /// Builds the spanning forest for the pair of poses.
  ///
  /// DihedralChange: each component's root is its lowest-numbered triangle
  /// (deterministic), rooted at that triangle's first point, its root edge
  /// the triangle's first edge.
  ///
  /// Stable: the breadth-first patches of `patchDepth` levels (0: one tree
  /// per component), each rooted at its root triangle's first point and
  /// edge too.
  static DualTree Build(const MeshTopology& topo, const Points& x0, const Points& x1,
    ArcWeights weights = ArcWeights::DihedralChange, int patchDepth = 0);

  int NumberOfComponents() const { return static_cast<int>(this->Roots.size()); }
  int RootTriangle(int component) const { return this->Roots[component]; }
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
  std::vector<int> Component;
  std::vector<int> Parent;
  std::vector<int> Order;
  int TreeArcs = 0;
};
}

#endif
