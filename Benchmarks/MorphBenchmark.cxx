// SPDX-License-Identifier: BSD-3-Clause
// Measures one method on one pose pair as users get it (vtkIsometricMorph in
// a VTK pipeline), in a process of its own so that its peak memory is its
// own: setup time, time per frame (median over frames spread over t), peak
// memory, the metrics of Documentation/metrics.md at t = 0.25, 0.5, 0.75 and Q/Q* over 11
// frames; and, for scale, the bare vtkPolyDataNormals pass on the same mesh
// with the same vtkSMPTools backend. Prints one line and appends a CSV row.
// --timing-only skips the metrics and writes only the times (the rows of
// the benchmark's interleaved scaling rounds).
//
//   MorphBenchmark --mesh NAME SOURCE.ply TARGET.ply --method METHOD
//                  [--frames 20] [--solver cholmod|ldlt] [--csv FILE]
//                  [--iterations N] [--acceleration H] [--normal-weight W]
//                  [--middle-iterations M] [--timing-only]
// METHOD: Linear, LeastSquares, Paper (ShapeSpace reconstructions),
// DeformationGradient, Refined (the default morph; N and W its settings).
#include "IsometricMorphCore.h"
#include "MorphMetrics.h"
#include "vtkIsometricMorph.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace
{
using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point a)
{
  return std::chrono::duration<double>(Clock::now() - a).count();
}

