// SPDX-License-Identifier: BSD-3-Clause
// Measures the morph as users get it (vtkIsometricMorph in a VTK pipeline):
// setup time, time per frame (median over frames spread over t), peak
// memory, and the metrics of SPEC.md at t = 0.25, 0.5, 0.75 plus Q/Q* over
// 11 frames, for each pose pair and method. Prints a table and writes CSV.
//
//   MorphBenchmark [--csv file] [--methods Linear,LeastSquares,Paper]
//                  [--frames 20] name source.ply target.ply [name source target ...]
#include "IsometricMorphCore.h"
#include "MorphMetrics.h"
#include "vtkIsometricMorph.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point a, Clock::time_point b)
{
  return std::chrono::duration<double>(b - a).count();
}

double PeakMegabytes()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

imorph::Points ToPoints(vtkPolyData* pd)
{
  imorph::Points x(3, pd->GetNumberOfPoints());
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
  {
    pd->GetPoint(i, x.col(i).data());
  }
  return x;
}

imorph::Triangles ToTriangles(vtkPolyData* pd)
{
  imorph::Triangles cells;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < pd->GetNumberOfCells(); ++c)
  {
    pd->GetCellPoints(c, ids);
    cells.push_back({ static_cast<int>(ids->GetId(0)), static_cast<int>(ids->GetId(1)),
      static_cast<int>(ids->GetId(2)) });
  }
  return cells;
}

vtkSmartPointer<vtkPolyData> Read(const std::string& file)
{
  vtkNew<vtkPLYReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkSmartPointer<vtkPolyData> pd = reader->GetOutput();
  return pd;
}

struct Row
{
  std::string Mesh, Method;
  long long Triangles = 0;
  // PeakMB: peak resident memory of the whole process so far.
  double Setup = 0, Frame = 0, PeakMB = 0, Q = 0, Endpoint = 0;
  imorph::FrameMetrics At[3];
  double MaxCandidates = 0, TotalCandidates = 0;
};
}

