// SPDX-License-Identifier: BSD-3-Clause
// Quasi-Newton (L-BFGS) steps on the refinement's energy, with the global
// solve as the initial inverse Hessian, so that each step reuses its
// factorisation (Liu, Bouaziz and Kavan, "Quasi-Newton Methods for Real-Time
// Simulation of Hyperelastic Materials", ACM TOG 2017). With the rotations
// at their best, the gradient of the energy the global solve minimises is
// 2 (L x - b), L the solve's matrix and b its right-hand side from the
// fitted edges, so the plain step's residual f = G(x) - x is the gradient
// preconditioned by (2 L)^-1: the curvature pairs are the iterates' changes
// s and the residuals' changes, with products in L's metric. (With a
// normal pull, or weights that differ from edge to edge, f is that only
// approximately; the refinement's safeguard still keeps the energy from
// rising.) The candidate the
// benchmark report measures against Anderson acceleration, which it does not
// beat; kept so that the comparison can be rerun. Sums run in a fixed order
// on one thread: the result never depends on the thread count.
#ifndef imorph_QuasiNewtonAcceleration_h
#define imorph_QuasiNewtonAcceleration_h

#include "FixedPointAccelerator.h"
#include "MeshTopology.h"

#include <vector>

namespace imorph
{
class QuasiNewtonAcceleration : public FixedPointAccelerator
{
public:
  /// `history`: how many curvature pairs the steps use; `weights`: the global
  /// solve's, 3 per triangle (empty for all 1), which set the metric.
  QuasiNewtonAcceleration(int history, const MeshTopology& topo, const std::vector<double>& weights);

  bool Accelerate(const Points& x, Points& g) override;
  void LastImage(Points& into) const override;
  void Restart() override;

private:
  /// L v, L the global solve's matrix on every point (its null space, a
  /// translation of a piece, is what the refinement's placing of the
  /// centroids changes, so the anchors need no rows of their own).
  Points Apply(const Points& v) const;

  struct CurvaturePair
  {
    Points Step, ResidualChange; // s and the change of f
    Points StepL, ResidualChangeL; // L s and L times the change of f
    double Curvature = 0.0;        // the change of f . L s, -y.s / 2 for the gradient's change y: negative where the energy curves up
  };

  int History;
  const MeshTopology& Topology;
  std::vector<double> Weights;
  std::vector<CurvaturePair> Pairs; // oldest first
  Points PreviousIterate, PreviousResidual, PreviousImage;
  bool HavePrevious = false;
};
}

#endif
