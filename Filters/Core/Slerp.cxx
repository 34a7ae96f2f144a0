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

Vec3 Slerp(const Vec3& a, const Vec3& b, double t, const Vec3& axisHint)
{
  const double c = a.dot(b);
  // q: unit direction in the plane of a and b, perpendicular to a, towards b.
  Vec3 perp = b - c * a;
  const double s = perp.norm();
  const double w = std::atan2(s, c);
  if (w < 1e-7)
  {
    return UnitOr((1.0 - t) * a + t * b, a);
  }
  Vec3 q;
  if (s > 1e-12)
  {
    q = perp / s;
  }
  else
  {
    // Antipodal: every great circle joins a and b; take the one about the hint.
    q = UnitOrPerpendicular(axisHint.cross(a), a);
  }
  // cos/sin form of SLERP: equal to sin((1-t)w)/sin w a + sin(tw)/sin w b,
  // but without dividing by sin w, which vanishes near pi.
  return std::cos(t * w) * a + std::sin(t * w) * q;
}
}
