// SPDX-License-Identifier: BSD-3-Clause
// The sparse least-squares room every stitched method shares: points from
// wanted edge vectors, minimising over every triangle g and each of its
// edges (i, j) w_ij^g |(x_j - x_i) - e_ij^g|^2 with the anchored points
// given. The normal matrix (a weighted graph Laplacian) depends only on the
// connectivity, the anchors and the weights, so it is factorised once per
// input (CHOLMOD's supernodal factorisation or Eigen's SimplicialLDLT) and
// every solve is one back-substitution.
#ifndef imorph_SparseLeastSquares_h
#define imorph_SparseLeastSquares_h

#include "MeshTopology.h"

#include <Eigen/SparseCholesky>
#ifdef ISOMETRICMORPH_HAVE_CHOLMOD
#include "SupernodalSolve.h"
#endif

#include <memory>

namespace imorph
{
/// The sparse Cholesky factorisation behind every least-squares solve.
enum class SparseSolver
{
  SimplicialLDLT, ///< Eigen's own, always available
  Cholmod         ///< SuiteSparse CHOLMOD (supernodal), when built with it
};

/// How each triangle's edge terms are weighted.
enum class PoissonWeights
{
  Uniform,  ///< every triangle edge alike
  Area,     ///< each triangle's edges weighted by its area in S0
  Cotangent ///< the Poisson (Dirichlet) energy: cotangent of the opposite angle in S0
};

/// Per-(triangle, edge) weights for the least-squares stitching, 3 per triangle.
std::vector<double> PoissonEdgeWeights(const MeshTopology& topo, const Points& x0, PoissonWeights kind);

/// Whether this build has CHOLMOD, and the solver used by default: CHOLMOD
/// when available (the benchmark report compares the two).
bool HaveCholmod();
SparseSolver DefaultSparseSolver();

class LeastSquaresStitching
{
public:
  /// anchored[v] marks point v as anchored (its position is given per
  /// frame); every connected piece of the vertex graph must hold one.
  /// `weights` (3 per triangle, edge k of triangle g at 3g + k; empty for
  /// all 1) weigh each triangle's edge terms.
  LeastSquaresStitching(const MeshTopology& topo, const std::vector<bool>& anchored,
    const std::vector<double>& weights = {}, SparseSolver solver = DefaultSparseSolver());

  /// Stitches a triangle soup: column 3g + k of `copies` is triangle g's
  /// copy of its point k. `x` holds the anchored positions on entry and all
  /// positions on exit.
  void StitchCopies(const MeshTopology& topo, const Points& copies, Points& x) const;

  /// The general solve: column 3g + k of `edges` is the wanted vector of
  /// edge k (from point k to point k + 1) of triangle g.
  void StitchEdges(const MeshTopology& topo, const Points& edges, Points& x) const;

  /// The weights of each triangle's edge terms (3 per triangle; empty for all 1).
  const std::vector<double>& EdgeWeights() const { return this->Weights; }

  /// Per point, the RMS distance of its triangle copies to its stitched position.
  static Eigen::VectorXd CopySpread(const MeshTopology& topo, const Points& copies, const Points& x);

private:
  /// The solve for the edge vectors edgeOf(g, k) (edge k of triangle g).
  template <typename EdgeOf>
  void StitchWith(const MeshTopology& topo, const EdgeOf& edgeOf, Points& x) const;

  std::vector<int> FreeIndex; // -1 for anchored points
  std::vector<int> FreePoints;
  Eigen::SparseMatrix<double> FreeAnchored; // L restricted to free rows, anchored columns
  std::vector<int> AnchoredPoints;
  std::vector<double> Weights;
  std::unique_ptr<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>> Simplicial;
#ifdef ISOMETRICMORPH_HAVE_CHOLMOD
  std::unique_ptr<SupernodalCholesky> Supernodal;
#endif
  /// Reused per frame, so a frame allocates little of the mesh's size.
  mutable Points Divergence;
  mutable Points SecondHalfDivergence;
};

}

#endif
