// SPDX-License-Identifier: BSD-3-Clause
#include "IsometricMorphCore.h"

#include "DeformationGradientMethod.h"
#include "LinearMethod.h"
#include "PaperMethod.h"
#include "ParallelBlocks.h"
#include "PoseGeometry.h"
#include "RefinedMethod.h"
#include "ShapeSpaceMethod.h"
#include "SkeletonMethod.h"
#include "SkeletonShapeSpace.h"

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

// Relative deviation of a length l from its wanted length, absolute where that is 0.
double Deviation(double l, double wanted)
{
  const double dev = std::abs(l - wanted);
  return wanted > 0.0 ? dev / wanted : dev;
}
}

std::unique_ptr<MorphMethod> MakeMorphMethod(const MorphOptions& options, bool skeleton)
{
  if (options.MorphMethod == Method::Linear)
  {
    return std::make_unique<LinearMethod>();
  }
  if (skeleton)
  {
    // Skeletons are exact in their shape space, whatever surface method is set.
    return std::make_unique<SkeletonMethod>(options.RootPoint);
  }
  switch (options.MorphMethod)
  {
    case Method::DeformationGradient:
      return std::make_unique<DeformationGradientMethod>(options.GradientWeighting);
    case Method::Refined:
      return std::make_unique<RefinedMethod>(options.Refinement, options.ArcWeighting);
    case Method::ShapeSpace:
    default:
      if (options.MorphReconstruction == Reconstruction::Paper)
      {
        return std::make_unique<PaperMethod>(options.ArcWeighting, options.CandidateBudget);
      }
      return std::make_unique<ShapeSpaceMethod>(options.ArcWeighting);
  }
}

void IsometricMorphCore::Setup(const Points& source, const Points& target, const Triangles& cells,
  const MorphOptions& options, const ProgressCallback& progress)
{
  MorphCells surface;
  surface.Faces = cells;
  this->Setup(source, target, surface, options, progress);
}

void IsometricMorphCore::Setup(const Points& source, const Points& target, const MorphCells& cells,
  const MorphOptions& options, const ProgressCallback& progress)
{
  this->Ready = false;
  this->Method.reset();
  this->Topo = MeshTopology();
  this->MorphedAs.clear();
  const bool skeleton = cells.IsSkeleton();
  if (skeleton)
  {
    CheckSkeleton(source, target, cells.Bones, options.RootPoint);
  }
  else
  {
    if (source.cols() != target.cols())
    {
      throw InputError("the source pose has " + std::to_string(source.cols()) +
        " points but the target pose has " + std::to_string(target.cols()) +
        "; both poses must be the same mesh");
    }
    CheckFinite(source, "source pose");
    CheckFinite(target, "target pose");
    MeshTopology::CheckCells(static_cast<int>(source.cols()), cells.Faces);
  }
  this->Opts = options;
  this->Cells = cells;
  if (skeleton && this->Cells.CellBones.empty())
  {
    for (size_t b = 0; b < cells.Bones.size(); ++b)
    {
      this->Cells.CellBones.emplace_back(static_cast<int>(b), 1); // one cell per bone
    }
  }
  if (!skeleton)
  {
    Triangles kept;
    this->MorphedAs.assign(cells.Faces.size(), -1);
    for (size_t g = 0; g < cells.Faces.size(); ++g)
    {
      if (!IsDegenerate(cells.Faces[g], source) && !IsDegenerate(cells.Faces[g], target))
      {
        this->MorphedAs[g] = static_cast<int>(kept.size());
        kept.push_back(cells.Faces[g]);
      }
    }
    if (kept.size() == cells.Faces.size())
    {
      this->MorphedAs.clear();
    }
    this->Topo = MeshTopology::Build(static_cast<int>(source.cols()), kept);
  }
  ReportProgress(progress, 0.1);

  this->X0 = source;
  this->Motion = options.Align ? AlignRigidly(target, source) : RigidMotion();
  this->X1 = this->Motion.Apply(target);
  this->Path = RigidPath(this->Motion, source.rowwise().mean());
  const std::vector<std::array<int, 2>>& segments = skeleton ? cells.Bones : this->Topo.Edges;
  this->Lengths0 = SegmentLengths(segments, this->X0);
  this->Lengths1 = SegmentLengths(segments, this->X1);
  ReportProgress(progress, 0.2);

  this->Method = MakeMorphMethod(options, skeleton);
  PosePair poses{ this->X0, this->X1 };
  poses.Topology = skeleton ? nullptr : &this->Topo;
  poses.Bones = skeleton ? &this->Cells.Bones : nullptr;
  this->Method->Setup(poses, [&](double v) { return !progress || progress(0.2 + 0.8 * v); });
  ReportProgress(progress, 1.0);
  this->Ready = true;
}

