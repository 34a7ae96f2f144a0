// SPDX-License-Identifier: BSD-3-Clause
// Synthetic pose pairs with known answers, shared by the core and rendering
// tests.
#ifndef imorph_SyntheticMeshes_h
#define imorph_SyntheticMeshes_h

#include "MeshTypes.h"

#include <cmath>

namespace imorph
{
namespace test
{
struct PosePair
{
  Points Source, Target;
  Triangles Cells;
};

/// The paper's Fig. 2 example: a triangulated 3D strip, points along
/// y = sin x at two heights with zig-zag triangles, morphed to y = -sin x.
/// The target's upper row is raised from 1.5 to 2.2 and stretched along x so
/// that the poses are not isometric (Q* > 0).
inline PosePair SineStrip(int columns = 40)
{
  PosePair p;
  p.Source.resize(3, 2 * columns);
  p.Target.resize(3, 2 * columns);
  for (int i = 0; i < columns; ++i)
  {
    const double x = 0.25 * i;
    for (int h = 0; h < 2; ++h)
    {
      p.Source.col(2 * i + h) = Vec3(x, std::sin(x), 1.5 * h);
      p.Target.col(2 * i + h) = Vec3((1.0 + 0.2 * h) * x, -std::sin(x), 2.2 * h);
    }
  }
  for (int i = 0; i + 1 < columns; ++i)
  {
    p.Cells.push_back({ 2 * i, 2 * i + 2, 2 * i + 1 });
    p.Cells.push_back({ 2 * i + 1, 2 * i + 2, 2 * i + 3 });
  }
  return p;
}

/// A closed tube (rings of points around the z axis, joined by triangles,
/// closed around its circumference) and the same tube with its far end
/// twisted by `twist` radians relative to the near end, the twist growing
/// linearly along the tube.
inline PosePair TwistedTube(double twist, int rings = 41, int around = 24, double length = 4.0)
{
  PosePair p;
  p.Source.resize(3, rings * around);
  p.Target.resize(3, rings * around);
  for (int r = 0; r < rings; ++r)
  {
    const double z = length * r / (rings - 1);
    const double turn = twist * r / (rings - 1);
    for (int k = 0; k < around; ++k)
    {
      const double a = 2.0 * M_PI * k / around;
      p.Source.col(r * around + k) = Vec3(0.5 * std::cos(a), 0.5 * std::sin(a), z);
      p.Target.col(r * around + k) = Vec3(0.5 * std::cos(a + turn), 0.5 * std::sin(a + turn), z);
    }
  }
  for (int r = 0; r + 1 < rings; ++r)
  {
    for (int k = 0; k < around; ++k)
    {
      const int a = r * around + k, b = r * around + (k + 1) % around;
      const int c = a + around, d = b + around;
      p.Cells.push_back({ a, b, d });
      p.Cells.push_back({ a, d, c });
    }
  }
  return p;
}
}
}

#endif
