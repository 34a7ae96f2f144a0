// SPDX-License-Identifier: BSD-3-Clause
// Spherical linear interpolation of unit vectors, the shape space's rule for
// the root edge direction, triangle normals and bone directions. Unit vectors
// avoid the poles of the paper's spherical coordinates.
#ifndef imorph_Slerp_h
#define imorph_Slerp_h

#include "MeshTypes.h"

#include <cmath>

namespace imorph
{
/// slerp(a, b, t) for unit a, b. Near angle 0 it lerps and normalises; at
/// (or within round-off of) angle pi, where the great circle is undefined,
/// it turns a about axisHint (any vector not parallel to a), so the result
/// never contains NaN and is continuous in t.
Vec3 Slerp(const Vec3& a, const Vec3& b, double t, const Vec3& axisHint);

/// What Slerp(a, b, t, axisHint) computes before it looks at t: the angle
/// from a to b and the unit direction q perpendicular to a toward b. A shape
/// space samples the same arcs at every frame, so it keeps these and pays one
/// sine and cosine per direction and frame (no atan2, no normalisation).
struct SlerpArc
{
  Vec3 Perpendicular = Vec3::Zero();
  double Angle = 0.0;
};
SlerpArc ArcOf(const Vec3& a, const Vec3& b, const Vec3& axisHint);

/// Slerp(a, b, t, axisHint), bit for bit, given arc = ArcOf(a, b, axisHint).
inline Vec3 SlerpAlong(const Vec3& a, const Vec3& b, const SlerpArc& arc, double t);

/// The unit vector of v, or fallback when v is (nearly) zero.
inline Vec3 UnitOr(const Vec3& v, const Vec3& fallback)
{
  const double n = v.norm();
  return n > 1e-300 ? Vec3(v / n) : fallback;
}

/// A unit vector perpendicular to a (a need not be unit).
Vec3 AnyPerpendicular(const Vec3& a);

/// v normalised, or AnyPerpendicular(a) when v vanishes. Unlike
/// UnitOr(v, AnyPerpendicular(a)) it computes the perpendicular only when
/// needed: it is called per triangle and per frame, and v almost never vanishes.
inline Vec3 UnitOrPerpendicular(const Vec3& v, const Vec3& a)
{
  const double n = v.norm();
  return n > 1e-300 ? Vec3(v / n) : AnyPerpendicular(a);
}

inline Vec3 SlerpAlong(const Vec3& a, const Vec3& b, const SlerpArc& arc, double t)
{
  if (arc.Angle < 1e-7)
  {
    return UnitOr((1.0 - t) * a + t * b, a);
  }
  // cos/sin form of SLERP: equal to sin((1-t)w)/sin w a + sin(tw)/sin w b,
  // but without dividing by sin w, which vanishes near pi.
  return std::cos(t * arc.Angle) * a + std::sin(t * arc.Angle) * arc.Perpendicular;
}
}

#endif
