// SPDX-License-Identifier: BSD-3-Clause
// Continuity of each method in its poses (Metrics/Continuity.h): for one
// pose pair, noise of k = 0.001, 0.01 and 0.05 mean edge lengths on the
// target, the worst ratio and largest point move over seeds 1 to 5, one line
// per method and k, after the line of the method's accuracy without noise
// (the RMS relative edge-length error at t = 0.5, what its continuity costs):
//   accuracy <mesh> <method> rms_length <e>
//   continuity <mesh> <method> <k> ratio <r> max_point_change <c> worst_seed <s>
// and the same with the noise on the source (in a series of poses, each is
// the source of a segment):
//   source_continuity <mesh> <method> <k> ratio <r> max_point_change <c> worst_seed <s>
// Each continues with where the largest move is, and how far the poses are
// from isometric there: the largest factor by which an edge at that point
// changes length from the source to the target (moved_point <p> stretch <f>).
// Every line then gives the mean growth of the total edge length, the noisy
// pose's and the output's (pose_growth <g> output_growth <h>); at k = 0.01
// and 0.05 with the noise on the target the change is also split into its
// parts odd and even in the noise (odd_ratio <o> even_ratio <v>;
// ContinuitySplit): the even part, second order, grows in proportion to k
// where the first-order part does not, and the two k tell them apart.
// First, the target's RMS distance from its centroid in mean edge lengths,
// which a uniform growth moves its points by, and the
// 99th percentile over the edges of the factor by which each changes length:
//   pose <mesh> rms_radius <R> stretch_99 <q>
//
//   MeasureContinuity MESH SOURCE.ply TARGET.ply [METHOD...]
// METHOD: Linear, LeastSquares, LeastSquaresStableTree (the stable forest
// from the connectivity alone), Paper, DeformationGradient, Refined, RefinedPlain (its
// iterations without acceleration), RefinedPlain30 and RefinedPlain100 (30
// and 100 of them), Refined:N:H:M (N iterations a frame, Anderson history H,
// M iterations of the middle frame) or Refined:N:H:M:W (with normal weight W)
// (default: Linear, LeastSquares, DeformationGradient, Refined).
#include "Continuity.h"
#include "MorphMetrics.h"
#include "PlyMesh.h"
#include "PoseGeometry.h"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

using namespace imorph;

namespace
{
// Per edge, the factor by which it changes length between the poses (at
// least 1; infinite where one length is 0 and the other not).
std::vector<double> Stretches(const MeshTopology& topo, const Points& x0, const Points& x1)
{
  const Eigen::VectorXd l0 = EdgeLengths(topo, x0), l1 = EdgeLengths(topo, x1);
  std::vector<double> f(l0.size(), 1.0);
  for (Eigen::Index e = 0; e < l0.size(); ++e)
  {
    const double shorter = std::min(l0[e], l1[e]), longer = std::max(l0[e], l1[e]);
    f[e] = longer == 0.0 ? 1.0 : shorter > 0.0 ? longer / shorter : std::numeric_limits<double>::infinity();
  }
  return f;
}

bool OptionsOf(const std::string& name, MorphOptions& o)
{
  o = MorphOptions();
  if (name == "Linear")
    o.MorphMethod = Method::Linear;
  else if (name == "LeastSquares")
    o.MorphMethod = Method::ShapeSpace;
  else if (name == "LeastSquaresStableTree")
  {
    o.MorphMethod = Method::ShapeSpace;
    o.ArcWeighting = DualTree::ArcWeights::Stable;
  }
  else if (name == "Paper")
  {
    o.MorphMethod = Method::ShapeSpace;
    o.MorphReconstruction = Reconstruction::Paper;
  }
  else if (name == "DeformationGradient")
    o.MorphMethod = Method::DeformationGradient;
  else if (name == "Refined")
    o.MorphMethod = Method::Refined;
  else if (name == "RefinedPlain" || name == "RefinedPlain30" || name == "RefinedPlain100")
  {
    o.MorphMethod = Method::Refined;
    o.Refinement.AccelerationHistory = 0;
    if (name != "RefinedPlain")
    {
      o.Refinement.Iterations = name == "RefinedPlain30" ? 30 : 100;
    }
  }
  else if (name.rfind("Refined:", 0) == 0)
  {
    o.MorphMethod = Method::Refined;
    RefinementOptions& r = o.Refinement;
    if (std::sscanf(name.c_str(), "Refined:%d:%d:%d:%lf", &r.Iterations, &r.AccelerationHistory,
          &r.MiddleIterations, &r.NormalWeight) < 3)
      return false;
  }
  else
    return false;
  return true;
}
}

