// SPDX-License-Identifier: BSD-3-Clause
// The quasi-Newton (L-BFGS) acceleration of the refinement, the candidate
// the benchmark report measures against Anderson acceleration: its frames
// keep the endpoints (t = 0 and 1 are fixed points of every step), are
// bit-identical whatever came before and whatever the threads, and its
// steps do accelerate: at 10 iterations on the hand and the horse the error
// is well below the plain iteration's, though above Anderson's, which is
// why Anderson is the default.
#include "TestHelpers.h"

#include <cmath>
#include <string>

using namespace imorph;

namespace
{
MorphOptions QuasiNewton(int iterations)
{
  MorphOptions options = test::RefinedOptions(iterations);
  options.Refinement.Acceleration = AccelerationMethod::QuasiNewton;
  return options;
}
}

int main()
{
  const PlyMesh horse = ReadPly(test::DataFile("horse-gallop-0001.ply"));
  const PlyMesh gallop = ReadPly(test::DataFile("horse-gallop-0020.ply"));

  // Endpoints: every step is a fixed point there.
  {
    IsometricMorphCore core;
    core.Setup(horse.X, gallop.X, horse.Cells, QuasiNewton(10));
    test::CheckAtMost(RelativeMaxDistance(core.Evaluate(0.0).Positions, core.Source()), 1e-9,
      "quasi-Newton: the frame at t = 0 is the source");
    test::CheckAtMost(RelativeMaxDistance(core.Evaluate(1.0).Positions, core.AlignedTarget()), 1e-9,
      "quasi-Newton: the frame at t = 1 is the aligned target");
  }

  // Determinism: the same frame after other frames, and on one thread.
  test::CheckFrameDeterminism(horse, gallop, QuasiNewton(10), "quasi-Newton");

  // It accelerates: measured 0.00338 (hand) and 0.00365 (horse) at 10
  // iterations, against plain 0.00547 and 0.00513, Anderson 0.00294 and 0.00327.
  struct Pair
  {
    const char* Name;
    const char* Source;
    const char* Target;
    double Bound;
  };
  for (const Pair& p : { Pair{ "hand", "hand-0.ply", "hand-20.ply", 0.0035 },
         Pair{ "horse", "horse-gallop-0001.ply", "horse-gallop-0020.ply", 0.0038 } })
  {
    const PlyMesh a = ReadPly(test::DataFile(p.Source)), b = ReadPly(test::DataFile(p.Target));
    const double quasiNewton = test::MetricsAtHalf(a, b, QuasiNewton(10)).RelativeRmsLengthError;
    const double plain = test::MetricsAtHalf(a, b, test::RefinedOptions(10, 0.0, 0)).RelativeRmsLengthError;
    const double anderson = test::MetricsAtHalf(a, b, test::RefinedOptions(10)).RelativeRmsLengthError;
    std::cout << p.Name << " N = 10: quasi-Newton " << quasiNewton << ", plain " << plain << ", Anderson "
              << anderson << "\n";
    const std::string name = std::string(p.Name) + " N = 10, quasi-Newton";
    test::CheckAtMost(quasiNewton, p.Bound, name + ": RMS edge-length error");
    test::CheckAtMost(quasiNewton, 0.75 * plain, name + ": error at most 3/4 of the plain iteration's");
    // The option takes effect: Anderson's steps, which would pass the bounds
    // above, give another frame.
    test::Check(std::abs(quasiNewton - anderson) > 0.05 * anderson,
      name + ": its error differs from Anderson's (" + test::Num(anderson) + ") by more than 5%, got " +
        test::Num(quasiNewton));
  }
  return test::Finish("TestQuasiNewton");
}
