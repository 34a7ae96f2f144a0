// SPDX-License-Identifier: BSD-3-Clause
#include "IsometricMorphCore.h"

#include "ParallelBlocks.h"

#include <cmath>

namespace imorph
{
namespace
{
void CheckFinite(const Points& x, const char* which)
{
  for (Eigen::Index i = 0; i < x.cols(); ++i)
  {
    if (!x.col(i).allFinite())
    {
      throw InputError(std::string(which) + " point " + std::to_string(i) +
        " has a non-finite coordinate");
    }
  }
}

void Report(const ProgressCallback& progress, double value)
{
  if (progress && !progress(value))
  {
    throw Aborted();
  }
}
}

void IsometricMorphCore::Setup(const Points& source, const Points& target, const Triangles& cells,
  const MorphOptions& options, const ProgressCallback& progress)
{
  this->Ready = false;
  if (source.cols() != target.cols())
  {
    throw InputError("the source pose has " + std::to_string(source.cols()) +
      " points but the target pose has " + std::to_string(target.cols()) +
      "; both poses must be the same mesh");
  }
  CheckFinite(source, "source pose");
  CheckFinite(target, "target pose");
  this->Opts = options;
  this->Interpolated = ShapeSpacePoint();
  this->Topo = MeshTopology::Build(static_cast<int>(source.cols()), cells);
  Report(progress, 0.1);

  this->X0 = source;
  this->Motion = options.Align ? AlignRigidly(target, source) : RigidMotion();
  this->X1 = this->Motion.Apply(target);
  Report(progress, 0.2);

  this->Tree_ = DualTree::Build(this->Topo, this->X0, this->X1, options.Weights);
  Report(progress, 0.4);
  this->Seg = ShapeSpaceSegment(this->Topo, this->Tree_, this->X0, this->X1);
  Report(progress, 0.5);

  this->Stitching.reset();
  this->Anchored = ChooseAnchors(this->Topo, this->Tree_);
  this->RefineFromShapeSpace = options.MorphMethod == Method::Refined &&
    this->Tree_.NumberOfTreeArcs() == static_cast<int>(this->Topo.Arcs.size());
  if ((options.MorphMethod == Method::ShapeSpace &&
        options.MorphReconstruction == Reconstruction::LeastSquares) ||
    this->RefineFromShapeSpace)
  {
    this->Stitching = std::make_unique<LeastSquaresStitching>(this->Topo, this->Anchored);
  }
  // What each reconstruction walks the tree with: the placement plan for the
  // stitched soup, the third points for the paper's candidates.
  this->Placement =
    this->Stitching ? TreePlacementPlan(this->Topo, this->Tree_) : TreePlacementPlan();
  this->ThirdPoints =
    options.MorphMethod == Method::ShapeSpace && options.MorphReconstruction == Reconstruction::Paper
    ? ThirdPointIndices(this->Topo, this->Tree_)
    : std::vector<int>();
  this->Paper = PaperReconstruction(options.CandidateBudget);
  if (options.MorphMethod == Method::DeformationGradient || options.MorphMethod == Method::Refined)
  {
    this->Gradient.Setup(this->Topo, this->X0, this->X1,
      options.MorphMethod == Method::Refined ? options.Refinement.Weights : options.Weighting);
  }
  Report(progress, 1.0);
  this->Ready = true;
}

MorphFrame IsometricMorphCore::Evaluate(double t, const ProgressCallback& progress)
{
  MorphFrame frame;
  if (!this->Ready)
  {
    return frame;
  }
  const int n = this->Topo.NumberOfPoints;
  // Points outside every triangle, and every point of the Linear baseline,
  // follow the linear blend of the aligned poses.
  frame.Positions = (1.0 - t) * this->X0 + t * this->X1;
  frame.PointSpread.setZero(n);
  // The other methods need only the interpolated lengths (for the deviation
  // array), not the SLERP of every normal.
  ShapeSpacePoint& s = this->Interpolated;
  const bool pull = this->Opts.MorphMethod == Method::Refined && this->Opts.Refinement.NormalWeight > 0.0;
  if (this->Opts.MorphMethod == Method::ShapeSpace || pull || this->RefineFromShapeSpace)
  {
    this->Seg.Interpolate(t, s);
  }
  else
  {
    s.Lengths = (1.0 - t) * this->Seg.Start().Lengths + t * this->Seg.End().Lengths;
  }
  Report(progress, 0.3);

  if (this->Opts.MorphMethod == Method::DeformationGradient || this->Opts.MorphMethod == Method::Refined)
  {
    if (this->RefineFromShapeSpace)
    {
      this->Placement.Place(s, this->Soup);
      this->Stitching->Stitch(this->Topo, this->Soup, frame.Positions);
    }
    else
    {
      this->Gradient.Evaluate(this->Topo, t, frame.Positions); // starts from the linear blend
    }
    if (this->Opts.MorphMethod == Method::Refined)
    {
      Report(progress, 0.5);
      RefineTowardShapeSpace(this->Topo, this->Gradient, s.Lengths, s.Normals, t,
        this->Opts.Refinement, frame.Positions);
    }
  }
  else if (this->Opts.MorphMethod == Method::ShapeSpace)
  {
    if (this->Opts.MorphReconstruction == Reconstruction::LeastSquares)
    {
      this->Placement.Place(s, this->Soup);
      Report(progress, 0.6);
      // Anchors sit on their interpolated (linear) positions, already in frame.Positions.
      this->Stitching->Stitch(this->Topo, this->Soup, frame.Positions);
      frame.PointSpread = LeastSquaresStitching::CopySpread(this->Topo, this->Soup, frame.Positions);
      frame.ClampedPlacements = this->Soup.ClampedTriangles;
    }
    else
    {
      frame.Candidates = this->Paper.Reconstruct(
        this->Topo, this->Tree_, this->ThirdPoints, s, frame.Positions, frame.PointSpread);
      frame.ClampedPlacements = frame.Candidates.ClampedPlacements;
    }
  }
  Report(progress, 0.9);

  // Per triangle the largest relative deviation of its edge lengths from the
  // interpolated ones (each edge measured from its triangle's side: the same
  // value whichever triangle measures it).
  const int m = static_cast<int>(this->Topo.Cells.size());
  frame.CellLengthDeviation.resize(m);
  ForEachBlock(m, 0, [&](int begin, int end) {
    for (int g = begin; g < end; ++g)
    {
      const Triangle& c = this->Topo.Cells[g];
      double worst = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        const double target = s.Lengths[this->Topo.TriangleEdges[g][k]];
        const double dev =
          std::abs((frame.Positions.col(c[(k + 1) % 3]) - frame.Positions.col(c[k])).norm() - target);
        worst = std::max(worst, target > 0.0 ? dev / target : dev);
      }
      frame.CellLengthDeviation[g] = worst;
    }
  });
  Report(progress, 1.0);
  return frame;
}
}
