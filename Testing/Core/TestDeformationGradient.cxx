// SPDX-License-Identifier: BSD-3-Clause
// The deformation-gradient baseline and the linear blend: a rigid motion
// stays rigid, the horse's endpoints are reproduced, rotations past pi do not
// tear the surface, and Linear is exactly (1 - t) S0 + t S1aligned.
#include "SyntheticMeshes.h"
#include "TestHelpers.h"

using namespace imorph;

namespace
{
double RmsAtHalf(const MeshTopology& topo, const Points& x0, const Points& x1, const Points& x)
{
  return MeasureFrame(topo, x0, x1, x, 0.5).RelativeRmsLengthError;
}
}

int main()
{
  const PlyMesh horse = ReadPly(test::DataFile("horse-gallop-0001.ply"));
  const PlyMesh gallop = ReadPly(test::DataFile("horse-gallop-0020.ply"));
  MorphOptions dg;
  dg.MorphMethod = Method::DeformationGradient;

  // Rigid motion: every frame keeps S0's edge lengths.
  for (PoissonWeights w : { PoissonWeights::Cotangent, PoissonWeights::Area, PoissonWeights::Uniform })
  {
    MorphOptions options = dg;
    options.GradientWeighting = w;
    test::CheckRigidMotionKeepsLengths(horse, options, 1e-9,
      "DeformationGradient (weights " + std::to_string(static_cast<int>(w)) + ")");
  }

  // Endpoints of the horse pair.
  IsometricMorphCore core;
  core.Setup(horse.X, gallop.X, horse.Cells, dg);
  test::CheckAtMost(RelativeMaxDistance(core.Evaluate(0.0).Positions, core.Source()), 1e-6,
    "DeformationGradient: |S(0) - S0| / diagonal");
  test::CheckAtMost(RelativeMaxDistance(core.Evaluate(1.0).Positions, core.AlignedTarget()), 1e-6,
    "DeformationGradient: |S(1) - aligned S1| / diagonal");

  // Rotations past pi. The tube twisted by 270 degrees, with the default
  // alignment, morphs cleanly.
  const test::PosePair tube = test::TwistedTube(1.5 * M_PI);
  IsometricMorphCore twisted;
  twisted.Setup(tube.Source, tube.Target, tube.Cells, dg);
  const double rms270 = RmsAtHalf(twisted.Topology(), twisted.Source(), twisted.AlignedTarget(),
    twisted.Evaluate(0.5).Positions);
  std::cout << "tube twisted 270 degrees: relative RMS edge-length error " << rms270 << "\n";
  test::CheckAtMost(rms270, 0.03, "tube twisted 270 degrees, relative RMS edge-length error at t = 0.5");

  // Without alignment a 200-degree twist makes triangles turn past pi:
  // shortest-arc SLERP sends neighbours round opposite ways and tears the
  // tube; the breadth-first unwrapping keeps it whole.
  const test::PosePair tube200 = test::TwistedTube(200.0 * M_PI / 180.0);
  const MeshTopology topo = MeshTopology::Build(static_cast<int>(tube200.Source.cols()), tube200.Cells);
  for (bool unwrap : { true, false })
  {
    DeformationGradientMorph morph;
    morph.Setup(topo, tube200.Source, tube200.Target, PoissonWeights::Cotangent,
      DeformationGradientMorph::PoolingWeight, unwrap);
    Points x = 0.5 * (tube200.Source + tube200.Target); // Evaluate starts from the linear blend
    morph.Evaluate(topo, 0.5, x);
    const double rms = RmsAtHalf(topo, tube200.Source, tube200.Target, x);
    std::cout << "tube twisted 200 degrees, unaligned, " << (unwrap ? "unwrapped" : "shortest arc")
              << ": relative RMS edge-length error " << rms << "\n";
    if (unwrap)
    {
      test::CheckAtMost(rms, 0.03, "200-degree twist with unwrapping");
    }
    else
    {
      test::Check(rms > 0.1, "shortest-arc SLERP tears the 200-degree twist (" + test::Num(rms) + ")");
    }
  }

  // Linear is exactly the blend of the aligned poses.
  MorphOptions linear;
  linear.MorphMethod = Method::Linear;
  IsometricMorphCore blend;
  blend.Setup(horse.X, gallop.X, horse.Cells, linear);
  for (double t : { 0.0, 0.3, 0.5, 1.0 })
  {
    const Points expected = (1.0 - t) * blend.Source() + t * blend.AlignedTarget();
    test::Check((blend.Evaluate(t).Positions - expected).cwiseAbs().maxCoeff() == 0.0,
      "Linear equals (1 - t) S0 + t S1aligned exactly at t = " + test::Num(t));
  }
  return test::Finish("TestDeformationGradient");
}
