// SPDX-License-Identifier: BSD-3-Clause
// A rigid motion of a real mesh must be morphed rigidly: with alignment the
// two poses coincide, and every frame keeps S0's edge lengths exactly:
// LeastSquares to 1e-9 relative. The paper's rule pairs candidates that came
// along different tree paths; on a real mesh the rounding of the rotated copy
// (1e-13 relative on its shortest edges) is amplified along deep paths
// through thin triangles, measured at up to 4e-9, so Paper is held to 1e-8.
#include "TestHelpers.h"

using namespace imorph;

int main()
{
  const PlyMesh horse = ReadPly(test::DataFile("horse-gallop-0001.ply"));
  for (Reconstruction r : { Reconstruction::LeastSquares, Reconstruction::Paper })
  {
    MorphOptions options;
    options.MorphReconstruction = r;
    test::CheckRigidMotionKeepsLengths(
      horse, options, r == Reconstruction::LeastSquares ? 1e-9 : 1e-8, test::Name(r));
  }
  return test::Finish("TestRigidMotion");
}
