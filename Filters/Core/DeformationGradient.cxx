// SPDX-License-Identifier: BSD-3-Clause
#include "DeformationGradient.h"

#include "ParallelBlocks.h"
#include "PoseGeometry.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <algorithm>
#include <deque>

namespace imorph
{
namespace
{
// Edge frame of a triangle with Sumner and Popovic's virtual fourth vertex:
// the normal scaled by 1/sqrt(|n|) so that it scales like the edges.
bool EdgeFrame(const Points& x, const Triangle& c, Eigen::Matrix3d& frame)
{
  const Vec3 e1 = x.col(c[1]) - x.col(c[0]);
  const Vec3 e2 = x.col(c[2]) - x.col(c[0]);
  const Vec3 n = e1.cross(e2);
  const double len = n.norm();
  if (!(len > 0.0))
  {
    return false;
  }
  frame.col(0) = e1;
  frame.col(1) = e2;
  frame.col(2) = n / std::sqrt(len);
  return true;
}

// The rotation of a's polar decomposition a = R S (the nearest rotation to
// a), and S, symmetric, if asked for.
Eigen::Matrix3d RotationFactor(const Eigen::Matrix3d& a, Eigen::Matrix3d* stretch = nullptr)
{
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(a, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0.0)
  {
    d(2, 2) = -1.0;
  }
  if (stretch)
  {
    *stretch = svd.matrixV() * d * svd.singularValues().asDiagonal() * svd.matrixV().transpose();
  }
  return svd.matrixU() * d * svd.matrixV().transpose();
}

}

void DeformationGradientMorph::Setup(const MeshTopology& topo, const Points& x0, const Points& x1,
  PoissonWeights weights, double pooling, bool unwrap)
{
  const int m = static_cast<int>(topo.Cells.size());
  const int n = topo.NumberOfPoints;
  std::vector<std::vector<int>> neighbours(m);
  for (const DualArc& arc : topo.Arcs)
  {
    neighbours[arc.TriangleA].push_back(arc.TriangleB);
    neighbours[arc.TriangleB].push_back(arc.TriangleA);
  }
  // Per half-edge the edge in S0 and S times it (S = I for a degenerate
  // triangle); per triangle its rotation vector, unwrapped below.
  this->Edge0 = HalfEdgeVectors(topo, x0);
  this->StretchedEdge0 = this->Edge0;
  std::vector<Eigen::Matrix3d> gradient(m, Eigen::Matrix3d::Identity());
  Eigen::VectorXd area = Eigen::VectorXd::Zero(m); // in S0; 0 for a degenerate triangle
  std::vector<bool> degenerate(m, false);
  for (int g = 0; g < m; ++g)
  {
    Eigen::Matrix3d f0, f1;
    if (!EdgeFrame(x0, topo.Cells[g], f0) || !EdgeFrame(x1, topo.Cells[g], f1))
    {
      degenerate[g] = true;
      continue; // a degenerate triangle keeps J = I
    }
    gradient[g] = f1 * f0.inverse();
    area[g] = 0.5 * f0.col(0).cross(f0.col(1)).norm();
  }
  Points omega = Points::Zero(3, m);
  Eigen::VectorXd angle = Eigen::VectorXd::Zero(m);
  for (int g = 0; g < m; ++g)
  {
    if (degenerate[g])
    {
      continue;
    }
    const Eigen::Matrix3d& j = gradient[g];
    Eigen::Matrix3d r, stretch;
    if (pooling > 0.0)
    {
      Eigen::Matrix3d pooled = area[g] * j;
      for (int h : neighbours[g])
      {
        pooled += pooling * area[h] * gradient[h];
      }
      r = RotationFactor(pooled);
      stretch = r.transpose() * j;
    }
    else
    {
      r = RotationFactor(j, &stretch);
    }
    for (int k = 0; k < 3; ++k)
    {
      this->StretchedEdge0.col(3 * g + k) = stretch * this->Edge0.col(3 * g + k);
    }
    const Eigen::AngleAxisd aa(r);
    angle[g] = aa.angle();
    omega.col(g) = aa.angle() * aa.axis();
  }

  // Unwrap rotations near pi. Which way round pi a triangle turns (its
  // rotation vector theta a, or (theta - 2 pi) a the long way) is decided
  // breadth first over the dual graph: each triangle turning by more than
  // BranchAngle takes whichever way is closer to its parent's choice, so
  // that neighbours go round pi the same way. Where the rotations pass pi
  // and come back, no choice agrees everywhere, and the choices meet along a
  // seam; to keep the frame continuous in the poses, the seam must not move
  // with noise. So the search follows the connectivity alone, from each
  // component's lowest-numbered triangle that turns by at most BranchAngle
  // (a root turning by about pi would flip its axis under noise, and its
  // whole component with it); a degenerate triangle, which has no rotation,
  // hands its parent's choice on. And the long way is taken in full only
  // above UnwrapAngle: between LongWayFrom and it the frame blends the two
  // ways (LongWeight), so a triangle's frame does not jump when its own
  // angle crosses a threshold. (Halfway through the blend, at t = 1/2, the
  // two ways differ by a half turn and the blended triangle is flat: the
  // seam's price, paid in a band of a few triangles instead of a jump.)
  std::vector<int> roots;
  std::vector<bool> seen(m, false);
  std::deque<int> queue;
  for (int first = 0; first < m; ++first)
  {
    if (seen[first])
    {
      continue;
    }
    int root = -1;
    seen[first] = true;
    queue.assign(1, first);
    while (!queue.empty())
    {
      const int f = queue.front();
      queue.pop_front();
      if (!degenerate[f] && angle[f] <= BranchAngle && (root < 0 || f < root))
      {
        root = f;
      }
      for (int g : neighbours[f])
      {
        if (!seen[g])
        {
          seen[g] = true;
          queue.push_back(g);
        }
      }
    }
    roots.push_back(root >= 0 ? root : first);
  }
  std::vector<bool> longWay(m, false);
  Points reference = omega; // what a triangle's children compare their two ways with
  std::fill(seen.begin(), seen.end(), false);
  for (int root : roots)
  {
    seen[root] = true;
    queue.assign(1, root);
    while (!queue.empty())
    {
      const int f = queue.front();
      queue.pop_front();
      for (int g : neighbours[f])
      {
        if (seen[g])
        {
          continue;
        }
        seen[g] = true;
        if (degenerate[g])
        {
          reference.col(g) = reference.col(f);
        }
        else if (unwrap && angle[g] > BranchAngle)
        {
          const Vec3 w = omega.col(g);
          const Vec3 other = w - 2.0 * M_PI * w / angle[g];
          longWay[g] = (other - reference.col(f)).squaredNorm() < (w - reference.col(f)).squaredNorm();
          reference.col(g) = longWay[g] ? other : w;
        }
        queue.push_back(g);
      }
    }
  }

  this->Axis.resize(3, m);
  this->Angle = angle;
  this->LongWeight.setZero(m);
  for (int g = 0; g < m; ++g)
  {
    this->Axis.col(g) = angle[g] > 0.0 ? Vec3(omega.col(g) / angle[g]) : Vec3::UnitZ();
    if (longWay[g])
    {
      // A smooth step from 0 at LongWayFrom to 1 at UnwrapAngle.
      const double u = std::clamp((angle[g] - LongWayFrom) / (UnwrapAngle - LongWayFrom), 0.0, 1.0);
      this->LongWeight[g] = u * u * (3.0 - 2.0 * u);
    }
  }

  // Pieces of the vertex graph: one pinned point each, centroids on their
  // linear path.
  int np = 0;
  this->Piece = topo.ConnectedPieces(np);
  std::vector<bool> anchored(n, false); // the first point of each piece is pinned
  std::vector<bool> pinned(np, false);
  for (int v = 0; v < n; ++v)
  {
    if (!pinned[this->Piece[v]])
    {
      pinned[this->Piece[v]] = true;
      anchored[v] = true;
    }
  }
  this->Centroid0.setZero(3, np);
  this->Centroid1.setZero(3, np);
  this->PieceSize.setZero(np);
  for (int v = 0; v < n; ++v)
  {
    this->Centroid0.col(this->Piece[v]) += x0.col(v);
    this->Centroid1.col(this->Piece[v]) += x1.col(v);
    this->PieceSize[this->Piece[v]] += 1.0;
  }
  for (int p = 0; p < np; ++p)
  {
    this->Centroid0.col(p) /= this->PieceSize[p];
    this->Centroid1.col(p) /= this->PieceSize[p];
  }
  this->Stitching = std::make_unique<LeastSquaresStitching>(topo, anchored, PoissonEdgeWeights(topo, x0, weights));
}

void DeformationGradientMorph::Evaluate(const MeshTopology& topo, double t, Points& x) const
{
  Points edges;
  this->Evaluate(topo, t, x, edges);
}

void DeformationGradientMorph::Evaluate(const MeshTopology& topo, double t, Points& x, Points& edges) const
{
  this->FrameEdges(topo, t, edges);
  this->StitchFrame(topo, t, edges, x);
}

void DeformationGradientMorph::StitchFrame(const MeshTopology& topo, double t, const Points& edges, Points& x) const
{
  this->Stitching->StitchEdges(topo, edges, x);
  this->MoveCentroidsOntoLinearPath(t, x);
}

DeformationGradientMorph::Turn DeformationGradientMorph::TurnOf(int g, double s) const
{
  // Rodrigues' rotation by s theta about the axis, or by s (theta - 2 pi)
  // the long way round, or a blend of the two. The long way's sine and
  // cosine only where it is blended in (a few triangles at most): this runs
  // every frame.
  Turn turn;
  turn.Axis = this->Axis.col(g);
  turn.LongWeight = this->LongWeight[g];
  const double w = turn.LongWeight;
  const double angle = s * (w < 1.0 ? this->Angle[g] : this->Angle[g] - 2.0 * M_PI);
  turn.Cos = std::cos(angle);
  turn.Sin = std::sin(angle);
  if (w > 0.0 && w < 1.0)
  {
    const double longAngle = s * (this->Angle[g] - 2.0 * M_PI);
    turn.LongCos = std::cos(longAngle);
    turn.LongSin = std::sin(longAngle);
  }
  return turn;
}

void DeformationGradientMorph::FrameEdges(const MeshTopology& topo, double t, Points& edges) const
{
  const int m = static_cast<int>(topo.Cells.size());
  edges.resize(3, 3 * m);
  ForEachBlock(m, 0, [&](int begin, int end) {
    for (int g = begin; g < end; ++g)
    {
      const Turn turn = this->TurnOf(g, t);
      for (int k = 0; k < 3; ++k)
      {
        edges.col(3 * g + k) =
          turn.Apply((1.0 - t) * this->Edge0.col(3 * g + k) + t * this->StretchedEdge0.col(3 * g + k));
      }
    }
  });
}

void DeformationGradientMorph::AddTurnedOffsets(
  double t, double from, double weight, const Points& offsets, Points& edges) const
{
  if (weight == 0.0)
  {
    return;
  }
  const int m = static_cast<int>(offsets.cols() / 3);
  ForEachBlock(m, 0, [&](int begin, int end) {
    for (int g = begin; g < end; ++g)
    {
      const Turn turn = this->TurnOf(g, t - from);
      for (int k = 0; k < 3; ++k)
      {
        edges.col(3 * g + k) += weight * turn.Apply(offsets.col(3 * g + k));
      }
    }
  });
}

void DeformationGradientMorph::MoveCentroidsOntoLinearPath(double t, Points& x) const
{
  this->MoveCentroidsTo((1.0 - t) * this->Centroid0 + t * this->Centroid1, x);
}

Points DeformationGradientMorph::CentroidsOf(const Points& x) const
{
  Points c = Points::Zero(3, this->PieceSize.size());
  for (Eigen::Index v = 0; v < x.cols(); ++v)
  {
    c.col(this->Piece[v]) += x.col(v) / this->PieceSize[this->Piece[v]];
  }
  return c;
}

void DeformationGradientMorph::MoveCentroidsTo(const Points& centroids, Points& x) const
{
  Points shift = -centroids;
  for (Eigen::Index v = 0; v < x.cols(); ++v)
  {
    shift.col(this->Piece[v]) += x.col(v) / this->PieceSize[this->Piece[v]];
  }
  for (Eigen::Index v = 0; v < x.cols(); ++v)
  {
    x.col(v) -= shift.col(this->Piece[v]);
  }
}
}
