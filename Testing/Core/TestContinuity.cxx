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
// 2. A sliver on a bent sheet: noise across its short altitude turns its
//    own deformation gradient by up to a half turn, and the classical
//    per-triangle rotation with it; rotations pooled with the neighbours'
//    keep the morph continuous.
// 3. At k = 0.001 and 0.01, the default (Refined) on the bundled horse and
//    elephant: a ratio of at most 0.8; DeformationGradient on every bundled
//    pair: at most 0.6 (pooled rotations give at most 0.53, per-triangle
//    ones up to 0.78); and for both no point moving more than 0.2 mean edge
//    lengths at k = 0.01. ShapeSpace along the stable tree on every bundled
//    pair at k = 0.001: at most 0.75 (measured 0.50 to 0.71; the paper's
//    tree gives 8 to 165, a breadth-first tree of the whole mesh 0.5 to 10),
//    and its largest point move at most 0.1 mean edge lengths (0.084 on the
//    elephant: a local jump at a sliver, whose normal's SLERP swings); with
//    the noise on the source instead at most 1.1 (measured 0.50 to 1.03).
//    At k = 0.05 the change is split into its parts odd and even in the
//    noise (ContinuitySplit): for the default and DeformationGradient on
//    every bundled pair the odd part, first order, at most 0.65 (measured
//    0.50 to 0.60), though the default's ratio reaches 1.25 on the
//    elephant: the rest is the even part, the response to the growth the
//    noise gives the target's lengths. A failed frame fails it (infinite).
//    The paper's tree, which jumps, has an odd part above 2 on the horse and
//    the elephant; the linear blend exactly 0.5 and no even part.
// 4. The measure for each method on every bundled pair, printed.
#include "Continuity.h"
#include "DeformationGradient.h"
#include "TestHelpers.h"

#include <cmath>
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

// A flat n x n grid of unit squares, each split along a diagonal, with the
// middle point moved to within `gap` of the midpoint of an edge of its
// ring, which makes the triangle on that edge a sliver; the target rolls
// the sheet onto a cylinder of radius 3 about the y axis.
Strip BentSheetWithSliver(int n, double gap)
{
  Strip s;
  s.Source.resize(3, n * n);
  s.Target.resize(3, n * n);
  const int middle = n / 2;
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      s.Source.col(j * n + i) = Vec3(i, j, 0.0);
    }
  }
  s.Source.col(middle * n + middle) = Vec3(middle + 0.5 - gap, middle - 0.5 + gap, 0.0);
  const double radius = 3.0;
  for (int v = 0; v < n * n; ++v)
  {
    const double x = s.Source(0, v);
    s.Target.col(v) = Vec3(radius * std::sin(x / radius), s.Source(1, v), radius * (1.0 - std::cos(x / radius)));
  }
  for (int j = 0; j + 1 < n; ++j)
  {
    for (int i = 0; i + 1 < n; ++i)
    {
      const int a = j * n + i;
      s.Cells.push_back({ a, a + 1, a + n + 1 });
      s.Cells.push_back({ a, a + n + 1, a + n });
    }
  }
  return s;
}

