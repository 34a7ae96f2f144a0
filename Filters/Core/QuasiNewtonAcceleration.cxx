// SPDX-License-Identifier: BSD-3-Clause
#include "QuasiNewtonAcceleration.h"

#include <algorithm>
#include <utility>

namespace imorph
{
namespace
{
double Dot(const Points& a, const Points& b)
{
  return a.cwiseProduct(b).sum();
}
}

QuasiNewtonAcceleration::QuasiNewtonAcceleration(
  int history, const MeshTopology& topo, const std::vector<double>& weights)
  : History(std::max(1, history))
  , Topology(topo)
  , Weights(weights)
{
}

void QuasiNewtonAcceleration::Restart()
{
  this->Pairs.clear();
  this->HavePrevious = false;
}

void QuasiNewtonAcceleration::LastImage(Points& into) const
{
  into = this->PreviousImage;
}

Points QuasiNewtonAcceleration::Apply(const Points& v) const
{
  Points out = Points::Zero(3, v.cols());
  const Triangles& cells = this->Topology.Cells;
  for (size_t g = 0; g < cells.size(); ++g)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int i = cells[g][k], j = cells[g][(k + 1) % 3];
      const double w = this->Weights.empty() ? 1.0 : this->Weights[3 * g + k];
      const Vec3 d = w * (v.col(j) - v.col(i));
      out.col(j) += d;
      out.col(i) -= d;
    }
  }
  return out;
}

bool QuasiNewtonAcceleration::Accelerate(const Points& x, Points& g)
{
  Points f = g - x;
  if (!this->HavePrevious || this->PreviousIterate.cols() != x.cols())
  {
    this->Pairs.clear();
    this->PreviousIterate = x;
    this->PreviousResidual = std::move(f);
    this->PreviousImage = g;
    this->HavePrevious = true;
    return false;
  }
  CurvaturePair pair;
  pair.Step = x - this->PreviousIterate;
  pair.ResidualChange = f - this->PreviousResidual;
  pair.StepL = this->Apply(pair.Step);
  pair.Curvature = Dot(pair.ResidualChange, pair.StepL);
  this->PreviousIterate = x;
  this->PreviousResidual = f;
  this->PreviousImage = g;
  // The gradient's change along the step is -2 times the curvature: only a
  // pair where the energy curves up keeps the inverse Hessian positive.
  const double scale = Dot(pair.Step, pair.StepL);
  if (pair.Curvature < -1e-12 * scale)
  {
    pair.ResidualChangeL = this->Apply(pair.ResidualChange);
    this->Pairs.push_back(std::move(pair));
    if (static_cast<int>(this->Pairs.size()) > this->History)
    {
      this->Pairs.erase(this->Pairs.begin());
    }
  }
  if (this->Pairs.empty())
  {
    return false;
  }
  // The two-loop recursion with gradients written as -2 L q: q starts as f,
  // the initial inverse Hessian (2 L)^-1 turns -2 L q into -q, and the step
  // is x - r.
  const int m = static_cast<int>(this->Pairs.size());
  std::vector<double> alpha(m);
  Points q = std::move(f);
  for (int i = m - 1; i >= 0; --i)
  {
    const CurvaturePair& p = this->Pairs[i];
    alpha[i] = Dot(p.StepL, q) / p.Curvature;
    q -= alpha[i] * p.ResidualChange;
  }
  Points r = -q;
  for (int i = 0; i < m; ++i)
  {
    const CurvaturePair& p = this->Pairs[i];
    const double beta = Dot(p.ResidualChangeL, r) / p.Curvature;
    r += (alpha[i] - beta) * p.Step;
  }
  if (!r.allFinite())
  {
    return false;
  }
  g = x - r;
  return true;
}
}
