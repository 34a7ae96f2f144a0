// SPDX-License-Identifier: BSD-3-Clause
#include "AndersonAcceleration.h"

#include "ParallelBlocks.h"

#include <Eigen/Dense>

#include <algorithm>
#include <vector>

namespace imorph
{
template <typename F>
void AndersonAcceleration::ForBlocks(int blocks, const F& f) const
{
  // A thread costs tens of microseconds to start on a virtual machine, about
  // what these passes take on 16k entries: only long vectors are split.
  const int threads = detail::ThreadsFor(blocks * Block, this->Threads, ParallelEntries);
  detail::SplitAcross(blocks, std::min(blocks, threads), [&](int begin, int end) {
    for (int b = begin; b < end; ++b)
    {
      f(b);
    }
  });
}

AndersonAcceleration::AndersonAcceleration(int history, int threads)
  : History(std::max(1, history))
  , Threads(threads)
{
}

void AndersonAcceleration::Restart()
{
  this->Count = 0;
  this->Next = 0;
  this->HavePrevious = false;
}

void AndersonAcceleration::LastImage(Points& into) const
{
  into = Eigen::Map<const Points>(this->PreviousImage.data(), 3, this->PreviousImage.size() / 3);
}

bool AndersonAcceleration::Accelerate(const Points& x, Points& g)
{
  const Eigen::Index size = g.size();
  Eigen::Map<Eigen::VectorXd> image(g.data(), size);
  const Eigen::Map<const Eigen::VectorXd> iterate(x.data(), size);
  if (!this->HavePrevious || this->PreviousResidual.size() != size)
  {
    this->ResidualChanges.resize(size, this->History);
    this->ImageChanges.resize(size, this->History);
    this->Gram.setZero(this->History, this->History);
    this->WithResidual.setZero(this->History);
    this->Count = 0;
    this->Next = 0;
    this->PreviousResidual = image - iterate;
    this->PreviousImage = image;
    this->HavePrevious = true;
    return false;
  }
  // The new differences replace the oldest column: dF = f - f_prev,
  // dG = g - g_prev; then f and g become the previous ones. One pass over
  // fixed blocks of the vectors, which also forms the products of dF with
  // every stored difference and with f (the Gram column c and the new
  // right-hand side entry): each block's sums, then the blocks' in order,
  // so the result never depends on the threads.
  const int c = this->Next;
  this->Next = (this->Next + 1) % this->History;
  this->Count = std::min(this->Count + 1, this->History);
  const int m = this->Count;
  const int blocks = static_cast<int>((size + Block - 1) / Block);
  std::vector<double> sums(static_cast<size_t>(blocks) * (m + 1), 0.0);
  this->ForBlocks(blocks, [&](int b) {
    const Eigen::Index j0 = static_cast<Eigen::Index>(b) * Block;
    const Eigen::Index n = std::min<Eigen::Index>(Block, size - j0);
    double df[Block];
    double stored[Block];
    double* residual = this->PreviousResidual.data() + j0;
    double* previousImage = this->PreviousImage.data() + j0;
    float* rc = this->ResidualChanges.col(c).data() + j0;
    float* ic = this->ImageChanges.col(c).data() + j0;
    const double* gj = image.data() + j0;
    const double* xj = iterate.data() + j0;
    for (Eigen::Index j = 0; j < n; ++j)
    {
      df[j] = (gj[j] - xj[j]) - residual[j];
      rc[j] = static_cast<float>(df[j]);
      ic[j] = static_cast<float>(gj[j] - previousImage[j]);
      residual[j] += df[j]; // now f
      previousImage[j] = gj[j];
    }
    const Eigen::Map<const Eigen::VectorXd> dfb(df, n);
    double* out = sums.data() + static_cast<size_t>(b) * (m + 1);
    for (int i = 0; i < m; ++i)
    {
      const float* ri = this->ResidualChanges.col(i).data() + j0;
      for (Eigen::Index j = 0; j < n; ++j)
      {
        stored[j] = ri[j];
      }
      out[i] = Eigen::Map<const Eigen::VectorXd>(stored, n).dot(dfb);
    }
    out[m] = dfb.dot(Eigen::Map<const Eigen::VectorXd>(residual, n));
  });
  Eigen::VectorXd column = Eigen::VectorXd::Zero(m);
  double withNew = 0.0;
  for (int b = 0; b < blocks; ++b)
  {
    const double* in = sums.data() + static_cast<size_t>(b) * (m + 1);
    for (int i = 0; i < m; ++i)
    {
      column(i) += in[i];
    }
    withNew += in[m];
  }
  // Gram column c against every stored difference; dF_i . f follows from
  // dF_i . f_prev (kept) plus dF_i . dF_c.
  for (int i = 0; i < m; ++i)
  {
    this->Gram(i, c) = this->Gram(c, i) = column(i);
    if (i != c)
    {
      this->WithResidual(i) += column(i);
    }
  }
  this->WithResidual(c) = withNew;
  // theta = argmin |f - dF theta| by the normal equations (m is small), with
  // a relative Tikhonov term so that nearly dependent differences stay tame.
  Eigen::MatrixXd gram = this->Gram.topLeftCorner(m, m);
  const double scale = gram.trace() / m;
  if (!(scale > 0.0))
  {
    return false; // the residual did not change: nothing to combine
  }
  gram.diagonal().array() += 1e-10 * scale;
  const Eigen::VectorXd theta = gram.ldlt().solve(this->WithResidual.head(m));
  if (!theta.allFinite())
  {
    return false;
  }
  // The combined iterate x_ = x - dX theta and image g_ = g - dG theta
  // (dX = dG - dF), then x_ + beta (g_ - x_) = g_ - (1 - beta) f_, where
  // f_ = f - dF theta is the combined residual.
  const double keep = 1.0 - Relaxation;
  this->ForBlocks(blocks, [&](int b) {
    const Eigen::Index j0 = static_cast<Eigen::Index>(b) * Block;
    const Eigen::Index n = std::min<Eigen::Index>(Block, size - j0);
    double* gj = image.data() + j0;
    const double* residual = this->PreviousResidual.data() + j0;
    for (Eigen::Index j = 0; j < n; ++j)
    {
      gj[j] -= keep * residual[j];
    }
    for (int i = 0; i < m; ++i)
    {
      const float* ii = this->ImageChanges.col(i).data() + j0;
      const float* ri = this->ResidualChanges.col(i).data() + j0;
      const double ti = theta(i);
      for (Eigen::Index j = 0; j < n; ++j)
      {
        gj[j] -= ti * (static_cast<double>(ii[j]) - keep * static_cast<double>(ri[j]));
      }
    }
  });
  return true;
}
}
