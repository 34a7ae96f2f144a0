// SPDX-License-Identifier: BSD-3-Clause
#include "MorphMetrics.h"

#include "Slerp.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <utility>

namespace imorph
{
double TotalArea(const MeshTopology& topo, const Points& x)
{
  double a = 0.0;
  for (const Triangle& c : topo.Cells)
  {
    a += 0.5 * (x.col(c[1]) - x.col(c[0])).cross(x.col(c[2]) - x.col(c[0])).norm();
  }
  return a;
}

double EnclosedVolume(const MeshTopology& topo, const Points& x)
{
  double v = 0.0;
  for (const Triangle& c : topo.Cells)
  {
    v += x.col(c[0]).dot(x.col(c[1]).cross(x.col(c[2]))) / 6.0;
  }
  return v;
}

double BoundingBoxDiagonal(const Points& x)
{
  if (x.cols() == 0)
  {
    return 0.0;
  }
  return (x.rowwise().maxCoeff() - x.rowwise().minCoeff()).norm();
}

double RelativeMaxDistance(const Points& x, const Points& reference)
{
  const double diag = BoundingBoxDiagonal(reference);
  const double d = x.cols() ? (x - reference).colwise().norm().maxCoeff() : 0.0;
  return diag > 0.0 ? d / diag : d;
}

double Percentile99(std::vector<double> values)
{
  const auto at = values.begin() + static_cast<std::ptrdiff_t>(values.size() * 99 / 100);
  std::nth_element(values.begin(), at, values.end());
  return *at;
}

FrameMetrics MeasureFrame(
  const MeshTopology& topo, const Points& x0, const Points& x1, const Points& x, double t)
{
  FrameMetrics fm;
  const Eigen::VectorXd l0 = EdgeLengths(topo, x0);
  const Eigen::VectorXd l1 = EdgeLengths(topo, x1);
  const Eigen::VectorXd lbar = (1.0 - t) * l0 + t * l1;
  const Eigen::VectorXd l = EdgeLengths(topo, x);
  const double den = lbar.squaredNorm();
  fm.RelativeRmsLengthError = den > 0.0 ? std::sqrt((l - lbar).squaredNorm() / den) : 0.0;
  std::vector<double> relative;
  relative.reserve(l.size());
  for (Eigen::Index e = 0; e < l.size(); ++e)
  {
    if (lbar[e] > 0.0)
    {
      relative.push_back(std::abs(l[e] - lbar[e]) / lbar[e]);
      fm.MaxRelativeLengthError = std::max(fm.MaxRelativeLengthError, relative.back());
    }
  }
  if (!relative.empty())
  {
    fm.P99RelativeLengthError = Percentile99(std::move(relative));
  }

  const Points n0 = TriangleNormals(topo, x0);
  const Points n1 = TriangleNormals(topo, x1);
  const Points n = TriangleNormals(topo, x);
  double sum = 0.0;
  int counted = 0;
  for (size_t g = 0; g < topo.Cells.size(); ++g)
  {
    if (n0.col(g).squaredNorm() == 0.0 || n1.col(g).squaredNorm() == 0.0)
    {
      continue; // no reference direction for a zero-area triangle
    }
    const Triangle& c = topo.Cells[g];
    const Vec3 ref = Slerp(n0.col(g), n1.col(g), t, x0.col(c[1]) - x0.col(c[0]));
    const double angle = std::atan2(ref.cross(n.col(g)).norm(), ref.dot(n.col(g))) * 180.0 / M_PI;
    sum += angle;
    fm.MaxNormalAngle = std::max(fm.MaxNormalAngle, angle);
    ++counted;
  }
  fm.MeanNormalAngle = counted ? sum / counted : 0.0;

  const double abar = (1.0 - t) * TotalArea(topo, x0) + t * TotalArea(topo, x1);
  fm.AreaDrift = abar > 0.0 ? std::abs(TotalArea(topo, x) - abar) / abar : 0.0;
  const double vbar = (1.0 - t) * EnclosedVolume(topo, x0) + t * EnclosedVolume(topo, x1);
  fm.VolumeDrift = vbar != 0.0 ? std::abs(EnclosedVolume(topo, x) - vbar) / std::abs(vbar) : 0.0;

  const double d0 = x.cols() ? std::sqrt((x - x0).colwise().squaredNorm().mean()) : 0.0;
  const double d1 = x.cols() ? std::sqrt((x - x1).colwise().squaredNorm().mean()) : 0.0;
  fm.Progress = d0 + d1 > 0.0 ? d0 / (d0 + d1) : t;
  return fm;
}

EdgeLengthPaths LengthPaths(const MeshTopology& topo, const std::vector<Points>& frames)
{
  EdgeLengthPaths paths;
  paths.Path = paths.Direct = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(topo.Edges.size()));
  if (frames.size() < 2)
  {
    return paths;
  }
  const Eigen::VectorXd first = EdgeLengths(topo, frames.front());
  Eigen::VectorXd previous = first;
  for (size_t i = 1; i < frames.size(); ++i)
  {
    Eigen::VectorXd l = EdgeLengths(topo, frames[i]);
    paths.Path += (l - previous).cwiseAbs();
    previous.swap(l);
  }
  paths.Direct = (previous - first).cwiseAbs();
  return paths;
}

double IsometryRatio(const EdgeLengthPaths& paths)
{
  const double q = paths.Path.sum(), qstar = paths.Direct.sum();
  return qstar > 0.0 ? q / qstar : (q == 0.0 ? 1.0 : INFINITY);
}

double IsometryRatio(const MeshTopology& topo, const std::vector<Points>& frames)
{
  return frames.size() < 2 ? 1.0 : IsometryRatio(LengthPaths(topo, frames));
}
}
