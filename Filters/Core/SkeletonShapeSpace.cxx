// SPDX-License-Identifier: BSD-3-Clause
#include "SkeletonShapeSpace.h"

#include "MeshTopology.h"
#include "Slerp.h"

#include <numeric>

namespace imorph
{

void CheckSkeleton(const Points& source, const Points& target, const std::vector<Bone>& bones, long long rootPoint)
{
  const int n = static_cast<int>(source.cols());
  if (target.cols() != source.cols())
  {
    throw InputError("the source skeleton has " + std::to_string(source.cols()) +
      " joints but the target has " + std::to_string(target.cols()));
  }
  for (int i = 0; i < n; ++i)
  {
    if (!source.col(i).allFinite() || !target.col(i).allFinite())
    {
      throw InputError(std::string(source.col(i).allFinite() ? "target" : "source") +
        " skeleton joint " + std::to_string(i) + " has a non-finite coordinate");
    }
  }
  // A forest: every bone must join two trees so far apart.
  DisjointSets trees(n);
  std::vector<bool> onBone(n, false);
  for (size_t b = 0; b < bones.size(); ++b)
  {
    const int i = bones[b][0], j = bones[b][1];
    if (i < 0 || j < 0 || i >= n || j >= n)
    {
      throw InputError("bone " + std::to_string(b) + " refers to a joint outside 0.." + std::to_string(n - 1));
    }
    if (i == j)
    {
      throw InputError("bone " + std::to_string(b) + " joins joint " + std::to_string(i) + " to itself");
    }
    if (!trees.Union(i, j))
    {
      throw InputError("bone " + std::to_string(b) + " (joints " + std::to_string(i) + ", " +
        std::to_string(j) + ") closes a cycle: a skeleton must be a tree or a forest");
    }
    onBone[i] = onBone[j] = true;
  }
  if (rootPoint >= n)
  {
    throw InputError("RootPoint " + std::to_string(rootPoint) + " is outside the skeleton's joints 0.." +
      std::to_string(n - 1) + "; give a joint id, or -1 to root each tree at its lowest joint");
  }
  if (rootPoint >= 0 && !onBone[static_cast<size_t>(rootPoint)])
  {
    throw InputError("RootPoint " + std::to_string(rootPoint) +
      " is a joint on no bone; give a joint of a bone, or -1 to root each tree at its lowest joint");
  }
}

void SkeletonMorph::Setup(const Points& source, const Points& target, const std::vector<Bone>& bones,
  bool align, long long rootPoint)
{
  CheckSkeleton(source, target, bones, rootPoint);
  const int n = static_cast<int>(source.cols());
  const int root = static_cast<int>(rootPoint); // below n: checked
  std::vector<std::vector<std::pair<int, int>>> adjacent(n);
  for (size_t b = 0; b < bones.size(); ++b)
  {
    adjacent[bones[b][0]].emplace_back(bones[b][1], static_cast<int>(b));
    adjacent[bones[b][1]].emplace_back(bones[b][0], static_cast<int>(b));
  }

  this->X0 = source;
  this->X1 = align ? AlignRigidly(target, source).Apply(target) : target;

  // Roots: the requested joint for its tree, the lowest joint elsewhere.
  this->RootJoints.clear();
  this->Order.clear();
  std::vector<bool> seen(n, false);
  std::vector<int> candidates;
  if (rootPoint >= 0)
  {
    candidates.push_back(root);
  }
  for (int v = 0; v < n; ++v)
  {
    candidates.push_back(v);
  }
  std::vector<int> stack;
  for (int r : candidates)
  {
    if (seen[r] || adjacent[r].empty())
    {
      continue;
    }
    this->RootJoints.push_back(r);
    seen[r] = true;
    stack.assign(1, r);
    while (!stack.empty())
    {
      const int v = stack.back();
      stack.pop_back();
      for (auto it = adjacent[v].rbegin(); it != adjacent[v].rend(); ++it)
      {
        if (!seen[it->first])
        {
          seen[it->first] = true;
          this->Order.push_back({ v, it->first, it->second });
          stack.push_back(it->first);
        }
      }
    }
  }

  // Encoding. A zero-length bone has no direction of its own: it borrows the
  // other pose's, else its parent bone's, else +z, so SLERP stays defined.
  const size_t m = this->Order.size();
  this->L0.resize(m);
  this->L1.resize(m);
  this->D0.resize(3, m);
  this->D1.resize(3, m);
  this->Axes.resize(3, m);
  this->BoneL0.setZero(bones.size());
  this->BoneL1.setZero(bones.size());
  std::vector<int> linkOfChild(n, -1);
  for (size_t k = 0; k < m; ++k)
  {
    const Link& link = this->Order[k];
    const Vec3 e0 = this->X0.col(link.Child) - this->X0.col(link.Parent);
    const Vec3 e1 = this->X1.col(link.Child) - this->X1.col(link.Parent);
    this->L0[k] = e0.norm();
    this->L1[k] = e1.norm();
    this->BoneL0[link.Bone] = this->L0[k];
    this->BoneL1[link.Bone] = this->L1[k];
    const int up = linkOfChild[link.Parent];
    const Vec3 inherited0 = up >= 0 ? Vec3(this->D0.col(up)) : Vec3::UnitZ();
    const Vec3 inherited1 = up >= 0 ? Vec3(this->D1.col(up)) : Vec3::UnitZ();
    const Vec3 d0 = UnitOr(e0, UnitOr(e1, inherited0));
    const Vec3 d1 = UnitOr(e1, UnitOr(e0, inherited1));
    this->D0.col(k) = d0;
    this->D1.col(k) = d1;
    // For a bone reversed exactly, turn about an axis across its parent bone.
    const Vec3 across = up >= 0 ? Vec3(this->D0.col(up).cross(d0)) : Vec3::Zero();
    this->Axes.col(k) = across.norm() > 1e-9 ? across : AnyPerpendicular(d0);
    linkOfChild[link.Child] = static_cast<int>(k);
  }
}

double SkeletonMorph::InterpolatedLength(int b, double t) const
{
  return imorph::InterpolatedLength(this->BoneL0[b], this->BoneL1[b], t);
}

Points SkeletonMorph::Evaluate(double t) const
{
  Points x = (1.0 - t) * this->X0 + t * this->X1;
  // Roots already sit on their linear path; children follow depth first.
  for (size_t k = 0; k < this->Order.size(); ++k)
  {
    const Link& link = this->Order[k];
    const double l = imorph::InterpolatedLength(this->L0[k], this->L1[k], t);
    x.col(link.Child) = x.col(link.Parent) + l * Slerp(this->D0.col(k), this->D1.col(k), t, this->Axes.col(k));
  }
  return x;
}
}
