// SPDX-License-Identifier: BSD-3-Clause
// Refinement toward the shape-space metric (Documentation/metrics.md):
// from a starting frame (the deformation gradient's), N as-rigid-as-possible
// local/global iterations toward the triangles whose edge lengths are the
// linearly interpolated ones. Local: per triangle the rotation that best maps
// its planar target triangle onto its current edges, in closed form (a
// triangle's current edges are planar, so the 3D fit is the plane's frame
// and a 2D Procrustes angle); optionally the plane is pulled toward the
// SLERP of the triangle's normals. Global: one back-substitution of the
// factorised Poisson system, then the centroids on their linear path. The
// steps are accelerated (Anderson's, or quasi-Newton), with a safeguard that keeps the energy
// from rising (Refine in the .cxx). At
// t = 0 and t = 1 every iteration is a fixed point; nothing depends on
// previously computed frames.
#ifndef imorph_IsometricRefinement_h
#define imorph_IsometricRefinement_h

#include "DeformationGradient.h"
#include "FixedPointAccelerator.h"

#include <functional>
#include <vector>

namespace imorph
{
/// How the refinement's steps are accelerated (with a history above 0).
enum class AccelerationMethod
{
  /// Anderson acceleration (AndersonAcceleration): the default.
  Anderson,
  /// L-BFGS steps preconditioned by the global solve
  /// (QuasiNewtonAcceleration): measured against Anderson in the benchmark
  /// report, where it loses at the default's iterations.
  QuasiNewton
};

struct RefinementOptions
{
  /// Global solves per frame (each after one local step). 10 accelerated
  /// ones reach the error of 30 plain ones (the benchmark report).
  int Iterations = 10;
  /// Iterations of the middle frame at set-up, for frames to start from it
  /// (MiddleFrameStart); 0: frames start from the deformation gradient's
  /// frame. 12 with 4 a frame: more accurate than the default at t = 0.25
  /// and 0.5, at under three quarters of its time a frame, but less continuous in
  /// the poses (a more isometric frame follows the noise of the lengths
  /// further; the benchmark report).
  int MiddleIterations = 0;
  /// Past steps the acceleration uses (0: plain local/global
  /// iterations, as in the classic as-rigid-as-possible solver).
  int AccelerationHistory = 5;
  /// What proposes the accelerated steps from them.
  AccelerationMethod Acceleration = AccelerationMethod::Anderson;
  /// Weight of the pull of each triangle's plane toward the SLERP of its
  /// normals, times the first step's residual relative to the target
  /// lengths (0: none), so the first step is never pulled (nor, with one
  /// iteration, any). 0.2 with 30 iterations: normals closer to their
  /// SLERP than plain iterations' at the same error (the benchmark report).
  double NormalWeight = 0.0;
  /// Threads for the local step (0: all cores).
  int Threads = 0;
  /// Weights of the global solve (and of the deformation-gradient start).
  /// Uniform: every edge has its own target length, so none should weigh
  /// more (the benchmark report compares the weightings).
  PoissonWeights PoissonWeighting = PoissonWeights::Uniform;
};

/// What the iterations did: the energy (sum over triangles and edges of the
/// squared distance of each edge to its target turned by the best rotation)
/// at each step's start, after the safeguard: never rising (with a normal
/// pull, from the second step on: the first is not pulled); and the
/// accelerated steps the safeguard rejected because they raised it.
struct RefinementReport
{
  std::vector<double> Energies;
  int RejectedSteps = 0;

  /// The energy at the last step's start (the output's is at most that).
  double FinalEnergy() const { return this->Energies.empty() ? 0.0 : this->Energies.back(); }
};

/// Storage for one frame's iterations: the triangles' fitted edges (the
/// start's too) and the image of each step (the acceleration's history is
/// made by each refinement, for its options and mesh). Made once per frame,
/// not per step: at a million triangles each step would otherwise map
/// 100 MB afresh. Not kept between frames, whose measures and output would
/// then come on top of it (the peak memory).
struct RefinementWorkspace
{
  Points Edges, Image;
  /// Called after each step with the share of the iterations done, for the
  /// progress bar: a long refinement (the middle frame's, or many
  /// iterations on a large mesh) must show it moves and honour an abort,
  /// which the hook signals by throwing (the frame then has no output).
  std::function<void(double)> AfterStep;
};

/// Refines x in place. `lengths`: interpolated length of every edge at t;
/// `normals`: the SLERP of the normals at t (used only with a normal weight).
/// `workspace`: made for these options, or null for storage of its own.
RefinementReport RefineTowardShapeSpace(const MeshTopology& topo, const DeformationGradientMorph& start,
  const Eigen::VectorXd& lengths, const Points& normals, double t, const RefinementOptions& options,
  Points& x, RefinementWorkspace* workspace = nullptr);

/// The same from the deformation gradient's morph at t (`start` set up with
/// pooled rotations): x holds the linear blend on entry (the anchored
/// points start there). The iterations start from the stitched points, not
/// from the frame's triangles: where a triangle turns unlike its neighbours,
/// the pooled rotation flattens it halfway, and a local step fitted to a
/// flat triangle would turn with the slightest noise. With no iterations, x
/// is the deformation gradient's morph.
RefinementReport RefineFromDeformationGradient(const MeshTopology& topo, const DeformationGradientMorph& start,
  const Eigen::VectorXd& lengths, const Points& normals, double t, const RefinementOptions& options, Points& x,
  RefinementWorkspace* workspace = nullptr);

/// The same iterations from any x toward `lengths` (no normal pull), each
/// piece keeping the centroid it has in x: for starts that are not this
/// pair's own morph, such as a spline through keyframes in their places.
RefinementReport RefineKeepingCentroids(const MeshTopology& topo, const DeformationGradientMorph& start,
  const Eigen::VectorXd& lengths, const RefinementOptions& options, Points& x,
  RefinementWorkspace* workspace = nullptr);
}

#endif
