// SPDX-License-Identifier: BSD-3-Clause
// Continuity in the poses (Metrics/Continuity.h): noise of k mean edge
// lengths on the target, the worst ratio of output change to noise over
// seeds 1 to 5, and the largest move of one point.
//
// 1. The deformation gradient's seam, on a strip twisted by a full turn: its
//    middle turns by pi and its two ends by almost nothing, so which way
//    round pi each triangle's rotation goes cannot agree along the whole
//    strip, and the choices meet along a seam. The seam must stay where it
//    is under noise: the decisions follow the connectivity from a fixed
//    triangle, never from one that noise picks (such as the least-rotated
//    triangle, which here is at either end).
// 2. The default (Refined) on the bundled horse and elephant: a ratio of at
//    most 0.8 at k = 0.001 and 0.01, and no point moving more than 0.2 mean
//    edge lengths at k = 0.01.
// 3. The measure for each method on every bundled pair, printed.
#include "Continuity.h"
#include "TestHelpers.h"

#include <cstdio>

using namespace imorph;

namespace
{
struct Strip
{
  Points Source, Target;
  Triangles Cells;
};

// A strip along x, `columns` squares long, each split in two; the target
// turned about the x axis by `turns` full turns from one end to the other.
Strip TwistedStrip(int columns, double turns)
{
  Strip s;
  s.Source.resize(3, 2 * (columns + 1));
  s.Target.resize(3, 2 * (columns + 1));
  for (int i = 0; i <= columns; ++i)
  {
    const double phi = 2.0 * M_PI * turns * i / columns;
    for (int j = 0; j < 2; ++j)
    {
      const double y = j - 0.5;
      s.Source.col(2 * i + j) = Vec3(i, y, 0.0);
      s.Target.col(2 * i + j) = Vec3(i, y * std::cos(phi), y * std::sin(phi));
    }
  }
  for (int i = 0; i < columns; ++i)
  {
    s.Cells.push_back({ 2 * i, 2 * i + 2, 2 * i + 1 });
    s.Cells.push_back({ 2 * i + 1, 2 * i + 2, 2 * i + 3 });
  }
  return s;
}

MorphOptions With(Method method)
{
  MorphOptions options;
  options.MorphMethod = method;
  return options;
}

struct Pair
{
  const char* Name;
  const char* Source;
  const char* Target;
  bool Asserted; // the default's bounds are asserted on this pair
};

struct Variant
{
  const char* Name;
  MorphOptions Options;
};
}

int main()
{
  // 1. The twisted strip. With the seam in place the frame moves smoothly
  // with the noise, no point by more than 0.05 of an edge; a seam that moves
  // to the strip's other side moves points by most of an edge (ratio 53 to
  // 236). The ratio stays above the 0.8 of real meshes: the strip is all
  // seam band. (The refined morph of a strip, whose dual graph is a tree,
  // starts from the shape space instead.)
  const Strip strip = TwistedStrip(60, 1.0);
  const ContinuityMeasure twisted =
    MeasureContinuity(strip.Source, strip.Target, strip.Cells, With(Method::DeformationGradient), 1e-3, 5);
  std::printf("twisted strip, DeformationGradient: ratio %.4g, largest point move %.4g mean edge lengths (k = 0.001)\n",
    twisted.Ratio, twisted.MaxPointChange);
  test::CheckAtMost(twisted.Ratio, 3.0, "twisted strip, DeformationGradient, k = 0.001: output change / noise");
  test::CheckAtMost(twisted.MaxPointChange, 0.05, "twisted strip, DeformationGradient, k = 0.001: largest point move");

  // 2 and 3. The bundled pairs.
  const Pair pairs[] = {
    { "horse", "horse-gallop-0001.ply", "horse-gallop-0020.ply", true },
    { "elephant", "elephant-pose-reference.ply", "elephant-pose-2.ply", true },
    { "hand", "hand-0.ply", "hand-20.ply", false },
    { "cactus", "cactus-0.ply", "cactus-18.ply", false },
    { "camel", "camel-01.ply", "camel-02.ply", false },
  };
  MorphOptions uniformTree = With(Method::ShapeSpace);
  uniformTree.ArcWeighting = DualTree::ArcWeights::Uniform;
  const Variant variants[] = { { "Refined (default)", With(Method::Refined) },
    { "DeformationGradient", With(Method::DeformationGradient) }, { "LeastSquares", With(Method::ShapeSpace) },
    { "LeastSquares, uniform tree", uniformTree }, { "Linear", With(Method::Linear) } };
  std::printf("\n| pair | method | k = 0.001 | k = 0.01 | k = 0.05 |\n|---|---|---|---|---|\n");
  for (const Pair& p : pairs)
  {
    const PlyMesh a = ReadPly(test::DataFile(p.Source)), b = ReadPly(test::DataFile(p.Target));
    for (const Variant& v : variants)
    {
      std::printf("| %s | %s |", p.Name, v.Name);
      for (double k : { 0.001, 0.01, 0.05 })
      {
        const ContinuityMeasure m = MeasureContinuity(a.X, b.X, a.Cells, v.Options, k, 5);
        std::printf(" %.3g (%.3g) |", m.Ratio, m.MaxPointChange);
        const bool asserted = p.Asserted && v.Options.MorphMethod == Method::Refined && k < 0.05;
        const std::string what = std::string(p.Name) + ", the default, k = " + test::Num(k);
        if (asserted)
        {
          test::CheckAtMost(m.Ratio, 0.8, what + ": output change / noise");
        }
        if (asserted && k == 0.01)
        {
          test::CheckAtMost(m.MaxPointChange, 0.2, what + ": largest point move in mean edge lengths");
        }
      }
      std::printf("\n");
      std::fflush(stdout);
    }
  }
  std::printf("(worst of seeds 1 to 5: output change / noise, and in brackets the largest point move in mean edge lengths)\n");
  return test::Finish("TestContinuity");
}
