// SPDX-License-Identifier: BSD-3-Clause
// The pull toward the normals' SLERP at the best setting (30 accelerated
// iterations, NormalWeight 0.2): on a pair far from isometric (the hand) and
// a nearly isometric one (the cactus, whose error is a hundredth of the
// hand's), its RMS edge-length error stays at most NRIC's, and its mean
// normal deviation from the SLERP is at most the plain iteration's at the
// same error. Accelerated steps alone keep normals 0.5% further from their
// SLERP than plain ones (the benchmark report); a pull whose weight were not
// relative to the start's residual would either leave that or, on the
// cactus, raise the error past NRIC's.
#include "TestHelpers.h"

#include <cmath>

using namespace imorph;

namespace
{
FrameMetrics AtHalf(const PlyMesh& a, const PlyMesh& b, int iterations, int history, double normalWeight)
{
  MorphOptions options;
  options.MorphMethod = Method::Refined;
  options.Refinement.Iterations = iterations;
  options.Refinement.AccelerationHistory = history;
  options.Refinement.NormalWeight = normalWeight;
  IsometricMorphCore core;
  core.Setup(a.X, b.X, a.Cells, options);
  return MeasureFrame(core.Topology(), core.Source(), core.AlignedTarget(), core.Evaluate(0.5).Positions, 0.5);
}

// The plain iteration's mean normal deviation at `error`, interpolated in
// log error between two plain runs on either side of it, as the benchmark does.
double PlainNormalAt(double error, const FrameMetrics& fewer, const FrameMetrics& more)
{
  const double w = std::log(error / fewer.RelativeRmsLengthError) /
    std::log(more.RelativeRmsLengthError / fewer.RelativeRmsLengthError);
  return fewer.MeanNormalAngle + w * (more.MeanNormalAngle - fewer.MeanNormalAngle);
}
}

int main()
{
  struct Pair
  {
    const char* Name;
    const char* Source;
    const char* Target;
    double NricError; // GOAST's NRIC on this machine (issue 15): RMS edge-length error at t = 0.5
  };
  const Pair pairs[] = {
    { "hand", "hand-0.ply", "hand-20.ply", 0.0020 },
    { "cactus", "cactus-0.ply", "cactus-18.ply", 3.8e-5 },
  };
  for (const Pair& p : pairs)
  {
    const PlyMesh a = ReadPly(test::DataFile(p.Source));
    const PlyMesh b = ReadPly(test::DataFile(p.Target));
    const FrameMetrics best = AtHalf(a, b, 30, 5, 0.2);
    const FrameMetrics plain100 = AtHalf(a, b, 100, 0, 0.0), plain300 = AtHalf(a, b, 300, 0, 0.0);
    const std::string name = std::string(p.Name) + " N = 30, NormalWeight 0.2";
    std::cout << name << ": RMS error " << best.RelativeRmsLengthError << ", mean normal " << best.MeanNormalAngle
              << " deg; plain N = 100: " << plain100.RelativeRmsLengthError << ", " << plain100.MeanNormalAngle
              << "; N = 300: " << plain300.RelativeRmsLengthError << ", " << plain300.MeanNormalAngle << "\n";
    test::CheckAtMost(best.RelativeRmsLengthError, p.NricError, name + ": RMS edge-length error at most NRIC's");
    test::Check(best.RelativeRmsLengthError <= plain100.RelativeRmsLengthError &&
        best.RelativeRmsLengthError >= plain300.RelativeRmsLengthError,
      name + ": error between plain N = 100's and N = 300's, where the comparison interpolates");
    test::CheckAtMost(best.MeanNormalAngle,
      PlainNormalAt(best.RelativeRmsLengthError, plain100, plain300),
      name + ": mean normal deviation at most the plain iteration's at the same error");
  }
  return test::Finish("TestNormalPull");
}
