// SPDX-License-Identifier: BSD-3-Clause
// The morph starts at the source and ends at the aligned target.
#include "TestHelpers.h"

using namespace imorph;

int main()
{
  const PlyMesh a = ReadPly(test::DataFile("horse-gallop-0001.ply"));
  const PlyMesh b = ReadPly(test::DataFile("horse-gallop-0020.ply"));
  for (Reconstruction r : { Reconstruction::LeastSquares, Reconstruction::Paper })
  {
    MorphOptions options;
    options.MorphReconstruction = r;
    IsometricMorphCore core;
    core.Setup(a.X, b.X, a.Cells, options);
    const std::string name = test::Name(r);
    test::CheckAtMost(RelativeMaxDistance(core.Evaluate(0.0).Positions, core.Source()), 1e-6,
      name + ": |S(0) - S0| / diagonal");
    test::CheckAtMost(RelativeMaxDistance(core.Evaluate(1.0).Positions, core.AlignedTarget()), 1e-6,
      name + ": |S(1) - aligned S1| / diagonal");
    // The alignment is a proper rotation.
    test::CheckAtMost(std::abs(core.Alignment().Rotation.determinant() - 1.0), 1e-12,
      name + ": |det R - 1|");
  }
  return test::Finish("TestEndpoints");
}
