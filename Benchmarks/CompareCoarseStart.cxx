// SPDX-License-Identifier: BSD-3-Clause
// Issue 15's coarse-to-fine candidate (Documentation/benchmark/REPORT.md):
// does the refinement converge slowly because of smooth error, which a
// coarse mesh could remove cheaply? At t = 0.5 (source's place), three
// kinds of start for the default's iterations:
// - gradient: the deformation-gradient frame (the default's start), at
//   N = 0, 5, 6, ..., 20 iterations, the curve the others are timed against;
// - converged: the same after 300 iterations, the floor of the oracles;
// - smoothed-<s>: the start plus its difference from the converged frame
//   smoothed with width s edge lengths, (I + s^2 L)^-1 with L the graph
//   Laplacian (each edge once): an oracle that shows which scales of the
//   start's error the iterations are slow to remove (plain iterations too);
// - on a coarse mesh (the source decimated by vtkDecimatePro, points kept
//   in place, so that both poses restrict to it), the displacement at its
//   points extended to the fine mesh harmonically (the graph Laplacian's
//   solve with them anchored): oracle-<r> to the converged frame, and
//   coarse-<r>-<Nc> to the coarse mesh's own refined morph with Nc
//   iterations, rigidly fitted onto the start there, the candidate, whose
//   time per frame is start_ms.
// Times are medians of 5 runs.
// Lines:
//   coarse <mesh> <start> <accelerator> <N> rms <e> start_ms <s> fine_ms <f>
//     points <p> triangles <t> setup_ms <ms>
// accelerator: AA5 (the default's) or plain; the coarse mesh's points and
// triangles, and its set-up per pair (decimation, the harmonic extension's
// factorisation, the coarse morph's set-up), 0 where there is none.
//
//   CompareCoarseStart MESH SOURCE.ply TARGET.ply
#include "IsometricMorphCore.h"
#include "IsometricRefinement.h"
#include "MorphMetrics.h"
#include "PlyMesh.h"
#include "RigidAlignment.h"
#include "ShapeSpaceEncoding.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkDecimatePro.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <Eigen/SparseCholesky>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

using namespace imorph;

namespace
{
using Clock = std::chrono::steady_clock;

double MsSince(Clock::time_point since)
{
  return std::chrono::duration<double, std::milli>(Clock::now() - since).count();
}

// The median time of 5 calls of f, in ms.
template <typename F>
double MedianMs(const F& f)
{
  std::vector<double> times;
  for (int k = 0; k < 5; ++k)
  {
    const auto since = Clock::now();
    f();
    times.push_back(MsSince(since));
  }
  std::nth_element(times.begin(), times.begin() + 2, times.end());
  return times[2];
}

// The mesh decimated by `reduction` (0.95: a twentieth of the triangles),
// its points kept in place: its triangles over its points, and in `kept`
// the fine point of each.
Triangles Decimate(const Points& x, const Triangles& cells, double reduction, std::vector<int>& kept)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName("FinePoint");
  for (Eigen::Index i = 0; i < x.cols(); ++i)
  {
    points->InsertNextPoint(x(0, i), x(1, i), x(2, i));
    ids->InsertNextValue(i);
  }
  vtkNew<vtkCellArray> polys;
  for (const Triangle& c : cells)
  {
    const vtkIdType p[3] = { c[0], c[1], c[2] };
    polys->InsertNextCell(3, p);
  }
  vtkNew<vtkPolyData> mesh;
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  mesh->GetPointData()->AddArray(ids);
  vtkNew<vtkDecimatePro> decimate;
  decimate->SetInputData(mesh);
  decimate->SetTargetReduction(reduction);
  decimate->PreserveTopologyOn();
  decimate->SplittingOff();
  decimate->BoundaryVertexDeletionOff();
  // Any vertex may go, wherever it sits: the level is judged by its result.
  decimate->SetFeatureAngle(180.0);
  decimate->SetMaximumError(VTK_DOUBLE_MAX);
  decimate->Update();
  vtkPolyData* out = decimate->GetOutput();
  auto* fine = vtkIdTypeArray::SafeDownCast(out->GetPointData()->GetArray("FinePoint"));
  if (!fine)
  {
    throw std::runtime_error("the decimation lost the point ids");
  }
  kept.resize(out->GetNumberOfPoints());
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    kept[i] = static_cast<int>(fine->GetValue(i));
  }
  Triangles coarse;
  auto it = vtk::TakeSmartPointer(out->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n = 0;
    const vtkIdType* p = nullptr;
    it->GetCurrentCell(n, p);
    if (n == 3)
    {
      coarse.push_back({ static_cast<int>(p[0]), static_cast<int>(p[1]), static_cast<int>(p[2]) });
    }
  }
  return coarse;
}

