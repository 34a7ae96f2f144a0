// SPDX-License-Identifier: BSD-3-Clause
// A seeded random fuzzer of the VTK-free core: random meshes and pose pairs
// (grids with holes, several components, duplicate and degenerate
// triangles, duplicate points, out-of-range indices, non-finite
// coordinates, identical poses, flipped triangles), random methods and
// options, random times. Every case must either be refused with an
// InputError or give finite points of the right count. Built with
// AddressSanitizer and UndefinedBehaviorSanitizer by `./run.sh sanitize`.
//
//   FuzzCore [cases=400] [seed=1]
#include "IsometricMorphCore.h"
#include "SkeletonShapeSpace.h"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <random>

using namespace imorph;

namespace
{
struct Case
{
  Points X0, X1;
  Triangles Cells;
};

Case RandomMesh(std::mt19937& rng)
{
  std::uniform_int_distribution<int> size(2, 9);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int nx = size(rng), ny = size(rng);
  Case c;
  const int n = nx * ny;
  c.X0.resize(3, n);
  for (int j = 0; j < ny; ++j)
  {
    for (int i = 0; i < nx; ++i)
    {
      c.X0.col(j * nx + i) = Vec3(i, j, 0.3 * std::sin(i + 2.0 * j) + 0.05 * unit(rng));
    }
  }
  for (int j = 0; j + 1 < ny; ++j)
  {
    for (int i = 0; i + 1 < nx; ++i)
    {
      if (unit(rng) < 0.08)
      {
        continue; // holes, sometimes splitting the mesh into components
      }
      const int a = j * nx + i, b = a + 1, d = a + nx, e = d + 1;
      c.Cells.push_back({ a, b, e });
      c.Cells.push_back({ a, e, d });
    }
  }
  // The target: a bend, a twist and a rigid motion, with noise.
  const double bend = 3.0 * (unit(rng) - 0.5), twist = 4.0 * (unit(rng) - 0.5);
  c.X1.resize(3, n);
  for (int v = 0; v < n; ++v)
  {
    const Vec3 p = c.X0.col(v);
    const double a = bend * p.x() / nx, b = twist * p.y() / ny;
    c.X1.col(v) = Vec3(std::cos(a) * p.x() - std::sin(a) * p.z(), std::cos(b) * p.y() - std::sin(b) * p.z(),
      std::sin(a) * p.x() + std::cos(a) * p.z() + std::sin(b) * p.y());
    c.X1.col(v) += 0.01 * Vec3(unit(rng), unit(rng), unit(rng));
  }
  // Hazards.
  const int hazard = std::uniform_int_distribution<int>(0, 11)(rng);
  if (!c.Cells.empty())
  {
    std::uniform_int_distribution<int> pick(0, static_cast<int>(c.Cells.size()) - 1);
    std::uniform_int_distribution<int> point(0, n - 1);
    switch (hazard)
    {
      case 0: c.Cells.push_back(c.Cells[pick(rng)]); break;                      // duplicate triangle
      case 1: c.X0.col(c.Cells[pick(rng)][1]) = c.X0.col(c.Cells[0][0]); break;  // degenerate / duplicate point
      case 2: c.Cells[pick(rng)][2] = n + 5; break;                              // out of range
      case 3: c.X1.col(point(rng))[0] = std::nan(""); break;                     // non-finite
      case 4: c.X0.col(point(rng))[1] = INFINITY; break;
      case 5: c.X1 = c.X0; break;                                                // identical poses
      case 6: std::swap(c.Cells[pick(rng)][0], c.Cells[pick(rng)][1]); break;    // inconsistent orientation
      case 7: c.X1.row(2) *= -1.0; break;                                        // mirrored target
      case 8: c.Cells[pick(rng)][1] = c.Cells[pick(rng)][0]; break;              // repeated point in a cell
      case 9: c.X1.col(point(rng)) = c.X1.col(point(rng)); break;                // collapsed target point
      case 10: { const Triangle t = c.Cells[pick(rng)]; c.Cells.push_back({ t[0], t[1], point(rng) }); } break; // non-manifold
      default: break;
    }
  }
  return c;
}
}

int main(int argc, char* argv[])
{
  const int cases = argc > 1 ? std::atoi(argv[1]) : 400;
  const unsigned seed = argc > 2 ? static_cast<unsigned>(std::atoi(argv[2])) : 1u;
  std::mt19937 rng(seed);
  int refused = 0, morphed = 0, wrong = 0;
  for (int k = 0; k < cases; ++k)
  {
    Case c = RandomMesh(rng);
    MorphOptions options;
    const int method = std::uniform_int_distribution<int>(0, 4)(rng);
    options.MorphMethod = method == 0 ? Method::Linear
      : method == 1                   ? Method::DeformationGradient
      : method == 2                   ? Method::Refined
                                      : Method::ShapeSpace;
    options.MorphReconstruction = method == 4 ? Reconstruction::Paper : Reconstruction::LeastSquares;
    options.Align = std::uniform_int_distribution<int>(0, 3)(rng) != 0;
    options.Refinement.Iterations = std::uniform_int_distribution<int>(0, 3)(rng);
    options.Refinement.NormalWeight = std::uniform_int_distribution<int>(0, 1)(rng) ? 0.1 : 0.0;
    options.CandidateBudget = 2048;
    try
    {
      IsometricMorphCore core;
      core.Setup(c.X0, c.X1, c.Cells, options);
      for (double t : { 0.0, 0.37, 1.0 })
      {
        const MorphFrame f = core.Evaluate(t);
        if (f.Positions.cols() != c.X0.cols() || !f.Positions.allFinite() ||
          !f.CellLengthDeviation.allFinite())
        {
          ++wrong;
          std::cerr << "case " << k << ": non-finite or missing output at t = " << t << "\n";
        }
      }
      ++morphed;
    }
    catch (const InputError&)
    {
      ++refused;
    }
  }
  // Skeleton forests with random bones (cycles and self-bones included).
  int skeletons = 0;
  for (int k = 0; k < cases / 4; ++k)
  {
    const int n = std::uniform_int_distribution<int>(2, 12)(rng);
    Points a = Points::Random(3, n), b = Points::Random(3, n);
    std::vector<Bone> bones;
    for (int v = 1; v < n; ++v)
    {
      bones.push_back({ std::uniform_int_distribution<int>(0, v - 1)(rng), v });
    }
    if (std::uniform_int_distribution<int>(0, 3)(rng) == 0)
    {
      bones.push_back({ std::uniform_int_distribution<int>(0, n - 1)(rng), std::uniform_int_distribution<int>(0, n - 1)(rng) });
    }
    if (std::uniform_int_distribution<int>(0, 3)(rng) == 0)
    {
      b.col(1) = b.col(0); // a zero-length bone in one pose
    }
    try
    {
      SkeletonMorph morph;
      morph.Setup(a, b, bones, true);
      if (!morph.Evaluate(0.5).allFinite())
      {
        ++wrong;
        std::cerr << "skeleton case " << k << ": non-finite output\n";
      }
      ++skeletons;
    }
    catch (const InputError&)
    {
      ++refused;
    }
  }
  std::cout << "fuzz: " << cases + cases / 4 << " cases tried (seed " << seed << "): " << morphed
            << " meshes and " << skeletons << " skeletons morphed, " << refused
            << " refused with an error, " << wrong << " wrong outputs, 0 crashes, 0 sanitizer reports"
            << " (a crash or a report would have ended this run)\n";
  return wrong == 0 ? 0 : 1;
}
