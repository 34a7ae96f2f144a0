// SPDX-License-Identifier: BSD-3-Clause
// The product's default reconstruction: place the triangle soup along the
// dual tree, then stitch it into one mesh by least squares, minimising over
// every triangle g and each of its edges (i, j) |(x_j - x_i) - e_ij^g|^2
// with one anchored point per connected piece. The normal matrix (a graph
// Laplacian) depends only on the connectivity, so it is factorised once per
// input and every frame costs one back-substitution.
#ifndef imorph_LeastSquaresReconstruction_h
#define imorph_LeastSquaresReconstruction_h

#include "TreePlacement.h"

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

/// Whether this build has CHOLMOD, and the solver used by default: CHOLMOD
/// when available (measured faster per frame at every size, see the benchmark report).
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

  /// Stitches the soup. `x` holds the anchored positions on entry and all
  /// positions on exit.
  void Stitch(const MeshTopology& topo, const TriangleSoup& soup, Points& x) const;

  /// The general solve: column 3g + k of `edges` is the wanted vector of
  /// edge k (from point k to point k + 1) of triangle g.
  void StitchEdges(const MeshTopology& topo, const Points& edges, Points& x) const;

  /// Per point, the RMS distance of its triangle copies to its stitched position.
  static Eigen::VectorXd CopySpread(const MeshTopology& topo, const TriangleSoup& soup, const Points& x);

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

/// The points, per connected piece of the vertex graph, to anchor: the root
/// point of the lowest-numbered dual component in each piece, or the point
/// itself when it is in no triangle.
std::vector<bool> ChooseAnchors(const MeshTopology& topo, const DualTree& tree);
}

#endif
