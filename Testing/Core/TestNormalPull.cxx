// SPDX-License-Identifier: BSD-3-Clause
// The pull toward the normals' SLERP at the best setting (30 accelerated
// iterations, NormalWeight 0.2): on the horse, the elephant, the hand and the
// cactus (nearly isometric: its error is a hundredth of the hand's), its RMS
// edge-length error stays at most NRIC's, and its mean normal deviation from
// the SLERP is below the unpulled iterations' and at most the plain
// iteration's at the same error. Accelerated steps alone keep normals
// further from their SLERP than plain ones at the same error (on the hand by
// 1.7%); a pull whose weight were not relative to the start's residual would
// either leave that or, on the cactus, raise the error past NRIC's.
#include "TestHelpers.h"

#include <cmath>
#include <vector>

using namespace imorph;

namespace
{
FrameMetrics AtHalf(const PlyMesh& a, const PlyMesh& b, int iterations, int history, double normalWeight)
{
  return test::MetricsAtHalf(a, b, test::RefinedOptions(iterations, normalWeight, history));
}

// The plain iteration's mean normal deviation at `error`, interpolated in
// log error between the two plain runs around it, as the benchmark does;
// `plain` in decreasing error. NaN where no two runs bracket `error`.
double PlainNormalAt(double error, const std::vector<FrameMetrics>& plain)
{
  for (size_t k = 0; k + 1 < plain.size(); ++k)
  {
    const FrameMetrics &fewer = plain[k], &more = plain[k + 1];
    if (error <= fewer.RelativeRmsLengthError && error >= more.RelativeRmsLengthError)
    {
      const double w = std::log(error / fewer.RelativeRmsLengthError) /
        std::log(more.RelativeRmsLengthError / fewer.RelativeRmsLengthError);
      return fewer.MeanNormalAngle + w * (more.MeanNormalAngle - fewer.MeanNormalAngle);
    }
  }
  return std::nan("");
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
    { "horse", "horse-gallop-0001.ply", "horse-gallop-0020.ply", 0.0036 },
    { "elephant", "elephant-pose-reference.ply", "elephant-pose-2.ply", 0.0012 },
  };
  for (const Pair& p : pairs)
  {
    const PlyMesh a = ReadPly(test::DataFile(p.Source));
    const PlyMesh b = ReadPly(test::DataFile(p.Target));
    const FrameMetrics best = AtHalf(a, b, 30, 5, 0.2), unpulled = AtHalf(a, b, 30, 5, 0.0);
    std::vector<FrameMetrics> plain;
    for (int n : { 30, 100, 300 })
    {
      plain.push_back(AtHalf(a, b, n, 0, 0.0));
    }
    const std::string name = std::string(p.Name) + " N = 30, NormalWeight 0.2";
    std::cout << name << ": RMS error " << best.RelativeRmsLengthError << ", mean normal " << best.MeanNormalAngle
              << " deg; without the pull " << unpulled.RelativeRmsLengthError << ", " << unpulled.MeanNormalAngle
              << "; plain N = 30, 100, 300:";
    for (const FrameMetrics& f : plain)
    {
      std::cout << " " << f.RelativeRmsLengthError << ", " << f.MeanNormalAngle << ";";
    }
    std::cout << "\n";
    test::CheckAtMost(best.RelativeRmsLengthError, p.NricError, name + ": RMS edge-length error at most NRIC's");
    test::Check(best.MeanNormalAngle < unpulled.MeanNormalAngle,
      name + ": mean normal deviation below the unpulled iterations' (" + test::Num(unpulled.MeanNormalAngle) +
        " deg), got " + test::Num(best.MeanNormalAngle));
    const double plainNormal = PlainNormalAt(best.RelativeRmsLengthError, plain);
    test::Check(std::isfinite(plainNormal), name + ": error between two plain runs, where the comparison interpolates");
    test::CheckAtMost(best.MeanNormalAngle, plainNormal,
      name + ": mean normal deviation at most the plain iteration's at the same error");
  }
  return test::Finish("TestNormalPull");
}
