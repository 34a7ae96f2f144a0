// SPDX-License-Identifier: BSD-3-Clause
// Refinement toward the shape-space metric (Documentation/metrics.md):
// from a starting frame (the deformation gradient's), N as-rigid-as-possible
// local/global iterations toward the triangles whose edge lengths are the
// linearly interpolated ones. Local: per triangle the rotation that best maps
// its planar target triangle onto its current edges, in closed form (a
// triangle's current edges are planar, so the 3D fit is the plane's frame
// and a 2D Procrustes angle); optionally the plane is pulled toward the
// SLERP of the triangle's normals. Global: one back-substitution of the
// factorised Poisson system, then the centroids on their linear path. At
// t = 0 and t = 1 every iteration is a fixed point; nothing depends on
// previously computed frames.
#ifndef imorph_IsometricRefinement_h
#define imorph_IsometricRefinement_h

#include "DeformationGradient.h"

namespace imorph
{
struct RefinementOptions
{
  int Iterations = 5;
  /// Weight of the pull of each triangle's plane toward the SLERP of its
  /// normals (0: none).
  double NormalWeight = 0.0;
  /// Threads for the local step (0: all cores).
  int Threads = 0;
  /// Weights of the global solve (and of the deformation-gradient start).
  /// Uniform: every edge has its own target length, so none should weigh
  /// more (the benchmark report compares the weightings).
  PoissonWeights PoissonWeighting = PoissonWeights::Uniform;
};

/// Refines x in place. `lengths`: interpolated length of every edge at t;
/// `normals`: the SLERP of the normals at t (used only with a normal weight).
void RefineTowardShapeSpace(const MeshTopology& topo, const DeformationGradientMorph& start,
  const Eigen::VectorXd& lengths, const Points& normals, double t, const RefinementOptions& options,
  Points& x);

/// The same iterations from any x toward `lengths` (no normal pull), each
/// piece keeping the centroid it has in x: for starts that are not this
/// pair's own morph, such as a spline through keyframes in their places.
void RefineKeepingCentroids(const MeshTopology& topo, const DeformationGradientMorph& start,
  const Eigen::VectorXd& lengths, const RefinementOptions& options, Points& x);
}

#endif
