// SPDX-License-Identifier: BSD-3-Clause
#include "ShapeSpaceEncoding.h"

#include "ParallelBlocks.h"
#include "Slerp.h"
#include "TrianglePlacement.h"

#include <Eigen/Geometry>

namespace imorph
{
ShapeSpacePoint Encode(
  const MeshTopology& topo, const DualTree& tree, const Points& x, const Points& fallbackNormals)
{
  ShapeSpacePoint s;
  s.Lengths = EdgeLengths(topo, x);
  s.Normals = TriangleNormals(topo, x);
  for (Eigen::Index g = 0; g < s.Normals.cols(); ++g)
  {
    if (s.Normals.col(g).squaredNorm() == 0.0)
    {
      const Vec3 f = fallbackNormals.col(g);
      s.Normals.col(g) = f.squaredNorm() > 0.0 ? f : Vec3::UnitZ();
    }
  }
  const int nc = tree.NumberOfComponents();
  s.RootPositions.resize(3, nc);
  s.RootDirections.resize(3, nc);
  for (int k = 0; k < nc; ++k)
  {
    const Triangle& r = topo.Cells[tree.RootTriangle(k)];
    s.RootPositions.col(k) = x.col(r[0]);
    const Vec3 d = x.col(r[1]) - x.col(r[0]);
    // A zero-length root edge has no direction: any unit vector in the
    // triangle's plane keeps the encoding valid.
    s.RootDirections.col(k) = UnitOrPerpendicular(d, s.Normals.col(tree.RootTriangle(k)));
  }
  return s;
}

ShapeSpaceSegment::ShapeSpaceSegment(
  const MeshTopology& topo, const DualTree& tree, const Points& x0, const Points& x1, RootTurn roots)
  : Roots(roots)
{
  const Points n0 = TriangleNormals(topo, x0);
  const Points n1 = TriangleNormals(topo, x1);
  this->S0 = Encode(topo, tree, x0, n1);
  this->S1 = Encode(topo, tree, x1, n0);
  // A normal turning by pi turns about an edge of its triangle; the root
  // edge direction, about the root triangle's normal.
  const int m = static_cast<int>(topo.Cells.size());
  this->NormalArcs.resize(m);
  for (int g = 0; g < m; ++g)
  {
    const Triangle& c = topo.Cells[g];
    this->NormalArcs[g] =
      ArcOf(this->S0.Normals.col(g), this->S1.Normals.col(g), x0.col(c[1]) - x0.col(c[0]));
  }
  if (roots == RootTurn::FittedToEdges)
  {
    for (int k = 0; k < tree.NumberOfComponents(); ++k)
    {
      this->RootTriangles.push_back(tree.RootTriangle(k));
      this->RootEdges.push_back(topo.TriangleEdges[tree.RootTriangle(k)]);
    }
    return;
  }
  this->RootArcs.resize(tree.NumberOfComponents());
  for (int k = 0; k < tree.NumberOfComponents(); ++k)
  {
    this->RootArcs[k] = ArcOf(this->S0.RootDirections.col(k), this->S1.RootDirections.col(k),
      this->S0.Normals.col(tree.RootTriangle(k)));
  }
}

namespace
{
// A root triangle's three edges (from point k to k + 1) rebuilt from its root
// edge direction u, its normal n and its lengths, first point at the origin.
void RootTriangleEdges(const Vec3& u, const Vec3& n, const Eigen::VectorXd& lengths,
  const std::array<int, 3>& te, Vec3 (&e)[3])
{
  bool clamped = false;
  const Vec3 b = lengths[te[0]] * u;
  const Vec3 c = PlaceThirdPoint(Vec3::Zero(), b, lengths[te[2]], lengths[te[1]], n, clamped);
  e[0] = b;
  e[1] = c - b;
  e[2] = -c;
}
}

Vec3 ShapeSpaceSegment::FittedRootDirection(int k, double t, const ShapeSpacePoint& s) const
{
  const int g = this->RootTriangles[k];
  const std::array<int, 3>& te = this->RootEdges[k];
  Vec3 e0[3], e1[3], e[3];
  RootTriangleEdges(this->S0.RootDirections.col(k), this->S0.Normals.col(g), this->S0.Lengths, te, e0);
  RootTriangleEdges(this->S1.RootDirections.col(k), this->S1.Normals.col(g), this->S1.Lengths, te, e1);
  // The triangle at t with its root edge along any direction p in its
  // plane, then turned about n by the angle that best fits its edges to the
  // SLERPs of theirs: maximising sum_j w_j (R e_j) . d_j over turns R about
  // n, each edge weighted by its length (in e_j) and by how far it turns.
  const Vec3 n = s.Normals.col(g);
  const Vec3 p = AnyPerpendicular(n);
  RootTriangleEdges(p, n, s.Lengths, te, e);
  double along = 0.0, across = 0.0;
  for (int j = 0; j < 3; ++j)
  {
    // A zero-length edge (its triangle's area zero in that pose) takes its
    // direction from the other pose, not from p, which would be arbitrary.
    const Vec3 a = UnitOr(e0[j], UnitOr(e1[j], p)), b = UnitOr(e1[j], a);
    const Vec3 d = Slerp(a, b, t, this->S0.Normals.col(g));
    // An edge turning by nearly a half turn has no stable great circle: its
    // weight fades to 0 there, continuously.
    const double w = 0.5 * (1.0 + a.dot(b));
    along += w * e[j].dot(d);
    across += w * n.dot(e[j].cross(d));
  }
  if (along * along + across * across < 1e-30 * (e[0].squaredNorm() + e[1].squaredNorm() + e[2].squaredNorm()))
  {
    // No turn is preferred (every edge reversed, or none with a weight):
    // the root edge's own SLERP, which is exact at the poses.
    return Slerp(this->S0.RootDirections.col(k), this->S1.RootDirections.col(k), t, this->S0.Normals.col(g));
  }
  const double angle = std::atan2(across, along);
  return std::cos(angle) * p + std::sin(angle) * n.cross(p);
}

ShapeSpacePoint ShapeSpaceSegment::Interpolate(double t) const
{
  ShapeSpacePoint s;
  this->Interpolate(t, s);
  return s;
}

void ShapeSpaceSegment::Interpolate(double t, ShapeSpacePoint& s) const
{
  s.Lengths = InterpolatedLengths(this->S0.Lengths, this->S1.Lengths, t);
  s.RootPositions = (1.0 - t) * this->S0.RootPositions + t * this->S1.RootPositions;
  s.Normals.resize(3, this->S0.Normals.cols());
  ForEachBlock(static_cast<int>(s.Normals.cols()), 0, [&](int begin, int end) {
    for (int g = begin; g < end; ++g)
    {
      s.Normals.col(g) =
        SlerpAlong(this->S0.Normals.col(g), this->S1.Normals.col(g), this->NormalArcs[g], t);
    }
  });
  s.RootDirections.resize(3, this->S0.RootDirections.cols());
  ForEachBlock(static_cast<int>(s.RootDirections.cols()), 0, [&](int begin, int end) {
    for (int k = begin; k < end; ++k)
    {
      s.RootDirections.col(k) = this->Roots == RootTurn::FittedToEdges
        ? this->FittedRootDirection(k, t, s)
        : SlerpAlong(this->S0.RootDirections.col(k), this->S1.RootDirections.col(k), this->RootArcs[k], t);
    }
  });
}

EncodedPoses::EncodedPoses(
  const MeshTopology& topo, const Points& x0, const Points& x1, DualTree::ArcWeights weights, int patchDepth)
  : Tree(DualTree::Build(topo, x0, x1, weights, patchDepth))
  , Segment(topo, this->Tree, x0, x1,
      weights == DualTree::ArcWeights::Stable ? ShapeSpaceSegment::RootTurn::FittedToEdges
                                              : ShapeSpaceSegment::RootTurn::Slerp)
{
}

const ShapeSpacePoint& EncodedPoses::At(double t)
{
  this->Segment.Interpolate(t, this->Interpolated);
  return this->Interpolated;
}

const ShapeSpacePoint& EncodedPoses::LengthsAt(double t)
{
  this->Interpolated.Lengths = InterpolatedLengths(this->Segment.Start().Lengths, this->Segment.End().Lengths, t);
  return this->Interpolated;
}
}