Points Restrict(const Points& x, const std::vector<int>& kept)
{
  Points r(3, static_cast<Eigen::Index>(kept.size()));
  for (size_t i = 0; i < kept.size(); ++i)
  {
    r.col(i) = x.col(kept[i]);
  }
  return r;
}

// d smoothed with width s edges: (I + s^2 L)^-1 d, L the graph Laplacian
// with each edge once.
Points Smoothed(const MeshTopology& topo, const Points& d, double s)
{
  std::vector<Eigen::Triplet<double>> entries;
  for (int i = 0; i < topo.NumberOfPoints; ++i)
  {
    entries.emplace_back(i, i, 1.0);
  }
  const double w = s * s;
  for (const auto& e : topo.Edges)
  {
    entries.emplace_back(e[0], e[0], w);
    entries.emplace_back(e[1], e[1], w);
    entries.emplace_back(e[0], e[1], -w);
    entries.emplace_back(e[1], e[0], -w);
  }
  Eigen::SparseMatrix<double> a(topo.NumberOfPoints, topo.NumberOfPoints);
  a.setFromTriplets(entries.begin(), entries.end());
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(a);
  return solver.solve(Eigen::MatrixX3d(d.transpose())).transpose();
}
}

int main(int argc, char* argv[])
{
  if (argc != 4)
  {
    std::cerr << "usage: CompareCoarseStart MESH SOURCE.ply TARGET.ply\n";
    return 2;
  }
  try
  {
    const char* name = argv[1];
    const double t = 0.5;
    const PlyMesh a = ReadPly(argv[2]), b = ReadPly(argv[3]);
    MorphOptions options;
    options.MorphMethod = Method::Refined;
    IsometricMorphCore core;
    core.Setup(a.X, b.X, a.Cells, options);
    const MeshTopology& topo = core.Topology();
    const Points& x0 = core.Source();
    const Points& x1 = core.AlignedTarget();
    // The default's start and targets, as RefinedMethod makes them.
    DeformationGradientMorph gradient;
    gradient.Setup(topo, x0, x1, options.Refinement.PoissonWeighting, DeformationGradientMorph::PoolingWeight);
    EncodedPoses encoded(topo, x0, x1, options.ArcWeighting);
    const Eigen::VectorXd lengths = encoded.LengthsAt(t).Lengths;
    Points start = (1.0 - t) * x0 + t * x1;
    gradient.Evaluate(topo, t, start);

    auto refined = [&](const Points& from, int iterations, int history) {
      Points x = from;
      RefinementOptions r = options.Refinement;
      r.Iterations = iterations;
      r.AccelerationHistory = history;
      if (iterations > 0)
      {
        RefineTowardShapeSpace(topo, gradient, lengths, Points(), t, r, x);
      }
      return x;
    };
    struct Level
    {
      size_t Points = 0, Triangles = 0;
      double SetupMs = 0.0;
    };
    auto report = [&](const std::string& kind, const Points& from, double startMs, int iterations, int history,
                    const Level& level) {
      Points x;
      const double fineMs = MedianMs([&] { x = refined(from, iterations, history); });
      std::printf("coarse %s %s %s %d rms %.5g start_ms %.4g fine_ms %.4g points %zu triangles %zu setup_ms %.4g\n",
        name, kind.c_str(), history > 0 ? "AA5" : "plain", iterations,
        MeasureFrame(topo, x0, x1, x, t).RelativeRmsLengthError, startMs, fineMs, level.Points, level.Triangles,
        level.SetupMs);
      std::fflush(stdout);
    };
    const Level noLevel;
    const int history = options.Refinement.AccelerationHistory;
    const int iterations = options.Refinement.Iterations;
    for (int n = 0; n <= 20; n = n == 0 ? 5 : n + 1)
    {
      report("gradient", start, 0.0, n, history, noLevel);
    }
    report("gradient", start, 0.0, iterations, 0, noLevel);
    const Points converged = refined(start, 300, history);
    std::printf("coarse %s converged AA5 300 rms %.5g start_ms 0 fine_ms 0 points 0 triangles 0 setup_ms 0\n", name,
      MeasureFrame(topo, x0, x1, converged, t).RelativeRmsLengthError);
    for (double s : { 1.0, 2.0, 4.0, 8.0, 16.0 })
    {
      const Points from = start + Smoothed(topo, converged - start, s);
      const std::string kind = "smoothed-" + std::to_string(static_cast<int>(s));
      report(kind, from, 0.0, iterations, history, noLevel);
      report(kind, from, 0.0, iterations, 0, noLevel);
    }
    for (double reduction : { 0.8, 0.95 })
    {
      const auto since = Clock::now();
      std::vector<int> kept;
      const Triangles coarseCells = Decimate(x0, topo.Cells, reduction, kept);
      // The kept points, and any in no triangle (which has no equation).
      std::vector<bool> anchored(topo.NumberOfPoints, true);
      for (const Triangle& c : topo.Cells)
      {
        for (int v : c)
        {
          anchored[v] = false;
        }
      }
      for (int v : kept)
      {
        anchored[v] = true;
      }
      const LeastSquaresStitching harmonic(topo, anchored);
      const Points zeroEdges = Points::Zero(3, 3 * static_cast<Eigen::Index>(topo.Cells.size()));
      const Points startAtKept = Restrict(start, kept);
      // The start plus the harmonic extension of its difference from `atKept`.
      auto corrected = [&](const Points& atKept) {
        Points d = Points::Zero(3, topo.NumberOfPoints);
        for (size_t i = 0; i < kept.size(); ++i)
        {
          d.col(kept[i]) = atKept.col(i) - start.col(kept[i]);
        }
        harmonic.StitchEdges(topo, zeroEdges, d);
        return Points(start + d);
      };
      Level level{ kept.size(), coarseCells.size(), MsSince(since) };
      // Each coarse morph's set-up is the same but for its iterations: the
      // first one's is the level's.
      std::vector<IsometricMorphCore> coarse(2);
      const int coarseIterations[2] = { 10, 30 };
      for (int k = 0; k < 2; ++k)
      {
        const auto coarseSince = Clock::now();
        MorphOptions o = options;
        o.Align = false; // the poses are the fine ones, aligned already
        o.Refinement.Iterations = coarseIterations[k];
        coarse[k].Setup(Restrict(x0, kept), Restrict(x1, kept), coarseCells, o);
        level.SetupMs += k == 0 ? MsSince(coarseSince) : 0.0;
      }
      const std::string percent = std::to_string(static_cast<int>(100.0 * reduction + 0.5));
      report("oracle-" + percent, corrected(Restrict(converged, kept)), 0.0, iterations, history, level);
      for (int k = 0; k < 2; ++k)
      {
        // Fitted rigidly onto the start at the coarse points: what the two
        // differ by as a whole is no error of the coarse morph's, and its
        // harmonic extension would not be rigid.
        Points from;
        const double startMs = MedianMs([&] {
          const Points coarseFrame = coarse[k].Evaluate(t).Positions;
          from = corrected(AlignRigidly(coarseFrame, startAtKept).Apply(coarseFrame));
        });
        report("coarse-" + percent + "-" + std::to_string(coarseIterations[k]), from, startMs, iterations, history,
          level);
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
