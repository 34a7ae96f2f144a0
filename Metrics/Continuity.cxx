// SPDX-License-Identifier: BSD-3-Clause
#include "Continuity.h"

#include "PoseGeometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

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
  const MorphOptions& options, double k, int seeds, double t)
{
  return MeasureContinuityOf(
    [&](const Points& y) { return InPlace(source, y, cells, options, t); }, target, cells, k, seeds);
}

ContinuityMeasure MeasureSourceContinuity(const Points& source, const Points& target, const Triangles& cells,
  const MorphOptions& options, double k, int seeds, double t)
{
  return MeasureContinuityOf(
    [&](const Points& y) { return InPlace(y, target, cells, options, t); }, source, cells, k, seeds);
}

ContinuityMeasure MeasureContinuityOf(const std::function<Points(const Points& pose)>& morph,
  const Points& pose, const Triangles& cells, double k, int seeds)
{
  const Points clean = morph(pose);
  const double edge = MeanEdgeLength(MeshTopology::Build(static_cast<int>(pose.cols()), cells), pose);
  ContinuityMeasure measure;
  for (int seed = 1; seed <= seeds; ++seed)
  {
    std::mt19937 rng(static_cast<unsigned>(seed));
    std::normal_distribution<double> normal(0.0, k * edge);
    Points noise(3, pose.cols());
    for (Eigen::Index i = 0; i < noise.size(); ++i)
    {
      noise.data()[i] = normal(rng);
    }
    const Points change = morph(pose + noise) - clean;
    const double ratio = std::sqrt(change.squaredNorm() / noise.squaredNorm());
    if (!std::isfinite(ratio) || !change.allFinite())
    {
      // A failed frame is no continuity: it must not read as a small change.
      measure.Ratio = measure.MaxPointChange = std::numeric_limits<double>::infinity();
      measure.WorstSeed = seed;
      return measure;
    }
    if (ratio > measure.Ratio)
    {
      measure.Ratio = ratio;
      measure.WorstSeed = seed;
    }
    measure.MaxPointChange = std::max(measure.MaxPointChange, change.colwise().norm().maxCoeff() / edge);
  }
  return measure;
}
}
