// SPDX-License-Identifier: BSD-3-Clause
#include "Slerp.h"

#include <Eigen/Geometry>

#include <cmath>

namespace imorph
{
Vec3 AnyPerpendicular(const Vec3& a)
{
  // Cross with the coordinate axis least aligned with a: never degenerate.
  Eigen::Index k;
  a.cwiseAbs().minCoeff(&k);
  return UnitOr(a.cross(Vec3::Unit(k)), Vec3::UnitX());
}

SlerpArc ArcOf(const Vec3& a, const Vec3& b, const Vec3& axisHint)
{
  const double c = a.dot(b);
  // q: unit direction in the plane of a and b, perpendicular to a, towards b.
  const Vec3 perp = b - c * a;
  const double s = perp.norm();
  SlerpArc arc;
  arc.Angle = std::atan2(s, c);
  if (arc.Angle < 1e-7)
  {
    return arc; // SlerpAlong lerps
  }
  // At (or within round-off of) pi the plane is undefined: turn about the hint.
  arc.Perpendicular = s > 1e-12 ? Vec3(perp / s) : UnitOrPerpendicular(axisHint.cross(a), a);
  return arc;
}

Vec3 Slerp(const Vec3& a, const Vec3& b, double t, const Vec3& axisHint)
{
  return SlerpAlong(a, b, ArcOf(a, b, axisHint), t);
}
}
