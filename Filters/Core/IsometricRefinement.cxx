// SPDX-License-Identifier: BSD-3-Clause
#include "IsometricRefinement.h"

#include "AndersonAcceleration.h"
#include "ParallelBlocks.h"
#include "QuasiNewtonAcceleration.h"
#include "Slerp.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace imorph
{
namespace
{
// 2D Procrustes in a plane with orthonormal axes u, v: the angle that
// maximises sum_k current_k . R target_k; writes target_k turned by it, as
// 3D vectors, into edges columns first..first + 2, and adds the in-plane
// squared distances to `energy`.
inline void FitInPlane(const Eigen::Vector2d (&target)[3], const Eigen::Vector2d (&current)[3], const Vec3& u,
  const Vec3& v, Points& edges, int first, double& energy)
{
  double cosSum = 0.0, sinSum = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    cosSum += target[k].x() * current[k].x() + target[k].y() * current[k].y();
    sinSum += target[k].x() * current[k].y() - target[k].y() * current[k].x();
  }
  // Sums of squared lengths: far from overflow, so no std::hypot (its
  // care for the extremes costs time in the innermost loop).
  const double r2 = cosSum * cosSum + sinSum * sinSum;
  const double inverseR = r2 > 0.0 ? 1.0 / std::sqrt(r2) : 0.0;
  const double co = r2 > 0.0 ? cosSum * inverseR : 1.0, si = r2 > 0.0 ? sinSum * inverseR : 0.0;
  for (int k = 0; k < 3; ++k)
  {
    const double ex = co * target[k].x() - si * target[k].y();
    const double ey = si * target[k].x() + co * target[k].y();
    edges.col(first + k) = ex * u + ey * v;
    energy += (current[k].x() - ex) * (current[k].x() - ex) + (current[k].y() - ey) * (current[k].y() - ey);
  }
}

// The fit in the plane of a non-flat triangle pulled toward the interpolated
// normal (`pull`: that normal times the weight): in the plane's frame, u
// along the first edge's projection (so its v part is 0) and v across, the
// first and the third edges' projections give the second's, and the fit's
// energy adds each edge's part off the plane. One square root and one
// division each for the plane's normal and for u (`a2`: the first edge's
// squared length): this runs every iteration on every triangle.
// Returns false, having done nothing, where the frame is ill-defined (the
// first edge within 1e-6 of the plane's normal, or a pull that cancels the
// triangle's normal): the general fit then takes the triangle.
inline bool FitPulled(const Eigen::Vector2d (&target)[3], const Vec3& first, const Vec3& across, const Vec3& nc,
  double twiceArea, double a2, const Vec3& pull, Points& edges, int column, double& energy)
{
  const Vec3 pulled = nc + twiceArea * pull;
  const double pulled2 = pulled.squaredNorm();
  if (!(pulled2 > 1e-12 * twiceArea * twiceArea))
  {
    return false;
  }
  // The plane's unit normal and the first edge's part along it both from
  // `pulled` as it is: the square root waits on neither.
  const double inversePulled2 = 1.0 / pulled2, inversePulled = std::sqrt(inversePulled2);
  const Vec3 n = inversePulled * pulled;
  const double firstAlong = first.dot(pulled), acrossAlong = across.dot(pulled);
  // The first edge's component along `pulled` as a multiple of it: formed
  // before it is squared, so that nothing reaches the sixth power of the
  // coordinates' scale.
  const double alongPulled = firstAlong * inversePulled2;
  const double along2 = a2 - firstAlong * alongPulled;
  if (!(along2 > 1e-12 * a2))
  {
    return false;
  }
  const double along = std::sqrt(along2);
  const Vec3 u = (1.0 / along) * (first - alongPulled * pulled);
  const double firstOff = firstAlong * inversePulled, acrossOff = acrossAlong * inversePulled;
  const Vec3 v = n.cross(u);
  const Eigen::Vector2d c2(across.dot(u), across.dot(v));
  const Eigen::Vector2d current[3] = { { along, 0.0 }, { c2.x() - along, c2.y() }, -c2 };
  FitInPlane(target, current, u, v, edges, column, energy);
  energy += firstOff * firstOff + (acrossOff - firstOff) * (acrossOff - firstOff) + acrossOff * acrossOff;
  return true;
}

// Each triangle's target, the planar triangle with the interpolated
// lengths, first point at the origin, first edge along x: as columns
// (first edge's length, the third point's x and y). The same for every step
// of a frame, so made once.
Points TargetShapes(const MeshTopology& topo, const Eigen::VectorXd& lengths, int threads)
{
  const int m = static_cast<int>(topo.Cells.size());
  Points shapes(3, m);
  ForEachBlock(m, threads, [&](int begin, int end) {
    for (int g = begin; g < end; ++g)
    {
      const auto& te = topo.TriangleEdges[g];
      const double l0 = lengths[te[0]], l1 = lengths[te[1]], l2 = lengths[te[2]];
      const double px = l0 > 0.0 ? (l0 * l0 + l2 * l2 - l1 * l1) / (2.0 * l0) : 0.0;
      shapes.col(g) = Vec3(l0, px, std::sqrt(std::max(0.0, l2 * l2 - px * px)));
    }
  });
  return shapes;
}

// The local step: into `edges` each triangle's target edges (`shapes`,
// TargetShapes) turned by its best rotation onto its current edges in x;
// returns the energy with those rotations, sum over triangles g and edges k
// of |current_k - R_g T_k|^2. Divisions and square roots are most of its
// time: each is taken once and multiplied by.
double LocalStepAt(const MeshTopology& topo, const Points& shapes, const Points& normals,
  const RefinementOptions& options, const Points& x, Points& edges)
{
  const int m = static_cast<int>(topo.Cells.size());
  const bool pull = options.NormalWeight > 0.0 && normals.cols() == m;
  return SumOverBlocks(m, options.Threads, [&](int begin, int end) {
    double energy = 0.0;
    for (int g = begin; g < end; ++g)
    {
      const double l0 = shapes(0, g), px = shapes(1, g), py = shapes(2, g);
      const Eigen::Vector2d target[3] = { { l0, 0.0 }, { px - l0, py }, { -px, -py } };
      const Triangle& c = topo.Cells[g];
      const Vec3 first = x.col(c[1]) - x.col(c[0]);
      const Vec3 across = x.col(c[2]) - x.col(c[0]);
      const Vec3 nc = first.cross(across);
      const double a2 = first.squaredNorm(), nc2 = nc.squaredNorm();
      const double inverseA = 1.0 / std::sqrt(a2), inverseTwiceArea = 1.0 / std::sqrt(nc2);
      double e = 0.0;
      // The frame below takes nc as perpendicular to the first edge, true to
      // round-off only while the triangle is not flat: below a sine of 1e-6
      // between its edges (or an edge length times twice the area below
      // 1e-300, or either zero) the general fit re-orthogonalises instead.
      const bool flat = !(nc2 > 1e-12 * a2 * across.squaredNorm() && inverseA * inverseTwiceArea < 1e300);
      if (!pull && !flat)
      {
        // The plane is the current triangle's own: in the frame u along its
        // first edge, v across it, its edges are (a, 0), (b - a, h),
        // (-b, -h), so the fit needs no projections.
        const double a = a2 * inverseA;
        const Vec3 u = inverseA * first;
        const Vec3 v = (inverseA * inverseTwiceArea) * nc.cross(first);
        const double b = first.dot(across) * inverseA, h = nc2 * inverseTwiceArea * inverseA;
        const Eigen::Vector2d current[3] = { { a, 0.0 }, { b - a, h }, { -b, -h } };
        FitInPlane(target, current, u, v, edges, 3 * g, e);
      }
      else if (flat || !FitPulled(target, first, across, nc, nc2 * inverseTwiceArea, a2,
                         options.NormalWeight * normals.col(g), edges, 3 * g, e))
      {
        const Vec3 current3[3] = { first, x.col(c[2]) - x.col(c[1]), -across };
        // The plane of the fit: the current triangle's, pulled toward the
        // interpolated normal when asked.
        Vec3 n = pull ? UnitOr(nc, normals.col(g)) : UnitOrPerpendicular(nc, first);
        if (pull)
        {
          n = UnitOr(n + options.NormalWeight * normals.col(g), n);
        }
        const Vec3 u = UnitOrPerpendicular(first - first.dot(n) * n, n);
        const Vec3 v = n.cross(u);
        Eigen::Vector2d current[3];
        for (int k = 0; k < 3; ++k)
        {
          current[k] = { current3[k].dot(u), current3[k].dot(v) };
        }
        FitInPlane(target, current, u, v, edges, 3 * g, e);
        // The parts of the current edges off the plane (none without a pull).
        for (int k = 0; k < 3; ++k)
        {
          e += (current3[k] - current[k].x() * u - current[k].y() * v).squaredNorm();
        }
      }
      energy += e;
    }
    return energy;
  });
}

// The square root of a local step's energy over the sum of the squared
// target lengths of every triangle's edges: the start's RMS distance from
// the target lengths, relative to them. The pull toward the normals' SLERP
// is scaled by it because its tilt must stay within what the lengths leave
// free: a weight that keeps a far-from-isometric pair's normals closer at
// little cost in lengths would, on a nearly isometric pair (the cactus's
// residual is a hundredth of the hand's), tilt triangles by more than its
// lengths allow and double their error. Round-off at t = 0 and 1, where the
// pull is toward the pose's own normals anyway; continuous in the poses, as
// the energy is.
double RelativeResidual(const MeshTopology& topo, const Eigen::VectorXd& lengths, double energy)
{
  double squared = 0.0;
  for (const auto& te : topo.TriangleEdges)
  {
    squared += lengths[te[0]] * lengths[te[0]] + lengths[te[1]] * lengths[te[1]] + lengths[te[2]] * lengths[te[2]];
  }
  return squared > 0.0 ? std::sqrt(energy / squared) : 0.0;
}

// The options' accelerator; the quasi-Newton steps take their metric from
// the global solve's weights.
std::unique_ptr<FixedPointAccelerator> MakeAccelerator(
  const MeshTopology& topo, const DeformationGradientMorph& start, const RefinementOptions& options)
{
  if (options.Acceleration == AccelerationMethod::QuasiNewton)
  {
    return std::make_unique<QuasiNewtonAcceleration>(
      options.AccelerationHistory, topo, start.Stitcher().EdgeWeights());
  }
  return std::make_unique<AndersonAcceleration>(options.AccelerationHistory, options.Threads);
}

// The iterations; `place` puts the pieces where they belong after each
// solve. With acceleration, the accelerator proposes the next iterate from
// each step's image and the previous ones (AndersonAcceleration: past their
// best combination by the relaxation factor); a proposal that raises the
// energy above the last accepted iterate's is rejected for the plain image
// it replaced (the safeguard), so the energy never rises. The first and the last steps
// are always plain.
template <typename Place>
RefinementReport Refine(const MeshTopology& topo, const DeformationGradientMorph& start,
  const Eigen::VectorXd& lengths, const Points& normals, const RefinementOptions& options, Points& x,
  RefinementWorkspace& workspace, Place&& place)
{
  const int m = static_cast<int>(topo.Cells.size());
  RefinementReport report;
  Points& edges = workspace.Edges;
  Points& g = workspace.Image;
  edges.resize(3, 3 * m);
  const bool accelerate = options.AccelerationHistory > 0;
  // Made here, for this mesh and these options (its storage is allocated
  // at its first step).
  const std::unique_ptr<FixedPointAccelerator> accelerator =
    accelerate ? MakeAccelerator(topo, start, options) : nullptr;
  bool accelerated = false; // whether x is a proposal, not a plain image
  double accepted = std::numeric_limits<double>::infinity();
  // The first step fits lengths alone; the pull of the others is the
  // option's weight times that step's residual (RelativeResidual).
  RefinementOptions step = options;
  step.NormalWeight = 0.0;
  const Points shapes = TargetShapes(topo, lengths, options.Threads);
  for (int iteration = 0; iteration < options.Iterations; ++iteration)
  {
    double e = LocalStepAt(topo, shapes, normals, step, x, edges);
    if (accelerated && e > accepted)
    {
      accelerator->LastImage(x); // the plain image the proposal replaced
      accelerator->Restart();
      e = LocalStepAt(topo, shapes, normals, step, x, edges);
      ++report.RejectedSteps;
    }
    if (iteration == 0 && options.NormalWeight > 0.0 && normals.cols() == m)
    {
      step.NormalWeight = options.NormalWeight * RelativeResidual(topo, lengths, e);
    }
    accepted = e;
    report.Energies.push_back(e);
    g = x; // the anchored points
    start.Stitcher().StitchEdges(topo, edges, g);
    place(g);
    // The first step's pair stays out of the accelerator's history: the
    // start is not an iterate of this map (its residual is the stitching's,
    // all over the mesh, not the slow smooth error), and Anderson's
    // combinations that include it converge more slowly (on the horse, at
    // 10 iterations, a 1% larger error).
    accelerated = accelerate && iteration >= 1 && iteration + 1 < options.Iterations && accelerator->Accelerate(x, g);
    x.swap(g);
    if (workspace.AfterStep)
    {
      workspace.AfterStep((iteration + 1.0) / options.Iterations);
    }
  }
  return report;
}
}

