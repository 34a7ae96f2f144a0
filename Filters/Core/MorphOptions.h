// SPDX-License-Identifier: BSD-3-Clause
// Every setting of a morph, in one place: which method, and each method's
// own parameters. IsometricMorphCore chooses the method from it once.
#ifndef imorph_MorphOptions_h
#define imorph_MorphOptions_h

#include "DualTree.h"
#include "IsometricRefinement.h"
#include "PaperReconstruction.h"
#include "SparseLeastSquares.h"

namespace imorph
{
enum class Method
{
  ShapeSpace,          ///< the paper's shape space with a chosen reconstruction
  Linear,              ///< linear blend of the aligned point coordinates (baseline)
  DeformationGradient, ///< Xu et al. 2005: per-triangle R(t) S(t), Poisson solve
  Refined              ///< the deformation gradient refined toward the shape-space lengths
                       ///< (from the exact shape space where the dual graph is a tree)
};

enum class Reconstruction
{
  LeastSquares, ///< tree placement of every triangle, then least-squares stitching
  Paper         ///< the paper's candidate rule and averaging
};

struct MorphOptions
{
  bool Align = true;
  Method MorphMethod = Method::ShapeSpace;
  Reconstruction MorphReconstruction = Reconstruction::LeastSquares;
  DualTree::ArcWeights ArcWeighting = DualTree::ArcWeights::DihedralChange;
  /// `Paper`: weighted candidate representatives stored in all (32 bytes each)
  /// before nearby candidates are merged; see PaperReconstruction.
  size_t CandidateBudget = PaperReconstruction::DefaultBudget;
  /// `DeformationGradient`: weights of the Poisson stitching.
  PoissonWeights GradientWeighting = PoissonWeights::Cotangent;
  /// `Refined`: iterations, normal pull and threads of the refinement.
  RefinementOptions Refinement;
  /// Skeletons: the joint each tree is rooted at where it lies in that tree
  /// (negative: every tree at its lowest joint).
  long long RootPoint = -1;
};

/// Whether two settings give the same morph (so a set-up can be kept).
inline bool operator==(const MorphOptions& a, const MorphOptions& b)
{
  return a.Align == b.Align && a.MorphMethod == b.MorphMethod &&
    a.MorphReconstruction == b.MorphReconstruction && a.ArcWeighting == b.ArcWeighting &&
    a.CandidateBudget == b.CandidateBudget && a.GradientWeighting == b.GradientWeighting &&
    a.Refinement.Iterations == b.Refinement.Iterations &&
    a.Refinement.MiddleIterations == b.Refinement.MiddleIterations &&
    a.Refinement.AccelerationHistory == b.Refinement.AccelerationHistory &&
    a.Refinement.NormalWeight == b.Refinement.NormalWeight &&
    a.Refinement.Threads == b.Refinement.Threads && a.Refinement.PoissonWeighting == b.Refinement.PoissonWeighting &&
    a.RootPoint == b.RootPoint;
}

inline bool operator!=(const MorphOptions& a, const MorphOptions& b)
{
  return !(a == b);
}
}

#endif
