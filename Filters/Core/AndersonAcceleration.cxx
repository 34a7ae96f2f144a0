// SPDX-License-Identifier: BSD-3-Clause
#include "AndersonAcceleration.h"

#include <Eigen/Dense>

#include <algorithm>

namespace imorph
{
AndersonAcceleration::AndersonAcceleration(int history)
  : History(std::max(1, history))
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

void AndersonAcceleration::Accelerate(const Points& x, Points& g)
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
    return;
  }
  // The new differences replace the oldest column: dF = f - f_prev,
  // dG = g - g_prev; then f and g become the previous ones.
  const int c = this->Next;
  const Eigen::VectorXd df = (image - iterate) - this->PreviousResidual;
  this->ResidualChanges.col(c) = df.cast<float>();
  this->ImageChanges.col(c) = (image - this->PreviousImage).cast<float>();
  this->PreviousResidual += df; // now f
  this->PreviousImage = image;
  this->Next = (this->Next + 1) % this->History;
  this->Count = std::min(this->Count + 1, this->History);
  const int m = this->Count;
  // Gram column c against every stored difference; dF_i . f follows from
  // dF_i . f_prev (kept) plus dF_i . dF_c. Each sum in double, in one order.
  Eigen::VectorXd column(m);
  for (int i = 0; i < m; ++i)
  {
    column(i) = this->ResidualChanges.col(i).cast<double>().dot(df);
  }
  for (int i = 0; i < m; ++i)
  {
    this->Gram(i, c) = this->Gram(c, i) = column(i);
    if (i != c)
    {
      this->WithResidual(i) += column(i);
    }
  }
  this->WithResidual(c) = df.dot(this->PreviousResidual);
  // theta = argmin |f - dF theta| by the normal equations (m is small), with
  // a relative Tikhonov term so that nearly dependent differences stay tame.
  Eigen::MatrixXd gram = this->Gram.topLeftCorner(m, m);
  const double scale = gram.trace() / m;
  if (!(scale > 0.0))
  {
    return; // the residual did not change: nothing to combine
  }
  gram.diagonal().array() += 1e-10 * scale;
  const Eigen::VectorXd theta = gram.ldlt().solve(this->WithResidual.head(m));
  if (theta.allFinite())
  {
    // The combined iterate x_ = x - dX theta and image g_ = g - dG theta
    // (dX = dG - dF), then x_ + beta (g_ - x_) = g_ - (1 - beta) f_, where
    // f_ = f - dF theta is the combined residual.
    const double keep = 1.0 - Relaxation;
    image.noalias() -= keep * this->PreviousResidual;
    for (int i = 0; i < m; ++i)
    {
      image.noalias() -= theta(i) *
        (this->ImageChanges.col(i).cast<double>() - keep * this->ResidualChanges.col(i).cast<double>());
    }
  }
}
}
