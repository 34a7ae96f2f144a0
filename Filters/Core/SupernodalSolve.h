// SPDX-License-Identifier: BSD-3-Clause
// The per-frame back-substitution of the least-squares stitching, on
// CHOLMOD's supernodal factor but without CHOLMOD's solve. A frame solves
// for three right-hand sides (x, y, z) only, where CHOLMOD's solve calls
// BLAS once per supernode and BLAS repacks every diagonal block on every
// call, bookkeeping that outweighs the arithmetic for three right-hand
// sides. Here each point's three coordinates are contiguous (the Points
// layout), the supernodes are walked with plain loops, and the elimination
// forest is split once into two halves solved on two threads.
#ifndef imorph_SupernodalSolve_h
#define imorph_SupernodalSolve_h

#include "MeshTypes.h"

#include <Eigen/SparseCore>

#include <cholmod.h>

#include <vector>

namespace imorph
{
class SupernodalCholesky
{
public:
  /// Factorises the symmetric positive definite `a` (both triangles stored)
  /// as P A P' = L L' with CHOLMOD's supernodal method and its default
  /// ordering. Throws std::runtime_error when CHOLMOD fails.
  explicit SupernodalCholesky(const Eigen::SparseMatrix<double>& a);
  ~SupernodalCholesky();
  SupernodalCholesky(const SupernodalCholesky&) = delete;
  SupernodalCholesky& operator=(const SupernodalCholesky&) = delete;

  /// Solves A X = B in place: column i of `b` is row i of B (3 columns).
  /// `parallel` false runs the two parts one after the other (the same
  /// arithmetic, so the same bits).
  void Solve(Points& b, bool parallel = true) const;

  /// Whether the forest was split into two parts (else one part and the top).
  bool HasTwoParts() const { return !this->PartSupernodes[1].empty(); }

private:
  void Forward(int part, Points& w) const;
  void Backward(int part, Points& w) const;

  cholmod_common Common;
  cholmod_factor* Factor = nullptr;
  int Size = 0;
  // The supernodes of the forest split once by structure (never by the
  // thread count, so the result is the same on any machine): two parts
  // whose subtrees touch only their own columns and those of the top, then
  // the top. Part p's supernodes, in elimination order.
  std::vector<int> PartSupernodes[2];
  std::vector<int> TopSupernodes;
  // Row indices of the parts' supernodes with every top column redirected
  // to that part's private copy (columns Size + p * TopColumns.size() + k),
  // so the two parts never write the same column in the forward pass.
  std::vector<int> RedirectedRows;
  std::vector<int> TopColumns;
  mutable Points Work;
};
}

#endif
