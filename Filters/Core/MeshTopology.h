// SPDX-License-Identifier: BSD-3-Clause
// The combinatorics both poses share: unique edges, which triangles use each
// edge, and the dual arcs (pairs of triangles sharing a manifold edge). Built
// once per input; every later stage indexes into it.
#ifndef imorph_MeshTopology_h
#define imorph_MeshTopology_h

#include "MeshTypes.h"

namespace imorph
{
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

  /// Validates indices (throws InputError naming the cell) and builds the rest.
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
