// SPDX-License-Identifier: BSD-3-Clause
#include "Continuity.h"

#include "PoseGeometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

namespace imorph
{
namespace
{
// The frame the filter outputs at t: the morph carried along the rigid
// motion between the poses (InterpolateRigidMotion, the default).
Points InPlace(const Points& source, const Points& target, const Triangles& cells, const MorphOptions& options, double t)
{
  IsometricMorphCore core;
  core.Setup(source, target, cells, options);
  Points x = core.Evaluate(t).Positions;
  core.Placement().Apply(t, x);
  return x;
}
}

double MeanEdgeLength(const MeshTopology& topo, const Points& x)
{
  return topo.Edges.empty() ? 0.0 : EdgeLengths(topo, x).mean();
}

ContinuityMeasure MeasureContinuity(const Points& source, const Points& target, const Triangles& cells,
  const MorphOptions& options, double k, int seeds, double t, ContinuitySplit split)
{
  return MeasureContinuityOf(
    [&](const Points& y) { return InPlace(source, y, cells, options, t); }, target, cells, k, seeds, split);
}

ContinuityMeasure MeasureSourceContinuity(const Points& source, const Points& target, const Triangles& cells,
  const MorphOptions& options, double k, int seeds, double t, ContinuitySplit split)
{
  return MeasureContinuityOf(
    [&](const Points& y) { return InPlace(y, target, cells, options, t); }, source, cells, k, seeds, split);
}

double RmsRadiusInEdges(const Points& x, const Triangles& cells)
{
  const double edge = MeanEdgeLength(MeshTopology::Build(static_cast<int>(x.cols()), cells), x);
  if (x.cols() == 0 || !(edge > 0.0))
  {
    return 0.0;
  }
  const Points centred = x.colwise() - x.rowwise().mean();
  return std::sqrt(centred.squaredNorm() / static_cast<double>(x.cols())) / edge;
}

ContinuityMeasure MeasureContinuityOf(const std::function<Points(const Points& pose)>& morph,
  const Points& pose, const Triangles& cells, double k, int seeds, ContinuitySplit split)
{
  if (seeds < 1)
  {
    throw std::invalid_argument("MeasureContinuityOf: at least one seed is needed, got " + std::to_string(seeds));
  }
  const Points clean = morph(pose);
  const MeshTopology topo = MeshTopology::Build(static_cast<int>(pose.cols()), cells);
  const double edge = MeanEdgeLength(topo, pose);
  const auto totalLength = [&](const Points& x) { return EdgeLengths(topo, x).sum(); };
  const double poseLength = totalLength(pose), cleanLength = totalLength(clean);
  const auto growth = [](double grown, double base) { return base > 0.0 ? grown / base - 1.0 : 0.0; };
  ContinuityMeasure measure;
  if (split == ContinuitySplit::Antithetic)
  {
    measure.OddRatio = measure.EvenRatio = 0.0;
  }
  for (int seed = 1; seed <= seeds; ++seed)
  {
    std::mt19937 rng(static_cast<unsigned>(seed));
    std::normal_distribution<double> normal(0.0, k * edge);
    Points noise(3, pose.cols());
    for (Eigen::Index i = 0; i < noise.size(); ++i)
    {
      noise.data()[i] = normal(rng);
    }
    const Points noisy = morph(pose + noise);
    const Points change = noisy - clean;
    const double noiseNorm = std::sqrt(noise.squaredNorm());
    const double ratio = std::sqrt(change.squaredNorm()) / noiseNorm;
    Points opposite; // the change for the opposite noise, when split
    if (split == ContinuitySplit::Antithetic)
    {
      opposite = morph(pose - noise) - clean;
    }
    if (!std::isfinite(ratio) || !change.allFinite() || !opposite.allFinite())
    {
      // A failed frame is no continuity: it must not read as a small change.
      const double failed = std::numeric_limits<double>::infinity();
      measure.Ratio = measure.MaxPointChange = failed;
      measure.PoseLengthGrowth = measure.OutputLengthGrowth = failed;
      if (split == ContinuitySplit::Antithetic)
      {
        measure.OddRatio = measure.EvenRatio = failed;
      }
      measure.WorstSeed = seed;
      return measure;
    }
    if (ratio > measure.Ratio)
    {
      measure.Ratio = ratio;
      measure.WorstSeed = seed;
    }
    if (change.cols() > 0)
    {
      Eigen::Index moved = 0;
      const double largest = change.colwise().norm().maxCoeff(&moved) / edge;
      if (largest > measure.MaxPointChange || measure.MovedPoint < 0)
      {
        measure.MaxPointChange = largest;
        measure.MovedPoint = static_cast<int>(moved);
      }
    }
    measure.PoseLengthGrowth += growth(totalLength(pose + noise), poseLength) / seeds;
    measure.OutputLengthGrowth += growth(totalLength(noisy), cleanLength) / seeds;
    if (split == ContinuitySplit::Antithetic)
    {
      measure.OddRatio = std::max(measure.OddRatio, 0.5 * std::sqrt((change - opposite).squaredNorm()) / noiseNorm);
      measure.EvenRatio = std::max(measure.EvenRatio, 0.5 * std::sqrt((change + opposite).squaredNorm()) / noiseNorm);
    }
  }
  return measure;
}
}
