// SPDX-License-Identifier: BSD-3-Clause
// The reconstruction's one geometric step: given two placed points a, b of a
// triangle, its interpolated normal and the two lengths to its third point
// c, put c in the plane through a and b with that normal, on the side that
// makes (a, b, c) counter-clockwise about the normal.
#ifndef imorph_TrianglePlacement_h
#define imorph_TrianglePlacement_h

#include "MeshTypes.h"
#include "Slerp.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace imorph
{
/// Returns c; sets `clamped` when the lengths violate the triangle inequality
/// for the actual distance |b - a| (possible once endpoints are averaged) and
/// the height had to be clamped to 0.
inline Vec3 PlaceThirdPoint(
  const Vec3& a, const Vec3& b, double lac, double lbc, const Vec3& n, bool& clamped)
{
  const Vec3 ab = b - a;
  const double d = ab.norm();
  // The actual distance, not the interpolated length: after averaging the two
  // differ, and using d keeps the third point consistent with a and b.
  const Vec3 u = d > 0.0 ? Vec3(ab / d) : AnyPerpendicular(n);
  const Vec3 m = UnitOrPerpendicular(n.cross(u), u);
  const double s = d > 0.0 ? (lac * lac - lbc * lbc + d * d) / (2.0 * d) : 0.0;
  const double h2 = lac * lac - s * s;
  clamped = h2 < 0.0;
  const double h = std::sqrt(std::max(0.0, h2));
  return a + s * u + h * m;
}

/// Local indices of the two points a, b before the third point c (local
/// index kc) in the triangle's cyclic order, and the local edge indices of
/// (c, a) and (b, c): edge k joins local points k and k + 1.
struct PlacementStencil
{
  int A, B, EdgeCA, EdgeBC;
  explicit PlacementStencil(int kc)
    : A((kc + 1) % 3)
    , B((kc + 2) % 3)
    , EdgeCA(kc)
    , EdgeBC((kc + 2) % 3)
  {
  }
};
}

#endif
