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
}
}

#endif
