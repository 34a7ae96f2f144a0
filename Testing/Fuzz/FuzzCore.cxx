// SPDX-License-Identifier: BSD-3-Clause
// A seeded random fuzzer of the VTK-free core (RandomPoses.h): random meshes
// and skeletons, each valid or with one planted defect, random methods,
// options and times. A valid case must be morphed: every frame finite, of
// the right size, starting on the source and ending on the aligned target. A
// defective case must be refused with an InputError that names its defect.
// Anything else is a failure and makes the exit code non-zero. Built with
// AddressSanitizer and UndefinedBehaviorSanitizer by `./run.sh sanitize`.
//
//   FuzzCore [cases=400] [seed=1]
#include "FuzzTally.h"
#include "IsometricMorphCore.h"
#include "RandomPoses.h"
#include "SkeletonShapeSpace.h"

#include <cstdlib>
#include <iostream>

using namespace imorph;

namespace
{
double Diagonal(const Points& x)
{
  return x.cols() ? (x.rowwise().maxCoeff() - x.rowwise().minCoeff()).norm() : 0.0;
}

double MaxDistance(const Points& a, const Points& b)
{
  return a.cols() ? (a - b).colwise().norm().maxCoeff() : 0.0;
}

std::string MethodName(const MorphOptions& o)
{
  return o.MorphMethod == Method::Linear ? ", Linear"
    : o.MorphMethod == Method::DeformationGradient ? ", DeformationGradient"
    : o.MorphMethod == Method::Refined ? ", Refined"
    : o.MorphReconstruction == Reconstruction::Paper ? ", Paper" : ", LeastSquares";
}

MorphOptions RandomOptions(std::mt19937& rng)
{
  MorphOptions options;
  const int method = fuzz::Uniform(rng, 0, 4);
  options.MorphMethod = method == 0 ? Method::Linear
    : method == 1                   ? Method::DeformationGradient
    : method == 2                   ? Method::Refined
                                    : Method::ShapeSpace;
  options.MorphReconstruction = method == 4 ? Reconstruction::Paper : Reconstruction::LeastSquares;
  options.Align = fuzz::Uniform(rng, 0, 3) != 0;
  options.ArcWeighting = fuzz::Uniform(rng, 0, 1) ? DualTree::ArcWeights::Stable : DualTree::ArcWeights::DihedralChange;
  const int weighting = fuzz::Uniform(rng, 0, 2);
  options.GradientWeighting = weighting == 0 ? PoissonWeights::Uniform
    : weighting == 1                 ? PoissonWeights::Area
                                     : PoissonWeights::Cotangent;
  options.Refinement.Iterations = fuzz::Uniform(rng, 0, 3);
  // The pull up to its largest weight, where a far-from-isometric case
  // tilts planes furthest (the pulled fit's frame must then hold).
  const int pull = fuzz::Uniform(rng, 0, 2);
  options.Refinement.NormalWeight = pull == 0 ? 0.0 : pull == 1 ? 0.2 : 10.0;
  options.CandidateBudget = 2048;
  return options;
}
}

