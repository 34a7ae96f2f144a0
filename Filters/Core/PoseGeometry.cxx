// SPDX-License-Identifier: BSD-3-Clause
#include "PoseGeometry.h"

#include "Slerp.h"

#include <Eigen/Geometry>

#include <cmath>

namespace imorph
{
Points HalfEdgeVectors(const MeshTopology& topo, const Points& x)
{
  const int m = static_cast<int>(topo.Cells.size());
  Points edges(3, 3 * m);
  for (int g = 0; g < m; ++g)
  {
    const Triangle& c = topo.Cells[g];
    for (int k = 0; k < 3; ++k)
    {
      edges.col(3 * g + k) = x.col(c[(k + 1) % 3]) - x.col(c[k]);
    }
  }
  return edges;
}

Points TriangleNormals(const MeshTopology& topo, const Points& x)
{
  const int m = static_cast<int>(topo.Cells.size());
  Points n(3, m);
  for (int g = 0; g < m; ++g)
  {
    const Triangle& c = topo.Cells[g];
    const Vec3 cr = (x.col(c[1]) - x.col(c[0])).cross(x.col(c[2]) - x.col(c[0]));
    n.col(g) = UnitOr(cr, Vec3::Zero());
  }
  return n;
}

Eigen::VectorXd SegmentLengths(const std::vector<std::array<int, 2>>& segments, const Points& x)
{
  Eigen::VectorXd l(segments.size());
  for (size_t e = 0; e < segments.size(); ++e)
  {
    l[e] = (x.col(segments[e][1]) - x.col(segments[e][0])).norm();
  }
  return l;
}

Eigen::VectorXd SignedDihedralAngles(const MeshTopology& topo, const Points& x)
{
  const Points n = TriangleNormals(topo, x);
  Eigen::VectorXd angle(topo.Arcs.size());
  for (size_t a = 0; a < topo.Arcs.size(); ++a)
  {
    const DualArc& arc = topo.Arcs[a];
    const auto& e = topo.Edges[arc.Edge];
    const Vec3 u = x.col(e[1]) - x.col(e[0]);
    const Vec3 na = n.col(arc.TriangleA);
    const Vec3 nb = n.col(arc.TriangleB);
    const double len = u.norm();
    angle[a] = len > 0.0 ? std::atan2(u.dot(na.cross(nb)) / len, na.dot(nb)) : 0.0;
  }
  return angle;
}
}
