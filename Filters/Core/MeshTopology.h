// SPDX-License-Identifier: BSD-3-Clause
// The combinatorics both poses share: unique edges, which triangles use each
// edge, and the dual arcs (pairs of triangles sharing a manifold edge). Built
// once per input; every later stage indexes into it.
#ifndef imorph_MeshTopology_h
#define imorph_MeshTopology_h

#include "MeshTypes.h"

#include <utility>

namespace imorph
{
/// Union-find over indices 0..n-1 (path halving): connected pieces of the
/// vertex graph, cycle detection in skeletons.
class DisjointSets
{
public:
  explicit DisjointSets(int n)
    : Parent(static_cast<size_t>(n))
  {
    for (int v = 0; v < n; ++v)
    {
      this->Parent[v] = v;
    }
  }
  int Find(int v)
  {
    while (this->Parent[v] != v)
    {
      this->Parent[v] = this->Parent[this->Parent[v]];
      v = this->Parent[v];
    }
    return v;
  }
  /// Joins the sets of a and b; false when they were one set already.
  bool Union(int a, int b)
  {
    const int ra = this->Find(a), rb = this->Find(b);
    this->Parent[ra] = rb;
    return ra != rb;
  }

private:
  std::vector<int> Parent;
};

/// Undirected pairs among n nodes in CSR form, each node's neighbours in
/// increasing order, so that every traversal over it is deterministic.
struct SortedAdjacency
{
  /// Node i's neighbours are Neighbours[Offsets[i]] to Neighbours[Offsets[i + 1] - 1].
  std::vector<int> Offsets;
  std::vector<int> Neighbours;

  SortedAdjacency(int n, const std::vector<std::pair<int, int>>& pairs);
};

struct DualArc
{
  int TriangleA;
  int TriangleB;
  int Edge;
};

struct MeshTopology
{
  int NumberOfPoints = 0;
  Triangles Cells;
  /// Unique undirected edges, lower index first.
  std::vector<std::array<int, 2>> Edges;
  /// For triangle g, TriangleEdges[g][k] is the edge (Cells[g][k], Cells[g][(k+1)%3]).
  std::vector<std::array<int, 3>> TriangleEdges;
  /// Number of triangles using each edge (1 boundary, 2 manifold, 3+ non-manifold).
  std::vector<int> EdgeValence;
  /// Arcs of the dual graph: only edges with exactly two triangles give one.
  std::vector<DualArc> Arcs;

  /// The connected pieces of the vertex graph (points joined by edges): the
  /// piece of every point, numbered in order of their lowest point; `count`
  /// receives the number of pieces. A point in no triangle is a piece alone.
  std::vector<int> ConnectedPieces(int& count) const;

  /// Throws InputError naming the first cell with an index outside
  /// 0..numberOfPoints-1 or a point repeated.
  static void CheckCells(int numberOfPoints, const Triangles& cells);
  /// Validates the cells (CheckCells) and builds the rest.
  static MeshTopology Build(int numberOfPoints, const Triangles& cells);

  /// The position (0..2) of vertex v in triangle g, or -1.
  int LocalIndex(int g, int v) const
  {
    for (int k = 0; k < 3; ++k)
    {
      if (this->Cells[g][k] == v)
      {
        return k;
      }
    }
    return -1;
  }
};
}

#endif