int main(int argc, char* argv[])
{
  const int cases = argc > 1 ? std::atoi(argv[1]) : 400;
  const unsigned seed = argc > 2 ? static_cast<unsigned>(std::atoi(argv[2])) : 1u;
  std::mt19937 rng(seed);
  fuzz::Tally meshes, skeletons;
  for (int k = 0; k < cases; ++k)
  {
    const fuzz::MeshCase c = fuzz::RandomMesh(rng);
    const MorphOptions options = RandomOptions(rng);
    // An extrapolated time too: the output must stay finite and complete.
    const double times[] = { 0.0, 1.0, fuzz::RandomTime(rng), 3.0 * fuzz::Unit(rng) - 1.0 };
    try
    {
      IsometricMorphCore core;
      core.Setup(c.X0, c.X1, c.Cells, options);
      if (!c.Defect.empty())
      {
        meshes.Fail(k, c.Hazard + MethodName(options), "the defect was not refused: expected an error naming '" + c.Defect + "'");
        continue;
      }
      // Ends within round-off of the poses (the linear blend's rounding at most).
      const double tolerance = 1e-9 * std::max(1.0, Diagonal(c.X0) + c.X0.cwiseAbs().maxCoeff());
      for (double t : times)
      {
        const MorphFrame f = core.Evaluate(t);
        if (f.Positions.cols() != c.X0.cols() || !f.Positions.allFinite() ||
          f.CellLengthDeviation.size() != static_cast<Eigen::Index>(c.Cells.size()) ||
          !f.CellLengthDeviation.allFinite() || f.PointSpread.size() != c.X0.cols() ||
          !f.PointSpread.allFinite())
        {
          meshes.Fail(k, c.Hazard + MethodName(options), "non-finite or missing output at t = " + std::to_string(t));
        }
        else if (t == 0.0 && MaxDistance(f.Positions, core.Source()) > tolerance)
        {
          meshes.Fail(k, c.Hazard + MethodName(options), "S(0) is " + std::to_string(MaxDistance(f.Positions, core.Source())) +
              " from the source");
        }
        else if (t == 1.0 && MaxDistance(f.Positions, core.AlignedTarget()) > tolerance)
        {
          meshes.Fail(k, c.Hazard + MethodName(options), "S(1) is " +
              std::to_string(MaxDistance(f.Positions, core.AlignedTarget())) + " from the aligned target");
        }
        else if (t == 1.0)
        {
          // In place, S(1) is the target where it is.
          Points placed = f.Positions;
          core.Placement().Apply(1.0, placed);
          if (MaxDistance(placed, c.X1) > tolerance)
          {
            meshes.Fail(k, c.Hazard + MethodName(options), "S(1) in place is " +
                std::to_string(MaxDistance(placed, c.X1)) + " from the target");
          }
        }
      }
      ++meshes.Morphed;
    }
    catch (const InputError& e)
    {
      meshes.Refusal(k, c.Hazard + MethodName(options), c.Defect, e.what());
    }
    catch (const std::exception& e)
    {
      meshes.Fail(k, c.Hazard + MethodName(options), std::string("failed with an internal error: ") + e.what());
    }
  }
  for (int k = 0; k < cases / 4; ++k)
  {
    const fuzz::SkeletonCase c = fuzz::RandomSkeleton(rng);
    try
    {
      // Through the core, as the filter runs it: exact or linear, one cell per bone.
      MorphCells cells;
      cells.Bones = c.Bones;
      MorphOptions options;
      options.Align = fuzz::Uniform(rng, 0, 1) != 0;
      options.MorphMethod = fuzz::Uniform(rng, 0, 3) == 0 ? Method::Linear : Method::Refined;
      options.RootPoint = c.RootPoint;
      IsometricMorphCore core;
      core.Setup(c.X0, c.X1, cells, options);
      if (!c.Defect.empty())
      {
        skeletons.Fail(k, c.Hazard, "the defect was not refused: expected an error naming '" + c.Defect + "'");
        continue;
      }
      const MorphFrame f = core.Evaluate(fuzz::RandomTime(rng));
      const double worst = f.CellLengthDeviation.size() ? f.CellLengthDeviation.maxCoeff() : 0.0;
      if (f.Positions.cols() != c.X0.cols() || !f.Positions.allFinite() ||
        f.CellLengthDeviation.size() != static_cast<Eigen::Index>(c.Bones.size()))
      {
        skeletons.Fail(k, c.Hazard, "non-finite or missing output");
      }
      else if (options.MorphMethod != Method::Linear && !(worst <= 1e-9))
      {
        skeletons.Fail(k, c.Hazard, "a bone is " + std::to_string(worst) + " off its interpolated length");
      }
      ++skeletons.Morphed;
    }
    catch (const InputError& e)
    {
      skeletons.Refusal(k, c.Hazard, c.Defect, e.what());
    }
    catch (const std::exception& e)
    {
      skeletons.Fail(k, c.Hazard, std::string("failed with an internal error: ") + e.what());
    }
  }
  const int failures = meshes.Failures + skeletons.Failures;
  std::cout << "fuzz: " << cases + cases / 4 << " cases (seed " << seed << "): " << meshes.Morphed
            << " meshes and " << skeletons.Morphed << " skeletons morphed, "
            << meshes.Refused + skeletons.Refused << " defects refused naming the defect, " << failures
            << " failures\n";
  meshes.PrintFailures();
  skeletons.PrintFailures();
  return failures == 0 ? 0 : 1;
}
