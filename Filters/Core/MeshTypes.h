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
