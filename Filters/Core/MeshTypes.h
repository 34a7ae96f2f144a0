// SPDX-License-Identifier: BSD-3-Clause
// Plain data shared by the VTK-free morphing core: points as a 3 x n Eigen
// matrix, triangles as index triples, and the one exception type the core
// throws for bad input (its message names the offending input and index).
#ifndef imorph_MeshTypes_h
#define imorph_MeshTypes_h

#include <Eigen/Core>

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

namespace imorph
{
using Vec3 = Eigen::Vector3d;
using Points = Eigen::Matrix3Xd;
using Triangle = std::array<int, 3>;
using Triangles = std::vector<Triangle>;
/// A skeleton's bone: the two joints (point indices) it joins.
using Bone = std::array<int, 2>;

/// A length of the shape space at t: linear between the poses' lengths l0
/// and l1. Past the poses (t outside [0, 1], an extrapolated morph) the line
/// can cross zero, so it is kept above a thousandth of the shorter length:
/// an edge or bone never asks for a negative length.
inline double InterpolatedLength(double l0, double l1, double t)
{
  const double l = (1.0 - t) * l0 + t * l1;
  if (t >= 0.0 && t <= 1.0)
  {
    return l;
  }
  const double floor = 1e-3 * (l0 < l1 ? l0 : l1);
  return l > floor ? l : floor;
}

/// InterpolatedLength for every entry.
inline Eigen::VectorXd InterpolatedLengths(const Eigen::VectorXd& l0, const Eigen::VectorXd& l1, double t)
{
  if (t >= 0.0 && t <= 1.0)
  {
    return (1.0 - t) * l0 + t * l1;
  }
  return ((1.0 - t) * l0 + t * l1).cwiseMax(1e-3 * l0.cwiseMin(l1));
}

/// Bad input detected by the core; what() is meant for the user.
class InputError : public std::runtime_error
{
public:
  explicit InputError(const std::string& what)
    : std::runtime_error(what)
  {
  }
};

/// Thrown when a progress callback asks to stop.
class Aborted : public std::runtime_error
{
public:
  Aborted()
    : std::runtime_error("aborted")
  {
  }
};
}

#endif