// A weight as %g prints it (0.2, not 0.200000), for the variant's label.
std::string Compact(double v)
{
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

double Median(std::vector<double> v)
{
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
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
  cells.reserve(pd->GetNumberOfCells());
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

double Field(vtkPolyData* pd, const char* name)
{
  vtkDataArray* a = pd->GetFieldData()->GetArray(name);
  return a ? a->GetTuple1(0) : 0.0;
}

// A CSV file gets its header only when it is new.
bool IsEmptyOrMissing(const std::string& path)
{
  std::ifstream probe(path);
  return !probe.good() || probe.peek() == std::ifstream::traits_type::eof();
}
}

int main(int argc, char* argv[])
{
  std::string mesh, sourceFile, targetFile, method = "LeastSquares", csv, solver;
  int frames = 20;
  int iterations = -1;       // Refined: -1 keeps the filter's default
  int acceleration = -1;     // Refined: Anderson history, -1 keeps the filter's default
  double normalWeight = 0.0; // Refined: pull toward the SLERP normals
  int middle = 0;            // Refined: iterations of the middle frame every frame starts from
  bool timingOnly = false;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--mesh" && i + 3 < argc)
    {
      mesh = argv[++i];
      sourceFile = argv[++i];
      targetFile = argv[++i];
    }
    else if (a == "--method" && i + 1 < argc)
    {
      method = argv[++i];
    }
    else if (a == "--frames" && i + 1 < argc)
    {
      frames = std::max(1, std::atoi(argv[++i]));
    }
    else if (a == "--csv" && i + 1 < argc)
    {
      csv = argv[++i];
    }
    else if (a == "--iterations" && i + 1 < argc)
    {
      iterations = std::atoi(argv[++i]);
    }
    else if (a == "--acceleration" && i + 1 < argc)
    {
      acceleration = std::atoi(argv[++i]);
    }
    else if (a == "--normal-weight" && i + 1 < argc)
    {
      normalWeight = std::atof(argv[++i]);
    }
    else if (a == "--middle-iterations" && i + 1 < argc)
    {
      middle = std::atoi(argv[++i]);
    }
    else if (a == "--solver" && i + 1 < argc)
    {
      solver = argv[++i];
    }
    else if (a == "--timing-only")
    {
      timingOnly = true;
    }
  }
  if (mesh.empty())
  {
    std::cerr << "usage: " << argv[0]
              << " --mesh NAME SOURCE.ply TARGET.ply --method METHOD [--frames N]"
                 " [--solver cholmod|ldlt] [--csv FILE] [--iterations N] [--acceleration H]"
                 " [--normal-weight W] [--middle-iterations M] [--timing-only]\n";
    return 2;
  }
  if (!solver.empty())
  {
    // The solver is chosen per build by default; the environment overrides it
    // so both can be measured with one build.
    setenv("ISOMETRICMORPH_SOLVER", solver.c_str(), 1);
  }

  auto source = Read(sourceFile);
  auto target = Read(targetFile);
  const long long triangles = source->GetNumberOfCells();

  // The yardstick: the bare normals pass every user knows, timed between the
  // frames as well as before them, so that both see the same machine (this
  // kind of shared virtual machine drifts by tens of percent within a run).
  std::vector<double> normalsTimes;
  auto timeNormals = [&]() {
    vtkNew<vtkPolyDataNormals> normals;
    normals->SetInputData(source);
    normals->SplittingOff();
    normals->ConsistencyOff();
    const auto t0 = Clock::now();
    normals->Update();
    normalsTimes.push_back(Seconds(t0));
  };
  for (int k = 0; k < 3; ++k)
  {
    timeNormals();
  }

  vtkNew<vtkIsometricMorph> morph;
  morph->SetInputData(0, source);
  morph->SetTargetData(target);
  if (method == "Linear")
  {
    morph->SetMethodToLinear();
  }
  else if (method == "LeastSquares")
  {
    morph->SetMethodToShapeSpace();
  }
  else if (method == "Paper")
  {
    morph->SetMethodToShapeSpace();
    morph->SetReconstructionToPaper();
  }
  else if (method == "DeformationGradient")
  {
    morph->SetMethodToDeformationGradient();
  }
  else if (method == "Refined")
  {
    morph->SetMethodToRefined();
    if (iterations >= 0)
    {
      morph->SetRefinementIterations(iterations);
    }
    if (acceleration >= 0)
    {
      morph->SetAccelerationHistory(acceleration);
    }
    morph->SetNormalWeight(normalWeight);
    morph->SetMiddleFrameIterations(middle);
  }
  else
  {
    std::cerr << "unknown method " << method << "\n";
    return 2;
  }

  // The first update sets the morph up and computes one frame; the setup is
  // that time less a frame's (the median of the frames below).
  const auto firstUpdate = Clock::now();
  morph->UpdateTimeStep(0.5);
  const double setupAndFrame = Seconds(firstUpdate);
  std::vector<double> times;
  for (int k = 0; k < frames; ++k)
  {
    const auto t0 = Clock::now();
    morph->UpdateTimeStep((k + 0.5) / frames);
    times.push_back(Seconds(t0));
    timeNormals();
  }
  const double frame = Median(times);
  const double setup = std::max(0.0, setupAndFrame - frame);
  const double normalsPass = Median(normalsTimes);
  const std::string label = method == "Refined"
    ? method + "-N" + std::to_string(morph->GetRefinementIterations()) +
      (morph->GetAccelerationHistory() > 0 ? "-AA" + std::to_string(morph->GetAccelerationHistory()) : "") +
      (normalWeight > 0 ? "-pull" + Compact(normalWeight) : "") +
      (morph->GetMiddleFrameIterations() > 0 ? "-M" + std::to_string(morph->GetMiddleFrameIterations()) : "")
    : method;
  if (timingOnly)
  {
    // Refined rows name their variant (Refined-N10-AA5), so that rounds of
    // two variants can be told apart.
    std::printf("%-12s %-20s %8lld tris  frame %9.5f s (%5.2f normals)  [timing only]\n",
      mesh.c_str(), label.c_str(), triangles, frame, frame / normalsPass);
    if (!csv.empty())
    {
      const bool fresh = IsEmptyOrMissing(csv);
      std::ofstream out(csv, std::ios::app);
      if (fresh)
      {
        out << "mesh,method,triangles,normals_s,setup_s,frame_s\n";
      }
      out << mesh << "," << label << "," << triangles << "," << normalsPass << "," << setup << ","
          << frame << "\n";
    }
    return 0;
  }

  // Metrics against the same alignment the filter uses.
  const imorph::MeshTopology topo =
    imorph::MeshTopology::Build(static_cast<int>(source->GetNumberOfPoints()), ToTriangles(source));
  const imorph::Points x0 = ToPoints(source);
  const imorph::Points x1 = imorph::AlignRigidly(ToPoints(target), x0).Apply(ToPoints(target));
  // The metrics compare a frame with the SLERP of the aligned poses' normals
  // and with their points (docs/metrics.md), so the frames measured stay in
  // the source's place: carried along the rigid motion between the poses, as
  // the timed frames are, every normal would also be turned by the part of
  // that motion at t (on the hand, 5 degrees of the mean normal deviation).
  morph->InterpolateRigidMotionOff();
  imorph::FrameMetrics at[3];
  double maxCandidates = 0.0, totalCandidates = 0.0;
  const double ts[3] = { 0.25, 0.5, 0.75 };
  for (int k = 0; k < 3; ++k)
  {
    morph->UpdateTimeStep(ts[k]);
    at[k] = imorph::MeasureFrame(topo, x0, x1, ToPoints(morph->GetOutput()), ts[k]);
    if (k == 1)
    {
      maxCandidates = Field(morph->GetOutput(), "MaxCandidatesPerPoint");
      totalCandidates = Field(morph->GetOutput(), "TotalCandidates");
    }
  }
  std::vector<imorph::Points> sampled;
  for (int k = 0; k <= 10; ++k)
  {
    morph->UpdateTimeStep(k / 10.0);
    sampled.push_back(ToPoints(morph->GetOutput()));
  }
  const double q = imorph::IsometryRatio(topo, sampled);
  const double endpoint = std::max(imorph::RelativeMaxDistance(sampled.front(), x0),
    imorph::RelativeMaxDistance(sampled.back(), x1));
  sampled.clear();
  const double peak = PeakMegabytes();
  const std::string backend = vtkSMPTools::GetBackend();
  const char* solverUsed = method == "Linear" || method == "Paper" ? "-"
    : (std::getenv("ISOMETRICMORPH_SOLVER") ? std::getenv("ISOMETRICMORPH_SOLVER")
                                            : (imorph::HaveCholmod() ? "cholmod" : "ldlt"));

  std::printf("%-12s %-20s %8lld tris  setup %8.4f s (%5.2f normals)  frame %9.5f s (%5.2f normals)"
              "  rms(0.5) %.5f  Q/Q* %.3f  peak %7.0f MB (%.2f KB/tri)  [%s, %s]\n",
    mesh.c_str(), label.c_str(), triangles, setup, setup / normalsPass, frame, frame / normalsPass,
    at[1].RelativeRmsLengthError, q, peak, peak * 1024.0 / triangles, backend.c_str(), solverUsed);

  if (!csv.empty())
  {
    std::string header = "mesh,method,iterations,acceleration,normal_weight,middle_iterations,triangles,backend,"
                         "solver,normals_s,setup_s,frame_s,peak_MB,q_ratio,endpoint_error";
    for (const char* t : { "0.25", "0.5", "0.75" })
    {
      for (const char* m : { "rms_length", "max_length", "p99_length", "mean_normal_deg", "max_normal_deg",
             "area_drift", "volume_drift", "progress" })
      {
        header += std::string(",") + m + "@" + t;
      }
    }
    header += ",max_candidates,total_candidates";
    const bool fresh = IsEmptyOrMissing(csv);
    if (!fresh)
    {
      // Rows appended under another header would be read under the wrong names.
      std::ifstream in(csv);
      std::string existing;
      std::getline(in, existing);
      if (existing != header)
      {
        std::cerr << csv << ": its header is not this benchmark's; write to a new file\n";
        return 1;
      }
    }
    std::ofstream out(csv, std::ios::app);
    if (fresh)
    {
      out << header << "\n";
    }
    out << mesh << "," << method << ","
        << (method == "Refined" ? morph->GetRefinementIterations() : 0) << ","
        << (method == "Refined" ? morph->GetAccelerationHistory() : 0) << ","
        << (method == "Refined" ? normalWeight : 0.0) << "," << (method == "Refined" ? morph->GetMiddleFrameIterations() : 0) << ","
        << triangles << "," << backend << ","
        << solverUsed << ","
        << normalsPass << "," << setup << "," << frame << "," << peak << "," << q << "," << endpoint;
    for (const imorph::FrameMetrics& m : at)
    {
      out << "," << m.RelativeRmsLengthError << "," << m.MaxRelativeLengthError << ","
          << m.P99RelativeLengthError << "," << m.MeanNormalAngle << "," << m.MaxNormalAngle << "," << m.AreaDrift << ","
          << m.VolumeDrift << "," << m.Progress;
    }
    out << "," << maxCandidates << "," << totalCandidates << "\n";
  }
  return 0;
}