// The measure for the deformation gradient alone, in the source's frame,
// with the given pooling of rotations.
ContinuityMeasure GradientContinuity(const Strip& s, double pooling, double k)
{
  const MeshTopology topo = MeshTopology::Build(static_cast<int>(s.Source.cols()), s.Cells);
  const auto morph = [&](const Points& target) {
    DeformationGradientMorph gradient;
    gradient.Setup(topo, s.Source, target, PoissonWeights::Cotangent, pooling);
    Points x = 0.5 * (s.Source + target); // Evaluate starts from the linear blend
    gradient.Evaluate(topo, 0.5, x);
    return x;
  };
  return MeasureContinuityOf(morph, s.Target, s.Cells, k, 5);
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

  // A frame that fails is no continuity: every figure of the measure,
  // the split's parts with it, must read as infinite, never as small.
  {
    const auto failsWithNoise = [&](const Points& target) {
      return Points(target == strip.Target ? Points(target) : Points::Constant(3, target.cols(), NAN));
    };
    const ContinuityMeasure failed =
      MeasureContinuityOf(failsWithNoise, strip.Target, strip.Cells, 0.05, 5, ContinuitySplit::Antithetic);
    test::Check(std::isinf(failed.Ratio) && std::isinf(failed.MaxPointChange) && std::isinf(failed.OddRatio) &&
        std::isinf(failed.EvenRatio) && std::isinf(failed.OutputLengthGrowth),
      "a morph failing under noise: ratio, largest move, odd and even parts and growth infinite");
  }
  // The largest move is reported where it is: a morph that passes the
  // noise on, a hundred times over at one point.
  {
    const int amplified = 7;
    const auto amplifies = [&](const Points& target) {
      Points x = target;
      x.col(amplified) += 100.0 * (target.col(amplified) - strip.Target.col(amplified));
      return x;
    };
    const ContinuityMeasure one = MeasureContinuityOf(amplifies, strip.Target, strip.Cells, 1e-3, 3);
    test::Check(one.MovedPoint == amplified, "the largest move is reported at the point that made it");
  }

  // 2. The sliver (quality 0.01), under noise of 0.01 edge lengths: its own
  // rotation moves the classical frame by 1.3 times the noise; pooled, the
  // frame moves by 0.52 of it, as a linear blend's would (0.5).
  const Strip sheet = BentSheetWithSliver(9, 0.005);
  const double classical = GradientContinuity(sheet, 0.0, 0.01).Ratio;
  const double pooled = GradientContinuity(sheet, DeformationGradientMorph::PoolingWeight, 0.01).Ratio;
  std::printf("bent sheet with a sliver, k = 0.01: per-triangle rotations %.4g, pooled %.4g\n", classical, pooled);
  test::Check(classical > 1.0, "the sliver moves the classical frame by more than the noise (" +
      test::Num(classical) + "): the case shows the cause");
  test::CheckAtMost(pooled, 0.6, "bent sheet with a sliver, pooled rotations, k = 0.01: output change / noise");

  // 3 and 4. The bundled pairs.
  const Pair pairs[] = {
    { "horse", "horse-gallop-0001.ply", "horse-gallop-0020.ply", true },
    { "elephant", "elephant-pose-reference.ply", "elephant-pose-2.ply", true },
    { "hand", "hand-0.ply", "hand-20.ply", false },
    { "cactus", "cactus-0.ply", "cactus-18.ply", false },
    { "camel", "camel-01.ply", "camel-02.ply", false },
  };
  MorphOptions stableTree = With(Method::ShapeSpace);
  stableTree.ArcWeighting = DualTree::ArcWeights::Stable;
  const Variant variants[] = { { "Refined (default)", With(Method::Refined) },
    { "DeformationGradient", With(Method::DeformationGradient) }, { "LeastSquares", With(Method::ShapeSpace) },
    { "LeastSquares, stable tree", stableTree }, { "Linear", With(Method::Linear) } };
  std::printf("\n| pair | method | k = 0.001 | k = 0.01 | k = 0.05 |\n|---|---|---|---|---|\n");
  for (const Pair& p : pairs)
  {
    const PlyMesh a = ReadPly(test::DataFile(p.Source)), b = ReadPly(test::DataFile(p.Target));
    for (const Variant& v : variants)
    {
      std::printf("| %s | %s |", p.Name, v.Name);
      for (double k : { 0.001, 0.01, 0.05 })
      {
        const ContinuityMeasure m = MeasureContinuity(a.X, b.X, a.Cells, v.Options, k, 5, 0.5,
          k == 0.05 ? ContinuitySplit::Antithetic : ContinuitySplit::None);
        std::printf(" %.3g (%.3g)", m.Ratio, m.MaxPointChange);
        if (k == 0.05)
        {
          std::printf(" odd %.3g even %.3g", m.OddRatio, m.EvenRatio);
        }
        std::printf(" |");
        const bool asserted = k < 0.05 &&
          ((p.Asserted && v.Options.MorphMethod == Method::Refined) ||
            v.Options.MorphMethod == Method::DeformationGradient);
        const std::string what = std::string(p.Name) + ", " + v.Name + ", k = " + test::Num(k);
        if (asserted)
        {
          const double bound = v.Options.MorphMethod == Method::DeformationGradient ? 0.6 : 0.8;
          test::CheckAtMost(m.Ratio, bound, what + ": output change / noise");
        }
        if (k == 0.001 && v.Options.ArcWeighting == DualTree::ArcWeights::Stable)
        {
          test::CheckAtMost(m.Ratio, 0.75, what + ": output change / noise");
          test::CheckAtMost(m.MaxPointChange, 0.1, what + ": largest point move in mean edge lengths");
          const ContinuityMeasure s = MeasureSourceContinuity(a.X, b.X, a.Cells, v.Options, k, 5);
          test::CheckAtMost(s.Ratio, 1.1, what + ", the noise on the source: output change / noise");
        }
        if (asserted && k == 0.01)
        {
          test::CheckAtMost(m.MaxPointChange, 0.2, what + ": largest point move in mean edge lengths");
        }
        if (k == 0.05 && (v.Options.MorphMethod == Method::Refined || v.Options.MorphMethod == Method::DeformationGradient))
        {
          // Where the ratio exceeds 0.8 at this k, the first-order part stays
          // near the linear blend's 0.5: the excess is the even part.
          test::CheckAtMost(m.OddRatio, 0.65, what + ": the change's part odd in the noise / noise");
        }
        if (k == 0.05 && v.Options.MorphMethod == Method::Linear)
        {
          // The blend is linear in the noise but for the rigid alignment.
          test::CheckAtMost(std::abs(m.OddRatio - 0.5), 1e-3, what + ": |odd part / noise - 0.5|");
          test::CheckAtMost(m.EvenRatio, 1e-3, what + ": even part / noise");
        }
        if (k == 0.05 && v.Options.MorphMethod == Method::ShapeSpace &&
          v.Options.ArcWeighting != DualTree::ArcWeights::Stable && p.Asserted)
        {
          // The split sees a jump: the paper's tree jumps at first order.
          test::Check(m.OddRatio > 2.0, what + ": the part odd in the noise shows the paper tree's jump (" +
              test::Num(m.OddRatio) + " / noise)");
        }
      }
      std::printf("\n");
      std::fflush(stdout);
    }
  }
  std::printf("(worst of seeds 1 to 5: output change / noise, and in brackets the largest point move in mean edge lengths)\n");
  return test::Finish("TestContinuity");
}
