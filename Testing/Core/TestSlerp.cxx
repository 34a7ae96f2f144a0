// SPDX-License-Identifier: BSD-3-Clause
// SLERP of unit vectors: endpoints, constant speed, and no NaN at angle 0,
// near pi and at exactly pi (where it turns about the given axis).
#include "Slerp.h"
#include "TestHelpers.h"

#include <Eigen/Geometry>

using namespace imorph;

int main()
{
  const Vec3 a = Vec3(1, 2, 3).normalized();
  const Vec3 b = Vec3(-2, 0.5, 1).normalized();
  const double w = std::acos(a.dot(b));
  for (int k = 0; k <= 10; ++k)
  {
    const double t = k / 10.0;
    const Vec3 s = Slerp(a, b, t, Vec3::UnitZ());
    test::CheckAtMost(std::abs(s.norm() - 1.0), 1e-14, "unit length at t = " + test::Num(t));
    test::CheckAtMost(std::abs(std::acos(std::min(1.0, s.dot(a))) - t * w), 1e-9,
      "angle from a grows linearly at t = " + test::Num(t));
  }
  test::CheckAtMost((Slerp(a, b, 1.0, Vec3::UnitZ()) - b).norm(), 1e-14, "slerp(a, b, 1) = b");
  test::CheckAtMost((Slerp(a, a, 0.3, Vec3::UnitZ()) - a).norm(), 1e-15, "slerp(a, a, t) = a");

  // Exactly antipodal: turn about the hint axis, half-way is perpendicular to both.
  const Vec3 axis = Vec3::UnitZ();
  const Vec3 half = Slerp(Vec3::UnitX(), -Vec3::UnitX(), 0.5, axis);
  test::Check(half.allFinite(), "antipodal: finite");
  test::CheckAtMost((half - Vec3::UnitY()).norm(), 1e-12, "antipodal: half-way is z x a");
  test::CheckAtMost((Slerp(Vec3::UnitX(), -Vec3::UnitX(), 1.0, axis) + Vec3::UnitX()).norm(), 1e-12,
    "antipodal: ends at b");

  // Nearly antipodal (1e-10 short of pi): finite, unit, on the short arc, continuous.
  const Vec3 c = Eigen::AngleAxisd(M_PI - 1e-10, Vec3::UnitZ()) * Vec3::UnitX();
  Vec3 previous = Vec3::UnitX();
  for (int k = 1; k <= 100; ++k)
  {
    const Vec3 s = Slerp(Vec3::UnitX(), c, k / 100.0, Vec3::UnitY());
    test::Check(s.allFinite(), "near pi: finite");
    test::CheckAtMost(std::abs(s.norm() - 1.0), 1e-12, "near pi: unit");
    test::CheckAtMost((s - previous).norm(), 1.01 * M_PI / 100, "near pi: continuous step");
    previous = s;
  }
  test::CheckAtMost((previous - c).norm(), 1e-9, "near pi: ends at b");
  return test::Finish("TestSlerp");
}