RefinementReport RefineTowardShapeSpace(const MeshTopology& topo, const DeformationGradientMorph& start,
  const Eigen::VectorXd& lengths, const Points& normals, double t, const RefinementOptions& options,
  Points& x, RefinementWorkspace* workspace)
{
  RefinementWorkspace own; // empty until used
  return Refine(topo, start, lengths, normals, options, x, workspace ? *workspace : own,
    [&](Points& y) { start.MoveCentroidsOntoLinearPath(t, y); });
}

RefinementReport RefineFromDeformationGradient(const MeshTopology& topo, const DeformationGradientMorph& start,
  const Eigen::VectorXd& lengths, const Points& normals, double t, const RefinementOptions& options, Points& x,
  RefinementWorkspace* workspace)
{
  RefinementWorkspace own;
  RefinementWorkspace& used = workspace ? *workspace : own;
  start.Evaluate(topo, t, x, used.Edges);
  return RefineTowardShapeSpace(topo, start, lengths, normals, t, options, x, &used);
}

RefinementReport RefineKeepingCentroids(const MeshTopology& topo, const DeformationGradientMorph& start,
  const Eigen::VectorXd& lengths, const RefinementOptions& options, Points& x, RefinementWorkspace* workspace)
{
  const Points centroids = start.CentroidsOf(x);
  RefinementWorkspace own;
  return Refine(topo, start, lengths, Points(), options, x, workspace ? *workspace : own,
    [&](Points& y) { start.MoveCentroidsTo(centroids, y); });
}
}
