// SPDX-License-Identifier: BSD-3-Clause
#include "MeshTopology.h"

#include <algorithm>
#include <cstdint>
#include <numeric>

namespace imorph
{
void MeshTopology::CheckCells(int numberOfPoints, const Triangles& cells)
{
  const int m = static_cast<int>(cells.size());
  for (int g = 0; g < m; ++g)
  {
    const Triangle& c = cells[g];
    for (int k = 0; k < 3; ++k)
    {
      if (c[k] < 0 || c[k] >= numberOfPoints)
      {
        throw InputError("triangle " + std::to_string(g) + " refers to point " +
          std::to_string(c[k]) + ", outside 0.." + std::to_string(numberOfPoints - 1));
      }
    }
    if (c[0] == c[1] || c[1] == c[2] || c[0] == c[2])
    {
      throw InputError("triangle " + std::to_string(g) + " repeats a point (" +
        std::to_string(c[0]) + ", " + std::to_string(c[1]) + ", " + std::to_string(c[2]) + ")");
    }
  }
}

MeshTopology MeshTopology::Build(int numberOfPoints, const Triangles& cells)
{
  CheckCells(numberOfPoints, cells);
  MeshTopology topo;
  topo.NumberOfPoints = numberOfPoints;
  topo.Cells = cells;
  const int m = static_cast<int>(cells.size());

  // Sort the 3m half-edges by their undirected key: equal keys are one edge.
  std::vector<std::uint64_t> keys(3 * static_cast<size_t>(m));
  for (int g = 0; g < m; ++g)
  {
    for (int k = 0; k < 3; ++k)
    {
      const auto a = static_cast<std::uint64_t>(std::min(cells[g][k], cells[g][(k + 1) % 3]));
      const auto b = static_cast<std::uint64_t>(std::max(cells[g][k], cells[g][(k + 1) % 3]));
      keys[3 * g + k] = (a << 32) | b;
    }
  }
  std::vector<int> order(keys.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int x, int y) { return keys[x] < keys[y]; });

  topo.TriangleEdges.assign(m, { -1, -1, -1 });
  size_t i = 0;
  while (i < order.size())
  {
    size_t j = i;
    while (j < order.size() && keys[order[j]] == keys[order[i]])
    {
      ++j;
    }
    const int e = static_cast<int>(topo.Edges.size());
    const std::uint64_t key = keys[order[i]];
    topo.Edges.push_back({ static_cast<int>(key >> 32), static_cast<int>(key & 0xffffffffu) });
    topo.EdgeValence.push_back(static_cast<int>(j - i));
    for (size_t q = i; q < j; ++q)
    {
      topo.TriangleEdges[order[q] / 3][order[q] % 3] = e;
    }
    if (j - i == 2)
    {
      topo.Arcs.push_back({ order[i] / 3, order[i + 1] / 3, e });
    }
    i = j;
  }
  return topo;
}

SortedAdjacency::SortedAdjacency(int n, const std::vector<std::pair<int, int>>& pairs)
  : Offsets(n + 1, 0)
{
  for (const auto& [a, b] : pairs)
  {
    ++this->Offsets[a + 1];
    ++this->Offsets[b + 1];
  }
  for (int i = 0; i < n; ++i)
  {
    this->Offsets[i + 1] += this->Offsets[i];
  }
  this->Neighbours.resize(this->Offsets[n]);
  std::vector<int> fill(this->Offsets.begin(), this->Offsets.end() - 1);
  for (const auto& [a, b] : pairs)
  {
    this->Neighbours[fill[a]++] = b;
    this->Neighbours[fill[b]++] = a;
  }
  for (int i = 0; i < n; ++i)
  {
    std::sort(this->Neighbours.begin() + this->Offsets[i], this->Neighbours.begin() + this->Offsets[i + 1]);
  }
}

std::vector<int> MeshTopology::ConnectedPieces(int& count) const
{
  DisjointSets sets(this->NumberOfPoints);
  for (const auto& e : this->Edges)
  {
    sets.Union(e[0], e[1]);
  }
  std::vector<int> pieceOfRoot(this->NumberOfPoints, -1), piece(this->NumberOfPoints);
  count = 0;
  for (int v = 0; v < this->NumberOfPoints; ++v)
  {
    const int r = sets.Find(v);
    if (pieceOfRoot[r] < 0)
    {
      pieceOfRoot[r] = count++;
    }
    piece[v] = pieceOfRoot[r];
  }
  return piece;
}
}
