// SPDX-License-Identifier: BSD-3-Clause
// The pipeline face of vtkIsometricMorph: reported time steps and range, the
// requested time as the morph parameter, the output arrays, and that a new
// time reuses the per-input setup.
#include "MorphTestUtilities.h"
#include "vtkIsometricMorph.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <cmath>

namespace
{
// Counts progress events and keeps the last value.
class ProgressCount : public vtkCommand
{
public:
  static ProgressCount* New() { return new ProgressCount; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    this->Last = *static_cast<double*>(data);
    ++this->Count;
  }
  int Count = 0;
  double Last = -1.0;
};

// Asks the algorithm to abort at its first progress report, as ParaView's
// abort button does.
class AbortOnProgress : public vtkCommand
{
public:
  static AbortOnProgress* New() { return new AbortOnProgress; }
  void Execute(vtkObject* caller, unsigned long, void*) override
  {
    static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
  }
};
}

int main()
{
  auto horse0 = ReadPose("horse-gallop-0001.ply");
  auto horse1 = ReadPose("horse-gallop-0020.ply");
  vtkNew<vtkIsometricMorph> morph;
  morph->SetInputData(0, horse0);
  morph->SetTargetData(horse1);
  morph->UpdateInformation();
  vtkInformation* info = morph->GetOutputInformation(0);
  const int n = info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  test::Check(n == 21, "21 time steps by default, got " + std::to_string(n));
  const double* steps = info->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  for (int i = 0; i < n; ++i)
  {
    test::Check(std::abs(steps[i] - i / 20.0) < 1e-15, "time step " + std::to_string(i) + " is i / 20");
  }
  const double* range = info->Get(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  test::Check(range && range[0] == 0.0 && range[1] == 1.0, "time range [0, 1]");

  morph->SetNumberOfTimeSteps(5);
  morph->UpdateInformation();
  test::Check(morph->GetOutputInformation(0)->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()) == 5,
    "NumberOfTimeSteps = 5 reports 5 steps");

  morph->UpdateTimeStep(0.0);
  vtkNew<vtkPolyData> start;
  start->DeepCopy(morph->GetOutput());
  morph->UpdateTimeStep(0.5);
  vtkPolyData* mid = morph->GetOutput();
  test::Check(mid->GetNumberOfPoints() == 8431, "the output has the source's points");
  test::Check(mid->GetNumberOfCells() == 16843, "the output has the source's cells");
  test::Check(mid->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()) == 0.5, "DATA_TIME_STEP is 0.5");
  vtkDataArray* t = mid->GetFieldData()->GetArray("MorphTime");
  test::Check(t && t->GetTuple1(0) == 0.5, "field MorphTime is 0.5");
  const double moved = MaxPointDistance(mid, start);
  test::Check(moved > 0.05, "t = 0.5 differs from t = 0 (max displacement " + std::to_string(moved) + ")");
  const double startError = MaxPointDistance(start, horse0);
  test::Check(startError < 1e-6, "t = 0 reproduces the source (max distance " + std::to_string(startError) + ")");

  vtkDataArray* deviation = mid->GetCellData()->GetArray("EdgeLengthDeviation");
  vtkDataArray* spread = mid->GetPointData()->GetArray("ReconstructionSpread");
  test::Check(deviation && deviation->GetNumberOfTuples() == 16843, "cell array EdgeLengthDeviation");
  test::Check(spread && spread->GetNumberOfTuples() == 8431, "point array ReconstructionSpread");
  if (deviation && spread)
  {
    test::Check(deviation->GetRange()[1] > 0.0, "the horse is not exactly isometric: some deviation");
  }
  // The least-squares shape space spreads its triangle copies; the default
  // (refined) morph has none.
  vtkNew<vtkIsometricMorph> shapeSpace;
  shapeSpace->SetInputData(0, horse0);
  shapeSpace->SetTargetData(horse1);
  shapeSpace->SetMethodToShapeSpace();
  shapeSpace->Update();
  vtkDataArray* copies = shapeSpace->GetOutput()->GetPointData()->GetArray("ReconstructionSpread");
  test::Check(copies && copies->GetRange()[1] > 0.0, "ShapeSpace: some spread of triangle copies");

  // No requested time: MorphTime is used.
  vtkNew<vtkIsometricMorph> plain;
  plain->SetInputData(0, horse0);
  plain->SetTargetData(horse1);
  plain->SetMorphTime(0.25);
  plain->Update();
  vtkDataArray* pt = plain->GetOutput()->GetFieldData()->GetArray("MorphTime");
  test::Check(pt && pt->GetTuple1(0) == 0.25, "without a requested time MorphTime is used");

  // Paper reports its candidate counts.
  plain->SetMethodToShapeSpace();
  plain->SetReconstructionToPaper();
  plain->Update();
  vtkDataArray* counts = plain->GetOutput()->GetFieldData()->GetArray("MaxCandidatesPerPoint");
  test::Check(counts && counts->GetTuple1(0) > 1e6, "Paper reports compounding candidate counts");
  // Progress reaches the progress bar, and an abort leaves an empty output.
  vtkNew<vtkIsometricMorph> watched;
  watched->SetInputData(0, horse0);
  watched->SetTargetData(horse1);
  vtkNew<ProgressCount> progress;
  watched->AddObserver(vtkCommand::ProgressEvent, progress);
  watched->Update();
  test::Check(progress->Count >= 3, "progress reported during setup and frame (" +
      std::to_string(progress->Count) + " events)");
  test::Check(progress->Last == 1.0, "progress ends at 1");
  vtkNew<vtkIsometricMorph> aborted;
  aborted->SetInputData(0, horse0);
  aborted->SetTargetData(horse1);
  vtkNew<AbortOnProgress> stopper;
  aborted->AddObserver(vtkCommand::ProgressEvent, stopper);
  aborted->Update();
  test::Check(aborted->GetOutput()->GetNumberOfPoints() == 0, "an aborted update leaves an empty output");
  return test::Finish("TestMorphTimeSteps");
}
