// SPDX-License-Identifier: BSD-3-Clause
#include "SparseLeastSquares.h"

#include "ParallelBlocks.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cstdlib>
#include <numeric>
#include <string>

namespace imorph
{
namespace
{
// Below this many triangles a second thread for the divergence costs more
// than it saves.
constexpr int ParallelTriangles = 20000;
}


std::vector<double> PoissonEdgeWeights(const MeshTopology& topo, const Points& x0, PoissonWeights kind)
{
  const size_t m = topo.Cells.size();
  std::vector<double> w(3 * m, 1.0);
  if (kind == PoissonWeights::Uniform)
  {
    return w;
  }
  for (size_t g = 0; g < m; ++g)
  {
    const Triangle& c = topo.Cells[g];
    const double area = 0.5 * (x0.col(c[1]) - x0.col(c[0])).cross(x0.col(c[2]) - x0.col(c[0])).norm();
    for (int k = 0; k < 3; ++k)
    {
      if (kind == PoissonWeights::Area)
      {
        w[3 * g + k] = area;
      }
      else
      {
        // Edge k joins points k and k + 1; the angle opposite is at k + 2.
        const Vec3 a = x0.col(c[k]) - x0.col(c[(k + 2) % 3]);
        const Vec3 b = x0.col(c[(k + 1) % 3]) - x0.col(c[(k + 2) % 3]);
        const double s = a.cross(b).norm();
        w[3 * g + k] = s > 0.0 ? 0.5 * a.dot(b) / s : 0.0;
      }
    }
  }
  // Normalise to a mean weight of 1, and keep every weight positive so the
  // system stays positive definite (obtuse angles give negative cotangents).
  const double mean = std::accumulate(w.begin(), w.end(), 0.0) / std::max<size_t>(1, w.size());
  const double scale = mean > 0.0 ? 1.0 / mean : 1.0;
  for (double& v : w)
  {
    v = std::max(v * scale, 1e-3);
  }
  return w;
}

bool HaveCholmod()
{
#ifdef ISOMETRICMORPH_HAVE_CHOLMOD
  return true;
#else
  return false;
#endif
}

SparseSolver DefaultSparseSolver()
{
  // ISOMETRICMORPH_SOLVER=ldlt (or cholmod) overrides the build's choice, so
  // that the benchmark can measure both with one build.
  const char* choice = std::getenv("ISOMETRICMORPH_SOLVER");
  if (choice && std::string(choice) == "ldlt")
  {
    return SparseSolver::SimplicialLDLT;
  }
  return HaveCholmod() ? SparseSolver::Cholmod : SparseSolver::SimplicialLDLT;
}

LeastSquaresStitching::LeastSquaresStitching(const MeshTopology& topo,
  const std::vector<bool>& anchored, const std::vector<double>& weights, SparseSolver solver)
  : Weights(weights)
{
  const int n = topo.NumberOfPoints;
  this->FreeIndex.assign(n, -1);
  std::vector<int> anchorIndex(n, -1);
  for (int v = 0; v < n; ++v)
  {
    if (anchored[v])
    {
      anchorIndex[v] = static_cast<int>(this->AnchoredPoints.size());
      this->AnchoredPoints.push_back(v);
    }
    else
    {
      this->FreeIndex[v] = static_cast<int>(this->FreePoints.size());
      this->FreePoints.push_back(v);
    }
  }
  // Every triangle contributes each of its edges once, so an edge shared by
  // two triangles weighs twice: the Laplacian of the edge multigraph.
  std::vector<Eigen::Triplet<double>> ff, fa;
  ff.reserve(12 * topo.Cells.size());
  for (size_t g = 0; g < topo.Cells.size(); ++g)
  {
    const Triangle& c = topo.Cells[g];
    for (int k = 0; k < 3; ++k)
    {
      const int i = c[k], j = c[(k + 1) % 3];
      const double w = this->Weights.empty() ? 1.0 : this->Weights[3 * g + k];
      for (const auto& [p, q] : { std::pair<int, int>(i, j), std::pair<int, int>(j, i) })
      {
        if (this->FreeIndex[p] < 0)
        {
          continue;
        }
        ff.emplace_back(this->FreeIndex[p], this->FreeIndex[p], w);
        if (this->FreeIndex[q] >= 0)
        {
          ff.emplace_back(this->FreeIndex[p], this->FreeIndex[q], -w);
        }
        else
        {
          fa.emplace_back(this->FreeIndex[p], anchorIndex[q], -w);
        }
      }
    }
  }
  const auto nf = static_cast<Eigen::Index>(this->FreePoints.size());
  Eigen::SparseMatrix<double> l(nf, nf);
  l.setFromTriplets(ff.begin(), ff.end());
  this->FreeAnchored.resize(nf, static_cast<Eigen::Index>(this->AnchoredPoints.size()));
  this->FreeAnchored.setFromTriplets(fa.begin(), fa.end());
  if (nf == 0)
  {
    return;
  }
#ifdef ISOMETRICMORPH_HAVE_CHOLMOD
  if (solver == SparseSolver::Cholmod)
  {
    this->Supernodal = std::make_unique<SupernodalCholesky>(l);
    return;
  }
#endif
  (void)solver;
  this->Simplicial = std::make_unique<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>>();
  this->Simplicial->compute(l);
}

void LeastSquaresStitching::StitchCopies(const MeshTopology& topo, const Points& copies, Points& x) const
{
  // The copies' edge vectors are read where the divergence needs them, not
  // stored first: on large meshes that buffer would be written and read
  // again every frame.
  this->StitchWith(topo,
    [&copies](int g, int k) { return Vec3(copies.col(3 * g + (k + 1) % 3) - copies.col(3 * g + k)); }, x);
}

void LeastSquaresStitching::StitchEdges(const MeshTopology& topo, const Points& edges, Points& x) const
{
  this->StitchWith(topo, [&edges](int g, int k) { return Vec3(edges.col(3 * g + k)); }, x);
}

template <typename EdgeOf>
void LeastSquaresStitching::StitchWith(const MeshTopology& topo, const EdgeOf& edgeOf, Points& x) const
{
  const auto nf = static_cast<Eigen::Index>(this->FreePoints.size());
  if (nf == 0)
  {
    return;
  }
  // Right-hand side: the (weighted) divergence of the wanted edge vectors.
  // Accumulated as 3 x n (each point's xyz contiguous, so the scattered
  // additions touch one cache line), the layout the solver works in. The
  // two halves of the triangles scatter into two buffers, added after: the
  // same sums whether the halves run on one thread or two.
  Points& divergence = this->Divergence;
  const int m = static_cast<int>(topo.Cells.size());
  RunTwo(m >= ParallelTriangles && DefaultThreads() > 1, [&](int half) {
    Points& into = half == 0 ? divergence : this->SecondHalfDivergence;
    into.setZero(3, nf);
    const auto [begin, end] = HalfOf(m, half);
    for (int g = begin; g < end; ++g)
    {
      const Triangle& c = topo.Cells[g];
      for (int k = 0; k < 3; ++k)
      {
        const int kn = (k + 1) % 3;
        const double w = this->Weights.empty() ? 1.0 : this->Weights[3 * g + k];
        const Vec3 e = w * edgeOf(g, k);
        if (this->FreeIndex[c[kn]] >= 0)
        {
          into.col(this->FreeIndex[c[kn]]) += e;
        }
        if (this->FreeIndex[c[k]] >= 0)
        {
          into.col(this->FreeIndex[c[k]]) -= e;
        }
      }
    }
  });
  divergence += this->SecondHalfDivergence;
  Eigen::MatrixX3d xa(this->AnchoredPoints.size(), 3);
  for (size_t a = 0; a < this->AnchoredPoints.size(); ++a)
  {
    xa.row(a) = x.col(this->AnchoredPoints[a]).transpose();
  }
  divergence -= (this->FreeAnchored * xa).transpose();
#ifdef ISOMETRICMORPH_HAVE_CHOLMOD
  if (this->Supernodal)
  {
    this->Supernodal->Solve(divergence); // in place, in the 3 x n layout
  }
  else
#endif
  {
    const Eigen::MatrixX3d xf = this->Simplicial->solve(Eigen::MatrixX3d(divergence.transpose()));
    divergence = xf.transpose();
  }
  for (Eigen::Index f = 0; f < nf; ++f)
  {
    x.col(this->FreePoints[f]) = divergence.col(f);
  }
}

Eigen::VectorXd LeastSquaresStitching::CopySpread(
  const MeshTopology& topo, const Points& copies, const Points& x)
{
  // Two halves of the triangles accumulate apart, as for the divergence.
  const int m = static_cast<int>(topo.Cells.size());
  Eigen::MatrixX2d sum = Eigen::MatrixX2d::Zero(topo.NumberOfPoints, 2);
  Eigen::MatrixX2d count = Eigen::MatrixX2d::Zero(topo.NumberOfPoints, 2);
  RunTwo(m >= ParallelTriangles && DefaultThreads() > 1, [&](int half) {
    const auto [begin, end] = HalfOf(m, half);
    for (int g = begin; g < end; ++g)
    {
      for (int k = 0; k < 3; ++k)
      {
        const int v = topo.Cells[g][k];
        sum(v, half) += (copies.col(3 * g + k) - x.col(v)).squaredNorm();
        count(v, half) += 1.0;
      }
    }
  });
  return (sum.rowwise().sum().array() / count.rowwise().sum().array().max(1.0)).sqrt().matrix();
}
}
