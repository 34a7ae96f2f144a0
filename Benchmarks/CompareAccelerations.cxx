// SPDX-License-Identifier: BSD-3-Clause
// The refinement's two accelerations side by side (issue 15's candidates,
// Documentation/benchmark/REPORT.md): Anderson acceleration, the default,
// and quasi-Newton (L-BFGS) steps preconditioned by the global solve, at
// the same history and iteration counts, and the plain iteration for
// reference. Per variant, the frame at t = 0.5 (source's place): the RMS
// relative edge-length error, the final energy, the steps the safeguard
// rejected, and the median time of 5 frames (t = 0.3 ... 0.7) in ms:
//   acceleration <mesh> <accelerator> <N> rms <e> energy <E> rejected <r> frame_ms <t>
// accelerator: plain, anderson or quasi-newton.
//
//   CompareAccelerations MESH SOURCE.ply TARGET.ply [HISTORY]
#include "IsometricMorphCore.h"
#include "MorphMetrics.h"
#include "PlyMesh.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

using namespace imorph;

int main(int argc, char* argv[])
{
  if (argc != 4 && argc != 5)
  {
    std::cerr << "usage: CompareAccelerations MESH SOURCE.ply TARGET.ply [HISTORY]\n";
    return 2;
  }
  try
  {
    const int history = argc == 5 ? std::stoi(argv[4]) : 5;
    const PlyMesh a = ReadPly(argv[2]), b = ReadPly(argv[3]);
    struct Variant
    {
      const char* Name;
      int History;
      AccelerationMethod Kind;
    };
    const Variant variants[] = { { "plain", 0, AccelerationMethod::Anderson },
      { "anderson", history, AccelerationMethod::Anderson },
      { "quasi-newton", history, AccelerationMethod::QuasiNewton } };
    for (int iterations : { 5, 10, 15, 30 })
    {
      for (const Variant& v : variants)
      {
        MorphOptions options;
        options.MorphMethod = Method::Refined;
        options.Refinement.Iterations = iterations;
        options.Refinement.AccelerationHistory = v.History;
        options.Refinement.Acceleration = v.Kind;
        IsometricMorphCore core;
        core.Setup(a.X, b.X, a.Cells, options);
        const MorphFrame half = core.Evaluate(0.5);
        const FrameMetrics m =
          MeasureFrame(core.Topology(), core.Source(), core.AlignedTarget(), half.Positions, 0.5);
        std::vector<double> times;
        for (double t : { 0.3, 0.4, 0.5, 0.6, 0.7 })
        {
          const auto start = std::chrono::steady_clock::now();
          core.Evaluate(t);
          times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
        }
        std::nth_element(times.begin(), times.begin() + 2, times.end());
        std::printf("acceleration %s %s %d rms %.5g energy %.5g rejected %g frame_ms %.4g\n", argv[1], v.Name,
          iterations, m.RelativeRmsLengthError, half.Statistic("RefinementEnergy"),
          half.Statistic("RejectedAcceleratedSteps"), times[2]);
        std::fflush(stdout);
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
