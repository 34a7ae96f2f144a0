// SPDX-License-Identifier: BSD-3-Clause
// The stable spanning forest of the dual graph, from the connectivity alone:
// each component's breadth-first tree from its centre, cut into patches of a
// few levels. A tree chosen from the poses (the paper's, by the dihedral-angle
// change) is a discrete function of them, so noise that reorders two nearly
// equal weights changes the tree and the reconstruction with it; this one
// never changes with the poses. Short patches, because the tree placement
// accumulates the interpolated data's inconsistency along every path: the
// move of a point under noise grows with its depth in the tree, and the least-
// squares stitching, which reads each copy's edges and not its place, joins
// patches rooted apart as well as it joins branches.
#ifndef imorph_BreadthFirstPatches_h
#define imorph_BreadthFirstPatches_h

#include "MeshTopology.h"

#include <utility>

namespace imorph
{
struct PatchForest
{
  /// Tree arcs as (lower, higher) triangle pairs.
  std::vector<std::pair<int, int>> Arcs;
  /// One root per tree: each component's centre first, then the cut
  /// triangles in breadth-first order.
  std::vector<int> Roots;
};

/// Breadth-first trees from the centre of each component of the dual graph
/// (the middle of a longest path found by two sweeps), neighbours in index
/// order, every triangle whose level is a positive multiple of `depth` the
/// root of its own patch. Components whose dual graph has no cycle keep their
/// whole tree: the shape space is exact there, whatever the path.
PatchForest BreadthFirstPatches(const MeshTopology& topo, int depth);
}

#endif
