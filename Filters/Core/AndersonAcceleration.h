// SPDX-License-Identifier: BSD-3-Clause
// Anderson acceleration of a fixed-point iteration x <- G(x) (Walker and Ni
// 2011; for local/global geometry solvers, Peng, Deng, Zhang and Liu,
// "Anderson Acceleration for Geometry Optimization and Physics Simulation",
// SIGGRAPH 2018). From the last few iterates and their images it takes the
// affine combination of the images whose residual G(x) - x is least, which
// removes much of the slow, smooth error that plain local/global steps leave.
// The next iterate goes past that combined image, along the combined step,
// by the relaxation factor (Walker and Ni's mixing parameter beta).
// The combination's coefficients sum to one, so quantities that every
// iterate and every image share (the pieces' centroids, pinned points) are
// kept. Every sum runs in a fixed order: the result never depends on the
// thread count.
#ifndef imorph_AndersonAcceleration_h
#define imorph_AndersonAcceleration_h

#include "FixedPointAccelerator.h"

namespace imorph
{
class AndersonAcceleration : public FixedPointAccelerator
{
public:
  /// `history`: how many past residual differences the combination uses;
  /// `threads`: for the passes over the vectors (0: all cores).
  explicit AndersonAcceleration(int history, int threads = 0);

  bool Accelerate(const Points& x, Points& g) override;
  void LastImage(Points& into) const override;
  void Restart() override;

  /// How far past the combined image the next iterate goes: x_ + beta (g_ - x_)
  /// from the combined iterate x_ and image g_. Over-relaxed, because the
  /// error the combination leaves is smooth and shrinks slowly, step after
  /// step, in the same direction; too far, and combinations start to raise
  /// the energy (then the safeguard rejects them).
  static constexpr double Relaxation = 1.8;

private:
  /// The vectors are walked in blocks of this many entries, a block's sums
  /// formed apart: their round-off never depends on the thread count.
  static constexpr int Block = 1024;
  /// Entries per thread: vectors shorter than this are walked on one thread.
  static constexpr int ParallelEntries = 65536;
  /// Calls f(b) for every block b, the blocks split across threads.
  template <typename F>
  void ForBlocks(int blocks, const F& f) const;

  int History;
  int Threads;
  int Count = 0; // differences stored
  int Next = 0;  // column of the next one
  bool HavePrevious = false;
  // The previous residual and image, flattened; the differences of the last
  // History steps as columns, with their Gram matrix and their products
  // with the current residual kept up to date instead of recomputed. The
  // differences are kept in single precision: they weigh the combination
  // and form its correction, where a relative error of 1e-7 is of a
  // correction that shrinks to nothing at the fixed point; and they are
  // most of the refinement's memory beyond the mesh. The previous image,
  // the fallback, stays exact.
  Eigen::VectorXd PreviousResidual, PreviousImage;
  Eigen::MatrixXf ResidualChanges, ImageChanges;
  Eigen::MatrixXd Gram;
  Eigen::VectorXd WithResidual;
};
}

#endif
