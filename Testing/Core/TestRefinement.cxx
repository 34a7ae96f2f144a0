// SPDX-License-Identifier: BSD-3-Clause
// The refined morph (the deformation gradient refined toward the shape-space
// lengths): endpoints exact, a rigid motion stays rigid, the exact answer is
// a fixed point, more iterations are more isometric, and a frame does not
// depend on the frames computed before it.
#include "TestHelpers.h"

using namespace imorph;

namespace
{
MorphOptions Refined(int iterations, double normalWeight = 0.0, int history = RefinementOptions().AccelerationHistory)
{
  return test::RefinedOptions(iterations, normalWeight, history);
}

double RmsAtHalf(const PlyMesh& a, const PlyMesh& b, const MorphOptions& options)
{
  return test::MetricsAtHalf(a, b, options).RelativeRmsLengthError;
}
}

int main()
{
  const PlyMesh horse = ReadPly(test::DataFile("horse-gallop-0001.ply"));
  const PlyMesh gallop = ReadPly(test::DataFile("horse-gallop-0020.ply"));

  // Endpoints, with and without the normal pull.
  for (double w : { 0.0, 0.1 })
  {
    IsometricMorphCore core;
    core.Setup(horse.X, gallop.X, horse.Cells, Refined(5, w));
    const std::string name = "Refined (normal weight " + test::Num(w) + ")";
    test::CheckAtMost(RelativeMaxDistance(core.Evaluate(0.0).Positions, core.Source()), 1e-9,
      name + ": |S(0) - S0| / diagonal");
    test::CheckAtMost(RelativeMaxDistance(core.Evaluate(1.0).Positions, core.AlignedTarget()), 1e-9,
      name + ": |S(1) - aligned S1| / diagonal");
  }

  // A rigid motion stays isometric at every t.
  test::CheckRigidMotionKeepsLengths(horse, Refined(5), 1e-9, "Refined");

  // Fixed point: iterating from the exact answer of an isometric pair leaves it.
  {
    MorphOptions options = Refined(0);
    IsometricMorphCore pair;
    pair.Setup(horse.X, test::RigidlyMoved(horse.X), horse.Cells, options);
    const Eigen::VectorXd l0 = EdgeLengths(pair.Topology(), horse.X);
    DeformationGradientMorph start;
    start.Setup(pair.Topology(), pair.Source(), pair.AlignedTarget(), PoissonWeights::Uniform,
      DeformationGradientMorph::PoolingWeight);
    Points x = pair.Source();
    RefinementOptions refine;
    refine.Iterations = 10;
    RefineTowardShapeSpace(pair.Topology(), start, l0, Points(), 0.5, refine, x);
    test::CheckAtMost(RelativeMaxDistance(x, pair.Source()), 1e-9,
      "10 iterations from the exact answer of a rigid pair stay there");
  }

  // More iterations, more isometric: the cactus over N = 0, 1, 3, 10.
  const PlyMesh cactus0 = ReadPly(test::DataFile("cactus-0.ply"));
  const PlyMesh cactus1 = ReadPly(test::DataFile("cactus-18.ply"));
  double previous = INFINITY;
  for (int n : { 0, 1, 3, 10 })
  {
    IsometricMorphCore core;
    core.Setup(cactus0.X, cactus1.X, cactus0.Cells, Refined(n));
    const double rms = MeasureFrame(core.Topology(), core.Source(), core.AlignedTarget(),
      core.Evaluate(0.5).Positions, 0.5).RelativeRmsLengthError;
    std::cout << "cactus, " << n << " iterations: relative RMS edge-length error " << rms << "\n";
    test::Check(rms < previous, "cactus: error decreases at N = " + std::to_string(n) + " (" +
        test::Num(rms) + " after " + test::Num(previous) + ")");
    previous = rms;
  }

  // The default (accelerated, over-relaxed) iterations reach the error of 30
  // plain ones: asserted against the plain run and as an absolute bound just
  // above the error measured when it was set (horse 0.003274, cactus
  // 5.445e-5; with the start's step combined and a relaxation of 1.5, as
  // before, 0.003345 and 5.526e-5).
  {
    const RefinementOptions defaults;
    for (const auto& [name, a, b, bound] :
      { std::make_tuple("horse", &horse, &gallop, 0.0033), std::make_tuple("cactus", &cactus0, &cactus1, 5.5e-5) })
    {
      const double accelerated = RmsAtHalf(*a, *b, Refined(defaults.Iterations));
      const double plain = RmsAtHalf(*a, *b, Refined(30, 0.0, 0));
      std::cout << name << ": default " << accelerated << ", 30 plain iterations " << plain << "\n";
      test::CheckAtMost(accelerated, plain, std::string(name) + ": default error / plain N = 30's");
      test::CheckAtMost(accelerated, bound, std::string(name) + ": default error");
    }
  }

  // The safeguard: on the camel, 30 accelerated iterations meet combinations
  // that raise the energy; each is rejected for the plain step, so the
  // energy at every step's start never rises.
  {
    const PlyMesh camel0 = ReadPly(test::DataFile("camel-01.ply"));
    const PlyMesh camel1 = ReadPly(test::DataFile("camel-02.ply"));
    IsometricMorphCore pair;
    pair.Setup(camel0.X, camel1.X, camel0.Cells, Refined(0));
    const Eigen::VectorXd l0 = EdgeLengths(pair.Topology(), pair.Source());
    const Eigen::VectorXd l1 = EdgeLengths(pair.Topology(), pair.AlignedTarget());
    DeformationGradientMorph start;
    start.Setup(pair.Topology(), pair.Source(), pair.AlignedTarget(), PoissonWeights::Uniform,
      DeformationGradientMorph::PoolingWeight);
    RefinementOptions refine;
    refine.Iterations = 30;
    Points x = 0.5 * (pair.Source() + pair.AlignedTarget());
    const RefinementReport report =
      RefineFromDeformationGradient(pair.Topology(), start, 0.5 * (l0 + l1), Points(), 0.5, refine, x);
    std::cout << "camel, 30 accelerated iterations: " << report.RejectedSteps << " steps rejected\n";
    test::Check(report.RejectedSteps >= 1, "camel: the safeguard rejects at least one accelerated step");
    bool falling = true;
    for (size_t k = 1; k < report.Energies.size(); ++k)
    {
      if (report.Energies[k] > report.Energies[k - 1])
      {
        std::cout << "  step " << k << ": energy " << report.Energies[k] << " after " << report.Energies[k - 1] << "\n";
        falling = false;
      }
    }
    test::Check(falling && report.Energies.size() == 30, "camel: the energy never rises over the 30 steps");
    // The camel's vectors are long enough for the acceleration's passes to
    // be split across threads: one thread gives the same bits.
    refine.Threads = 1;
    Points single = 0.5 * (pair.Source() + pair.AlignedTarget());
    RefineFromDeformationGradient(pair.Topology(), start, 0.5 * (l0 + l1), Points(), 0.5, refine, single);
    test::Check((x.array() == single.array()).all(), "camel, 30 accelerated iterations: one thread or many: bit-identical");
  }

  // The middle-frame start: 4 iterations a frame from the middle frame
  // refined with 12 are more accurate at t = 0.25 and 0.5 than the default
  // (measured 0.002425 and 0.002586 on the horse; the default 0.002842 and
  // 0.003274), with exact endpoints and a rigid motion kept rigid; past the
  // poses the middle frame has no weight: frames start from the gradient's.
  MorphOptions middle = Refined(4);
  middle.Refinement.MiddleIterations = 12;
  {
    IsometricMorphCore core, plain;
    core.Setup(horse.X, gallop.X, horse.Cells, middle);
    plain.Setup(horse.X, gallop.X, horse.Cells, Refined(RefinementOptions().Iterations));
    test::CheckAtMost(RelativeMaxDistance(core.Evaluate(0.0).Positions, core.Source()), 1e-9,
      "middle frame: |S(0) - S0| / diagonal");
    test::CheckAtMost(RelativeMaxDistance(core.Evaluate(1.0).Positions, core.AlignedTarget()), 1e-9,
      "middle frame: |S(1) - aligned S1| / diagonal");
    for (const auto& [t, bound] : { std::make_pair(0.25, 0.0025), std::make_pair(0.5, 0.00265) })
    {
      auto rms = [&](IsometricMorphCore& c) {
        return MeasureFrame(c.Topology(), c.Source(), c.AlignedTarget(), c.Evaluate(t).Positions, t)
          .RelativeRmsLengthError;
      };
      const double withMiddle = rms(core), byDefault = rms(plain);
      std::cout << "horse at t = " << t << ": middle frame " << withMiddle << ", default " << byDefault << "\n";
      test::CheckAtMost(withMiddle, bound, "horse, middle frame: error at t = " + test::Num(t));
      test::CheckAtMost(withMiddle, byDefault, "horse, middle frame: error / the default's at t = " + test::Num(t));
    }
    IsometricMorphCore fromGradient;
    fromGradient.Setup(horse.X, gallop.X, horse.Cells, Refined(4));
    for (double t : { -0.25, 1.25 })
    {
      test::Check((core.Evaluate(t).Positions.array() == fromGradient.Evaluate(t).Positions.array()).all(),
        "horse, middle frame at t = " + test::Num(t) + ": the gradient's frame's start, bit-identical");
    }
  }
  test::CheckRigidMotionKeepsLengths(horse, middle, 1e-9, "Refined from the middle frame");

  // Progress from inside the iterations, the middle frame's at set-up and a
  // frame's, and an abort honoured there: the set-up or the frame throws
  // Aborted, and the morph's later frames are as if nothing had happened.
  {
    int calls = 0;
    const ProgressCallback count = [&](double) { return ++calls, true; };
    IsometricMorphCore withMiddle, without;
    withMiddle.Setup(horse.X, gallop.X, horse.Cells, middle, count);
    const int middleCalls = calls;
    calls = 0;
    without.Setup(horse.X, gallop.X, horse.Cells, Refined(4), count);
    test::Check(middleCalls >= calls + 12, "set-up: a progress report per iteration of the middle frame (" +
        std::to_string(middleCalls) + " reports, " + std::to_string(calls) + " without it)");
    calls = 0;
    without.Evaluate(0.5, count);
    const int fourCalls = calls;
    IsometricMorphCore twelve;
    twelve.Setup(horse.X, gallop.X, horse.Cells, Refined(12));
    calls = 0;
    twelve.Evaluate(0.5, count);
    test::Check(calls >= fourCalls + 8, "frame: a progress report per iteration (" + std::to_string(calls) +
        " reports with 12, " + std::to_string(fourCalls) + " with 4)");
    calls = 0;
    withMiddle.Evaluate(0.5, count);
    const Points undisturbed = withMiddle.Evaluate(0.3).Positions;

    int left = middleCalls - 6; // into the middle frame's iterations
    const ProgressCallback stopLate = [&](double) { return --left > 0; };
    bool aborted = false;
    IsometricMorphCore stopped;
    try
    {
      stopped.Setup(horse.X, gallop.X, horse.Cells, middle, stopLate);
    }
    catch (const Aborted&)
    {
      aborted = true;
    }
    test::Check(aborted && left == 0, "set-up: aborted within the middle frame's iterations");
    left = calls - 2;
    aborted = false;
    try
    {
      withMiddle.Evaluate(0.3, stopLate);
    }
    catch (const Aborted&)
    {
      aborted = true;
    }
    test::Check(aborted && left == 0, "frame: aborted within its iterations");
    test::Check((withMiddle.Evaluate(0.3).Positions.array() == undisturbed.array()).all(),
      "after an aborted frame, the same frame again: bit-identical");
  }
  // With no iterations a frame, the frame at t = 1/2 is the middle frame
  // itself: its triangles' offsets restore its edges exactly, and the one
  // solve puts them back where they were.
  {
    MorphOptions only = Refined(0);
    only.Refinement.MiddleIterations = 12;
    IsometricMorphCore core;
    core.Setup(horse.X, gallop.X, horse.Cells, only);
    const MeshTopology& topo = core.Topology();
    DeformationGradientMorph start;
    start.Setup(topo, core.Source(), core.AlignedTarget(), PoissonWeights::Uniform,
      DeformationGradientMorph::PoolingWeight);
    RefinementOptions twelve;
    twelve.Iterations = 12;
    Points x = 0.5 * (core.Source() + core.AlignedTarget());
    RefineFromDeformationGradient(topo, start,
      0.5 * (EdgeLengths(topo, core.Source()) + EdgeLengths(topo, core.AlignedTarget())), Points(), 0.5, twelve, x);
    test::CheckAtMost(RelativeMaxDistance(core.Evaluate(0.5).Positions, x), 1e-10,
      "no iterations a frame: the frame at t = 1/2 is the middle frame refined with 12");
  }

  // Determinism: t = 0.5 is the same whatever came before, and whatever the
  // number of threads of the local step; with the middle frame too.
  test::CheckFrameDeterminism(horse, gallop, Refined(5), "N = 5");
  test::CheckFrameDeterminism(horse, gallop, middle, "N = 4 from a middle frame of 12");
  return test::Finish("TestRefinement");
}
