// SPDX-License-Identifier: BSD-3-Clause
// The whole morph without VTK: validate, align, encode both poses, build the
// dual tree and the factorisation once (Setup), then produce any frame S(t)
// from the interpolated shape-space point (Evaluate). The VTK filter is a
// thin adapter around this class.
#ifndef imorph_IsometricMorphCore_h
#define imorph_IsometricMorphCore_h

#include "DeformationGradient.h"
#include "IsometricRefinement.h"
#include "LeastSquaresReconstruction.h"
#include "PaperReconstruction.h"
#include "RigidAlignment.h"

#include <functional>
#include <memory>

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
  DualTree::ArcWeights Weights = DualTree::ArcWeights::DihedralChange;
  /// `Paper`: weighted candidate representatives stored in all (32 bytes each)
  /// before nearby candidates are merged; see PaperReconstruction.
  size_t CandidateBudget = PaperReconstruction::DefaultBudget;
  /// `DeformationGradient`: weights of the Poisson stitching.
  StitchWeights Weighting = StitchWeights::Cotangent;
  /// `Refined`: iterations, normal pull and threads of the refinement.
  RefinementOptions Refinement;
};

struct MorphFrame
{
  Points Positions;
  /// Per point: RMS distance of its candidates (Paper) or triangle copies
  /// (LeastSquares) to its final position; 0 for Linear.
  Eigen::VectorXd PointSpread;
  /// Per input triangle: the largest |l - lbar| / lbar over its three edges,
  /// lbar the interpolated length.
  Eigen::VectorXd CellLengthDeviation;
  int ClampedPlacements = 0;
  CandidateStatistics Candidates; ///< Paper only
};

/// Progress in [0, 1]; return false to abort (Setup and Evaluate then throw Aborted).
using ProgressCallback = std::function<bool(double)>;

class IsometricMorphCore
{
public:
  /// Throws InputError naming the problem; the object is then empty.
  void Setup(const Points& source, const Points& target, const Triangles& cells,
    const MorphOptions& options, const ProgressCallback& progress = {});

  MorphFrame Evaluate(double t, const ProgressCallback& progress = {});

  bool IsReady() const { return this->Ready; }
  /// The triangles that are morphed: the input's, without those of zero area
  /// in either pose (their points move with their other triangles, or with
  /// the linear blend if they have none).
  const MeshTopology& Topology() const { return this->Topo; }
  const DualTree& Tree() const { return this->Tree_; }
  const Points& Source() const { return this->X0; }
  const Points& AlignedTarget() const { return this->X1; }
  const RigidMotion& Alignment() const { return this->Motion; }
  const ShapeSpaceSegment& Segment() const { return this->Seg; }
  const MorphOptions& Options() const { return this->Opts; }

private:
  void AddDegenerateCells(double t, MorphFrame& frame) const;

  bool Ready = false;
  MorphOptions Opts;
  MeshTopology Topo;
  /// When some input triangles are degenerate: all of them, and the indices
  /// of those in Topo (empty when every triangle is morphed).
  Triangles AllCells;
  std::vector<int> KeptCells;
  DualTree Tree_;
  Points X0, X1;
  RigidMotion Motion;
  ShapeSpaceSegment Seg;
  std::vector<int> ThirdPoints;      // Paper only
  TreePlacementPlan Placement;       // LeastSquares and a polygon's Refined only
  std::unique_ptr<LeastSquaresStitching> Stitching;
  std::vector<bool> Anchored;
  PaperReconstruction Paper;
  TriangleSoup Soup;
  ShapeSpacePoint Interpolated;      // s(t) of the last frame, its storage reused
  DeformationGradientMorph Gradient;
  /// Refined on a mesh whose dual graph is a tree (a triangulated polygon):
  /// start from the shape space, which is exact there (Theorem 3.1), so the
  /// refinement has nothing to change.
  bool RefineFromShapeSpace = false;
};
}

#endif
