// SPDX-License-Identifier: BSD-3-Clause
// Skeleton shape space on cases with known answers: a chain turning about a
// joint moves on circular arcs; bones that change length, zero-length bones
// and a bone turning by exactly pi stay exact and finite; a cycle, a bone
// to itself and mismatched joint counts are refused with their reasons.
#include "SkeletonShapeSpace.h"
#include "TestHelpers.h"

#include <Eigen/Geometry>

using namespace imorph;

namespace
{
std::string ErrorOf(const Points& a, const Points& b, const std::vector<Bone>& bones)
{
  try
  {
    SkeletonMorph morph;
    morph.Setup(a, b, bones, false);
  }
  catch (const InputError& e)
  {
    return e.what();
  }
  return "";
}
}

int main()
{
  // A chain of 6 joints along x; joints 2..5 turn by 120 degrees about joint 2.
  const int n = 6;
  Points x0(3, n), x1(3, n);
  std::vector<Bone> bones;
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(2.0 * M_PI / 3.0, Vec3::UnitZ()).toRotationMatrix();
  for (int i = 0; i < n; ++i)
  {
    x0.col(i) = Vec3(i, 0, 0);
    x1.col(i) = i <= 2 ? Vec3(i, 0, 0) : Vec3(Vec3(2, 0, 0) + turn * Vec3(i - 2, 0, 0));
    if (i > 0)
    {
      bones.push_back({ i - 1, i });
    }
  }
  SkeletonMorph morph;
  morph.Setup(x0, x1, bones, false);
  test::Check(morph.Roots().size() == 1 && morph.Roots()[0] == 0, "the chain is rooted at joint 0");
  for (int k = 0; k <= 20; ++k)
  {
    const double t = k / 20.0;
    const Points x = morph.Evaluate(t);
    for (int i = 3; i < n; ++i)
    {
      // On its circle about the pivot, at the angle t * 120 degrees.
      const Vec3 r = x.col(i) - x.col(2);
      test::CheckAtMost(std::abs(r.norm() - (i - 2)), 1e-12,
        "joint " + std::to_string(i) + " keeps its distance to the pivot at t = " + test::Num(t));
      const double angle = std::atan2(r.y(), r.x());
      test::CheckAtMost(std::abs(angle - t * 2.0 * M_PI / 3.0), 1e-12,
        "joint " + std::to_string(i) + " turns at constant speed, t = " + test::Num(t));
      test::CheckAtMost(std::abs(r.z()), 1e-15, "the arc stays in its plane");
    }
    for (int i = 0; i <= 2; ++i)
    {
      test::CheckAtMost((x.col(i) - x0.col(i)).norm(), 1e-15, "joints before the pivot stay");
    }
  }

  // Rooted at the chain's far end instead: same arcs, measured from the moving side.
  SkeletonMorph reversed;
  reversed.Setup(x0, x1, bones, false, 5);
  test::Check(reversed.Roots()[0] == 5, "RootPoint = 5 roots the chain at joint 5");
  for (int k = 0; k <= 10; ++k)
  {
    const Points x = reversed.Evaluate(k / 10.0);
    for (size_t b = 0; b < bones.size(); ++b)
    {
      test::CheckAtMost(std::abs((x.col(bones[b][1]) - x.col(bones[b][0])).norm() - 1.0), 1e-12,
        "reversed root: bone lengths stay 1");
    }
  }

  // Lengths that change, a zero-length bone (an end site), a bone reversed by pi.
  Points y0(3, 5), y1(3, 5);
  y0 << 0, 1, 2, 2, 3, /**/ 0, 0, 0, 0, 0, /**/ 0, 0, 0, 0, 0;
  y1 << 0, 2, 3, 3, 2, /**/ 0, 0, 0, 0, 0, /**/ 0, 0, 0, 0, 0;
  // Bones: 0-1 grows 1 -> 2; 1-2 stays; 2-3 has zero length; 3-4 turns by pi.
  const std::vector<Bone> chain = { { 0, 1 }, { 1, 2 }, { 2, 3 }, { 3, 4 } };
  SkeletonMorph odd;
  odd.Setup(y0, y1, chain, false);
  for (int k = 0; k <= 10; ++k)
  {
    const double t = k / 10.0;
    const Points x = odd.Evaluate(t);
    test::Check(x.allFinite(), "odd bones: finite at t = " + test::Num(t));
    for (size_t b = 0; b < chain.size(); ++b)
    {
      const double l = (x.col(chain[b][1]) - x.col(chain[b][0])).norm();
      test::CheckAtMost(std::abs(l - odd.InterpolatedLength(static_cast<int>(b), t)), 1e-12,
        "bone " + std::to_string(b) + " has its interpolated length at t = " + test::Num(t));
    }
  }
  test::CheckAtMost((odd.Evaluate(1.0) - y1).norm(), 1e-12, "odd bones: S(1) = S1");
  // Extrapolated: bone 0 continues its line 1 -> 2 until it would shrink
  // below a thousandth of its shorter length; the others keep theirs.
  const std::vector<std::pair<double, std::array<double, 4>>> past = { { -0.5, { 0.5, 1, 0, 1 } },
    { 1.5, { 2.5, 1, 0, 1 } }, { 3.0, { 4.0, 1, 0, 1 } }, { -2.0, { 0.001, 1, 0, 1 } } };
  for (const auto& [t, lengths] : past)
  {
    const Points x = odd.Evaluate(t);
    for (size_t b = 0; b < chain.size(); ++b)
    {
      const double l = (x.col(chain[b][1]) - x.col(chain[b][0])).norm();
      test::CheckAtMost(std::abs(l - lengths[b]), 1e-12,
        "bone " + std::to_string(b) + " has its extrapolated length at t = " + test::Num(t));
    }
  }

  // Refusals.
  Points tri(3, 3);
  tri << 0, 1, 0, 0, 0, 1, 0, 0, 0;
  const std::string cycle = ErrorOf(tri, tri, { { 0, 1 }, { 1, 2 }, { 2, 0 } });
  test::Check(cycle.find("bone 2 (joints 2, 0) closes a cycle") != std::string::npos, "cycle refused: " + cycle);
  const std::string self = ErrorOf(tri, tri, { { 1, 1 } });
  test::Check(self.find("joins joint 1 to itself") != std::string::npos, "self bone refused: " + self);
  const std::string count = ErrorOf(tri, Points(3, 4), { { 0, 1 } });
  test::Check(count.find("3 joints but the target has 4") != std::string::npos, "counts refused: " + count);
  return test::Finish("TestSkeletonSynthetic");
}
