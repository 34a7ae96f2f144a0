// SPDX-License-Identifier: BSD-3-Clause
// Placement of every triangle along its own dual-tree path: each triangle
// keeps its own copy of its three points, the two it shares with its parent
// copied from the parent's copy. The result is a triangle soup that is exact
// wherever the interpolated shape-space point fits a mesh, and the input to
// the least-squares stitching.
#ifndef imorph_TreePlacement_h
#define imorph_TreePlacement_h

#include "DualTree.h"
#include "ShapeSpaceEncoding.h"

namespace imorph
{
struct TriangleSoup
{
  /// Column 3g + k is triangle g's copy of its point k.
  Points Copies;
  /// Triangles whose height had to be clamped to 0.
  int ClampedTriangles = 0;
};

/// For each triangle g with a parent, the local index of its third point (the
/// one not shared with the parent); for a root, 2 (its first edge is the
/// root edge). Computed once per input.
std::vector<int> ThirdPointIndices(const MeshTopology& topo, const DualTree& tree);

/// The points, per connected piece of the vertex graph, to anchor: the root
/// point of the lowest-numbered dual component in each piece, or the point
/// itself when it is in no triangle.
std::vector<bool> ChooseAnchors(const MeshTopology& topo, const DualTree& tree);

/// The depth-first walk of the dual tree resolved once per input into one
/// record per triangle, in walk order: which soup columns to copy from the
/// parent, which to write, which lengths to read. A frame then streams
/// through these records instead of chasing the topology's per-triangle
/// arrays in tree order, which on large meshes missed the cache on every
/// triangle.
///
/// The walk is split once for two threads: the path from a root down to the
/// triangle whose subtree is closest to half of all triangles, then that
/// subtree and the rest, which depend only on the path and on themselves;
/// or, in a forest of many small trees, no path, the trees before the root
/// nearest half of all triangles, and the rest.
/// Every triangle is placed from the same parent copy either way, so the
/// soup is the same on one thread as on two.
class TreePlacementPlan
{
public:
  TreePlacementPlan() = default;
  TreePlacementPlan(const MeshTopology& topo, const DualTree& tree);

  /// `parallel` false walks the two parts one after the other.
  void Place(const ShapeSpacePoint& s, TriangleSoup& soup, bool parallel = true) const;

private:
  struct Step
  {
    int Triangle;
    int ParentA, ParentB; // soup columns of the shared points in the parent; ParentA = -1 - component for a root
    int A, B, C;          // soup columns written: the two shared points, the third point
    int EdgeCA, EdgeBC;   // lengths from the third point to A and to B
    int RootEdge;         // a root's first edge (A to B), else -1
  };
  int Walk(const ShapeSpacePoint& s, Points& x, size_t begin, size_t end) const;
  std::vector<Step> Steps;
  // Steps[0, SubtreeBegin) is the path, [SubtreeBegin, SubtreeEnd) the subtree
  // (or the first trees, after an empty path).
  size_t SubtreeBegin = 0, SubtreeEnd = 0;
};
}

#endif
