// SPDX-License-Identifier: BSD-3-Clause
// Shared helpers of the core tests: assertions that say what was expected
// and what came, the bundled data folder, and small mesh utilities.
#ifndef imorph_TestHelpers_h
#define imorph_TestHelpers_h

#include "IsometricMorphCore.h"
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
inline int& Failures()
{
  static int failures = 0;
  return failures;
}

/// Records a failure with a message unless `ok`.
inline bool Check(bool ok, const std::string& what)
{
  if (!ok)
  {
    std::cerr << "FAILED: " << what << "\n";
    ++Failures();
  }
  return ok;
}

inline std::string Num(double v)
{
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.6g", v);
  return buf;
}

/// `value <= bound`, reporting both.
inline bool CheckAtMost(double value, double bound, const std::string& what)
{
  return Check(value <= bound, what + ": expected at most " + Num(bound) + ", got " + Num(value));
}

inline int Finish(const char* name)
{
  if (Failures() == 0)
  {
    std::cout << name << ": all checks passed\n";
    return 0;
  }
  std::cerr << name << ": " << Failures() << " check(s) failed\n";
  return 1;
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

inline const char* Name(Reconstruction r)
{
  return r == Reconstruction::Paper ? "Paper" : "LeastSquares";
}
}
}

#endif
