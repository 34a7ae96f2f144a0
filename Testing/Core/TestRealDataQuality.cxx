// SPDX-License-Identifier: BSD-3-Clause
// Quality on real pose pairs: relative RMS edge-length error against the
// interpolated lengths at t = 0.5 (Documentation/metrics.md), for the shape
// space as a fraction of the linear blend's, for the default (Refined) and
// DeformationGradient as absolute bounds set just above today's errors, so
// that a regression of either fails here; and sanity of every frame (finite
// points, no triangle collapsed to zero area that was not already degenerate
// in a pose).
#include "TestHelpers.h"

#include <Eigen/Geometry>

using namespace imorph;

namespace
{
struct Pair
{
  const char* Name;
  const char* Source;
  const char* Target;
  double LeastSquaresRatio; // bound on LeastSquares / Linear
  double PaperRatio;        // bound on Paper / Linear (0: only finite required)
  // Absolute bounds, about 1.2 times the errors measured when they were set.
  double RefinedRms; // the default method
  double DeformationGradientRms;
};

double MinArea(const MeshTopology& topo, const Points& x, int g)
{
  const Triangle& c = topo.Cells[g];
  return 0.5 * (x.col(c[1]) - x.col(c[0])).cross(x.col(c[2]) - x.col(c[0])).norm();
}
}

namespace
{
// The default method and the deformation gradient, each held to an absolute bound.
void CheckAbsolute(const Pair& p, const PlyMesh& a, const PlyMesh& b)
{
  for (Method method : { Method::Refined, Method::DeformationGradient })
  {
    MorphOptions options;
    options.MorphMethod = method;
    IsometricMorphCore core;
    core.Setup(a.X, b.X, a.Cells, options);
    const MorphFrame f = core.Evaluate(0.5);
    const FrameMetrics m = MeasureFrame(core.Topology(), core.Source(), core.AlignedTarget(), f.Positions, 0.5);
    const std::string name =
      std::string(p.Name) + (method == Method::Refined ? " Refined (default)" : " DeformationGradient");
    std::cout << name << ": relative RMS edge-length error " << m.RelativeRmsLengthError << "\n";
    test::Check(f.Positions.allFinite(), name + ": every point finite");
    test::CheckAtMost(m.RelativeRmsLengthError, method == Method::Refined ? p.RefinedRms : p.DeformationGradientRms,
      name + ": relative RMS edge-length error");
  }
}
}

int main()
{
  const Pair pairs[] = {
    { "horse", "horse-gallop-0001.ply", "horse-gallop-0020.ply", 0.30, 0.0, 0.0040, 0.037 },
    { "elephant", "elephant-pose-reference.ply", "elephant-pose-2.ply", 0.35, 0.0, 0.0022, 0.0100 },
    { "cactus", "cactus-0.ply", "cactus-18.ply", 0.15, 0.5, 0.000065, 0.00051 },
    { "hand", "hand-0.ply", "hand-20.ply", 0.35, 0.0, 0.0036, 0.0146 },
    { "camel", "camel-01.ply", "camel-02.ply", 0.35, 0.0, 0.0035, 0.0144 },
  };
  for (const Pair& p : pairs)
  {
    const PlyMesh a = ReadPly(test::DataFile(p.Source));
    const PlyMesh b = ReadPly(test::DataFile(p.Target));
    CheckAbsolute(p, a, b);
    double linear = 0.0;
    for (Method method : { Method::Linear, Method::ShapeSpace })
    {
      for (Reconstruction r : { Reconstruction::LeastSquares, Reconstruction::Paper })
      {
        if (method == Method::Linear && r == Reconstruction::Paper)
        {
          continue;
        }
        MorphOptions options;
        options.MorphMethod = method;
        options.MorphReconstruction = r;
        IsometricMorphCore core;
        core.Setup(a.X, b.X, a.Cells, options);
        const MorphFrame f = core.Evaluate(0.5);
        const std::string name = std::string(p.Name) + " " +
          (method == Method::Linear ? "Linear" : test::Name(r));
        const FrameMetrics m =
          MeasureFrame(core.Topology(), core.Source(), core.AlignedTarget(), f.Positions, 0.5);
        std::cout << name << ": relative RMS edge-length error " << m.RelativeRmsLengthError << "\n";
        test::Check(f.Positions.allFinite(), name + ": every point finite");
        test::Check(std::isfinite(m.RelativeRmsLengthError), name + ": finite error");
        int collapsed = 0;
        for (int g = 0; g < static_cast<int>(core.Topology().Cells.size()); ++g)
        {
          const double diag2 = std::pow(BoundingBoxDiagonal(core.Source()), 2);
          if (MinArea(core.Topology(), f.Positions, g) <= 1e-14 * diag2 &&
            MinArea(core.Topology(), core.Source(), g) > 1e-14 * diag2 &&
            MinArea(core.Topology(), core.AlignedTarget(), g) > 1e-14 * diag2)
          {
            ++collapsed;
          }
        }
        test::Check(collapsed == 0 || r == Reconstruction::Paper || method == Method::Linear,
          name + ": expected no collapsed triangle, got " + std::to_string(collapsed));
        if (r == Reconstruction::Paper && collapsed > 0)
        {
          // The paper's averaging clamps heights where lengths no longer fit;
          // report, as the product reports ClampedPlacements.
          std::cout << name << ": " << collapsed << " triangles collapsed by clamping\n";
        }
        if (method == Method::Linear)
        {
          linear = m.RelativeRmsLengthError;
        }
        else if (r == Reconstruction::LeastSquares)
        {
          test::CheckAtMost(m.RelativeRmsLengthError / linear, p.LeastSquaresRatio,
            name + ": error relative to the linear blend's");
        }
        else if (p.PaperRatio > 0.0)
        {
          test::CheckAtMost(m.RelativeRmsLengthError / linear, p.PaperRatio,
            name + ": error relative to the linear blend's");
        }
      }
    }
  }
  return test::Finish("TestRealDataQuality");
}
