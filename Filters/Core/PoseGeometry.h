// SPDX-License-Identifier: BSD-3-Clause
// What a single pose's geometry gives on the shared topology: triangle
// normals, edge lengths and the signed dihedral angle across every dual arc.
// The shape space encodes the first two; the dual tree weighs its arcs by
// the change of the third.
#ifndef imorph_PoseGeometry_h
#define imorph_PoseGeometry_h

#include "MeshTopology.h"

namespace imorph
{
/// Unit normals of every triangle of a pose; a zero-area triangle gets a zero column.
Points TriangleNormals(const MeshTopology& topo, const Points& x);

/// Per half-edge (column 3g + k): edge k of triangle g, from its point k to
/// its point k + 1, in x.
Points HalfEdgeVectors(const MeshTopology& topo, const Points& x);

/// Lengths of segments (point index pairs: edges, bones) in a pose.
Eigen::VectorXd SegmentLengths(const std::vector<std::array<int, 2>>& segments, const Points& x);

/// Edge lengths of a pose.
inline Eigen::VectorXd EdgeLengths(const MeshTopology& topo, const Points& x)
{
  return SegmentLengths(topo.Edges, x);
}

/// Signed dihedral angle across every dual arc of a pose, in (-pi, pi]:
/// the angle from the first triangle's normal to the second's about the
/// shared edge, oriented from its lower to its higher point index.
Eigen::VectorXd SignedDihedralAngles(const MeshTopology& topo, const Points& x);
}

#endif