int main(int argc, char* argv[])
{
  std::string csv;
  std::vector<std::string> methods = { "Linear", "LeastSquares", "Paper" };
  int frames = 20;
  std::vector<std::string> args;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--csv" && i + 1 < argc)
    {
      csv = argv[++i];
    }
    else if (a == "--methods" && i + 1 < argc)
    {
      methods.clear();
      std::stringstream list(argv[++i]);
      for (std::string m; std::getline(list, m, ',');)
      {
        methods.push_back(m);
      }
    }
    else if (a == "--frames" && i + 1 < argc)
    {
      frames = std::max(1, std::atoi(argv[++i]));
    }
    else
    {
      args.push_back(a);
    }
  }
  if (args.empty() || args.size() % 3 != 0)
  {
    std::cerr << "usage: " << argv[0]
              << " [--csv file] [--methods Linear,LeastSquares,Paper] [--frames N]"
                 " name source.ply target.ply [...]\n";
    return 2;
  }
  std::cout << "vtkSMPTools backend: " << vtkSMPTools::GetBackend() << "\n";

  std::vector<Row> rows;
  for (size_t p = 0; p < args.size(); p += 3)
  {
    auto source = Read(args[p + 1]);
    auto target = Read(args[p + 2]);
    for (const std::string& method : methods)
    {
      Row row;
      row.Mesh = args[p];
      row.Method = method;
      row.Triangles = source->GetNumberOfCells();
      vtkNew<vtkIsometricMorph> morph;
      morph->SetInputData(0, source);
      morph->SetTargetData(target);
      if (method == "Linear")
      {
        morph->SetMethodToLinear();
      }
      else if (method == "Paper")
      {
        morph->SetReconstructionToPaper();
      }

      // Setup (alignment, encoding, dual tree, factorisation) timed on the
      // core with the filter's options; frames timed through the filter.
      {
        imorph::MorphOptions options;
        options.MorphMethod = method == "Linear" ? imorph::Method::Linear : imorph::Method::ShapeSpace;
        options.MorphReconstruction =
          method == "Paper" ? imorph::Reconstruction::Paper : imorph::Reconstruction::LeastSquares;
        const imorph::Points x0 = ToPoints(source), x1 = ToPoints(target);
        const imorph::Triangles cells = ToTriangles(source);
        imorph::IsometricMorphCore core;
        const auto t0 = Clock::now();
        core.Setup(x0, x1, cells, options);
        row.Setup = Seconds(t0, Clock::now());
      }
      morph->UpdateTimeStep(0.5);
      std::vector<double> times;
      for (int k = 0; k < frames; ++k)
      {
        const auto a = Clock::now();
        morph->UpdateTimeStep((k + 0.5) / frames);
        times.push_back(Seconds(a, Clock::now()));
      }
      std::nth_element(times.begin(), times.begin() + times.size() / 2, times.end());
      row.Frame = times[times.size() / 2];

      // Metrics, against the same alignment the filter used.
      imorph::IsometricMorphCore reference;
      imorph::MorphOptions options;
      options.MorphMethod = imorph::Method::Linear;
      reference.Setup(ToPoints(source), ToPoints(target), ToTriangles(source), options);
      const imorph::MeshTopology& topo = reference.Topology();
      const double ts[3] = { 0.25, 0.5, 0.75 };
      for (int k = 0; k < 3; ++k)
      {
        morph->UpdateTimeStep(ts[k]);
        row.At[k] = imorph::MeasureFrame(
          topo, reference.Source(), reference.AlignedTarget(), ToPoints(morph->GetOutput()), ts[k]);
        if (k == 1)
        {
          if (vtkDataArray* a = morph->GetOutput()->GetFieldData()->GetArray("MaxCandidatesPerPoint"))
          {
            row.MaxCandidates = a->GetTuple1(0);
          }
          if (vtkDataArray* a = morph->GetOutput()->GetFieldData()->GetArray("TotalCandidates"))
          {
            row.TotalCandidates = a->GetTuple1(0);
          }
        }
      }
      std::vector<imorph::Points> sampled;
      for (int k = 0; k <= 10; ++k)
      {
        morph->UpdateTimeStep(k / 10.0);
        sampled.push_back(ToPoints(morph->GetOutput()));
      }
      row.Q = imorph::IsometryRatio(topo, sampled);
      row.Endpoint = std::max(imorph::RelativeMaxDistance(sampled.front(), reference.Source()),
        imorph::RelativeMaxDistance(sampled.back(), reference.AlignedTarget()));
      row.PeakMB = PeakMegabytes();
      rows.push_back(row);

      std::printf("%-10s %-13s %8lld tris  setup %8.4f s  frame %8.5f s  rms(0.5) %.5f  max(0.5) %.3f"
                  "  Q/Q* %.3f  normal %.2f deg  area %.4f  volume %.4f  progress %.3f  end %.1e"
                  "  peak %.0f MB",
        row.Mesh.c_str(), row.Method.c_str(), row.Triangles, row.Setup, row.Frame,
        row.At[1].RelativeRmsLengthError, row.At[1].MaxRelativeLengthError, row.Q,
        row.At[1].MeanNormalAngle, row.At[1].AreaDrift, row.At[1].VolumeDrift, row.At[1].Progress,
        row.Endpoint, row.PeakMB);
      if (row.MaxCandidates > 0)
      {
        std::printf("  candidates max %.3g total %.3g", row.MaxCandidates, row.TotalCandidates);
      }
      std::printf("\n");
      std::fflush(stdout);
    }
  }

  if (!csv.empty())
  {
    std::ofstream out(csv);
    out << "mesh,method,triangles,setup_s,frame_s,peak_MB,q_ratio,endpoint_error";
    for (const char* t : { "0.25", "0.5", "0.75" })
    {
      for (const char* m : { "rms_length", "max_length", "mean_normal_deg", "max_normal_deg",
             "area_drift", "volume_drift", "progress" })
      {
        out << "," << m << "@" << t;
      }
    }
    out << ",max_candidates,total_candidates\n";
    for (const Row& r : rows)
    {
      out << r.Mesh << "," << r.Method << "," << r.Triangles << "," << r.Setup << "," << r.Frame << ","
          << r.PeakMB << "," << r.Q << "," << r.Endpoint;
      for (const imorph::FrameMetrics& m : r.At)
      {
        out << "," << m.RelativeRmsLengthError << "," << m.MaxRelativeLengthError << ","
            << m.MeanNormalAngle << "," << m.MaxNormalAngle << "," << m.AreaDrift << ","
            << m.VolumeDrift << "," << m.Progress;
      }
      out << "," << r.MaxCandidates << "," << r.TotalCandidates << "\n";
    }
    std::cout << "wrote " << csv << "\n";
  }
  return 0;
}
