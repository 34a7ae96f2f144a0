// SPDX-License-Identifier: BSD-3-Clause
// Random pose pairs for the fuzzers, each with its verdict: either valid
// (it must be morphed) or carrying one planted defect, with the text its
// refusal must contain. A verdict is set by the generator from what it
// planted, never read back from the morph, so a valid mesh that is refused
// and a defect that is let through both count as failures.
#ifndef imorph_RandomPoses_h
#define imorph_RandomPoses_h

#include "SkeletonShapeSpace.h"

#include <cmath>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace imorph
{
namespace fuzz
{
struct MeshCase
{
  Points X0, X1;
  Triangles Cells;
  std::string Hazard; ///< what was done to the mesh, for reports
  std::string Defect; ///< empty: valid; else a text the refusal must contain
  /// The case is what it says only in double precision (in float, its
  /// small triangles far from the origin would collapse).
  bool NeedsDoublePrecision = false;
};

struct SkeletonCase
{
  Points X0, X1;
  std::vector<Bone> Bones;
  int RootPoint = -1;
  std::string Hazard;
  std::string Defect;
};

inline int Uniform(std::mt19937& rng, int lo, int hi)
{
  return std::uniform_int_distribution<int>(lo, hi)(rng);
}

inline double Unit(std::mt19937& rng)
{
  return std::uniform_real_distribution<double>(0.0, 1.0)(rng);
}

/// A morph parameter: often an end, otherwise anywhere in [0, 1].
inline double RandomTime(std::mt19937& rng)
{
  const int kind = Uniform(rng, 0, 5);
  return kind == 0 ? 0.0 : kind == 1 ? 1.0 : Unit(rng);
}

/// A height field over an nx x ny grid, triangulated with random holes (which
/// may split it into pieces), and a target bent, twisted, moved rigidly and
/// perturbed; then at most one hazard, valid or not.
inline MeshCase RandomMesh(std::mt19937& rng)
{
  const int nx = Uniform(rng, 2, 9), ny = Uniform(rng, 2, 9);
  MeshCase c;
  int n = nx * ny;
  c.X0.resize(3, n);
  for (int j = 0; j < ny; ++j)
  {
    for (int i = 0; i < nx; ++i)
    {
      c.X0.col(j * nx + i) = Vec3(i, j, 0.3 * std::sin(i + 2.0 * j) + 0.05 * Unit(rng));
    }
  }
  for (int j = 0; j + 1 < ny; ++j)
  {
    for (int i = 0; i + 1 < nx; ++i)
    {
      if (Unit(rng) < 0.08)
      {
        continue;
      }
      const int a = j * nx + i, b = a + 1, d = a + nx, e = d + 1;
      c.Cells.push_back({ a, b, e });
      c.Cells.push_back({ a, e, d });
    }
  }
  const double bend = 3.0 * (Unit(rng) - 0.5), twist = 4.0 * (Unit(rng) - 0.5);
  const double angle = 6.3 * Unit(rng);
  const Vec3 shift(Unit(rng), Unit(rng), Unit(rng));
  c.X1.resize(3, n);
  for (int v = 0; v < n; ++v)
  {
    const Vec3 p = c.X0.col(v);
    const double a = bend * p.x() / nx, b = twist * p.y() / ny;
    const Vec3 q(std::cos(a) * p.x() - std::sin(a) * p.z(), std::cos(b) * p.y() - std::sin(b) * p.z(),
      std::sin(a) * p.x() + std::cos(a) * p.z() + std::sin(b) * p.y());
    c.X1.col(v) = Vec3(std::cos(angle) * q.x() - std::sin(angle) * q.y(),
                    std::sin(angle) * q.x() + std::cos(angle) * q.y(), q.z()) +
      shift + 0.01 * Vec3(Unit(rng), Unit(rng), Unit(rng));
  }

  const int hazard = Uniform(rng, 0, 23);
  const int m = static_cast<int>(c.Cells.size());
  if (m == 0)
  {
    c.Hazard = "no triangle (every grid cell a hole)";
    return c;
  }
  const int g = Uniform(rng, 0, m - 1);
  const int v = Uniform(rng, 0, n - 1);
  auto collapse = [&](Points& x) { x.col(c.Cells[g][1]) = x.col(c.Cells[g][0]); };
  switch (hazard)
  {
    case 0:
      c.Hazard = "duplicate triangle";
      c.Cells.push_back(c.Cells[g]);
      break;
    case 1:
      c.Hazard = "two points at one place in the source (a degenerate triangle)";
      collapse(c.X0);
      break;
    case 2:
      c.Hazard = "a collapsed triangle in the target";
      collapse(c.X1);
      break;
    case 3:
      c.Hazard = "identical poses";
      c.X1 = c.X0;
      break;
    case 4:
      c.Hazard = "one triangle's orientation flipped";
      std::swap(c.Cells[g][0], c.Cells[g][1]);
      break;
    case 5:
      c.Hazard = "mirrored target";
      c.X1.row(2) *= -1.0;
      break;
    case 6:
      c.Hazard = "non-manifold edge (a third triangle on it)";
      c.Cells.push_back({ c.Cells[g][0], c.Cells[g][1], v == c.Cells[g][0] || v == c.Cells[g][1]
          ? c.Cells[g][2] : v });
      if (c.Cells.back()[2] == c.Cells.back()[0] || c.Cells.back()[2] == c.Cells.back()[1])
      {
        c.Cells.pop_back();
      }
      break;
    case 7:
    {
      c.Hazard = "points on no triangle";
      const int extra = Uniform(rng, 1, 4);
      c.X0.conservativeResize(3, n + extra);
      c.X1.conservativeResize(3, n + extra);
      for (int k = 0; k < extra; ++k)
      {
        c.X0.col(n + k) = Vec3(Unit(rng), Unit(rng), Unit(rng)) * 5.0;
        c.X1.col(n + k) = Vec3(Unit(rng), Unit(rng), Unit(rng)) * 5.0;
      }
      n += extra;
      break;
    }
    case 8:
      c.Hazard = "a single triangle";
      c.Cells.assign(1, c.Cells[g]);
      break;
    case 9:
      c.Hazard = "far from the origin and small";
      c.NeedsDoublePrecision = true;
      c.X0 = (c.X0 * 1e-3).colwise() + Vec3(1e6, -2e6, 3e5);
      c.X1 = (c.X1 * 1e-3).colwise() + Vec3(1e6, -2e6, 3e5);
      break;
    case 10:
      c.Hazard = "flat source";
      c.X0.row(2).setZero();
      break;
    case 11:
      c.Hazard = "index out of range";
      c.Cells[g][2] = n + Uniform(rng, 0, 5);
      c.Defect = "triangle " + std::to_string(g) + " refers to point " + std::to_string(c.Cells[g][2]) + ", outside";
      break;
    case 12:
      c.Hazard = "negative index";
      c.Cells[g][0] = -1 - Uniform(rng, 0, 3);
      c.Defect = "triangle " + std::to_string(g) + " refers to point " + std::to_string(c.Cells[g][0]) + ", outside";
      break;
    case 13:
      c.Hazard = "repeated index in a triangle";
      c.Cells[g][Uniform(rng, 1, 2)] = c.Cells[g][0];
      c.Defect = "triangle " + std::to_string(g) + " repeats a point";
      break;
    case 14:
      c.Hazard = "NaN in the target";
      c.X1.col(v)[Uniform(rng, 0, 2)] = std::nan("");
      c.Defect = "target pose point " + std::to_string(v) + " has a non-finite coordinate";
      break;
    case 15:
      c.Hazard = "infinity in the source";
      c.X0.col(v)[Uniform(rng, 0, 2)] = Uniform(rng, 0, 1) ? INFINITY : -INFINITY;
      c.Defect = "source pose point " + std::to_string(v) + " has a non-finite coordinate";
      break;
    case 16:
    {
      c.Hazard = "target with a different point count";
      const int k = Uniform(rng, 1, 3);
      c.X1.conservativeResize(3, Uniform(rng, 0, 1) ? n + k : n - k);
      if (c.X1.cols() > n)
      {
        c.X1.rightCols(k).setOnes();
      }
      c.Defect = " " + std::to_string(n) + " points but the target pose has " + std::to_string(c.X1.cols()) + ";";
      break;
    }
    case 17:
      c.Hazard = "a triangle with collinear points in the source";
      c.X0.col(c.Cells[g][1]) = 0.5 * (c.X0.col(c.Cells[g][0]) + c.X0.col(c.Cells[g][2]));
      break;
    case 18:
    {
      // A sliver: the height 1e-5 of the base, still a triangle with a normal.
      c.Hazard = "a sliver triangle in the source";
      const Vec3 a = c.X0.col(c.Cells[g][0]), b = c.X0.col(c.Cells[g][2]);
      const Vec3 up = (b - a).cross(Vec3(0.3, -0.5, 0.8)).normalized();
      c.X0.col(c.Cells[g][1]) = 0.5 * (a + b) + 1e-5 * (b - a).norm() * up;
      break;
    }
    default:
      c.Hazard = "none";
      break;
  }
  return c;
}

/// A random forest of bones, maybe with a zero-length bone, a chosen root,
/// or one planted defect.
inline SkeletonCase RandomSkeleton(std::mt19937& rng)
{
  SkeletonCase c;
  const int n = Uniform(rng, 2, 12);
  c.X0.resize(3, n);
  c.X1.resize(3, n);
  for (int v = 0; v < n; ++v)
  {
    c.X0.col(v) = Vec3(Unit(rng), Unit(rng), Unit(rng)) * 2.0 - Vec3::Ones();
    c.X1.col(v) = Vec3(Unit(rng), Unit(rng), Unit(rng)) * 2.0 - Vec3::Ones();
  }
  for (int v = 1; v < n; ++v)
  {
    if (Uniform(rng, 0, 9) != 0) // sometimes a joint starts a new tree
    {
      c.Bones.push_back({ Uniform(rng, 0, v - 1), v });
    }
  }
  if (c.Bones.empty())
  {
    c.Bones.push_back({ 0, 1 });
  }
  const int nb = static_cast<int>(c.Bones.size());
  const int b = Uniform(rng, 0, nb - 1);
  switch (Uniform(rng, 0, 9))
  {
    case 0:
      c.Hazard = "zero-length bone in the target";
      c.X1.col(c.Bones[b][1]) = c.X1.col(c.Bones[b][0]);
      break;
    case 1:
      c.Hazard = "root on a joint of a bone";
      c.RootPoint = c.Bones[b][Uniform(rng, 0, 1)];
      break;
    case 2:
      c.Hazard = "root out of range";
      c.RootPoint = n + Uniform(rng, 0, 3);
      c.Defect = "RootPoint " + std::to_string(c.RootPoint) + " is outside";
      break;
    case 3:
    {
      c.Hazard = "a bone from a joint to itself";
      const int j = Uniform(rng, 0, n - 1);
      c.Bones.push_back({ j, j });
      c.Defect = "bone " + std::to_string(nb) + " joins joint " + std::to_string(j) + " to itself";
      break;
    }
    case 4:
    {
      c.Hazard = "a bone closing a cycle";
      // Two joints of one tree: a bone's ends and the parent of its start, if any.
      const Bone bone = c.Bones[b];
      c.Bones.push_back({ bone[1], bone[0] });
      c.Defect = "bone " + std::to_string(nb) + " (joints " + std::to_string(bone[1]) + ", " +
        std::to_string(bone[0]) + ") closes a cycle";
      break;
    }
    case 5:
    {
      c.Hazard = "bone index out of range";
      c.Bones[b][Uniform(rng, 0, 1)] = Uniform(rng, 0, 1) ? n + Uniform(rng, 0, 3) : -1;
      c.Defect = "bone " + std::to_string(b) + " refers to a joint outside 0.." + std::to_string(n - 1);
      c.Bones.resize(b + 1); // so that no earlier defect than this one can exist
      break;
    }
    case 6:
    {
      c.Hazard = "NaN joint in the target";
      const int v = Uniform(rng, 0, n - 1);
      c.X1.col(v)[1] = std::nan("");
      c.Defect = "target skeleton joint " + std::to_string(v) + " has a non-finite coordinate";
      break;
    }
    default:
      c.Hazard = "none";
      break;
  }
  return c;
}
}
}

#endif
