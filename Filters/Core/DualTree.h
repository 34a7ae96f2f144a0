// SPDX-License-Identifier: BSD-3-Clause
// The dual graph (a node per triangle, an arc per manifold edge) weighted by
// how much the two triangles bend against each other between the poses, and
// its minimum spanning forest (Kruskal with the Boost Graph Library's
// disjoint sets): the most rigid paths
// along which the shape-space reconstruction propagates. One tree per
// connected component of the dual graph, each with a fixed root triangle.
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
    Uniform         ///< every arc alike (for comparison only)
  };

  DualTree() = default;

  /// Builds the spanning forest for the pair of poses. Each component's root
  /// is its lowest-numbered triangle (deterministic), rooted at that
  /// triangle's first point, its root edge the triangle's first edge.
  static DualTree Build(const MeshTopology& topo, const Points& x0, const Points& x1,
    ArcWeights weights = ArcWeights::DihedralChange);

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
