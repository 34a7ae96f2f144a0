// SPDX-License-Identifier: BSD-3-Clause
// Shared helpers of the core tests: the bundled data folder and small mesh
// utilities (the assertions are in TestChecks.h, shared with the filter tests).
#ifndef imorph_TestHelpers_h
#define imorph_TestHelpers_h

#include "IsometricMorphCore.h"
#include "TestChecks.h"
#include "MorphMetrics.h"
#include "PlyMesh.h"

#include <Eigen/Geometry>

#include <cmath>
#include <iostream>
#include <string>

namespace imorph
{
namespace test
{
/// The refined morph's options with these iterations, normal pull and
/// Anderson history; the rest at their defaults.
inline MorphOptions RefinedOptions(
  int iterations, double normalWeight = 0.0, int history = RefinementOptions().AccelerationHistory)
{
  MorphOptions options;
  options.MorphMethod = Method::Refined;
  options.Refinement.Iterations = iterations;
  options.Refinement.NormalWeight = normalWeight;
  options.Refinement.AccelerationHistory = history;
  return options;
}

/// The metrics of the morph from a to b with these options at t = 0.5.
inline FrameMetrics MetricsAtHalf(const PlyMesh& a, const PlyMesh& b, const MorphOptions& options)
{
  IsometricMorphCore core;
  core.Setup(a.X, b.X, a.Cells, options);
  return MeasureFrame(core.Topology(), core.Source(), core.AlignedTarget(), core.Evaluate(0.5).Positions, 0.5);
}

/// The frame at t = 0.5 of the morph from a to b with `options` must be
/// bit-identical after the frame at t = 0.2 and after t = 0.9 (a frame never
/// depends on earlier frames), and on one thread of the local step or many.
inline void CheckFrameDeterminism(
  const PlyMesh& a, const PlyMesh& b, const MorphOptions& options, const std::string& label)
{
  IsometricMorphCore many, one;
  many.Setup(a.X, b.X, a.Cells, options);
  MorphOptions oneThread = options;
  oneThread.Refinement.Threads = 1;
  one.Setup(a.X, b.X, a.Cells, oneThread);
  many.Evaluate(0.2);
  const Points afterLow = many.Evaluate(0.5).Positions;
  many.Evaluate(0.9);
  const Points afterHigh = many.Evaluate(0.5).Positions;
  Check((afterLow.array() == afterHigh.array()).all(),
    label + ": t = 0.5 after t = 0.2 and after t = 0.9: bit-identical");
  Check((afterLow.array() == one.Evaluate(0.5).Positions.array()).all(),
    label + ": one thread or many: bit-identical");
}

inline std::string DataFile(const std::string& name)
{
  return std::string(ISOMETRICMORPH_DATA_DIR) + "/" + name;
}

/// Largest relative deviation of the frame's edge lengths from `reference`.
inline double MaxRelativeLengthDeviation(
  const MeshTopology& topo, const Points& x, const Eigen::VectorXd& reference)
{
  const Eigen::VectorXd l = EdgeLengths(topo, x);
  double worst = 0.0;
  for (Eigen::Index e = 0; e < l.size(); ++e)
  {
    worst = std::max(worst, std::abs(l[e] - reference[e]) / std::max(reference[e], 1e-300));
  }
  return worst;
}

/// The same points after a fixed, generic rigid motion (a rotation by 2.1
/// radians about a skew axis and a translation): the rigid-motion tests' pose.
inline Points RigidlyMoved(const Points& x)
{
  const Eigen::Matrix3d rotation =
    Eigen::AngleAxisd(2.1, Vec3(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
  return (rotation * x).colwise() + Vec3(3.0, -7.0, 11.0);
}

/// Morphs `mesh` to a rigid motion of itself (RigidlyMoved) with `options`:
/// every one of 11 frames over [0, 1] must keep the source's edge lengths
/// to `tolerance`, relative.
inline void CheckRigidMotionKeepsLengths(
  const PlyMesh& mesh, const MorphOptions& options, double tolerance, const std::string& label)
{
  IsometricMorphCore core;
  core.Setup(mesh.X, RigidlyMoved(mesh.X), mesh.Cells, options);
  const Eigen::VectorXd l0 = EdgeLengths(core.Topology(), mesh.X);
  for (int k = 0; k <= 10; ++k)
  {
    const double t = k / 10.0;
    CheckAtMost(MaxRelativeLengthDeviation(core.Topology(), core.Evaluate(t).Positions, l0), tolerance,
      label + ": rigid motion keeps lengths at t = " + Num(t));
  }
}

inline const char* Name(Reconstruction r)
{
  return r == Reconstruction::Paper ? "Paper" : "LeastSquares";
}
}
}

#endif