int main(int argc, char* argv[])
{
  if (argc < 4)
  {
    std::cerr << "usage: MeasureContinuity MESH SOURCE.ply TARGET.ply [METHOD...]\n";
    return 2;
  }
  std::vector<std::string> methods(argv + 4, argv + argc);
  if (methods.empty())
  {
    methods = { "Linear", "LeastSquares", "DeformationGradient", "Refined" };
  }
  try
  {
    const PlyMesh a = ReadPly(argv[2]), b = ReadPly(argv[3]);
    const MeshTopology topo = MeshTopology::Build(static_cast<int>(a.X.cols()), a.Cells);
    const std::vector<double> stretch = Stretches(topo, a.X, b.X);
    // Per point, the largest factor of its edges.
    std::vector<double> pointStretch(a.X.cols(), 1.0);
    for (size_t e = 0; e < topo.Edges.size(); ++e)
    {
      for (int v : topo.Edges[e])
      {
        pointStretch[v] = std::max(pointStretch[v], stretch[e]);
      }
    }
    std::printf("pose %s rms_radius %.4g stretch_99 %.4g\n", argv[1], RmsRadiusInEdges(b.X, b.Cells),
      stretch.empty() ? 1.0 : Percentile99(stretch));
    for (const std::string& method : methods)
    {
      MorphOptions options;
      if (!OptionsOf(method, options))
      {
        std::cerr << "unknown method " << method << "\n";
        return 2;
      }
      {
        IsometricMorphCore core;
        core.Setup(a.X, b.X, a.Cells, options);
        const FrameMetrics f =
          MeasureFrame(core.Topology(), core.Source(), core.AlignedTarget(), core.Evaluate(0.5).Positions, 0.5);
        std::printf("accuracy %s %s rms_length %.4g\n", argv[1], method.c_str(), f.RelativeRmsLengthError);
      }
      struct Noisy
      {
        const char* Label;
        decltype(&MeasureContinuity) Measure;
        bool Split; // the change at k = 0.01 and 0.05 split in its odd and even parts
      };
      const Noisy noisy[] = { { "continuity", &MeasureContinuity, true },
        { "source_continuity", &MeasureSourceContinuity, false } };
      for (const auto& [label, measure, splitChange] : noisy)
      {
        for (double k : { 0.001, 0.01, 0.05 })
        {
          const bool split = splitChange && k >= 0.01;
          const ContinuityMeasure m =
            measure(a.X, b.X, a.Cells, options, k, 5, 0.5, split ? ContinuitySplit::Antithetic : ContinuitySplit::None);
          std::printf("%s %s %s %g ratio %.4g max_point_change %.4g worst_seed %d pose_growth %.4g output_growth %.4g",
            label, argv[1], method.c_str(), k, m.Ratio, m.MaxPointChange, m.WorstSeed, m.PoseLengthGrowth,
            m.OutputLengthGrowth);
          if (split)
          {
            std::printf(" odd_ratio %.4g even_ratio %.4g", m.OddRatio, m.EvenRatio);
          }
          std::printf(" moved_point %d stretch %.4g", m.MovedPoint,
            m.MovedPoint >= 0 ? pointStretch[m.MovedPoint] : 1.0);
          std::printf("\n");
          std::fflush(stdout);
        }
      }
    }
  }
  catch (const std::exception& e)
  {
    std::cerr << e.what() << "\n";
    return 1;
  }
  return 0;
}