MorphFrame IsometricMorphCore::Evaluate(double t, const ProgressCallback& progress)
{
  MorphFrame frame;
  if (!this->Ready)
  {
    return frame;
  }
  // Points outside every cell, and every point of the Linear baseline,
  // follow the linear blend of the aligned poses.
  frame.Positions = (1.0 - t) * this->X0 + t * this->X1;
  frame.PointSpread.setZero(this->X0.cols());
  ReportProgress(progress, 0.1);
  this->Method->Evaluate(t, frame, [&](double v) { return !progress || progress(0.1 + 0.8 * v); });
  ReportProgress(progress, 0.9);
  this->Measure(InterpolatedLengths(this->Lengths0, this->Lengths1, t), t, frame);
  ReportProgress(progress, 1.0);
  return frame;
}

Eigen::VectorXd IsometricMorphCore::LengthsOf(const Points& pose) const
{
  return SegmentLengths(this->Cells.IsSkeleton() ? this->Cells.Bones : this->Topo.Edges, pose);
}

void IsometricMorphCore::PullToward(const Eigen::VectorXd& lengths, Points& x) const
{
  if (this->Ready)
  {
    this->Method->PullToward(lengths, x);
  }
}

void IsometricMorphCore::Measure(const Eigen::VectorXd& lengths, double t, MorphFrame& frame) const
{
  if (this->Cells.IsSkeleton())
  {
    this->MeasureSkeleton(lengths, frame);
  }
  else
  {
    this->MeasureSurface(lengths, t, frame);
  }
}

void IsometricMorphCore::MeasureSurface(const Eigen::VectorXd& lengths, double t, MorphFrame& frame) const
{
  // Per input triangle the largest relative deviation of its edge lengths
  // from the wanted ones (each edge measured from its triangle's side: the
  // same value whichever triangle measures it).
  const Triangles& all = this->Cells.Faces;
  const int m = static_cast<int>(all.size());
  frame.CellLengthDeviation.resize(m);
  const bool everyCell = this->MorphedAs.empty();
  const Points& x = frame.Positions;
  ForEachBlock(m, 0, [&](int begin, int end) {
    for (int g = begin; g < end; ++g)
    {
      const Triangle& c = all[g];
      const int h = everyCell ? g : this->MorphedAs[g];
      double worst = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        const int i = c[k], j = c[(k + 1) % 3];
        // A triangle left out has no edges in the topology: its own lengths.
        const double wanted = h >= 0 ? lengths[this->Topo.TriangleEdges[h][k]]
                                     : InterpolatedLength((this->X0.col(j) - this->X0.col(i)).norm(),
                                         (this->X1.col(j) - this->X1.col(i)).norm(), t);
        worst = std::max(worst, Deviation((x.col(j) - x.col(i)).norm(), wanted));
      }
      frame.CellLengthDeviation[g] = worst;
    }
  });
}

void IsometricMorphCore::MeasureSkeleton(const Eigen::VectorXd& lengths, MorphFrame& frame) const
{
  // Per cell the largest relative deviation of its bones' lengths; a cell
  // without bones (a vertex cell) has none.
  const std::vector<std::pair<int, int>>& cells = this->Cells.CellBones;
  frame.CellLengthDeviation.setZero(static_cast<Eigen::Index>(cells.size()));
  for (size_t c = 0; c < cells.size(); ++c)
  {
    for (int b = cells[c].first; b < cells[c].first + cells[c].second; ++b)
    {
      const auto [i, j] = this->Cells.Bones[b];
      const double wanted = lengths[b];
      const double l = (frame.Positions.col(j) - frame.Positions.col(i)).norm();
      frame.CellLengthDeviation[c] = std::max(frame.CellLengthDeviation[c], Deviation(l, wanted));
    }
  }
}
}
