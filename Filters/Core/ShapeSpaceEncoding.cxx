// SPDX-License-Identifier: BSD-3-Clause
#include "ShapeSpaceEncoding.h"

#include "ParallelBlocks.h"
#include "Slerp.h"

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
    const int a = r[tree.RootCorner(k)], b = r[(tree.RootCorner(k) + 1) % 3];
    s.RootPositions.col(k) = x.col(a);
    const Vec3 d = x.col(b) - x.col(a);
    // A zero-length root edge has no direction: any unit vector in the
    // triangle's plane keeps the encoding valid.
    s.RootDirections.col(k) = UnitOrPerpendicular(d, s.Normals.col(tree.RootTriangle(k)));
  }
  return s;
}

ShapeSpaceSegment::ShapeSpaceSegment(
  const MeshTopology& topo, const DualTree& tree, const Points& x0, const Points& x1)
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
  this->RootArcs.resize(tree.NumberOfComponents());
  for (int k = 0; k < tree.NumberOfComponents(); ++k)
  {
    this->RootArcs[k] = ArcOf(this->S0.RootDirections.col(k), this->S1.RootDirections.col(k),
      this->S0.Normals.col(tree.RootTriangle(k)));
  }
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
  s.RootDirections.resize(3, this->S0.RootDirections.cols());
  for (Eigen::Index k = 0; k < s.RootDirections.cols(); ++k)
  {
    s.RootDirections.col(k) = SlerpAlong(
      this->S0.RootDirections.col(k), this->S1.RootDirections.col(k), this->RootArcs[k], t);
  }
  s.Normals.resize(3, this->S0.Normals.cols());
  ForEachBlock(static_cast<int>(s.Normals.cols()), 0, [&](int begin, int end) {
    for (int g = begin; g < end; ++g)
    {
      s.Normals.col(g) =
        SlerpAlong(this->S0.Normals.col(g), this->S1.Normals.col(g), this->NormalArcs[g], t);
    }
  });
}

EncodedPoses::EncodedPoses(
  const MeshTopology& topo, const Points& x0, const Points& x1, DualTree::ArcWeights weights, int patchDepth)
  : Tree(DualTree::Build(topo, x0, x1, weights, patchDepth))
  , Segment(topo, this->Tree, x0, x1)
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
