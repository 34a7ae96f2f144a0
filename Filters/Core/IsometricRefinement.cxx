// SPDX-License-Identifier: BSD-3-Clause
#include "IsometricRefinement.h"

#include "ParallelBlocks.h"
#include "Slerp.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <vector>

namespace imorph
{
namespace
{
// The iterations; `place` puts the pieces where they belong after each solve.
template <typename Place>
void Refine(const MeshTopology& topo, const DeformationGradientMorph& start, const Eigen::VectorXd& lengths,
  const Points& normals, const RefinementOptions& options, Points& x, Place&& place)
{
  const int m = static_cast<int>(topo.Cells.size());
  const int threads = options.Threads;
  const bool pull = options.NormalWeight > 0.0 && normals.cols() == m;
  Points edges(3, 3 * m);
  for (int iteration = 0; iteration < options.Iterations; ++iteration)
  {
    ForEachBlock(m, threads, [&](int begin, int end) {
      for (int g = begin; g < end; ++g)
      {
        const Triangle& c = topo.Cells[g];
        const auto& te = topo.TriangleEdges[g];
        // Target: the planar triangle with the interpolated lengths, first
        // point at the origin, first edge along x.
        const double l0 = lengths[te[0]], l1 = lengths[te[1]], l2 = lengths[te[2]];
        const double px = l0 > 0.0 ? (l0 * l0 + l2 * l2 - l1 * l1) / (2.0 * l0) : 0.0;
        const double py = std::sqrt(std::max(0.0, l2 * l2 - px * px));
        const Eigen::Vector2d target[3] = { { l0, 0.0 }, { px - l0, py }, { -px, -py } };
        const Vec3 current[3] = { x.col(c[1]) - x.col(c[0]), x.col(c[2]) - x.col(c[1]),
          x.col(c[0]) - x.col(c[2]) };
        // The plane of the fit: the current triangle's, pulled toward the
        // interpolated normal when asked.
        const Vec3 nc = current[0].cross(-current[2]);
        Vec3 n = pull ? UnitOr(nc, normals.col(g)) : UnitOrPerpendicular(nc, current[0]);
        if (pull)
        {
          n = UnitOr(n + options.NormalWeight * normals.col(g), n);
        }
        const Vec3 u = UnitOrPerpendicular(current[0] - current[0].dot(n) * n, n);
        const Vec3 v = n.cross(u);
        // 2D Procrustes in that plane: the angle maximising sum c_k . R T_k.
        double cosSum = 0.0, sinSum = 0.0;
        for (int k = 0; k < 3; ++k)
        {
          const double cx = current[k].dot(u), cy = current[k].dot(v);
          cosSum += target[k].x() * cx + target[k].y() * cy;
          sinSum += target[k].x() * cy - target[k].y() * cx;
        }
        // Sums of squared lengths: far from overflow, so no std::hypot (its
        // care for the extremes costs time in the innermost loop).
        const double r = std::sqrt(cosSum * cosSum + sinSum * sinSum);
        const double co = r > 0.0 ? cosSum / r : 1.0, si = r > 0.0 ? sinSum / r : 0.0;
        for (int k = 0; k < 3; ++k)
        {
          const double ex = co * target[k].x() - si * target[k].y();
          const double ey = si * target[k].x() + co * target[k].y();
          edges.col(3 * g + k) = ex * u + ey * v;
        }
      }
    });
    start.Stitcher().StitchEdges(topo, edges, x);
    place(x);
  }
}
}

void RefineTowardShapeSpace(const MeshTopology& topo, const DeformationGradientMorph& start,
  const Eigen::VectorXd& lengths, const Points& normals, double t, const RefinementOptions& options,
  Points& x)
{
  Refine(topo, start, lengths, normals, options, x, [&](Points& y) { start.MoveCentroidsOntoLinearPath(t, y); });
}

void RefineKeepingCentroids(const MeshTopology& topo, const DeformationGradientMorph& start,
  const Eigen::VectorXd& lengths, const RefinementOptions& options, Points& x)
{
  const Points centroids = start.CentroidsOf(x);
  Refine(topo, start, lengths, Points(), options, x, [&](Points& y) { start.MoveCentroidsTo(centroids, y); });
}
}
