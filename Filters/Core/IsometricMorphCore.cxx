// SPDX-License-Identifier: BSD-3-Clause
#include "IsometricMorphCore.h"

#include "ParallelBlocks.h"

#include <algorithm>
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

// A triangle of (numerically) zero area in either pose has no normal and no
// deformation gradient: placed along the dual tree it would misplace every
// triangle placed from it. It carries no shape, so it is left out of the
// morph and its points move with their other triangles. The bound is
// relative (twice the area against the longest edge squared, the sine of an
// angle): thinner slivers lose the endpoints' exactness to round-off, and
// real scans' thinnest triangles are far thicker.
bool IsDegenerate(const Triangle& t, const Points& x)
{
  constexpr double minimumSine = 1e-6;
  const Vec3 a = x.col(t[0]), b = x.col(t[1]), c = x.col(t[2]);
  const double longest2 = std::max({ (b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm() });
  return !((b - a).cross(c - a).norm() > minimumSine * longest2);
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
  MeshTopology::CheckCells(static_cast<int>(source.cols()), cells);
  this->AllCells.clear();
  this->KeptCells.clear();
  Triangles kept;
  for (size_t g = 0; g < cells.size(); ++g)
  {
    if (!IsDegenerate(cells[g], source) && !IsDegenerate(cells[g], target))
    {
      this->KeptCells.push_back(static_cast<int>(g));
    }
  }
  if (this->KeptCells.size() < cells.size())
  {
    this->AllCells = cells;
    kept.reserve(this->KeptCells.size());
    for (int g : this->KeptCells)
    {
      kept.push_back(cells[g]);
    }
  }
  this->Topo = MeshTopology::Build(static_cast<int>(source.cols()), this->AllCells.empty() ? cells : kept);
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
  if (!this->AllCells.empty())
  {
    this->AddDegenerateCells(t, frame);
  }
  Report(progress, 1.0);
  return frame;
}

void IsometricMorphCore::AddDegenerateCells(double t, MorphFrame& frame) const
{
  // The deviation array has one value per input triangle: the morphed ones'
  // values in their places, the left-out ones' own, against the blend of
  // their edge lengths in the two poses.
  Eigen::VectorXd all(static_cast<Eigen::Index>(this->AllCells.size()));
  std::vector<bool> morphed(this->AllCells.size(), false);
  for (size_t k = 0; k < this->KeptCells.size(); ++k)
  {
    all[this->KeptCells[k]] = frame.CellLengthDeviation[static_cast<Eigen::Index>(k)];
    morphed[this->KeptCells[k]] = true;
  }
  for (size_t g = 0; g < this->AllCells.size(); ++g)
  {
    if (morphed[g])
    {
      continue;
    }
    const Triangle& c = this->AllCells[g];
    double worst = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      const int i = c[k], j = c[(k + 1) % 3];
      const double target =
        (1.0 - t) * (this->X0.col(j) - this->X0.col(i)).norm() + t * (this->X1.col(j) - this->X1.col(i)).norm();
      const double dev = std::abs((frame.Positions.col(j) - frame.Positions.col(i)).norm() - target);
      worst = std::max(worst, target > 0.0 ? dev / target : dev);
    }
    all[static_cast<Eigen::Index>(g)] = worst;
  }
  frame.CellLengthDeviation.swap(all);
}
}
